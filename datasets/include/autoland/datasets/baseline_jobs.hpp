// `autoland train hinzmann` and `autoland tune`: the baselines' learned and tuned parts, over datasets.
#pragma once

#include <autoland/core/detector.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace autoland::datasets {

struct TrainReport {
  std::size_t frames = 0;
  std::size_t patches = 0;
  std::size_t positives = 0;
  std::size_t held_out = 0;
  double held_out_accuracy = 0.0;
};

// Patches of every frame's RGB, labelled by its semantic image (docs/baselines.md, Hinzmann step 2);
// every fifth frame (by order) is held out for the reported accuracy; the forest is trained on the rest
// and written as a versioned model file. Throws io::IoError or std::invalid_argument.
TrainReport trainHinzmann(const std::filesystem::path& dataset, const std::filesystem::path& model, int max_frames = 0);

// Is a UAV of radius R safe at p_W? A ring of vertical rays at R around it against the scene's exact
// geometry: every ray hits within 5 cm of the centre's height and the ring's plane is at most 15 deg.
class SafetyOracle {
 public:
  virtual ~SafetyOracle() = default;
  virtual bool safe(const Eigen::Vector3d& p_W, double radius_m) const = 0;
};
// The oracle of a dataset's scene: its analytic world (autoland dataset analytic) or its mesh (scene.ply
// beside scene.json, via Embree). Throws io::IoError when the scene cannot be rebuilt.
std::unique_ptr<SafetyOracle> safetyOracleFor(const std::filesystem::path& dataset, const std::string& scene_id);

struct TuneResult {
  std::map<std::string, double> best;  // the overrides with the best safe-site rate
  double best_rate = 0.0;
  std::vector<std::pair<std::map<std::string, double>, double>> tried;  // every grid point and its rate
  std::size_t frames = 0;
};

// Grid search over the method's main parameters on the tuning split (frames at even positions) for the
// best safe-site rate of the top-1 candidate per frame. Writes PARAMS.json: {"method", "params",
// "safe_rate", "frames", "grid"}; `autoland detect --params` reads "params".
TuneResult tuneDetector(const std::string& method, const DetectorConfig& base, const std::filesystem::path& dataset,
                        const std::filesystem::path& out_json);

// The "params" object of a PARAMS.json as overrides. Throws io::IoError naming the file.
std::map<std::string, double> readParamsJson(const std::filesystem::path& path);

}  // namespace autoland::datasets
