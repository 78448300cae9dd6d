#include <autoland/base/files.hpp>
#include <autoland/io/pictures.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace autoland::io {

namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 | static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}
std::int32_t littleEndian32(const unsigned char* p) {
  const std::uint32_t u = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
                          static_cast<std::uint32_t>(p[3]) << 24;
  std::int32_t s;
  std::memcpy(&s, &u, 4);
  return s;
}

// A name read from a file, fit for a one-line message: bytes outside printable ASCII become '?'.
std::string printable(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return out;
}

}  // namespace

cv::Size imageHeaderSize(const std::string& head, const std::string& where) {
  const auto* b = reinterpret_cast<const unsigned char*>(head.data());
  const std::size_t n = head.size();
  // PNG: the 8-byte signature, then the IHDR chunk first: length, "IHDR", width and height (big-endian).
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 8 && std::memcmp(b, kPng, 8) == 0) {
    if (n < 24 || std::memcmp(b + 12, "IHDR", 4) != 0) throw IoError(where + ": a PNG without its IHDR chunk (cut short or corrupt)");
    const std::uint32_t w = bigEndian32(b + 16), h = bigEndian32(b + 20);
    if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu) throw IoError(where + ": a PNG of " + std::to_string(w) + " x " + std::to_string(h) + " pixels");
    return {static_cast<int>(w), static_cast<int>(h)};
  }
  // OpenEXR: magic 76 2f 31 01, a 4-byte version field (bit 12: multi-part), then the header's attributes, each
  // a name and a type (NUL-terminated), a size and a value, up to an empty name; dataWindow is a box2i. Every
  // attribute is walked, not only those before dataWindow: OpenEXR allocates whatever size an attribute claims.
  if (n >= 8 && b[0] == 0x76 && b[1] == 0x2f && b[2] == 0x31 && b[3] == 0x01) {
    if (b[5] & 0x10) throw IoError(where + ": a multi-part OpenEXR file (autoland reads single-part ones)");
    std::size_t at = 8;
    const auto text = [&](std::string& out) {
      const void* end = at < n ? std::memchr(b + at, 0, std::min<std::size_t>(n - at, 256)) : nullptr;
      if (!end) return false;
      out.assign(reinterpret_cast<const char*>(b + at), static_cast<const unsigned char*>(end) - (b + at));
      at += out.size() + 1;
      return true;
    };
    const auto cut = [&] {
      return IoError(where + ": an OpenEXR header cut short, corrupt or longer than " + std::to_string(n) + " bytes");
    };
    std::string name, type;
    cv::Size window;
    while (true) {
      if (!text(name)) throw cut();
      if (name.empty()) break;
      if (!text(type) || at + 4 > n) throw cut();
      const std::int32_t size = littleEndian32(b + at);
      at += 4;
      if (size < 0 || static_cast<std::size_t>(size) > n - at) {
        throw IoError(where + ": an OpenEXR attribute '" + printable(name) + "' of " + std::to_string(size) + " bytes, past its header");
      }
      if (name == "dataWindow") {
        if (type != "box2i" || size != 16) throw IoError(where + ": an OpenEXR dataWindow that is not a box2i");
        const std::int64_t x0 = littleEndian32(b + at), y0 = littleEndian32(b + at + 4), x1 = littleEndian32(b + at + 8),
                           y1 = littleEndian32(b + at + 12);
        const std::int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
        if (w <= 0 || h <= 0 || w > 0x7fffffff || h > 0x7fffffff) {
          throw IoError(where + ": an OpenEXR dataWindow of " + std::to_string(w) + " x " + std::to_string(h) + " pixels");
        }
        window = cv::Size(static_cast<int>(w), static_cast<int>(h));
      }
      at += static_cast<std::size_t>(size);
    }
    if (window.empty()) throw IoError(where + ": an OpenEXR header without its dataWindow");
    return window;
  }
  throw IoError(where + ": neither a PNG nor an OpenEXR file");
}

void checkImageHeader(const std::filesystem::path& path, int width, int height, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::string head(ec ? 0 : static_cast<std::size_t>(std::min<std::uintmax_t>(size, 64 * 1024)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  const cv::Size s = imageHeaderSize(head, path.string());
  if (s.width != width || s.height != height) {
    throw IoError(path.string() + ": " + what + " image is " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                  ", the intrinsics say " + std::to_string(width) + "x" + std::to_string(height));
  }
}

cv::Mat colourizeMap(const cv::Mat& map01, const cv::Mat& valid) {
  cv::Mat grey, colour;
  map01.convertTo(grey, CV_8UC1, 255.0);
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  if (!valid.empty()) colour.setTo(cv::Scalar(0, 0, 0), valid == 0);
  return colour;
}

cv::Mat drawCandidates(const cv::Mat& rgb, const cv::Mat& depth_m, const PinholeCamera& camera,
                       const std::vector<Candidate>& candidates, double uav_radius_m) {
  cv::Mat canvas;
  if (!rgb.empty()) {
    cv::cvtColor(rgb, canvas, cv::COLOR_RGB2BGR);
  } else {
    // Depth as grey, near bright; invalid black.
    cv::Mat valid = (depth_m > 0.0f) & (depth_m < 1e6f);
    double lo = 0.0, hi = 1.0;
    cv::minMaxLoc(depth_m, &lo, &hi, nullptr, nullptr, valid);
    cv::Mat grey;
    const double span = hi > lo ? hi - lo : 1.0;
    depth_m.convertTo(grey, CV_8UC1, -200.0 / span, 230.0 + 200.0 * lo / span);
    grey.setTo(0, ~valid);
    cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  }
  const cv::Scalar cyan(255, 255, 0);  // BGR: the paper's colour for its own sites
  for (std::size_t i = candidates.size(); i-- > 0;) {
    const Candidate& c = candidates[i];
    const float z = depth_m.at<float>(c.v, c.u);
    const int r = std::max(2, static_cast<int>(std::lround(camera.fx * uav_radius_m / std::max(z, 1e-3f))));
    cv::circle(canvas, cv::Point(c.u, c.v), r, cyan, i == 0 ? 3 : 1, cv::LINE_AA);
    if (i == 0) cv::drawMarker(canvas, cv::Point(c.u, c.v), cyan, cv::MARKER_CROSS, 2 * r + 8, 2);
  }
  return canvas;
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", image, buf)) throw IoError("cannot encode PNG " + path.string());
  writeFileAtomic(path, buf.data(), buf.size());
}

}  // namespace autoland::io
