#include <autoland/core/detector.hpp>
#include <autoland/core/mittal_detector.hpp>

#include <mutex>
#include <stdexcept>

namespace autoland {

void DetectorRegistry::add(const std::string& name, const std::string& description,
                           DetectorFactory factory) {
  if (name.empty() || !factory) throw std::invalid_argument("DetectorRegistry::add: empty name or factory");
  entries_[name] = Entry{description, std::move(factory)};
}

std::unique_ptr<Detector> DetectorRegistry::create(const std::string& name,
                                                   const DetectorConfig& config) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.first;
    throw std::invalid_argument("unknown detector method '" + name + "' (known: " + known + ")");
  }
  return it->second.factory(config);
}

bool DetectorRegistry::contains(const std::string& name) const { return entries_.count(name) > 0; }

std::vector<std::string> DetectorRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

std::string DetectorRegistry::description(const std::string& name) const {
  const auto it = entries_.find(name);
  return it == entries_.end() ? std::string() : it->second.description;
}

DetectorRegistry& detectorRegistry() {
  static DetectorRegistry registry;
  static std::once_flag once;
  std::call_once(once, [] {
    registry.add("mittal",
                 "the paper's costmap detector (depth accuracy, flatness, steepness, energy)",
                 makeMittalDetector);
  });
  return registry;
}

double paramOr(const ParamList& params, const std::string& name, double fallback) {
  for (const auto& [n, v] : params) {
    if (n == name) return v;
  }
  return fallback;
}

namespace {

class MittalAdapter final : public Detector {
 public:
  explicit MittalAdapter(const MittalParams& params) : detector_(params) {}
  std::string name() const override { return "mittal"; }
  ParamList params() const override { return detector_.params().list(); }
  SiteListParams siteListParams() const override { return detector_.params().sites; }
  double uavRadius() const override { return detector_.params().uav_radius_m; }

  DetectorOutput process(const DetectorFrame& frame) override {
    MittalResult r = detector_.detect(frame.depth_m, frame.camera, frame.T_W_C);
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

}  // namespace autoland
