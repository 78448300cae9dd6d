// A binary glTF (glb) file's header and chunk table checked against the glTF 2.0 specification (section 4.4,
// "GLB File Format Specification") before assimp reads the file: assimp trusts the JSON chunk's length and
// allocates it before it reads a byte (a 40-byte file claiming a 4 GiB chunk asked for 4 GiB). Found by
// fuzz_mesh_import.
#pragma once

#include <filesystem>

namespace autoland::scenes {

// Whether the file starts with the glb magic "glTF" (assimp's glTF importers then read it as binary glTF
// whatever its name).
bool looksLikeGlb(const std::filesystem::path& file);

// The 12-byte header (magic, version 2, total length no greater than the file), then chunks of an 8-byte
// header (length, type) and their data, each inside the total length, the first of type JSON. IoError naming
// the file and what is wrong at the first that is not.
void checkGlbHeader(const std::filesystem::path& glb);

// A glTF's JSON (a .gltf file, or with glb a checked glb's JSON chunk) checked where assimp trusts it: JSON as the
// specification requires it (UTF-8), and every image's mimeType, when given, a media type "type/subtype" (assimp's
// import of an embedded image takes what follows the '/' without looking for one: a read at address 1). IoError
// naming the file and what is wrong. Found by fuzz_mesh_import
// (fuzz/regressions/mesh_import/glb-image-mimetype-without-slash).
void checkGltfJson(const std::filesystem::path& file, bool glb);

}  // namespace autoland::scenes
