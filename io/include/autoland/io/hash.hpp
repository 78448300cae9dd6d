// SHA-256 of bytes and of files (OpenSSL), as frames.jsonl lists them for every file of a frame.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace autoland::io {

std::string sha256Hex(const void* data, std::size_t size);
std::string sha256OfFile(const std::filesystem::path& path);

}  // namespace autoland::io
