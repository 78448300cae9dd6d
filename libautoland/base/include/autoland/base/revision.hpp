// The git revision the build was configured from ("unknown" outside a checkout), for the records and pages that
// name it (dataset.json, report.html, mission.html). A function in one generated source (cmake/revision.cpp.in), not
// a macro in config.hpp: a commit then recompiles that one file, and every other object stays the same (ccache).
#pragma once

namespace autoland {

const char* gitRevision();

}  // namespace autoland
