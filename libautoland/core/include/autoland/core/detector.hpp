// One interface for every landing-site detector (the paper's method and the baselines), and a registry
// that maps method names to factories and to everything a caller needs to know about a method (its
// presets, its emergency preset, its tuning grid, its colour, the files it needs), so that tools and
// evaluation never switch on a method name.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/site_list.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace autoland {

// One frame in: views of the caller's images, no copies.
struct DetectorFrame {
  std::string frame_id;
  cv::Mat depth_m;   // CV_32FC1 planar depth z_C in metres (required)
  cv::Mat rgb;       // CV_8UC3 in RGB order, or empty
  PinholeCamera camera;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  // CV_32FC1 sigma of each depth pixel in metres (0 = unknown), or empty: exact depth, or a sensor of unknown
  // noise (autoland/core/depth_noise.hpp: depthSigmaMap). A method may use it; every method's candidates
  // carry it (Detector::process).
  cv::Mat depth_sigma_m;
  // The depth may hold gross errors beyond its sigma: a stereo matcher's wrong matches (a disparity off by a pixel at
  // 1.5 px puts a point metres away). A terrain map then lets a cell show a hazard only once a second look confirms it.
  bool depth_outliers = false;
};

// A picture-ready map of a detector: CV_32FC1 in [0, 1] (1 = best), invalid pixels 0.
struct NamedMap {
  std::string name;  // e.g. "J_FL"; used in file names
  cv::Mat map;
};

struct DetectorOutput {
  std::vector<Candidate> candidates;  // best first, scores in [0, 1]
  std::vector<NamedMap> maps;         // optional, valid until the next process() call
  cv::Mat valid;                      // CV_8UC1 valid-depth mask of the frame, optional
  // Index into maps of the per-pixel decision map (higher = more landable), the one that evaluation
  // scores against the ground-truth mask; -1 when the method has none in the image.
  int decision_map = -1;
  // Sites the method judged and refused (the terrain map's resolved-unsafe ones, best first), for evaluation: no
  // caller lands on them. Empty for a per-frame detector.
  std::vector<Candidate> refused;
  // Wall time of the method's stages for this frame (milliseconds, in order), empty when it has none.
  std::vector<std::pair<std::string, double>> stage_ms;
};

// Scored candidates out of frames; some detectors keep state over a sequence.
// Implementations are not thread-safe: use one instance per thread.
class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string name() const = 0;
  virtual ParamList params() const = 0;         // every parameter, for sites.json
  // Runs the method (run()), then gives every candidate the method left without sigma the sigma of the frame's
  // depth at its pixel (attachDepthSigma, with the default flatness tolerance). Throws what run() throws.
  DetectorOutput process(const DetectorFrame& frame);
  virtual void reset() {}                        // forget the sequence state
  // True when a frame's output depends on the frames before it (a map built over the sequence): such a
  // detector must see every frame of a sequence in order (a sharded evaluation keeps its sequences whole).
  virtual bool keepsSequenceState() const { return false; }
  virtual SiteListParams siteListParams() const { return SiteListParams(); }
  virtual double uavRadius() const = 0;          // metres, for drawing footprints
  // The lowest score of a site that the method calls safe: its decision threshold, or the method's own
  // minimum safe score (the lost-link choice, precision and recall at the method's operating point).
  virtual double minSafeScore() const = 0;

 protected:
  // The method itself: candidates, best first, with scores in [0, 1]. A method that knows better than the
  // default what its flatness test resolves fills the candidates' sigma fields itself.
  virtual DetectorOutput run(const DetectorFrame& frame) = 0;
};

// How a detector is asked for: a preset name ("" = the method's default) and parameter overrides by
// the names of params(). A factory throws std::invalid_argument on an unknown preset or parameter.
struct DetectorConfig {
  std::string preset;
  std::map<std::string, double> overrides;
  std::map<std::string, std::string> files;  // by the keys of DetectorInfo::files, e.g. {"model": path}
};

using DetectorFactory = std::function<std::unique_ptr<Detector>(const DetectorConfig&)>;

// One axis of a tuning grid: a parameter and the values to try.
struct TuningAxis {
  std::string name;
  std::vector<double> values;
};

// A file a method reads (config.files[key]), e.g. hinzmann's "model".
struct DetectorFile {
  std::string key;
  std::string doc;
  bool required = false;  // without it the method refuses to run (else it runs degraded, and says so)
};

// Everything the tools, the evaluation and the tuner know of a method, kept beside its implementation.
struct DetectorInfo {
  std::string name;
  std::string description;
  std::vector<std::string> presets;    // names config.preset accepts; the first is the default
  std::string emergency_preset;        // the preset for the low-battery situation; "" = the method has none
  std::vector<TuningAxis> tuning_grid;  // what `autoland tune` searches
  std::array<unsigned char, 3> colour_rgb = {200, 200, 200};  // marks on pictures (the paper's colours)
  std::string colour_hex = "#777777";  // a darker shade of the same hue for lines on a white page
  std::vector<DetectorFile> files;
  std::vector<ParamDoc> params;        // the default preset's parameters
  DetectorFactory factory;
};

// Thread-safe for concurrent create() once registration is over.
class DetectorRegistry {
 public:
  // Throws std::invalid_argument on an empty name, no factory, or a name already taken.
  void add(DetectorInfo info);
  // Checks the preset against the method's presets and the files against the ones it reads, then calls
  // its factory. Throws std::invalid_argument listing the known names when `name` is unknown.
  std::unique_ptr<Detector> create(const std::string& name, const DetectorConfig& config) const;
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;
  // Throws std::invalid_argument listing the known names when `name` is unknown.
  const DetectorInfo& info(const std::string& name) const;

 private:
  std::map<std::string, DetectorInfo> entries_;
};

// The paper's method behind the interface (presets sim, real, emergency). Maps: J_DE, J_FL, J_N, J_EC, J.
DetectorInfo mittalDetectorInfo();
std::unique_ptr<Detector> makeMittalDetector(const DetectorConfig& config);

}  // namespace autoland
