#include <autoland/core/depth_noise.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/mittal_detector.hpp>

#include <algorithm>
#include <stdexcept>

namespace autoland {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void DetectorRegistry::add(DetectorInfo info) {
  if (info.name.empty() || !info.factory) throw std::invalid_argument("DetectorRegistry::add: empty name or factory");
  if (entries_.count(info.name)) throw std::invalid_argument("DetectorRegistry::add: '" + info.name + "' is registered already");
  const std::string name = info.name;
  entries_.emplace(name, std::move(info));
}

const DetectorInfo& DetectorRegistry::info(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw std::invalid_argument("unknown detector method '" + name + "' (known: " + joined(names()) + ")");
  return it->second;
}

std::unique_ptr<Detector> DetectorRegistry::create(const std::string& name, const DetectorConfig& config) const {
  const DetectorInfo& i = info(name);
  if (!config.preset.empty() && std::find(i.presets.begin(), i.presets.end(), config.preset) == i.presets.end()) {
    throw std::invalid_argument(name + ": no preset '" + config.preset + "' (" +
                                (i.presets.size() > 1 ? "presets: " + joined(i.presets) : "this method has only its defaults") + ")");
  }
  for (const auto& file : config.files) {
    const std::string& key = file.first;  // a plain name: a lambda cannot capture a structured binding in C++17
    const bool known = std::any_of(i.files.begin(), i.files.end(), [&](const DetectorFile& f) { return f.key == key; });
    if (!known) throw std::invalid_argument(name + ": reads no '" + key + "' file");
  }
  for (const DetectorFile& f : i.files) {
    const auto it = config.files.find(f.key);
    if (f.required && (it == config.files.end() || it->second.empty())) {
      throw std::invalid_argument(name + ": needs its '" + f.key + "' file (" + f.doc + ")");
    }
  }
  return i.factory(config);
}

bool DetectorRegistry::contains(const std::string& name) const { return entries_.count(name) > 0; }

std::vector<std::string> DetectorRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

DetectorOutput Detector::process(const DetectorFrame& frame) {
  DetectorOutput out = run(frame);
  attachDepthSigma(out.candidates, frame.depth_sigma_m, frame.camera, frame.T_W_C);
  return out;
}

namespace {

class MittalAdapter final : public Detector {
 public:
  explicit MittalAdapter(const MittalParams& params) : detector_(params) {}
  std::string name() const override { return "mittal"; }
  ParamList params() const override { return detector_.params().list(); }
  SiteListParams siteListParams() const override { return detector_.params().sites; }
  double uavRadius() const override { return detector_.params().uav_radius_m; }
  double minSafeScore() const override { return detector_.params().threshold; }

  DetectorOutput run(const DetectorFrame& frame) override {
    MittalResult r;
    detector_.detect(frame.depth_m, frame.camera, frame.T_W_C, r, frame.depth_sigma_m);
    DetectorOutput out;
    out.candidates = std::move(r.candidates);
    const MittalMaps& m = *r.maps;
    out.maps = {{"J_DE", m.J_DE}, {"J_FL", m.J_FL}, {"J_N", m.J_N}, {"J_EC", m.J_EC}, {"J", m.J}};
    out.valid = m.valid;
    out.decision_map = 4;
    out.stage_ms = std::move(r.stage_ms);
    return out;
  }

 private:
  MittalDetector detector_;
};

}  // namespace

std::unique_ptr<Detector> makeMittalDetector(const DetectorConfig& config) {
  MittalParams params = MittalParams::preset(config.preset);
  // The UAV radius first, since it also sets the default NMS radius that an override may change.
  if (const auto it = config.overrides.find("uav_radius_m"); it != config.overrides.end()) {
    params.set(it->first, it->second);
  }
  for (const auto& [key, value] : config.overrides) {
    if (key != "uav_radius_m") params.set(key, value);
  }
  params.validate();
  return std::make_unique<MittalAdapter>(params);
}

DetectorInfo mittalDetectorInfo() {
  DetectorInfo i;
  i.name = "mittal";
  i.description = "the paper's costmap detector (depth accuracy, flatness, steepness, energy)";
  i.presets = {"sim", "real", "emergency", "stereo"};
  i.emergency_preset = "emergency";
  i.tuning_grid = {{"threshold", {0.6, 0.72, 0.8}}, {"canny_low_m", {0.04, 0.08}}};
  i.colour_rgb = {0, 255, 255};
  i.colour_hex = "#00b8c8";
  i.params = paramDocs(MittalParams::sim(), MittalParams::table());
  i.factory = makeMittalDetector;
  return i;
}

}  // namespace autoland
