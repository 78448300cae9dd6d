#include <autoland/base/files.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace autoland {

namespace fs = std::filesystem;

namespace {

std::string errnoText() { return std::strerror(errno); }

void writeAll(int fd, const char* data, std::size_t size, const fs::path& shown) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot write " + shown.string() + ": " + errnoText());
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

void writeFileAtomic(const fs::path& path, const void* data, std::size_t size) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot create " + path.string() + ": " + errnoText());
  try {
    writeAll(fd, static_cast<const char*>(data), size, path);
    if (::fsync(fd) != 0) throw IoError("cannot flush " + path.string() + ": " + errnoText());
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const std::string why = errnoText();
    ::unlink(tmp.c_str());
    throw IoError("cannot write " + path.string() + ": " + why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = errnoText();
    ::unlink(tmp.c_str());
    throw IoError("cannot rename into " + path.string() + ": " + why);
  }
}

void appendLineDurable(const fs::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot open " + path.string() + " for appending: " + errnoText());
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw IoError("cannot stat " + path.string() + ": " + errnoText());
  }
  const std::string text = line + "\n";
  try {
    writeAll(fd, text.data(), text.size(), path);
    if (::fsync(fd) != 0) throw IoError("cannot flush " + path.string() + ": " + errnoText());
  } catch (...) {
    // Never leave a torn line: cut the file back to where it was.
    if (::ftruncate(fd, st.st_size) != 0) {
      // Nothing more can be done; the reader reports a torn last line.
    }
    ::close(fd);
    throw;
  }
  ::close(fd);
}

std::string readTextFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + path.string() + ": " + errnoText());
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("cannot read " + path.string());
  return ss.str();
}

void ensureWritableDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir)) throw IoError(dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0) {
    throw IoError("directory " + dir.string() + " is not writable: " + errnoText());
  }
}

}  // namespace autoland
