#include <autoland/config.hpp>
#include <autoland/detectors/all.hpp>
#if AUTOLAND_BUILD_BASELINES
#include <autoland/baselines/baselines.hpp>
#endif

#include <mutex>

namespace autoland {

DetectorRegistry& detectorRegistry() {
  static DetectorRegistry registry;
  static std::once_flag once;
  std::call_once(once, [] {
    registry.add(mittalDetectorInfo());
#if AUTOLAND_BUILD_BASELINES
    registry.add(baselines::parkDetectorInfo());
    registry.add(baselines::forsterDetectorInfo());
    registry.add(baselines::hinzmannDetectorInfo());
    registry.add(baselines::px4slpDetectorInfo());
#endif
  });
  return registry;
}

}  // namespace autoland
