#include "message_check.hpp"

namespace autoland::ros1 {

namespace {

// A cursor over the serialized bytes; the first shortfall is recorded and every later read is a no-op.
class Walk {
 public:
  Walk(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  const std::string& problem() const { return problem_; }
  bool ok() const { return problem_.empty(); }
  std::size_t left() const { return size_ - pos_; }

  std::uint32_t u32(const char* what) {
    if (!ok()) return 0;
    if (left() < 4) {
      short_(what, 4);
      return 0;
    }
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | data_[pos_ + static_cast<std::size_t>(k)];  // little-endian
    pos_ += 4;
    return v;
  }
  void skip(const char* what, std::uint64_t bytes) {
    if (!ok()) return;
    if (bytes > left()) {
      short_(what, bytes);
      return;
    }
    pos_ += static_cast<std::size_t>(bytes);
  }
  void string(const char* what) { skip(what, u32(what)); }
  // A variable-length array of elements of at least `element_bytes` each; returns its length.
  std::uint32_t array(const char* what, const char* unit, std::uint64_t element_bytes) {
    const std::uint32_t n = u32(what);
    if (ok() && n * element_bytes > left()) {
      problem_ = std::string("the ") + what + " array claims " + std::to_string(n) + " " + unit + " in " +
                 std::to_string(left()) + " bytes";
    }
    return ok() ? n : 0;
  }
  void header() {  // std_msgs/Header: seq, stamp, frame_id
    skip("header", 4 + 8);
    string("frame_id");
  }

 private:
  void short_(const char* what, std::uint64_t bytes) {
    problem_ = std::string("the ") + what + " needs " + std::to_string(bytes) + " bytes and " + std::to_string(left()) +
               " are left";
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string problem_;
};

}  // namespace

std::string serializedLengthProblem(MessageKind kind, const std::uint8_t* data, std::size_t size) {
  Walk w(data, size);
  switch (kind) {
    case MessageKind::Image:  // header, height, width, encoding, is_bigendian, step, data
      w.header();
      w.skip("height and width", 8);
      w.string("encoding");
      w.skip("is_bigendian and step", 1 + 4);
      w.skip("data", w.array("data", "bytes", 1));
      break;
    case MessageKind::CameraInfo:  // header, height, width, distortion_model, D, K, R, P, binning, roi
      w.header();
      w.skip("height and width", 8);
      w.string("distortion_model");
      w.skip("D", 8ull * w.array("D", "doubles", 8));
      w.skip("K, R and P", 8 * (9 + 9 + 12));
      w.skip("binning and roi", 4 * 2 + 4 * 4 + 1);
      break;
    case MessageKind::TFMessage: {  // transforms[]: header, child_frame_id, translation, rotation
      // Each transform takes at least 4 + 8 + 4 + 4 + 7 * 8 bytes: the count is bounded before the walk.
      const std::uint32_t n = w.array("transforms", "transforms", 76);
      for (std::uint32_t k = 0; k < n && w.ok(); ++k) {
        w.header();
        w.string("child_frame_id");
        w.skip("transform", 7 * 8);
      }
      break;
    }
  }
  return w.problem();
}

}  // namespace autoland::ros1
