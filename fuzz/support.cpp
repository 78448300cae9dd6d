#include "support.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include <autoland/base/one_line.hpp>

namespace autoland::fuzz {

namespace fs = std::filesystem;

const fs::path& scratch() {
  static const fs::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    fs::path d = fs::path(tmp && *tmp ? tmp : "/tmp") / ("autoland-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void reset() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scratch(), ec)) fs::remove_all(entry.path(), ec);
}

void writeBytes(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  writeBytes(path, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::vector<std::string> splitParts(const std::uint8_t* data, std::size_t size, std::size_t max_parts) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string sep(kSeparator);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = text.find(sep, start);
    if (at == std::string::npos) break;
    parts.push_back(text.substr(start, at - start));
    start = at + sep.size();
  }
  parts.push_back(text.substr(start));
  parts.resize(max_parts);
  return parts;
}

// The program prints a refusal through oneLine (tools/cli/common.cpp), so a name with a line break that a message
// quotes from the file stays on its line; what must hold is a message at all.
void refused(const char* kind, const char* what) {
  const std::string line = oneLine(what);
  if (line.find_first_not_of(' ') == std::string::npos) finding(kind, "(an empty message)");
}

void finding(const char* kind, const char* what) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", kind, what);
  std::abort();
}

}  // namespace autoland::fuzz
