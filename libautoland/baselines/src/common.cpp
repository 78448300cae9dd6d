#include <autoland/base/check.hpp>
#include <autoland/baselines/baselines.hpp>

namespace autoland::baselines {

const ParamTable<CommonParams>& CommonParams::table() {
  using P = CommonParams;
  static const ParamTable<P> t = {
      {"uav_radius_m", "m", 1e-3, 50, "UAV footprint radius R", [](P& p) -> ParamRef { return &p.uav_radius_m; }},
      {"margin", "", 0, 5, "R_eff = R (1 + margin)", [](P& p) -> ParamRef { return &p.margin; }},
      {"max_sites", "", 1, 10000, "sites per frame after NMS at 2 R_eff", [](P& p) -> ParamRef { return &p.max_sites; }},
      {"min_range_m", "m", 0, 1e4, "nearer depth is no measurement", [](P& p) -> ParamRef { return &p.min_range_m; }},
      {"max_range_m", "m", 0, 1e5, "farther depth is no measurement", [](P& p) -> ParamRef { return &p.max_range_m; }},
      {"min_safe_score", "", 0, 1, "a site scoring at least this is called safe (lost link, operating point)",
       [](P& p) -> ParamRef { return &p.min_safe_score; }},
  };
  return t;
}

void CommonParams::validate(const std::string& who) const {
  checkParams(*this, table(), who);
  checkRange(who, "max_range_m", max_range_m, min_range_m + 1e-6, 1e5);
}

}  // namespace autoland::baselines
