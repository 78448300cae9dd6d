// A PLY file's header checked against the format's specification (Greg Turk's, as Paul Bourke's page gives it)
// before CGAL or assimp read the file: both trust the header (assimp's reader loops forever without an
// end_header line; CGAL's indexes its element list before an element exists). Found by fuzz_mesh_import.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace autoland::scenes {

struct PlyProperty {
  std::string name;
  std::string type;        // a scalar's type, or a list's item type
  std::string count_type;  // a list's count type; empty for a scalar
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;                               // ascii, binary_little_endian or binary_big_endian
  std::uint64_t body_offset = 0;                    // the byte after end_header's line
  std::uint64_t header_lines = 0;                   // end_header's line number
  std::vector<PlyElement> elements;                 // in the header's order
  bool semantic = false;                            // a face property named "semantic" (autoland's own scene.ply)
  std::map<std::string, std::string> vertex_types;  // the vertex element's scalar properties: name to type
  std::vector<std::string> face_lists;              // the face element's list properties' names
};

// A scene.ply as autoland writes it (docs/conventions.md), before CGAL's reader sees it: the elements vertex
// then face, nothing else (an edge element made CGAL read an uninitialised flag; found by fuzz_mesh_import); the
// face's one list is vertex_indices (or vertex_index); x, y and z float and a colour's red, green, blue and
// alpha uchar, since CGAL takes them so whatever the header declares (a uchar z made it call through a null
// pointer; found by fuzz_mesh_import). IoError naming the file at the first that is not.
void checkScenePlyLayout(const PlyHeader& header, const std::filesystem::path& ply);

// The first line "ply", a "format ascii|binary_little_endian|binary_big_endian 1.0" line, then only comment,
// obj_info, element NAME COUNT and property lines (each property after an element, of the specification's
// types; a list's count of an integer type), up to end_header within 4096 lines; no control character but a tab
// in any line, and nothing outside ASCII but in comments. IoError naming the file and
// the line at the first that is not.
PlyHeader checkPlyHeader(const std::filesystem::path& ply);

// The header (checkPlyHeader), then the body checked against it, so that no reader is asked to trust a count:
// every element instance the header declares is there; in ascii, each on a line of its own (as assimp reads
// them) with exactly its properties' numbers, each a finite number and, for an integer type, a whole number
// within the type's range; in binary, every list's count within its type and the bytes left; a face's
// vertex_indices (or vertex_index) each within the vertex element's count. An element without properties
// may not claim instances. assimp's ascii reader takes a list's count as whatever number the line holds and
// allocates that many indices, and its triangulation as many triangles: a 269-byte file asked for 2 GiB
// (found by fuzz_mesh_import). What follows the last element is not read. IoError naming the file and the
// element instance (and, in ascii, the line) at the first problem.
PlyHeader checkPlyFile(const std::filesystem::path& ply);

// Whether the file starts with "ply" (assimp then reads it as a PLY whatever its name).
bool looksLikePly(const std::filesystem::path& file);

}  // namespace autoland::scenes
