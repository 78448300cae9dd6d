// A test's scratch folder: <temp>/autoland_<suite>_<pid>/<name>, emptied (removed if it was there, not created), so
// that tests of one process do not see each other's files and a re-run starts clean.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace autoland::testing {

inline std::filesystem::path scratchDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("autoland_" + suite + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace autoland::testing
