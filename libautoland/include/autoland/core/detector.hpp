// One interface for every landing-site detector (the paper's method and the baselines), and a registry
// that maps method names to factories, so that tools and evaluation never switch on a method name.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/site_list.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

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
  // Wall time of the method's stages for this frame (milliseconds, in order), empty when it has none.
  std::vector<std::pair<std::string, double>> stage_ms;
};

using ParamList = std::vector<std::pair<std::string, double>>;

// The value of the parameter called name, or fallback when the list has none of that name.
double paramOr(const ParamList& params, const std::string& name, double fallback);

// Scored candidates out of frames; some detectors keep state over a sequence.
// Implementations are not thread-safe: use one instance per thread.
class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string name() const = 0;
  virtual ParamList params() const = 0;         // every parameter, for sites.json
  virtual DetectorOutput process(const DetectorFrame& frame) = 0;
  virtual void reset() {}                        // forget the sequence state
  virtual SiteListParams siteListParams() const { return SiteListParams(); }
  virtual double uavRadius() const = 0;          // metres, for drawing footprints
};

// How a detector is asked for: a preset name ("" = the method's default) and parameter overrides by
// the names of params(). A factory throws std::invalid_argument on an unknown preset or parameter.
struct DetectorConfig {
  std::string preset;
  std::map<std::string, double> overrides;
  std::map<std::string, std::string> files;  // e.g. {"model": path} for a learned detector
};

using DetectorFactory = std::function<std::unique_ptr<Detector>(const DetectorConfig&)>;

// Thread-safe for concurrent create() once registration is over.
class DetectorRegistry {
 public:
  void add(const std::string& name, const std::string& description, DetectorFactory factory);
  // Throws std::invalid_argument listing the known names when `name` is unknown.
  std::unique_ptr<Detector> create(const std::string& name, const DetectorConfig& config) const;
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;
  std::string description(const std::string& name) const;

 private:
  struct Entry {
    std::string description;
    DetectorFactory factory;
  };
  std::map<std::string, Entry> entries_;
};

// The process-wide registry, with the detectors of autoland::core ("mittal") registered.
// Other libraries add theirs with their own register function (e.g. the baselines).
DetectorRegistry& detectorRegistry();

// The paper's method behind the interface. Maps: J_DE, J_FL, J_N, J_EC, J.
std::unique_ptr<Detector> makeMittalDetector(const DetectorConfig& config);

}  // namespace autoland
