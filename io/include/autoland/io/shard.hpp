// --shard K/N of the jobs that scale out (render, eval): the K-th of N disjoint slices of a list, item i
// belonging to shard i mod N + 1.
#pragma once

#include <cstddef>
#include <string>

namespace autoland::io {

struct ShardSpec {
  int k = 1;
  int n = 1;
  static ShardSpec parse(const std::string& text);  // throws std::invalid_argument on "5/4", "0/2", "x"
  bool owns(std::size_t index) const { return static_cast<int>(index % static_cast<std::size_t>(n)) == k - 1; }
  bool whole() const { return n == 1; }
  std::string tag() const { return "shard-" + std::to_string(k) + "-of-" + std::to_string(n); }
};

}  // namespace autoland::io
