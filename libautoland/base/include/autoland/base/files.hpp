// Crash-safe file writing. Every file autoland writes goes to a temporary name in the same directory, is
// flushed to disk, and is renamed over the target: a killed run or a full disk leaves the old file or no
// file, never half of one. Errors are IoError with the path and the reason.
#pragma once

#include <autoland/base/errors.hpp>

#include <cstddef>
#include <filesystem>
#include <string>

namespace autoland {

// Writes bytes to path through a temporary file and a rename. The temporary is ".NAME.tmp.HOST.PID" beside
// the target, so that a run killed mid-write leaves a file whose writer can be told dead or alive.
void writeFileAtomic(const std::filesystem::path& path, const void* data, std::size_t size);
inline void writeFileAtomic(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomic(path, text.data(), text.size());
}

// Appends one line (a '\n' is added) and flushes it to disk; a failed append leaves the file as it was.
void appendLineDurable(const std::filesystem::path& path, const std::string& line);

// Removes, from dir (not its subdirectories), the temporaries of writeFileAtomic whose writer is gone: one
// written on this host by a process that no longer exists, or any older than an hour (a write takes far
// less; this covers writers on other hosts of a shared file system). A live writer's temporary is kept, so
// shards writing into one directory at once never remove each other's. Returns how many it removed.
std::size_t removeStaleTemporaries(const std::filesystem::path& dir);

// Whole file as text; IoError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// Creates the directory (and parents); IoError when it cannot, or when it is not writable.
void ensureWritableDirectory(const std::filesystem::path& dir);

}  // namespace autoland
