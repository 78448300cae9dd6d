// The process-wide detector registry with every method this build has: mittal (autoland::core) and, when
// the baselines are built, park, forster and hinzmann (autoland::baselines). Each method's entry is kept
// beside its implementation; this is the one place that registers them, once, on first use. A program
// may add methods of its own to it.
#pragma once

#include <autoland/core/detector.hpp>

namespace autoland::detectors {

DetectorRegistry& registry();

}  // namespace autoland::detectors
