#include "ply_header.hpp"

#include <autoland/base/errors.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace autoland::scenes {

namespace {

const std::set<std::string>& plyTypes() {
  static const std::set<std::string> t = {"char",  "uchar",  "short", "ushort", "int",   "uint",   "float",  "double",
                                          "int8",  "uint8",  "int16", "uint16", "int32", "uint32", "float32", "float64"};
  return t;
}

bool integerType(const std::string& t) { return plyTypes().count(t) && t.find("float") == std::string::npos && t != "double"; }

}  // namespace

void checkScenePlyLayout(const PlyHeader& header, const std::filesystem::path& ply) {
  if (header.elements != std::vector<std::string>{"vertex", "face"}) {
    std::string found;
    for (const std::string& e : header.elements) found += (found.empty() ? "" : ", ") + e.substr(0, 40);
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
    } else if (key == "element") {
      std::string name, count, extra;
      words >> name >> count;
      if (name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19 || (words >> extra)) {
        throw bad("expected \"element NAME COUNT\"");
      }
      element = true;
      element_name = name;
      h.elements.push_back(name);
    } else if (key == "property") {
      if (!element) throw bad("a property before any element");
      std::string type, a, b, extra;
      words >> type >> a;
      if (type == "list") {
        words >> b;
        if (!integerType(a) || !plyTypes().count(b)) throw bad("expected \"property list COUNT_TYPE ITEM_TYPE NAME\" of the format's types");
        a = b;
        words >> b;
        if (b.empty() || (words >> extra)) throw bad("expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
        if (b == "semantic") h.semantic = true;
        if (element_name == "face") h.face_lists.push_back(b);
      } else {
        if (!plyTypes().count(type) || a.empty() || (words >> extra)) throw bad("expected \"property TYPE NAME\" of the format's types");
        if (a == "semantic") h.semantic = true;
        if (element_name == "vertex") h.vertex_types[a] = type;
      }
    } else if (key == "end_header") {
      return h;
    } else {
      throw bad("\"" + key.substr(0, 40) + "\" is not a PLY header keyword");
    }
  }
  throw IoError(ply.string() + ": its PLY header has no end_header line (within 4096 lines)");
}

}  // namespace autoland::scenes
