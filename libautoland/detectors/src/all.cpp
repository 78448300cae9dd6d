#include <autoland/config.hpp>
#include <autoland/core/map_detector.hpp>
#include <autoland/detectors/all.hpp>
#if AUTOLAND_BUILD_BASELINES
#include <autoland/baselines/baselines.hpp>
#endif

#include <mutex>

namespace autoland::detectors {

DetectorRegistry& registry() {
  static DetectorRegistry all;
  static std::once_flag once;
  std::call_once(once, [] {
    all.add(mittalDetectorInfo());
    all.add(mapDetectorInfo());
#if AUTOLAND_BUILD_BASELINES
    all.add(baselines::parkDetectorInfo());
    all.add(baselines::forsterDetectorInfo());
    all.add(baselines::hinzmannDetectorInfo());
    all.add(baselines::px4slpDetectorInfo());
#endif
  });
  return all;
}

}  // namespace autoland::detectors
