// A message as the program prints it (tools/cli/common.cpp): one line, whatever text from a file it quotes.
#pragma once

#include <string>

namespace autoland {

// Line breaks and tabs become spaces, other control bytes '?' (a name, pattern or parameter quoted from a file
// can then neither split the line nor move a terminal's cursor); everything else, UTF-8 included, is kept.
std::string oneLine(std::string message);

}  // namespace autoland
