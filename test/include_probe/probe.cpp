// A file of the core that includes a header of autoland::sim, a part above it. Built twice by the test
// tests.undeclared_include (cmake/CheckUndeclaredInclude.cmake): by a target that links autoland::sim, where it
// compiles, and by one that links only autoland::core, where it must not (docs/architecture.md: each part's headers
// are in its own include folder, so an include of a part one does not link fails to compile).
#include <autoland/sim/analytic_world.hpp>

int autolandIncludeProbe() { return static_cast<int>(autoland::sim::AnalyticWorld::names().size()); }
