#include <autoland/base/check.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/io/pictures.hpp>

#include <Eigen/Dense>
#include <opencv2/imgcodecs.hpp>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::eval {

const ParamTable<TruthParams>& TruthParams::table() {
  using P = TruthParams;
  static const ParamTable<P> t = {
      {"cell_m", "m", 0.005, 1, "grid spacing", [](P& p) -> ParamRef { return &p.cell_m; }},
      {"uav_radius_m", "m", 0.01, 10, "UAV radius R", [](P& p) -> ParamRef { return &p.uav_radius_m; }},
      {"margin_m", "m", 0, 10, "added to R for the footprint", [](P& p) -> ParamRef { return &p.margin_m; }},
      {"max_slope_deg", "deg", 0, 89, "steepest landable plane", [](P& p) -> ParamRef { return &p.max_slope_deg; }},
      {"roughness_m", "m", 0, 10, "largest deviation from the plane inside the footprint",
       [](P& p) -> ParamRef { return &p.roughness_m; }},
      {"ring_m", "m", 0, 10, "width of the obstacle ring around the footprint", [](P& p) -> ParamRef { return &p.ring_m; }},
      {"clearance_m", "m", 0, 100, "an obstacle rises more than this above the plane", [](P& p) -> ParamRef { return &p.clearance_m; }},
  };
  return t;
}

void TruthParams::validate() const { checkParams(*this, table(), "TruthParams"); }

bool LandabilityMap::cellOf(double x, double y, int* col, int* row) const {
  const int c = static_cast<int>(std::lround((x - x0) / cell)), r = static_cast<int>(std::lround((y - y0) / cell));
  if (c < 0 || r < 0 || c >= landable.cols || r >= landable.rows) return false;
  *col = c;
  *row = r;
  return true;
}

bool LandabilityMap::landableAt(double x, double y) const {
  int c = 0, r = 0;
  return cellOf(x, y, &c, &r) && landable.at<unsigned char>(r, c) != 0;
}

namespace {

// The footprint rule of one cell (computeLandability, unlandableAt): footprint and ring offsets, and the plane fit's
// pseudo-inverse, the same for every full footprint.
struct CellJudge {
  explicit CellJudge(const TruthParams& p) : p(p) {
    const double rf = p.uav_radius_m + p.margin_m, rr = rf + p.ring_m;
    kr = static_cast<int>(std::ceil(rr / p.cell_m));
    for (int dy = -kr; dy <= kr; ++dy) {
      for (int dx = -kr; dx <= kr; ++dx) {
        const double d = std::hypot(dx, dy) * p.cell_m;
        if (d <= rf) foot.emplace_back(dx, dy);
        else if (d <= rr) ring.emplace_back(dx, dy);
      }
    }
    Eigen::MatrixXd A(foot.size(), 3);
    for (std::size_t i = 0; i < foot.size(); ++i) A.row(static_cast<Eigen::Index>(i)) << foot[i].x * p.cell_m, foot[i].y * p.cell_m, 1.0;
    pinv = (A.transpose() * A).inverse() * A.transpose();  // 3 x n
    max_grad = std::tan(p.max_slope_deg * M_PI / 180.0);
  }

  // Why the cell (c, r), at least kr from the map's edge, is not landable; kNone when it is. z: scratch of foot's
  // size. debris: the whole footprint is Rocks or Houses.
  Unlandable operator()(const LandabilityMap& m, int c, int r, Eigen::VectorXd& z, bool* debris) const {
    bool ok = true, bears = true, measured = true;
    *debris = true;
    for (std::size_t i = 0; i < foot.size() && ok; ++i) {
      const float h = m.height.at<float>(r + foot[i].y, c + foot[i].x);
      const unsigned char cls = m.semantic.at<unsigned char>(r + foot[i].y, c + foot[i].x);
      if (!std::isfinite(h)) ok = false;
      measured &= cls != kUnmeasuredClass;
      z[static_cast<Eigen::Index>(i)] = h;
      bears &= cls != static_cast<unsigned char>(SemanticClass::kTrees) && cls != static_cast<unsigned char>(SemanticClass::kFlora) &&
               cls != static_cast<unsigned char>(SemanticClass::kSky) && cls != 255;
      *debris &= cls == static_cast<unsigned char>(SemanticClass::kRocks) || cls == static_cast<unsigned char>(SemanticClass::kHouses);
    }
    if (!ok) return Unlandable::kNoSurface;
    if (!measured) return Unlandable::kUnmeasured;
    if (!bears) return Unlandable::kVegetation;
    const Eigen::Vector3d plane = pinv * z;  // z = a x + b y + c around the cell
    Unlandable fails = Unlandable::kNone;
    if (std::hypot(plane[0], plane[1]) > max_grad) fails = Unlandable::kSlope;
    if (fails == Unlandable::kNone) {
      double dev = 0;
      for (std::size_t i = 0; i < foot.size(); ++i) {
        dev = std::max(dev, std::fabs(z[static_cast<Eigen::Index>(i)] - (plane[0] * foot[i].x * p.cell_m + plane[1] * foot[i].y * p.cell_m + plane[2])));
      }
      if (dev > p.roughness_m) fails = Unlandable::kRoughness;
    }
    if (fails == Unlandable::kNone) {
      for (const cv::Point& o : ring) {
        const float h = m.height.at<float>(r + o.y, c + o.x);
        if (std::isfinite(h) && h - (plane[0] * o.x * p.cell_m + plane[1] * o.y * p.cell_m + plane[2]) > p.clearance_m) {
          return Unlandable::kObstacle;
        }
      }
      return Unlandable::kNone;
    }
    // The footprint's own geometry fails: a step where neighbouring cells of it part by more than twice the roughness
    // allowed (the plane over a step tilts, so a step reads as slope or roughness to the fit).
    for (const cv::Point& f : foot) {
      const float h = m.height.at<float>(r + f.y, c + f.x);
      if ((f.x < kr && std::fabs(h - m.height.at<float>(r + f.y, c + f.x + 1)) > 2.0 * p.roughness_m) ||
          (f.y < kr && std::fabs(h - m.height.at<float>(r + f.y + 1, c + f.x)) > 2.0 * p.roughness_m)) {
        return Unlandable::kStep;
      }
    }
    return fails;
  }

  const TruthParams& p;
  int kr = 0;
  std::vector<cv::Point> foot, ring;
  Eigen::MatrixXd pinv;
  double max_grad = 0;
};

}  // namespace

std::string unlandableName(Unlandable u) {
  switch (u) {
    case Unlandable::kNone: return "landable";
    case Unlandable::kNoSurface: return "no surface";
    case Unlandable::kVegetation: return "vegetation";
    case Unlandable::kSlope: return "slope";
    case Unlandable::kStep: return "step";
    case Unlandable::kRoughness: return "roughness";
    case Unlandable::kObstacle: return "obstacle";
    case Unlandable::kNotJudged: return "not judged";
    case Unlandable::kUnmeasured: return "unmeasured";
  }
  return "?";
}

Unlandable unlandableAt(const LandabilityMap& map, double x, double y) {
  int c = 0, r = 0;
  if (!map.cellOf(x, y, &c, &r) || !map.judgedCell(c, r)) return Unlandable::kNotJudged;
  const CellJudge judge(map.params);
  if (judge.kr > map.border) return Unlandable::kNotJudged;
  Eigen::VectorXd z(static_cast<Eigen::Index>(judge.foot.size()));
  bool debris = false;
  return judge(map, c, r, z, &debris);
}

LandabilityMap computeLandability(const scenes::Scene& scene, const TruthParams& p, const cv::Rect2d& region) {
  p.validate();
  if (scene.triangleCount() == 0) throw std::invalid_argument("computeLandability: the scene has no triangles");
  const datasets::EmbreeRenderer rt(scene, {}, datasets::LightSettings());
  cv::Rect2d area = region;
  if (area.width <= 0 || area.height <= 0) {
    const auto b = scene.bounds();
    area = cv::Rect2d(b.min().x(), b.min().y(), b.sizes().x(), b.sizes().y());
  }
  return computeLandability(sceneProbe(rt, scene), area, p);
}

SurfaceProbe sceneProbe(const datasets::EmbreeRenderer& rt, const scenes::Scene& scene) {
  std::vector<bool> unmeasured;
  for (const auto& o : scene.objects()) {
    if (o.kind != "survey_filled") continue;
    if (unmeasured.size() <= static_cast<std::size_t>(o.instance)) unmeasured.resize(static_cast<std::size_t>(o.instance) + 1, false);
    unmeasured[static_cast<std::size_t>(o.instance)] = true;
  }
  return [&rt, unmeasured](double x, double y, double* z, std::uint8_t* cls) {
    std::int32_t inst = 0;
    if (!rt.surfaceBelow(x, y, z, nullptr, cls, &inst)) return false;
    if (inst >= 0 && static_cast<std::size_t>(inst) < unmeasured.size() && unmeasured[static_cast<std::size_t>(inst)]) *cls = kUnmeasuredClass;
    return true;
  };
}

LandabilityMap computeLandability(const SurfaceProbe& probe, const cv::Rect2d& area, const TruthParams& p) {
  p.validate();
  if (!(area.width > 0 && area.height > 0)) throw std::invalid_argument("computeLandability: the region is empty");
  LandabilityMap m;
  m.params = p;
  m.cell = p.cell_m;
  m.x0 = area.x + 0.5 * p.cell_m;
  m.y0 = area.y + 0.5 * p.cell_m;
  const int nx = std::max(1, static_cast<int>(std::floor(area.width / p.cell_m)));
  const int ny = std::max(1, static_cast<int>(std::floor(area.height / p.cell_m)));
  if (static_cast<double>(nx) * ny > 4.0e8) throw std::invalid_argument("computeLandability: the grid would exceed 4e8 cells");
  m.height.create(ny, nx, CV_32FC1);
  m.semantic.create(ny, nx, CV_8UC1);
  tbb::parallel_for(0, ny, [&](int r) {
    for (int c = 0; c < nx; ++c) {
      double z = 0;
      std::uint8_t cls = 255;
      const bool hit = probe(m.x0 + c * p.cell_m, m.y0 + r * p.cell_m, &z, &cls);
      m.height.at<float>(r, c) = hit ? static_cast<float>(z) : std::numeric_limits<float>::quiet_NaN();
      m.semantic.at<unsigned char>(r, c) = hit ? cls : 255;
    }
  });
  const CellJudge judge(p);
  m.landable = cv::Mat::zeros(ny, nx, CV_8UC1);
  m.mission = cv::Mat::zeros(ny, nx, CV_8UC1);
  m.border = judge.kr;
  tbb::parallel_for(judge.kr, std::max(judge.kr, ny - judge.kr), [&](int r) {
    Eigen::VectorXd z(static_cast<Eigen::Index>(judge.foot.size()));
    for (int c = judge.kr; c < nx - judge.kr; ++c) {
      bool debris = false;
      if (judge(m, c, r, z, &debris) != Unlandable::kNone) continue;
      m.landable.at<unsigned char>(r, c) = 255;
      if (debris) m.mission.at<unsigned char>(r, c) = 255;
    }
  });
  return m;
}

cv::Mat frameMask(const LandabilityMap& map, const cv::Mat& depth, const PinholeCamera& cam, const Eigen::Isometry3d& T,
                  double tol, cv::Mat* judged) {
  checkDepthImage(depth, cam, "frameMask");
  cv::Mat mask = cv::Mat::zeros(depth.size(), CV_8UC1);
  if (judged) *judged = cv::Mat::zeros(depth.size(), CV_8UC1);
  for (int v = 0; v < depth.rows; ++v) {
    const float* d = depth.ptr<float>(v);
    unsigned char* out = mask.ptr<unsigned char>(v);
    unsigned char* seen = judged ? judged->ptr<unsigned char>(v) : nullptr;
    for (int u = 0; u < depth.cols; ++u) {
      if (!std::isfinite(d[u]) || d[u] <= 0.0f) continue;
      const Eigen::Vector3d p = T * cam.backProject(u, v, d[u]);
      int c = 0, r = 0;
      if (!map.cellOf(p.x(), p.y(), &c, &r) || !map.judgedCell(c, r)) continue;
      const float h = map.height.at<float>(r, c);
      if (!std::isfinite(h)) continue;
      if (seen) seen[u] = 255;
      if (std::fabs(p.z() - h) <= tol && map.landable.at<unsigned char>(r, c)) out[u] = 255;
    }
  }
  return mask;
}

void writeLandability(const LandabilityMap& m, const std::filesystem::path& dir) {
  ensureWritableDirectory(dir);
  cv::Mat picture(m.landable.size(), CV_8UC3);
  for (int r = 0; r < picture.rows; ++r) {
    for (int c = 0; c < picture.cols; ++c) {
      const unsigned char cls = m.semantic.at<unsigned char>(r, c);
      cv::Vec3b col(0, 0, 0);
      if (m.mission.at<unsigned char>(r, c)) col = cv::Vec3b(255, 255, 0);        // cyan (BGR)
      else if (m.landable.at<unsigned char>(r, c)) col = cv::Vec3b(60, 200, 60);   // green
      else if (cls < kClasses.size()) {
        const auto& k = kClasses[cls].color;
        col = cv::Vec3b(k[2] / 3, k[1] / 3, k[0] / 3);
      }
      picture.at<cv::Vec3b>(picture.rows - 1 - r, c) = col;  // north up
    }
  }
  cv::Mat mask;
  cv::flip(m.landable, mask, 0);
  std::vector<unsigned char> exr;
  cv::Mat height;
  cv::flip(m.height, height, 0);
  if (!cv::imencode(".exr", height, exr)) throw IoError("cannot encode height.exr");
  nlohmann::ordered_json j;
  j["format"] = "autoland-landability";
  j["version"] = 1;
  j["georeference"] = {{"x0_m", m.x0}, {"y0_m", m.y0}, {"cell_m", m.cell}, {"columns", m.landable.cols}, {"rows", m.landable.rows},
                       {"unjudged_border_cells", m.border},
                       {"images", "row 0 is the northernmost row (largest y); the column index grows with x"}};
  j["params"] = {{"uav_radius_m", m.params.uav_radius_m}, {"margin_m", m.params.margin_m}, {"max_slope_deg", m.params.max_slope_deg},
                 {"roughness_m", m.params.roughness_m}, {"ring_m", m.params.ring_m}, {"clearance_m", m.params.clearance_m}};
  j["landable_cells"] = cv::countNonZero(m.landable);
  j["mission_relevant_cells"] = cv::countNonZero(m.mission);
  j["files"] = {{"landable", "landable.png"}, {"mission", "mission.png"}, {"semantic", "semantic.png"}, {"height", "height.exr"},
                {"picture", "landability.png"}};
  cv::Mat mission, semantic;
  cv::flip(m.mission, mission, 0);
  cv::flip(m.semantic, semantic, 0);
  io::writePng(dir / "landable.png", mask);
  io::writePng(dir / "mission.png", mission);
  io::writePng(dir / "semantic.png", semantic);
  io::writePng(dir / "landability.png", picture);
  writeFileAtomic(dir / "height.exr", exr.data(), exr.size());
  writeFileAtomic(dir / "truth.json", j.dump(2) + "\n");  // last: the map counts once its description is there
}

LandabilityMap readLandability(const std::filesystem::path& dir) {
  const std::filesystem::path json_path = dir / "truth.json";
  const std::string where = json_path.string();
  const nlohmann::json j = readJsonFile(json_path);
  checkFormat(j, where, "autoland-landability", 1);
  LandabilityMap m;
  const nlohmann::json& g = jsonKey(j, "georeference", where);
  m.x0 = jsonNumber(g, "x0_m", where);
  m.y0 = jsonNumber(g, "y0_m", where);
  m.cell = jsonNumber(g, "cell_m", where);
  m.params.cell_m = m.cell;
  m.border = jsonInt(g, "unjudged_border_cells", where);
  const int cols = jsonInt(g, "columns", where), rows = jsonInt(g, "rows", where);
  const nlohmann::json& pj = jsonKey(j, "params", where);
  m.params.uav_radius_m = jsonNumber(pj, "uav_radius_m", where);
  m.params.margin_m = jsonNumber(pj, "margin_m", where);
  m.params.max_slope_deg = jsonNumber(pj, "max_slope_deg", where);
  m.params.roughness_m = jsonNumber(pj, "roughness_m", where);
  m.params.ring_m = jsonNumber(pj, "ring_m", where);
  m.params.clearance_m = jsonNumber(pj, "clearance_m", where);
  const auto image = [&](const char* name, int type) {
    const std::filesystem::path path = dir / name;
    cv::Mat img = std::filesystem::exists(path) ? cv::imread(path.string(), cv::IMREAD_UNCHANGED) : cv::Mat();
    if (img.empty()) throw IoError(path.string() + ": missing or not an image (a landability map needs it)");
    if (img.type() != type || img.cols != cols || img.rows != rows) {
      throw IoError(path.string() + ": not a " + std::to_string(cols) + "x" + std::to_string(rows) + " map of the type truth.json describes");
    }
    cv::Mat out;
    cv::flip(img, out, 0);  // stored north up
    return out;
  };
  m.landable = image("landable.png", CV_8UC1);
  m.mission = image("mission.png", CV_8UC1);
  m.semantic = image("semantic.png", CV_8UC1);
  m.height = image("height.exr", CV_32FC1);
  return m;
}

}  // namespace autoland::eval
