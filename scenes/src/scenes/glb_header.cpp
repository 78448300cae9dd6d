#include "glb_header.hpp"

#include <autoland/base/errors.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <string>
#include <system_error>

namespace autoland::scenes {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"

// A little-endian uint32 from 4 bytes (the format's byte order, whatever the machine's).
std::uint32_t le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

bool readAt(std::ifstream& in, std::uint64_t offset, unsigned char* out, std::size_t n) {
  in.seekg(static_cast<std::streamoff>(offset));
  return static_cast<bool>(in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n)));
}

}  // namespace

bool looksLikeGlb(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char head[4] = {};
  return readAt(in, 0, head, 4) && le32(head) == kMagic;
}

void checkGlbHeader(const std::filesystem::path& glb) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(glb, ec);
  std::ifstream in(glb, std::ios::binary);
  if (ec || !in) throw IoError("cannot read " + glb.string());
  const auto bad = [&](const std::string& what) { return IoError(glb.string() + ": binary glTF " + what); };
  unsigned char header[12];
  if (size < 12 || !readAt(in, 0, header, 12)) throw bad("shorter than its 12-byte header");
  if (le32(header) != kMagic) throw bad("without the magic \"glTF\"");
  if (const std::uint32_t version = le32(header + 4); version != 2) {
    throw bad("version " + std::to_string(version) + " (only version 2 is read)");
  }
  const std::uint64_t length = le32(header + 8);
  if (length > size) {
    throw bad("truncated: its header says " + std::to_string(length) + " bytes, the file has " + std::to_string(size));
  }
  if (length < 20) throw bad("of " + std::to_string(length) + " bytes by its header, too short for a JSON chunk");
  std::uint64_t at = 12;
  for (int chunk = 0; at < length; ++chunk) {
    unsigned char head[8];
    if (length - at < 8 || !readAt(in, at, head, 8)) {
      throw bad("chunk " + std::to_string(chunk) + " at byte " + std::to_string(at) + ": header cut off");
    }
    const std::uint64_t chunk_length = le32(head);
    if (chunk == 0 && le32(head + 4) != kJsonChunk) throw bad("first chunk is not JSON");
    if (chunk_length > length - at - 8) {
      throw bad("chunk " + std::to_string(chunk) + " claims " + std::to_string(chunk_length) + " bytes, " +
                std::to_string(length - at - 8) + " remain");
    }
    at += 8 + chunk_length;
  }
}

void checkGltfJson(const std::filesystem::path& file, bool glb) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read " + file.string());
  std::string text;
  if (glb) {  // the JSON chunk, whose length checkGlbHeader has checked against the file
    unsigned char head[8];
    if (!readAt(in, 12, head, 8)) throw IoError(file.string() + ": binary glTF header cut off");
    text.resize(le32(head));
    if (!text.empty() && !readAt(in, 20, reinterpret_cast<unsigned char*>(text.data()), text.size())) {
      throw IoError(file.string() + ": binary glTF JSON chunk cut off");
    }
  } else {
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw IoError(file.string() + ": glTF whose JSON does not parse (the specification asks for UTF-8 JSON)");
  if (!j.is_object() || !j.contains("images") || !j["images"].is_array()) return;
  const nlohmann::json& images = j["images"];
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (!images[i].is_object() || !images[i].contains("mimeType")) continue;
    const nlohmann::json& m = images[i]["mimeType"];
    if (!m.is_string() || m.get<std::string>().find('/') == std::string::npos) {
      throw IoError(file.string() + ": glTF image " + std::to_string(i) + "'s mimeType " + m.dump().substr(0, 40) +
                    " is not a media type such as \"image/png\"");
    }
  }
}

}  // namespace autoland::scenes
