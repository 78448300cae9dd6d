#include <autoland/baselines/baselines.hpp>
#include <autoland/core/check.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoland::baselines {

ParamList listFields(const FieldList& fields) {
  ParamList out;
  for (const auto& [name, ptr] : fields) out.emplace_back(name, *ptr);
  return out;
}

void setField(const FieldList& fields, const std::string& name, double value, const std::string& who) {
  for (const auto& [n, ptr] : fields) {
    if (n == name) {
      if (!std::isfinite(value)) throw std::invalid_argument(who + ": " + name + " must be finite");
      *ptr = value;
      return;
    }
  }
  throw std::invalid_argument(who + ": unknown parameter '" + name + "'");
}

void CommonParams::addFields(FieldList& f) {
  f.emplace_back("uav_radius_m", &uav_radius_m);
  f.emplace_back("margin", &margin);
  f.emplace_back("max_sites", &max_sites);
  f.emplace_back("min_range_m", &min_range_m);
  f.emplace_back("max_range_m", &max_range_m);
}

void CommonParams::validate(const std::string& who) const {
  auto check = [&](const char* n, double v, double lo, double hi) { checkRange(who, n, v, lo, hi); };
  check("uav_radius_m", uav_radius_m, 1e-3, 50.0);
  check("margin", margin, 0.0, 5.0);
  check("max_sites", max_sites, 1.0, 10000.0);
  check("min_range_m", min_range_m, 0.0, 1e4);
  check("max_range_m", max_range_m, min_range_m + 1e-6, 1e5);
}

std::vector<Candidate> greedyNms(std::vector<Candidate> c, double radius_m, int k) {
  std::stable_sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  std::vector<Candidate> out;
  const double r2 = radius_m * radius_m;
  for (const Candidate& x : c) {
    if (static_cast<int>(out.size()) >= k) break;
    bool near = false;
    for (const Candidate& y : out) {
      if ((x.p_W - y.p_W).squaredNorm() < r2) {
        near = true;
        break;
      }
    }
    if (!near) out.push_back(x);
  }
  return out;
}

}  // namespace autoland::baselines
