#include "ply_header.hpp"

#include <autoland/base/errors.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

namespace autoland::scenes {

namespace {

const std::set<std::string>& plyTypes() {
  static const std::set<std::string> t = {"char",  "uchar",  "short", "ushort", "int",   "uint",   "float",  "double",
                                          "int8",  "uint8",  "int16", "uint16", "int32", "uint32", "float32", "float64"};
  return t;
}

bool integerType(const std::string& t) { return plyTypes().count(t) && t.find("float") == std::string::npos && t != "double"; }

// Bytes of one value of a type of plyTypes().
int typeBytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

bool signedType(const std::string& t) { return t == "char" || t == "short" || t == "int" || t.rfind("int", 0) == 0; }

// The values an integer type holds.
std::pair<double, double> integerRange(const std::string& t) {
  const int bits = 8 * typeBytes(t);
  if (signedType(t)) return {-std::ldexp(1.0, bits - 1), std::ldexp(1.0, bits - 1) - 1};
  return {0.0, std::ldexp(1.0, bits) - 1};
}

bool vertexIndexList(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && !p.count_type.empty() && (p.name == "vertex_indices" || p.name == "vertex_index");
}

std::string numberText(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e18) return std::to_string(static_cast<long long>(v));
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string instanceText(const PlyElement& e, std::uint64_t i) {
  return "element " + e.name.substr(0, 40) + " " + std::to_string(i) + " (of " + std::to_string(e.count) + ")";
}

// The body of a binary PLY, read in chunks: the bytes left are known, so that no count is believed beyond them.
class BinaryBody {
 public:
  BinaryBody(std::istream& in, std::uint64_t bytes, bool big_endian) : in_(in), left_(bytes), big_(big_endian) {}

  std::uint64_t left() const { return left_ + (end_ - pos_); }

  // Skips n bytes; false where fewer are left.
  bool skip(std::uint64_t n) {
    if (n > left()) return false;
    const std::uint64_t buffered = end_ - pos_;
    if (n <= buffered) {
      pos_ += n;
      return true;
    }
    n -= buffered;
    pos_ = end_ = 0;
    in_.ignore(static_cast<std::streamsize>(n));
    left_ -= n;
    return static_cast<std::uint64_t>(in_.gcount()) == n;
  }

  // One value of the type, as a double (every value of the format's integer types is exact in one); false at
  // the end of the file.
  bool value(const std::string& type, double& out) {
    const int n = typeBytes(type);
    unsigned char b[8];
    if (!bytes(b, n)) return false;
    std::uint64_t u = 0;
    for (int k = 0; k < n; ++k) u |= static_cast<std::uint64_t>(b[big_ ? k : n - 1 - k]) << (8 * (n - 1 - k));
    if (type == "float" || type == "float32") {
      const auto u32 = static_cast<std::uint32_t>(u);
      float f;
      std::memcpy(&f, &u32, 4);
      out = f;
    } else if (type == "double" || type == "float64") {
      std::memcpy(&out, &u, 8);
    } else if (signedType(type) && (u >> (8 * n - 1)) != 0) {
      out = static_cast<double>(u) - std::ldexp(1.0, 8 * n);
    } else {
      out = static_cast<double>(u);
    }
    return true;
  }

 private:
  bool bytes(unsigned char* dst, int n) {
    if (end_ - pos_ < static_cast<std::size_t>(n)) {
      std::memmove(buf_, buf_ + pos_, end_ - pos_);
      end_ -= pos_;
      pos_ = 0;
      const std::uint64_t want = std::min<std::uint64_t>(sizeof buf_ - end_, left_);
      in_.read(reinterpret_cast<char*>(buf_) + end_, static_cast<std::streamsize>(want));
      const auto got = static_cast<std::uint64_t>(in_.gcount());
      end_ += got;
      left_ -= got;
      if (end_ < static_cast<std::size_t>(n)) return false;
    }
    std::memcpy(dst, buf_ + pos_, n);
    pos_ += n;
    return true;
  }

  std::istream& in_;
  std::uint64_t left_;  // in the file, not yet read into buf_
  bool big_;
  unsigned char buf_[1 << 16];
  std::size_t pos_ = 0, end_ = 0;
};

void checkBinaryBody(const PlyHeader& h, std::istream& in, std::uint64_t bytes, const std::filesystem::path& ply) {
  BinaryBody body(in, bytes, h.format == "binary_big_endian");
  std::uint64_t vertices = 0;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") vertices = e.count;
  }
  for (const PlyElement& e : h.elements) {
    const auto bad = [&](std::uint64_t i, const std::string& what) {
      return IoError(ply.string() + ": PLY " + instanceText(e, i) + ": " + what);
    };
    bool lists = false;
    std::uint64_t row = 0;
    for (const PlyProperty& p : e.properties) {
      lists = lists || !p.count_type.empty();
      row += typeBytes(p.type);
    }
    if (!lists) {  // a table of fixed rows: its size alone
      if (e.count > 0 && e.count > body.left() / row) {
        throw IoError(ply.string() + ": PLY element " + e.name.substr(0, 40) + " declares " + std::to_string(e.count) +
                      " instances of " + std::to_string(row) + " bytes, more than the file's " +
                      std::to_string(body.left()) + " bytes left");
      }
      body.skip(e.count * row);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (p.count_type.empty()) {
          if (!body.skip(typeBytes(p.type))) throw bad(i, "the file ends in it");
          continue;
        }
        double n = 0;
        if (!body.value(p.count_type, n)) throw bad(i, "the file ends in it");
        if (n < 0) throw bad(i, "list " + p.name.substr(0, 40) + " has a negative count");
        const auto count = static_cast<std::uint64_t>(n);
        const int item = typeBytes(p.type);
        if (count > body.left() / item) {
          throw bad(i, "list " + p.name.substr(0, 40) + " claims " + std::to_string(count) + " items, more than the file's " +
                           std::to_string(body.left()) + " bytes left");
        }
        if (!vertexIndexList(e, p)) {
          body.skip(count * item);
          continue;
        }
        for (std::uint64_t k = 0; k < count; ++k) {
          double v = 0;
          body.value(p.type, v);
          if (!(v >= 0 && v < static_cast<double>(vertices) && v == std::floor(v))) {
            throw bad(i, "refers to vertex " + numberText(v) + " but the file declares " + std::to_string(vertices));
          }
        }
      }
    }
  }
}

// A number of an ascii body, of the property's type: false if it is none (or not finite, or not a whole number
// within an integer type's range).
bool asciiNumber(std::string_view word, const std::string& type, double& out) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  if (word.empty() || word.front() == '+') return false;
  const char* end = word.data() + word.size();
  if (integerType(type)) {
    long long v = 0;
    const auto r = std::from_chars(word.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end) return false;
    const auto [lo, hi] = integerRange(type);
    out = static_cast<double>(v);
    return out >= lo && out <= hi;
  }
  const auto r = std::from_chars(word.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

void checkAsciiBody(const PlyHeader& h, std::istream& in, std::uint64_t header_lines, const std::filesystem::path& ply) {
  std::uint64_t vertices = 0;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") vertices = e.count;
  }
  std::uint64_t line_no = header_lines;
  std::string line;
  std::vector<std::string_view> words;
  for (const PlyElement& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const auto bad = [&](const std::string& what) {
        return IoError(ply.string() + ": PLY line " + std::to_string(line_no) + ", " + instanceText(e, i) + ": " + what);
      };
      ++line_no;
      if (!std::getline(in, line)) throw bad("the file ends before it");
      if (!line.empty() && line.back() == '\r') line.pop_back();
      words.clear();
      for (std::size_t a = 0; a < line.size();) {
        const auto c = static_cast<unsigned char>(line[a]);
        if (c == ' ' || c == '\t') {
          ++a;
          continue;
        }
        std::size_t b = a;
        for (; b < line.size() && line[b] != ' ' && line[b] != '\t'; ++b) {
          const auto d = static_cast<unsigned char>(line[b]);
          if (d < 0x20 || d >= 0x7f) throw bad("a byte " + std::to_string(d) + " that no number holds");
        }
        words.emplace_back(line.data() + a, b - a);
        a = b;
      }
      std::size_t w = 0;
      const auto next = [&](const PlyProperty& p, const std::string& type, double& v) {
        if (w == words.size()) throw bad("it holds fewer numbers than its properties (one instance a line)");
        if (!asciiNumber(words[w], type, v)) {
          throw bad("'" + std::string(words[w].substr(0, 40)) + "' of " + p.name.substr(0, 40) + " is no " + type +
                    (integerType(type) ? " in the type's range" : " (a finite number)"));
        }
        ++w;
      };
      for (const PlyProperty& p : e.properties) {
        double v = 0;
        if (p.count_type.empty()) {
          next(p, p.type, v);
          continue;
        }
        next(p, p.count_type, v);
        if (v < 0) throw bad("list " + p.name.substr(0, 40) + " has a negative count");
        const auto count = static_cast<std::uint64_t>(v);
        if (count > words.size() - w) {
          throw bad("list " + p.name.substr(0, 40) + " claims " + std::to_string(count) + " items, the line holds " +
                    std::to_string(words.size() - w));
        }
        for (std::uint64_t k = 0; k < count; ++k) {
          next(p, p.type, v);
          if (vertexIndexList(e, p) && !(v >= 0 && v < static_cast<double>(vertices) && v == std::floor(v))) {
            throw bad("refers to vertex " + std::string(words[w - 1].substr(0, 40)) + " but the file declares " +
                      std::to_string(vertices));
          }
        }
      }
      if (w != words.size()) throw bad("it holds more numbers than its properties (one instance a line)");
    }
  }
}

}  // namespace

void checkScenePlyLayout(const PlyHeader& header, const std::filesystem::path& ply) {
  std::vector<std::string> names;
  for (const PlyElement& e : header.elements) names.push_back(e.name);
  if (names != std::vector<std::string>{"vertex", "face"}) {
    std::string found;
    for (const std::string& e : names) found += (found.empty() ? "" : ", ") + e.substr(0, 40);
    throw IoError(ply.string() + ": a scene.ply has the elements vertex and face, in that order (found: " +
                  (found.empty() ? "none" : found) + ")");
  }
  if (header.face_lists.size() != 1 || (header.face_lists[0] != "vertex_indices" && header.face_lists[0] != "vertex_index")) {
    throw IoError(ply.string() + ": a scene.ply's face has one list property, vertex_indices");
  }
  const auto& types = header.vertex_types;
  for (const char* axis : {"x", "y", "z"}) {
    const auto it = types.find(axis);
    if (it == types.end() || (it->second != "float" && it->second != "float32")) {
      throw IoError(ply.string() + ": a scene.ply's vertex " + axis + " must be a float property");
    }
  }
  for (const char* channel : {"red", "green", "blue", "alpha"}) {
    const auto it = types.find(channel);
    if (it != types.end() && it->second != "uchar" && it->second != "uint8") {
      throw IoError(ply.string() + ": a scene.ply's vertex " + channel + " must be a uchar property");
    }
  }
}

bool looksLikePly(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[3] = {};
  return in.read(head, 3) && head[0] == 'p' && head[1] == 'l' && head[2] == 'y';
}

PlyHeader checkPlyHeader(const std::filesystem::path& ply) {
  std::ifstream in(ply, std::ios::binary);
  if (!in) throw IoError("cannot read " + ply.string());
  PlyHeader h;
  bool format = false, element = false;
  std::string element_name;
  std::string line;
  for (int n = 1; n <= 4096 && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto bad = [&](const std::string& what) {
      return IoError(ply.string() + ": PLY header line " + std::to_string(n) + ": " + what);
    };
    if (n == 1) {
      if (line != "ply") throw bad("the first line is not \"ply\"");
      continue;
    }
    // Words are separated by spaces (and tabs); a control character is none (assimp does not skip a vertical
    // tab before end_header, which istringstream does, and read on forever; found by fuzz_mesh_import).
    bool outside_ascii = false;
    for (const char ch : line) {
      const auto c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t') || c == 0x7f) throw bad("a control character (byte " + std::to_string(c) + ") in the header");
      outside_ascii = outside_ascii || c >= 0x80;
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "comment" || key == "obj_info") continue;
    if (outside_ascii) throw bad("a byte outside ASCII in a header line that is no comment");
    if (!format) {
      std::string kind, version, extra;
      words >> kind >> version;
      if (key != "format" || (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0" ||
          (words >> extra)) {
        throw bad("expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      }
      format = true;
      h.format = kind;
    } else if (key == "element") {
      std::string name, count, extra;
      words >> name >> count;
      if (name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19 || (words >> extra)) {
        throw bad("expected \"element NAME COUNT\"");
      }
      if (!h.elements.empty() && h.elements.back().properties.empty() && h.elements.back().count > 0) {
        throw bad("element " + h.elements.back().name.substr(0, 40) + " claims instances but has no property");
      }
      element = true;
      element_name = name;
      h.elements.push_back({name, std::stoull(count), {}});
    } else if (key == "property") {
      if (!element) throw bad("a property before any element");
      std::string type, a, b, extra;
      words >> type >> a;
      // A name twice in one element: CGAL's reader looks a property up by name and takes the first, of the other type
      // (a null dereference under UBSan; found by fuzz_mesh_import: fuzz/regressions/mesh_import/duplicate-property).
      const std::string name = type == "list" ? std::string() : a;
      const auto declared = [&](const std::string& n) {
        for (const PlyProperty& p : h.elements.back().properties) {
          if (p.name == n) throw bad("element " + element_name.substr(0, 40) + " declares the property " + n.substr(0, 40) + " twice");
        }
      };
      if (!name.empty()) declared(name);
      if (type == "list") {
        words >> b;
        if (!integerType(a) || !plyTypes().count(b)) throw bad("expected \"property list COUNT_TYPE ITEM_TYPE NAME\" of the format's types");
        const std::string type_of_count = a;
        a = b;
        words >> b;
        if (b.empty() || (words >> extra)) throw bad("expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
        declared(b);
        if (b == "semantic") h.semantic = true;
        if (element_name == "face") h.face_lists.push_back(b);
        h.elements.back().properties.push_back({b, a, type_of_count});
      } else {
        if (!plyTypes().count(type) || a.empty() || (words >> extra)) throw bad("expected \"property TYPE NAME\" of the format's types");
        if (a == "semantic") h.semantic = true;
        if (element_name == "vertex") h.vertex_types[a] = type;
        h.elements.back().properties.push_back({a, type, ""});
      }
    } else if (key == "end_header") {
      if (!h.elements.empty() && h.elements.back().properties.empty() && h.elements.back().count > 0) {
        throw bad("element " + h.elements.back().name.substr(0, 40) + " claims instances but has no property");
      }
      h.body_offset = static_cast<std::uint64_t>(in.tellg());
      h.header_lines = static_cast<std::uint64_t>(n);
      return h;
    } else {
      throw bad("\"" + key.substr(0, 40) + "\" is not a PLY header keyword");
    }
  }
  throw IoError(ply.string() + ": its PLY header has no end_header line (within 4096 lines)");
}

PlyHeader checkPlyFile(const std::filesystem::path& ply) {
  const PlyHeader h = checkPlyHeader(ply);
  std::ifstream in(ply, std::ios::binary);
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(ply, ec);
  if (!in || ec || size < h.body_offset) throw IoError("cannot read " + ply.string());
  in.seekg(static_cast<std::streamoff>(h.body_offset));
  if (h.format == "ascii") {
    checkAsciiBody(h, in, h.header_lines, ply);
  } else {
    checkBinaryBody(h, in, size - h.body_offset, ply);
  }
  if (in.bad()) throw IoError("cannot read " + ply.string());
  return h;
}

}  // namespace autoland::scenes
