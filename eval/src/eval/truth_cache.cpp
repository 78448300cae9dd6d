// The ground-truth cache shared by the shards of an evaluation (truth.hpp, cachedLandability).
#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/hash.hpp>
#include <autoland/scenes/scene.hpp>

#include <cerrno>
#include <cstring>
#include <locale>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace autoland::eval {

namespace fs = std::filesystem;

namespace {

// Every parameter that changes the map (the whole table, so that a new one keys the cache too), in a
// fixed text form: NAME=VALUE;... at 17 digits, in table order and the classic locale.
std::string paramsText(const TruthParams& p) {
  TruthParams copy = p;
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(17);
  for (const auto& f : TruthParams::table()) s << (s.tellp() > 0 ? ";" : "") << f.name << "=" << paramNumber(f.ref(copy));
  return s.str();
}

// An exclusive lock on a file, released when the object goes.
class FileLock {
 public:
  explicit FileLock(const fs::path& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw IoError("cannot open the lock " + path.string() + ": " + std::strerror(errno));
    int rc = 0;
    do {
      rc = ::flock(fd_, LOCK_EX);
    } while (rc != 0 && errno == EINTR);
    if (rc != 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw IoError("cannot lock " + path.string() + ": " + why);
    }
  }
  ~FileLock() { ::close(fd_); }  // closing releases the lock
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

}  // namespace

std::string truthCacheKey(const fs::path& scene_ply, const TruthParams& params) {
  const std::string p = paramsText(params);
  return io::sha256OfFile(scene_ply).substr(0, 20) + "-" + io::sha256Hex(p.data(), p.size()).substr(0, 12);
}

CachedTruth cachedLandability(const fs::path& scene_ply, const TruthParams& params, const fs::path& cache_dir,
                              const std::string& key) {
  params.validate();
  if (!fs::exists(scene_ply)) throw IoError(scene_ply.string() + ": no such file (the scene's mesh is needed for its ground truth)");
  CachedTruth out;
  out.key = key.empty() ? truthCacheKey(scene_ply, params) : key;
  out.dir = cache_dir / out.key;
  ensureWritableDirectory(cache_dir);
  if (!fs::exists(out.dir / "truth.json")) {
    const FileLock lock(cache_dir / (out.key + ".lock"));
    if (!fs::exists(out.dir / "truth.json")) {
      // A directory left by a run killed before its rename, or a cache entry without its description.
      std::error_code ec;
      const fs::path tmp = cache_dir / ("." + out.key + ".partial");
      fs::remove_all(tmp, ec);
      fs::remove_all(out.dir, ec);
      writeLandability(computeLandability(scenes::readScenePly(scene_ply), params), tmp);
      fs::rename(tmp, out.dir, ec);
      if (ec) throw IoError(out.dir.string() + ": cannot move the computed truth into the cache (" + ec.message() + ")");
      out.computed = true;
    }
  }
  out.map = readLandability(out.dir);
  return out;
}

}  // namespace autoland::eval
