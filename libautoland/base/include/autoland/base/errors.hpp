// The error every reader and writer of files throws: one line that names the file and what is wrong.
#pragma once

#include <stdexcept>

namespace autoland {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace autoland
