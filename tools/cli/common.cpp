#include "cli.hpp"

#include <autoland/base/one_line.hpp>
#include <autoland/detectors/all.hpp>

#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace autoland::cli {

namespace {
bool progress_open = false;
}  // namespace

void showProgress(const char* format, ...) {
  static const bool tty = ::isatty(STDERR_FILENO) == 1;
  if (!tty) return;
  std::fputc('\r', stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  progress_open = true;
}

void endProgress() {
  if (progress_open) std::fputc('\n', stderr);
  progress_open = false;
}

int fail(const std::string& command, const std::string& message) {
  endProgress();
  const std::string line = oneLine(message);
  std::cerr << "autoland " << command << (command.empty() ? "" : ": ") << "error: " << line << "\n";
  return 1;
}

std::pair<std::string, std::string> splitPair(const std::string& s, const char* flag, const char* form) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
    throw std::invalid_argument(std::string(flag) + " wants " + form + ", got '" + s + "'");
  }
  return {s.substr(0, eq), s.substr(eq + 1)};
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  return out;
}

bool setModelFile(const std::string& method, const std::string& path, std::map<std::string, std::string>& files, bool quiet) {
  const DetectorInfo& info = detectors::registry().info(method);
  if (info.files.empty()) {
    if (quiet) return false;
    throw std::invalid_argument(method + " reads no model file (--model)");
  }
  files[info.files.front().key] = path;
  return true;
}

std::string detectorHelp() {
  std::string out = "Methods:\n";
  for (const std::string& name : detectors::registry().names()) {
    const DetectorInfo& i = detectors::registry().info(name);
    out += "\n" + name + ": " + i.description + "\n  presets:";
    for (const auto& p : i.presets) out += " " + p;
    out += i.emergency_preset.empty() ? " (no emergency preset)\n" : " (low battery: " + i.emergency_preset + ")\n";
    for (const auto& f : i.files) out += "  file '" + f.key + "' (--model): " + f.doc + "\n";
    out += "  parameters (--param NAME=VALUE):\n" + paramHelp(i.params);
  }
  return out;
}

}  // namespace autoland::cli
