// The paper's detector on every view of the analytic worlds' sequences, printed so that two builds can be
// compared: per view the counts, every candidate (pixel, score and world point, in hexadecimal floating
// point so that nothing is rounded away), and an FNV-1a digest of the bits of each map. scripts/test.sh arm64
// runs it on x86-64 and under qemu on aarch64 and compares (docs/onboard.md says what it found).
// Usage: detector_digest [--write-depth DIR | --read-depth DIR]  (the rendered depth of every view saved, or
// read instead of rendering: the detector on the same input bits on both machines)
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

std::uint64_t fnv(const cv::Mat& m) {
  std::uint64_t h = 1469598103934665603ull;
  for (int r = 0; r < m.rows; ++r) {
    const auto* p = m.ptr<unsigned char>(r);
    for (std::size_t i = 0; i < static_cast<std::size_t>(m.cols) * m.elemSize(); ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace autoland;
  const std::string mode = argc == 3 ? argv[1] : "", dir = argc == 3 ? argv[2] : "";
  if (argc != 1 && !(argc == 3 && (mode == "--write-depth" || mode == "--read-depth"))) {
    std::fprintf(stderr, "usage: detector_digest [--write-depth DIR | --read-depth DIR]\n");
    return 2;
  }
  const PinholeCamera cam = PinholeCamera::defaultCamera();
  MittalDetector det(MittalParams::sim());
  for (const std::string& name : sim::AnalyticWorld::names()) {
    const sim::AnalyticWorld world = sim::AnalyticWorld::named(name, 1);
    int k = 0;
    for (const sim::ViewSpec& v : sim::namedSequence(name)) {
      const Eigen::Isometry3d T = cameraPoseFromMount({v.x_m, v.y_m, v.height_m}, degToRad(v.tilt_deg), degToRad(v.pan_deg));
      FrameImages view = world.render(cam, T);
      const std::string file = dir + "/" + name + "-" + std::to_string(k) + ".f32";
      if (!mode.empty()) {
        std::FILE* f = std::fopen(file.c_str(), mode == "--write-depth" ? "wb" : "rb");
        const std::size_t n = view.depth_m.total();
        const bool ok = f && (mode == "--write-depth" ? std::fwrite(view.depth_m.ptr<float>(), 4, n, f) : std::fread(view.depth_m.ptr<float>(), 4, n, f)) == n;
        if (f) std::fclose(f);
        if (!ok) {
          std::fprintf(stderr, "detector_digest: cannot %s %s\n", mode == "--write-depth" ? "write" : "read", file.c_str());
          return 1;
        }
      }
      const MittalResult r = det.detect(view.depth_m, cam, T);
      std::printf("view %s %d valid %d above %d passed %d candidates %zu\n", name.c_str(), k, r.valid_pixels, r.above_threshold,
                  r.passed_filters, r.candidates.size());
      const MittalMaps& m = *r.maps;
      std::printf("maps %s %d depth %016llx normals %016llx edges %016llx J_FL %016llx J_N %016llx J_DE %016llx J_EC %016llx J %016llx\n",
                  name.c_str(), k, static_cast<unsigned long long>(fnv(view.depth_m)), static_cast<unsigned long long>(fnv(m.normals_W)),
                  static_cast<unsigned long long>(fnv(m.edges)), static_cast<unsigned long long>(fnv(m.J_FL)),
                  static_cast<unsigned long long>(fnv(m.J_N)), static_cast<unsigned long long>(fnv(m.J_DE)),
                  static_cast<unsigned long long>(fnv(m.J_EC)), static_cast<unsigned long long>(fnv(m.J)));
      for (const Candidate& c : r.candidates) {
        std::printf("cand %s %d %d %d %a %a %a %a\n", name.c_str(), k, c.u, c.v, static_cast<double>(c.score), c.p_W.x(), c.p_W.y(), c.p_W.z());
      }
      ++k;
    }
  }
  return 0;
}
