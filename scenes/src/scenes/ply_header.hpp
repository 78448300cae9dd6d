// A PLY file's header checked against the format's specification (Greg Turk's, as Paul Bourke's page gives it)
// before CGAL or assimp read the file: both trust the header (assimp's reader loops forever without an
// end_header line; CGAL's indexes its element list before an element exists). Found by fuzz_mesh_import.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace autoland::scenes {

struct PlyHeader {
  bool semantic = false;                            // a face property named "semantic" (autoland's own scene.ply)
  std::map<std::string, std::string> vertex_types;  // the vertex element's scalar properties: name to type
  std::vector<std::string> elements;                // the elements' names, in order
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

// Whether the file starts with "ply" (assimp then reads it as a PLY whatever its name).
bool looksLikePly(const std::filesystem::path& file);

}  // namespace autoland::scenes
