#include <autoland/baselines/baselines.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/datasets/baseline_jobs.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/files.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <cmath>

namespace autoland::datasets {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

TrainReport trainHinzmann(const fs::path& dataset, const fs::path& model, int max_frames) {
  const io::DatasetReader reader(dataset);
  cv::Mat train_x, held_x;
  std::vector<int> train_y, held_y;
  TrainReport report;
  for (const std::string& scene : reader.info().scenes) {
    auto frames = reader.frames(scene);
    if (max_frames > 0 && static_cast<int>(frames.size()) > max_frames) frames.resize(max_frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const cv::Mat rgb = reader.loadRgb(scene, frames[i]), sem = reader.loadSemantic(scene, frames[i]);
      if (rgb.empty() || sem.empty()) continue;
      ++report.frames;
      const bool held = report.frames % 5 == 0;
      baselines::collectTrainingPatches(rgb, sem, 32, held ? held_x : train_x, held ? held_y : train_y);
    }
  }
  if (report.frames == 0) throw io::IoError(dataset.string() + ": no frame has both rgb and semantic images to train on");
  if (train_y.size() < 10) throw std::invalid_argument("too few labelled patches to train on (" + std::to_string(train_y.size()) + ")");
  baselines::TextureClassifier forest;
  forest.train(train_x, train_y);
  std::size_t right = 0;
  for (int r = 0; r < held_x.rows; ++r) {
    const std::vector<float> f(held_x.ptr<float>(r), held_x.ptr<float>(r) + baselines::kTextureFeatureCount);
    right += (forest.probability(f) >= 0.5f) == (held_y[static_cast<std::size_t>(r)] == 1);
  }
  report.patches = train_y.size() + held_y.size();
  for (int y : train_y) report.positives += y;
  for (int y : held_y) report.positives += y;
  report.held_out = held_y.size();
  report.held_out_accuracy = held_y.empty() ? 0.0 : static_cast<double>(right) / held_y.size();
  forest.save(model.string());
  return report;
}

namespace {

// The shared footprint test: centre and a ring of 16 vertical probes.
template <class Probe>
bool footprintSafe(const Eigen::Vector3d& p, double radius, const Probe& probe) {
  double z0 = 0;
  if (!probe(p.x(), p.y(), &z0) || std::fabs(z0 - p.z()) > 0.10) return false;
  std::vector<Eigen::Vector3d> pts{{p.x(), p.y(), z0}};
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * kPi * k / 16.0, x = p.x() + radius * std::cos(a), y = p.y() + radius * std::sin(a);
    double z = 0;
    if (!probe(x, y, &z) || std::fabs(z - z0) > 0.05) return false;
    pts.emplace_back(x, y, z);
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : pts) cov += (q - mean) * (q - mean).transpose();
  const Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  return std::acos(std::min(1.0, std::fabs(n.z()))) <= degToRad(15.0);
}

class AnalyticOracle final : public SafetyOracle {
 public:
  explicit AnalyticOracle(sim::AnalyticWorld w) : world_(std::move(w)) {}
  bool safe(const Eigen::Vector3d& p, double r) const override {
    return footprintSafe(p, r, [&](double x, double y, double* z) {
      double t;
      if (!world_.castRay({x, y, 500.0}, {0, 0, -1}, &t, nullptr, nullptr)) return false;
      *z = 500.0 - t;
      return true;
    });
  }

 private:
  sim::AnalyticWorld world_;
};

class MeshOracle final : public SafetyOracle {
 public:
  explicit MeshOracle(const scenes::Scene& s) : renderer_(s, {}, LightSettings()) {}
  bool safe(const Eigen::Vector3d& p, double r) const override {
    return footprintSafe(p, r, [&](double x, double y, double* z) { return renderer_.surfaceBelow(x, y, z, nullptr); });
  }

 private:
  EmbreeRenderer renderer_;
};

struct GridAxis {
  std::string name;
  std::vector<double> values;
};

std::vector<GridAxis> gridFor(const std::string& method) {
  if (method == "mittal") return {{"threshold", {0.6, 0.72, 0.8}}, {"canny_low_m", {0.04, 0.08}}};
  if (method == "park") return {{"sigma_f_m", {0.03, 0.05, 0.1}}, {"max_deviation_m", {0.05, 0.1}}};
  if (method == "forster") return {{"tau_h_m", {0.03, 0.05, 0.08}}, {"cell_m", {0.1, 0.2}}};
  if (method == "hinzmann") return {{"p_min", {0.3, 0.5, 0.7}}, {"r_max_m", {0.03, 0.05}}};
  throw std::invalid_argument("no tuning grid for method '" + method + "'");
}

}  // namespace

std::unique_ptr<SafetyOracle> safetyOracleFor(const fs::path& dataset, const std::string& scene_id) {
  const fs::path recipe = dataset / scene_id / "scene.json";
  json j;
  try {
    j = json::parse(io::readTextFile(recipe));
  } catch (const json::parse_error& e) {
    throw io::IoError(recipe.string() + ": not valid JSON (" + e.what() + ")");
  }
  const std::string format = j.value("format", std::string());
  if (format == "autoland-analytic-world") {
    return std::make_unique<AnalyticOracle>(sim::AnalyticWorld::named(j.at("world").get<std::string>(), j.at("seed").get<std::uint64_t>()));
  }
  if (format == "autoland-scene" && j.value("preset", std::string()) != "import") {
    scenes::SceneParams p = scenes::SceneParams::forPreset(j.at("preset").get<std::string>());
    p.seed = j.at("seed").get<std::uint64_t>();
    for (auto it = j.at("params").begin(); it != j.at("params").end(); ++it) {
      if (it.key() == "ramp_angles_deg") p.ramp_angles_deg = it.value().get<std::vector<double>>();
      else p.set(it.key(), it.value().get<double>());
    }
    return std::make_unique<MeshOracle>(scenes::generateScene(p));
  }
  throw io::IoError(recipe.string() + ": the scene cannot be rebuilt for ground truth (format '" + format + "')");
}

std::map<std::string, double> readParamsJson(const fs::path& path) {
  json j;
  try {
    j = json::parse(io::readTextFile(path));
  } catch (const json::parse_error& e) {
    throw io::IoError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("params") || !j.at("params").is_object()) {
    throw io::IoError(path.string() + ": expected an object with a \"params\" object");
  }
  std::map<std::string, double> out;
  for (auto it = j.at("params").begin(); it != j.at("params").end(); ++it) {
    if (!it.value().is_number()) throw io::IoError(path.string() + ": params." + it.key() + " must be a number");
    out[it.key()] = it.value().get<double>();
  }
  return out;
}

TuneResult tuneDetector(const std::string& method, const DetectorConfig& base, const fs::path& dataset, const fs::path& out_json) {
  const std::vector<GridAxis> grid = gridFor(method);
  const io::DatasetReader reader(dataset);
  struct Scene {
    std::string id;
    std::vector<io::FrameRecord> frames;
    std::unique_ptr<SafetyOracle> oracle;
  };
  std::vector<Scene> scenes_;
  TuneResult result;
  for (const std::string& id : reader.info().scenes) {
    Scene s;
    s.id = id;
    for (const auto& f : reader.frames(id)) {
      if (f.position % 2 == 0) s.frames.push_back(f);  // the tuning split: even positions
    }
    s.oracle = safetyOracleFor(dataset, id);
    result.frames += s.frames.size();
    scenes_.push_back(std::move(s));
  }
  if (result.frames == 0) throw std::invalid_argument("the tuning split (frames at even positions) is empty");
  // Every grid point.
  std::vector<std::size_t> idx(grid.size(), 0);
  while (true) {
    DetectorConfig cfg = base;
    std::map<std::string, double> point;
    for (std::size_t a = 0; a < grid.size(); ++a) point[grid[a].name] = grid[a].values[idx[a]];
    for (const auto& [k, v] : point) cfg.overrides[k] = v;
    auto det = detectorRegistry().create(method, cfg);
    std::size_t safe = 0;
    for (const Scene& s : scenes_) {
      det->reset();
      for (const auto& rec : s.frames) {
        DetectorFrame f;
        f.frame_id = rec.frame_id;
        f.camera = reader.info().camera;
        f.T_W_C = rec.T_W_C;
        f.depth_m = reader.loadDepth(s.id, rec);
        f.rgb = reader.loadRgb(s.id, rec);
        const DetectorOutput out = det->process(f);
        if (!out.candidates.empty() && s.oracle->safe(out.candidates.front().p_W, det->uavRadius())) ++safe;
      }
    }
    const double rate = static_cast<double>(safe) / result.frames;
    result.tried.emplace_back(point, rate);
    if (result.tried.size() == 1 || rate > result.best_rate) {
      result.best_rate = rate;
      result.best = point;
    }
    std::size_t a = 0;
    while (a < grid.size() && ++idx[a] == grid[a].values.size()) idx[a++] = 0;
    if (a == grid.size()) break;
  }
  ojson j;
  j["method"] = method;
  j["params"] = result.best;
  j["safe_rate"] = result.best_rate;
  j["frames"] = result.frames;
  j["split"] = "frames at even positions";
  ojson tried = ojson::array();
  for (const auto& [point, rate] : result.tried) tried.push_back({{"params", point}, {"safe_rate", rate}});
  j["grid"] = tried;
  io::writeFileAtomic(out_json, j.dump(2) + "\n");
  return result;
}

}  // namespace autoland::datasets
