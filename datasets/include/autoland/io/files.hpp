// Crash-safe file writing and hashing. Every file autoland writes goes to a temporary name in the same
// directory, is flushed to disk, and is renamed over the target: a killed run or a full disk leaves the
// old file or no file, never half of one. Errors are IoError with the path and the reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoland::io {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string sha256Hex(const void* data, std::size_t size);
std::string sha256OfFile(const std::filesystem::path& path);

// Writes bytes to path through a temporary file and a rename.
void writeFileAtomic(const std::filesystem::path& path, const void* data, std::size_t size);
inline void writeFileAtomic(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomic(path, text.data(), text.size());
}

// Appends one line (a '\n' is added) and flushes it to disk.
void appendLineDurable(const std::filesystem::path& path, const std::string& line);

// Whole file as text; IoError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// Creates the directory (and parents); IoError when it cannot, or when it is not writable.
void ensureWritableDirectory(const std::filesystem::path& dir);

}  // namespace autoland::io
