#include <autoland/base/files.hpp>
#include <autoland/io/hash.hpp>

#include <openssl/evp.h>

namespace autoland::io {

std::string sha256Hex(const void* data, std::size_t size) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(data, size, digest, &len, EVP_sha256(), nullptr) != 1) {
    throw IoError("sha256Hex: OpenSSL digest failed");
  }
  static const char* kHex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out.push_back(kHex[digest[i] >> 4]);
    out.push_back(kHex[digest[i] & 15]);
  }
  return out;
}

std::string sha256OfFile(const std::filesystem::path& path) {
  const std::string bytes = readTextFile(path);
  return sha256Hex(bytes.data(), bytes.size());
}

}  // namespace autoland::io
