// PARAMS.json, the parameter file `autoland tune` writes and `detect --params` / `eval --params` read:
// {"format": "autoland-params", "version": 1, "method": NAME, "params": {NAME: VALUE, ...}, ...}.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace autoland::io {

inline constexpr int kParamsFormatVersion = 1;

// extra_json: a JSON object whose keys are added after "params" (the tuner's rates and grid).
void writeParamsFile(const std::filesystem::path& path, const std::string& method, const std::map<std::string, double>& params,
                     const std::string& extra_json = "");

// The "params" object as overrides. A file without "format" (written by hand) is read as version 1; a
// foreign format, a newer version or a non-numeric value is refused with one IoError naming the file.
std::map<std::string, double> readParamsFile(const std::filesystem::path& path);

}  // namespace autoland::io
