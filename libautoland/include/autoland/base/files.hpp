// Crash-safe file writing. Every file autoland writes goes to a temporary name in the same directory, is
// flushed to disk, and is renamed over the target: a killed run or a full disk leaves the old file or no
// file, never half of one. Errors are IoError with the path and the reason.
#pragma once

#include <autoland/base/errors.hpp>

#include <cstddef>
#include <filesystem>
#include <string>

namespace autoland {

// Writes bytes to path through a temporary file and a rename.
void writeFileAtomic(const std::filesystem::path& path, const void* data, std::size_t size);
inline void writeFileAtomic(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomic(path, text.data(), text.size());
}

// Appends one line (a '\n' is added) and flushes it to disk; a failed append leaves the file as it was.
void appendLineDurable(const std::filesystem::path& path, const std::string& line);

// Whole file as text; IoError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// Creates the directory (and parents); IoError when it cannot, or when it is not writable.
void ensureWritableDirectory(const std::filesystem::path& dir);

}  // namespace autoland
