#include <autoland/base/files.hpp>

#include <cerrno>
#include <cstring>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace autoland {

namespace fs = std::filesystem;

namespace {

std::string errnoText() { return std::strerror(errno); }

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "localhost";
  std::string host(name);
  for (char& c : host) {
    if (c == '/' || c == '.') c = '_';  // one path component, and the pid stays the last dotted field
  }
  return host;
}

const std::string& thisHost() {
  static const std::string host = hostName();
  return host;
}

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
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp." + thisHost() + "." + std::to_string(::getpid()));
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

std::size_t removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::size_t removed = 0;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (name.empty() || name[0] != '.' || at == std::string::npos || !entry.is_regular_file(ec)) continue;
    // ".NAME.tmp.HOST.PID"; the older ".NAME.tmp.PID" counts as this host's.
    const std::string rest = name.substr(at + 5);
    const std::size_t dot = rest.rfind('.');
    const std::string host = dot == std::string::npos ? thisHost() : rest.substr(0, dot);
    const std::string pid_text = dot == std::string::npos ? rest : rest.substr(dot + 1);
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    bool stale = false;
    if (host == thisHost() && pid > 0) stale = ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    const auto modified = fs::last_write_time(entry.path(), ec);
    if (!ec && now - modified > std::chrono::hours(1)) stale = true;
    if (stale && fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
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
