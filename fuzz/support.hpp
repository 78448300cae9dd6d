// What every fuzz target shares (docs/reliability.md). A target writes the fuzzer's bytes to files in a scratch
// directory of its own process and calls a reader exactly as the program calls it. A reader may refuse the input
// with the errors the program turns into its one line (std::runtime_error, IoError among them, and
// std::invalid_argument); anything else, or a message that is empty or spans lines, is a finding and aborts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace autoland::fuzz {

// This process's scratch directory (under $TMPDIR or /tmp), made on the first call and emptied by reset() (a
// target whose reader writes, such as the bag import, calls it; the others overwrite the same files each run).
const std::filesystem::path& scratch();
void reset();

void writeBytes(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size);
void writeBytes(const std::filesystem::path& path, const std::string& bytes);

// The input cut at each kSeparator line into at most max_parts parts (the last part keeps any further
// separators). The seed corpora are written the same way (fuzz/make-seeds.sh).
inline constexpr const char* kSeparator = "\n--autoland-fuzz-part--\n";
std::vector<std::string> splitParts(const std::uint8_t* data, std::size_t size, std::size_t max_parts);

// Runs the reader; returns normally when it succeeds or refuses with one line, aborts on anything else.
template <typename F>
void expectOneLine(F&& reader);
void refused(const char* kind, const char* what);  // aborts when the line the program would print is empty
[[noreturn]] void finding(const char* kind, const char* what);

template <typename F>
void expectOneLine(F&& reader) {
  try {
    reader();
  } catch (const std::invalid_argument& e) {
    refused("std::invalid_argument", e.what());
  } catch (const std::runtime_error& e) {
    refused("std::runtime_error", e.what());
  } catch (const std::exception& e) {
    finding("an exception the program does not expect from a reader", e.what());
  } catch (...) {
    finding("a non-standard exception", "");
  }
}

}  // namespace autoland::fuzz
