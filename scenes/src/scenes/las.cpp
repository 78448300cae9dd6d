// LAS point clouds, read from the ASPRS specification (LAS 1.4 R15, which also defines 1.0 to 1.3's layouts).
#include <autoland/scenes/survey.hpp>

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace autoland::scenes {
namespace fs = std::filesystem;

namespace {

// Little-endian reads at an offset the caller has checked.
template <typename T>
T at(std::string_view b, std::size_t off) {
  T v;
  std::memcpy(&v, b.data() + off, sizeof v);
  return v;
}

std::string text(std::string_view b, std::size_t off, std::size_t n) {
  std::string s(b.substr(off, n));
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  return s;
}

// The smallest record of each point format (formats 4, 5, 9, 10 carry waveforms: not read).
int formatSize(int f) {
  switch (f) {
    case 0: return 20;
    case 1: return 28;
    case 2: return 26;
    case 3: return 34;
    case 6: return 30;
    case 7: return 36;
    case 8: return 38;
    default: return 0;
  }
}

// A WKT element: KEYWORD[arg, ...], an argument a quoted string, a number, or an element.
struct Wkt {
  std::string keyword;
  std::vector<std::string> values;  // the quoted and bare arguments, in order
  std::vector<Wkt> children;
};

// WKT 1 or 2 (OGC 01-009, 18-010): brackets or parentheses; throws std::runtime_error on a malformed text.
class WktParser {
 public:
  explicit WktParser(std::string_view s) : s_(s) {}
  Wkt element(int depth = 0) {
    if (depth > 32) throw std::runtime_error("nested too deeply");
    Wkt w;
    skip();
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) w.keyword += s_[i_++];
    if (w.keyword.empty()) throw std::runtime_error("an element without a keyword");
    skip();
    if (i_ >= s_.size() || (s_[i_] != '[' && s_[i_] != '(')) throw std::runtime_error("'" + w.keyword + "' without its bracket");
    const char close = s_[i_] == '[' ? ']' : ')';
    ++i_;
    for (;;) {
      skip();
      if (i_ >= s_.size()) throw std::runtime_error("'" + w.keyword + "' is not closed");
      if (s_[i_] == '"') {
        std::string v;
        for (++i_;; ++i_) {
          if (i_ >= s_.size()) throw std::runtime_error("a string is not closed");
          if (s_[i_] == '"') {
            if (i_ + 1 < s_.size() && s_[i_ + 1] == '"') {  // "" inside a string is a quote
              v += '"';
              ++i_;
              continue;
            }
            ++i_;
            break;
          }
          v += s_[i_];
        }
        w.values.push_back(v);
      } else if (std::isalpha(static_cast<unsigned char>(s_[i_]))) {
        const std::size_t save = i_;
        std::string word;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) word += s_[i_++];
        skip();
        if (i_ < s_.size() && (s_[i_] == '[' || s_[i_] == '(')) {
          i_ = save;
          w.children.push_back(element(depth + 1));
        } else {
          w.values.push_back(word);  // an enumeration such as NORTH
        }
      } else {
        std::string v;
        while (i_ < s_.size() && s_[i_] != ',' && s_[i_] != close && !std::isspace(static_cast<unsigned char>(s_[i_]))) v += s_[i_++];
        if (v.empty()) throw std::runtime_error("an empty argument in '" + w.keyword + "'");
        w.values.push_back(v);
      }
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == close) {
        ++i_;
        return w;
      }
      throw std::runtime_error("'" + w.keyword + "' has a stray character");
    }
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

const Wkt* child(const Wkt& w, std::initializer_list<const char*> keywords) {
  for (const Wkt& c : w.children) {
    for (const char* k : keywords) {
      if (c.keyword == k) return &c;
    }
  }
  return nullptr;
}

// A unit element's name and metres per unit.
bool unitOf(const Wkt* u, std::string* name, double* metres) {
  if (!u || u->values.size() < 2) return false;
  char* end = nullptr;
  const double f = std::strtod(u->values[1].c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(f) || f <= 0.0) return false;
  *name = u->values[0];
  *metres = f;
  return true;
}

// The units of an OGC WKT coordinate system: the projected system's linear unit and the vertical one.
void wktUnits(const std::string& wkt, const std::string& name, LasCloud& c) {
  std::string trimmed = wkt;
  trimmed.erase(std::find(trimmed.begin(), trimmed.end(), '\0'), trimmed.end());
  if (trimmed.find_first_not_of(" \t\r\n'\"") == std::string::npos) return;  // an empty text: no system declared
  Wkt root;
  try {
    root = WktParser(trimmed).element();
  } catch (const std::exception& e) {
    throw IoError(name + ": its OGC WKT coordinate system cannot be read (" + e.what() + ")");
  }
  const Wkt* horizontal = nullptr;
  const Wkt* vertical = nullptr;
  if (root.keyword == "COMPD_CS" || root.keyword == "COMPOUNDCRS") {
    horizontal = child(root, {"PROJCS", "PROJCRS", "GEOGCS", "GEOGCRS", "GEODCRS"});
    vertical = child(root, {"VERT_CS", "VERTCRS"});
  } else {
    horizontal = &root;
  }
  if (horizontal && (horizontal->keyword == "GEOGCS" || horizontal->keyword == "GEOGCRS" || horizontal->keyword == "GEODCRS")) {
    throw IoError(name + ": its coordinates are geographic (degrees); project them to metres or feet first");
  }
  const auto unitIn = [](const Wkt* cs) -> const Wkt* {
    if (!cs) return nullptr;
    if (const Wkt* u = child(*cs, {"UNIT", "LENGTHUNIT"})) return u;
    // WKT 2 may keep it in each AXIS instead.
    for (const Wkt& a : cs->children) {
      if (a.keyword == "AXIS") {
        if (const Wkt* u = child(a, {"UNIT", "LENGTHUNIT"})) return u;
      }
    }
    return nullptr;
  };
  std::string n;
  double f = 0;
  if (unitOf(unitIn(horizontal), &n, &f)) {
    c.horizontal_unit = n;
    c.horizontal_unit_m = f;
    c.vertical_unit = n;  // without a vertical system, heights are in the horizontal unit
    c.vertical_unit_m = f;
  }
  if (unitOf(unitIn(vertical), &n, &f)) {
    c.vertical_unit = n;
    c.vertical_unit_m = f;
  }
}

// GeoTIFF's EPSG unit codes (GeoTIFF 1.1, 7.5.4): metres per unit.
bool epsgUnit(int code, std::string* name, double* metres) {
  switch (code) {
    case 9001: *name = "metre"; *metres = 1.0; return true;
    case 9002: *name = "foot"; *metres = 0.3048; return true;
    case 9003: *name = "US survey foot"; *metres = 1200.0 / 3937.0; return true;
    default: return false;
  }
}

// The units in a GeoKeyDirectoryTag record (GeoTIFF 1.1, 7.1): GTModelType (1024), ProjLinearUnits (3076),
// VerticalUnits (4099).
void geoKeyUnits(std::string_view d, const std::string& name, LasCloud& c) {
  if (d.size() < 8) throw IoError(name + ": its GeoKeyDirectoryTag is shorter than its 8-byte header");
  const int keys = at<std::uint16_t>(d, 6);
  if (d.size() < 8u + 8u * static_cast<std::size_t>(keys)) {
    throw IoError(name + ": its GeoKeyDirectoryTag claims " + std::to_string(keys) + " keys, more than its record holds");
  }
  for (int k = 0; k < keys; ++k) {
    const std::size_t o = 8 + 8 * static_cast<std::size_t>(k);
    const int id = at<std::uint16_t>(d, o), location = at<std::uint16_t>(d, o + 2), value = at<std::uint16_t>(d, o + 6);
    if (location != 0) continue;  // a value kept elsewhere (doubles, ASCII): not a unit code
    std::string n;
    double f = 0;
    if (id == 1024 && value == 2) throw IoError(name + ": its coordinates are geographic (degrees); project them to metres or feet first");
    if (id == 3076 || id == 4099) {
      if (!epsgUnit(value, &n, &f)) {
        throw IoError(name + ": its GeoTIFF key " + std::to_string(id) + " declares unit code " + std::to_string(value) +
                      ", not metre (9001), foot (9002) or US survey foot (9003)");
      }
      if (id == 3076) {
        c.horizontal_unit = n;
        c.horizontal_unit_m = f;
        if (c.vertical_unit.rfind("metre (assumed", 0) == 0) {  // heights in the horizontal unit unless a key says so
          c.vertical_unit = n;
          c.vertical_unit_m = f;
        }
      } else {
        c.vertical_unit = n;
        c.vertical_unit_m = f;
      }
    }
  }
}

// LAS 1.4's extended variable-length records, after the points (points_end): where writers put a WKT too long for a
// record. Their start is checked to lie after the points and within the file, and each record within the file.
void readExtendedRecords(std::string_view b, const std::string& name, std::uint64_t points_end, LasCloud& c) {
  const std::uint64_t first = at<std::uint64_t>(b, 235), evlrs = at<std::uint32_t>(b, 243);
  if (evlrs == 0) return;
  if (first < points_end || first > b.size()) {
    throw IoError(name + ": its extended variable-length records start at byte " + std::to_string(first) + ", not after the points (" +
                  std::to_string(points_end) + ") within the file (" + std::to_string(b.size()) + ")");
  }
  std::uint64_t e = first;
  for (std::uint64_t v = 0; v < evlrs; ++v) {
    if (b.size() - e < 60) throw IoError(name + ": extended variable-length record " + std::to_string(v + 1) + " runs past the file's end");
    const std::string user = text(b, e + 2, 16);
    const std::uint16_t record = at<std::uint16_t>(b, e + 18);
    const std::uint64_t length = at<std::uint64_t>(b, e + 20);
    if (length > b.size() - e - 60) throw IoError(name + ": extended variable-length record " + std::to_string(v + 1) + " runs past the file's end");
    if (user == "LASF_Projection" && record == 2112) wktUnits(std::string(b.substr(e + 60, length)), name, c);
    if (user == "LASF_Projection" && record == 34735) geoKeyUnits(b.substr(e + 60, length), name, c);
    e += 60 + length;
  }
}

}  // namespace

LasCloud parseLas(std::string_view b, const std::string& name) {
  LasCloud c;
  if (b.size() < 227) throw IoError(name + ": " + std::to_string(b.size()) + " bytes, shorter than a LAS header (227)");
  if (b.substr(0, 4) != "LASF") throw IoError(name + ": not a LAS file (no 'LASF' signature)");
  c.version_major = at<std::uint8_t>(b, 24);
  c.version_minor = at<std::uint8_t>(b, 25);
  if (c.version_major != 1 || c.version_minor > 4) {
    throw IoError(name + ": LAS version " + std::to_string(c.version_major) + "." + std::to_string(c.version_minor) + " (this reads 1.0 to 1.4)");
  }
  c.system_id = text(b, 26, 32);
  c.software = text(b, 58, 32);
  const std::size_t header_size = at<std::uint16_t>(b, 94);
  const std::size_t need = c.version_minor >= 4 ? 375 : c.version_minor == 3 ? 235 : 227;
  if (header_size < need || header_size > b.size()) {
    throw IoError(name + ": header size " + std::to_string(header_size) + " (LAS 1." + std::to_string(c.version_minor) + " needs " +
                  std::to_string(need) + ", the file has " + std::to_string(b.size()) + " bytes)");
  }
  const std::size_t point_offset = at<std::uint32_t>(b, 96);
  if (point_offset < header_size || point_offset > b.size()) {
    throw IoError(name + ": offset to point data " + std::to_string(point_offset) + " outside [" + std::to_string(header_size) + ", " +
                  std::to_string(b.size()) + "]");
  }
  const std::uint32_t vlrs = at<std::uint32_t>(b, 100);
  const int format_byte = at<std::uint8_t>(b, 104);
  if (format_byte & 0xC0) throw IoError(name + ": compressed (LAZ, point format byte " + std::to_string(format_byte) + "); decompress it first");
  c.point_format = format_byte;
  const int size = formatSize(c.point_format);
  if (size == 0) {
    throw IoError(name + ": point format " + std::to_string(c.point_format) + " (this reads 0 to 3 and 6 to 8; 4, 5, 9, 10 carry waveforms)");
  }
  if (c.point_format >= 6 && c.version_minor < 4) {
    throw IoError(name + ": point format " + std::to_string(c.point_format) + " needs LAS 1.4, the file is 1." + std::to_string(c.version_minor));
  }
  c.record_length = at<std::uint16_t>(b, 105);
  if (c.record_length < size) {
    throw IoError(name + ": point record length " + std::to_string(c.record_length) + " is shorter than format " +
                  std::to_string(c.point_format) + "'s " + std::to_string(size) + " bytes");
  }
  const std::uint64_t legacy = at<std::uint32_t>(b, 107);
  std::uint64_t count = legacy;
  if (c.version_minor >= 4) {
    const std::uint64_t wide = at<std::uint64_t>(b, 247);
    if (legacy != 0 && wide != 0 && legacy != wide) {
      throw IoError(name + ": its point counts disagree (legacy " + std::to_string(legacy) + ", LAS 1.4 " + std::to_string(wide) + ")");
    }
    count = wide != 0 ? wide : legacy;
  }
  for (int a = 0; a < 3; ++a) {
    c.scale[a] = at<double>(b, 131 + 8 * a);
    c.offset[a] = at<double>(b, 155 + 8 * a);
    c.header_max[a] = at<double>(b, 179 + 16 * a);
    c.header_min[a] = at<double>(b, 187 + 16 * a);
    const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
    if (!std::isfinite(c.scale[a]) || c.scale[a] == 0.0) throw IoError(name + ": " + axis + " scale factor is zero or not finite");
    if (!std::isfinite(c.offset[a])) throw IoError(name + ": " + axis + " offset is not finite");
    if (!std::isfinite(c.header_min[a]) || !std::isfinite(c.header_max[a])) throw IoError(name + ": " + axis + " bounds are not finite");
  }
  const std::uint64_t room = (b.size() - point_offset) / static_cast<std::uint64_t>(c.record_length);
  if (count > room) {
    throw IoError(name + ": its header claims " + std::to_string(count) + " points, the file holds " + std::to_string(room));
  }
  // The variable-length records between the header and the points: the coordinate system's units.
  std::size_t o = header_size;
  for (std::uint32_t v = 0; v < vlrs; ++v) {
    if (o + 54 > point_offset) throw IoError(name + ": variable-length record " + std::to_string(v + 1) + " of " + std::to_string(vlrs) + " runs into the point data");
    const std::string user = text(b, o + 2, 16);
    const std::uint16_t record = at<std::uint16_t>(b, o + 18);
    const std::size_t length = at<std::uint16_t>(b, o + 20);
    if (o + 54 + length > point_offset) throw IoError(name + ": variable-length record " + std::to_string(v + 1) + " runs into the point data");
    const std::string_view data = b.substr(o + 54, length);
    if (user == "LASF_Projection" && record == 34735) geoKeyUnits(data, name, c);
    if (user == "LASF_Projection" && record == 2112) wktUnits(std::string(data), name, c);
    o += 54 + length;
  }
  if (c.version_minor >= 4) readExtendedRecords(b, name, point_offset + count * static_cast<std::uint64_t>(c.record_length), c);
  c.has_rgb = c.point_format == 2 || c.point_format == 3 || c.point_format == 7 || c.point_format == 8;
  const int rgb_at = c.point_format == 2 ? 20 : c.point_format == 3 ? 28 : 30;
  c.points.resize(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::size_t p = point_offset + i * static_cast<std::size_t>(c.record_length);
    LasPoint& q = c.points[i];
    q.x = at<std::int32_t>(b, p) * c.scale.x() + c.offset.x();
    q.y = at<std::int32_t>(b, p + 4) * c.scale.y() + c.offset.y();
    q.z = at<std::int32_t>(b, p + 8) * c.scale.z() + c.offset.z();
    if (!std::isfinite(q.x * c.horizontal_unit_m) || !std::isfinite(q.y * c.horizontal_unit_m) || !std::isfinite(q.z * c.vertical_unit_m)) {
      throw IoError(name + ": point " + std::to_string(i + 1) + "'s coordinates are not finite in metres (its scale, offset or unit is out of range)");
    }
    const std::uint8_t returns = at<std::uint8_t>(b, p + 14);
    if (c.point_format < 6) {
      q.return_number = returns & 7;
      q.number_of_returns = (returns >> 3) & 7;
      const std::uint8_t cls = at<std::uint8_t>(b, p + 15);
      q.classification = cls & 31;
      q.withheld = (cls & 128) != 0;
    } else {
      q.return_number = returns & 15;
      q.number_of_returns = returns >> 4;
      q.withheld = (at<std::uint8_t>(b, p + 15) & 4) != 0;
      q.classification = at<std::uint8_t>(b, p + 16);
    }
    if (c.has_rgb) {
      for (int k = 0; k < 3; ++k) q.rgb[k] = at<std::uint16_t>(b, p + rgb_at + 2 * k);
    }
  }
  return c;
}

LasCloud readLas(const fs::path& las) {
  if (!fs::exists(las)) throw IoError(las.string() + ": no such file");
  const std::string bytes = readTextFile(las);
  return parseLas(bytes, las.string());
}

}  // namespace autoland::scenes
