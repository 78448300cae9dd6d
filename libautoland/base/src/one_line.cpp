#include <autoland/base/one_line.hpp>

namespace autoland {

std::string oneLine(std::string message) {
  for (char& c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    else if (u < 0x20 || u == 0x7f) c = '?';
  }
  return message;
}

}  // namespace autoland
