#include <autoland/io/shard.hpp>

#include <stdexcept>

namespace autoland::io {

ShardSpec ShardSpec::parse(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&]() { return std::invalid_argument("--shard wants K/N with 1 <= K <= N, got '" + text + "'"); };
  if (slash == std::string::npos) throw bad();
  ShardSpec s;
  try {
    std::size_t used_k = 0, used_n = 0;
    const std::string ks = text.substr(0, slash), ns = text.substr(slash + 1);
    s.k = std::stoi(ks, &used_k);
    s.n = std::stoi(ns, &used_n);
    if (used_k != ks.size() || used_n != ns.size()) throw bad();
  } catch (const std::invalid_argument&) {
    throw bad();
  } catch (const std::out_of_range&) {
    throw bad();
  }
  if (s.n < 1 || s.n > 1000000 || s.k < 1 || s.k > s.n) throw bad();
  return s;
}

}  // namespace autoland::io
