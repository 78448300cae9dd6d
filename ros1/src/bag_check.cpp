#include "bag_check.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoland::ros1 {

namespace {

std::uint32_t le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
         static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t le64(const unsigned char* p) { return le32(p) | static_cast<std::uint64_t>(le32(p + 4)) << 32; }

// One record's header fields by name, and where its data lies.
struct Record {
  std::map<std::string, std::string> fields;
  std::uint64_t pos = 0, data_pos = 0, data_len = 0, end = 0;
  int op() const {
    const auto it = fields.find("op");
    return it != fields.end() && it->second.size() == 1 ? static_cast<unsigned char>(it->second[0]) : -1;
  }
};

class Checker {
 public:
  explicit Checker(const std::filesystem::path& path) : where_(path.string()) {}

  [[noreturn]] void fail(std::uint64_t pos, const std::string& what) const {
    throw std::runtime_error(where_ + ": " + what + " (the record at byte " + std::to_string(pos) + "; corrupt or cut short)");
  }

  // The header fields of the record at pos: header_len bytes at bytes[0, header_len).
  void fields(Record& r, const unsigned char* bytes, std::uint64_t header_len) const {
    for (std::uint64_t f = 0; f < header_len;) {
      if (header_len - f < 4) fail(r.pos, "a header field's length runs past its header");
      const std::uint64_t len = le32(bytes + f);
      if (header_len - f - 4 < len) fail(r.pos, "a header field runs past its header");
      const std::string field(reinterpret_cast<const char*>(bytes + f + 4), len);
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) fail(r.pos, "a header field without '='");
      r.fields[field.substr(0, eq)] = field.substr(eq + 1);
      f += 4 + len;
    }
  }

  // The record at pos of bytes [0, end): lengths checked, fields split.
  Record parse(const unsigned char* bytes, std::uint64_t pos, std::uint64_t end, const char* in) const {
    Record r;
    r.pos = pos;
    if (end - pos < 4) fail(pos, std::string("a record header's length runs past its ") + in);
    const std::uint64_t header_len = le32(bytes + pos);
    if (end - pos - 4 < header_len + 4) fail(pos, "a " + std::to_string(header_len) + "-byte header runs past its " + in);
    r.data_len = le32(bytes + pos + 4 + header_len);
    r.data_pos = pos + 8 + header_len;
    if (end - r.data_pos < r.data_len) fail(pos, std::to_string(r.data_len) + " bytes of data run past its " + in);
    r.end = r.data_pos + r.data_len;
    fields(r, bytes + pos + 4, header_len);
    return r;
  }

  // A connection record's data is a header of its own (topic, type, md5sum, message_definition), which rosbag
  // parses as it parses a record's header, trusting every field's length (found by fuzz_bag_import).
  void connectionHeader(const Record& connection, const unsigned char* data) const {
    Record c;
    c.pos = connection.pos;
    fields(c, data, connection.data_len);
  }

  std::uint64_t number(const Record& r, const char* name, std::size_t bytes) const {
    const auto it = r.fields.find(name);
    if (it == r.fields.end() || it->second.size() != bytes) fail(r.pos, std::string("no ") + std::to_string(bytes) + "-byte '" + name + "' field");
    const auto* p = reinterpret_cast<const unsigned char*>(it->second.data());
    return bytes == 8 ? le64(p) : le32(p);
  }

  // A chunk's records, uncompressed: their starts (what index entries may point at).
  std::set<std::uint64_t> chunkRecords(const Record& chunk, const std::vector<unsigned char>& data) const {
    std::set<std::uint64_t> starts;
    for (std::uint64_t pos = 0; pos < data.size();) {
      const Record r = parse(data.data(), pos, data.size(), "chunk");
      if (r.op() != 0x02 && r.op() != 0x07) fail(chunk.pos, "a chunk holds a record that is neither a message nor a connection");
      if (r.op() == 0x07) connectionHeader(r, data.data() + r.data_pos);
      starts.insert(pos);
      pos = r.end;
    }
    return starts;
  }

  std::vector<unsigned char> decompress(const Record& chunk, const std::vector<unsigned char>& raw) const {
    const std::uint64_t size = number(chunk, "size", 4);
    if (size > kMaxBagChunkBytes) {
      fail(chunk.pos, "a chunk claims " + std::to_string(size) + " bytes uncompressed, more than the " +
                          std::to_string(kMaxBagChunkBytes >> 20) + " MiB a chunk may hold");
    }
    const auto it = chunk.fields.find("compression");
    const std::string compression = it == chunk.fields.end() ? "" : it->second;
    if (compression == "none") {
      if (raw.size() != size) fail(chunk.pos, "an uncompressed chunk's size field is not its length");
      return raw;
    }
    std::vector<unsigned char> out(size);  // only a compressed chunk needs a buffer of its own
    unsigned int got = static_cast<unsigned int>(size);
    auto* in = reinterpret_cast<char*>(const_cast<unsigned char*>(raw.data()));
    if (compression == "bz2") {
      if (BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &got, in, static_cast<unsigned int>(raw.size()), 0, 0) != BZ_OK) {
        fail(chunk.pos, "a bz2 chunk does not decompress to its size");
      }
    } else if (compression == "lz4") {
      if (roslz4_buffToBuffDecompress(in, static_cast<unsigned int>(raw.size()), reinterpret_cast<char*>(out.data()), &got) != 0) {
        fail(chunk.pos, "an lz4 chunk does not decompress to its size");
      }
    } else {
      fail(chunk.pos, "a chunk compressed with '" + compression + "' (rosbag writes none, bz2 or lz4)");
    }
    if (got != size) fail(chunk.pos, "a chunk decompresses to " + std::to_string(got) + " bytes, its size field says " + std::to_string(size));
    return out;
  }

  void run(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string magic = "#ROSBAG V2.0\n";
    std::string head(magic.size(), '\0');
    if (!in.read(head.data(), static_cast<std::streamsize>(head.size())) || head != magic) {
      throw std::runtime_error(where_ + ": not a ROS bag of format 2.0 (its first line is not #ROSBAG V2.0)");
    }
    const std::uint64_t file_size = std::filesystem::file_size(path);
    std::map<std::uint64_t, std::set<std::uint64_t>> chunks;  // a chunk's position: its records' starts
    std::uint64_t last_chunk = 0, index_pos = 0;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_infos;  // (record, chunk_pos)
    std::vector<std::pair<std::uint64_t, int>> records;                // every top-level record: (position, op)
    std::uint64_t conn_count = 0, chunk_count = 0;
    std::vector<unsigned char> header, data;
    for (std::uint64_t pos = magic.size(); pos < file_size;) {
      // The record's lengths from the file, then the header and data read whole (each within the file).
      unsigned char len[4];
      in.seekg(static_cast<std::streamoff>(pos));
      if (file_size - pos < 4 || !in.read(reinterpret_cast<char*>(len), 4)) fail(pos, "a record header's length runs past the file");
      const std::uint64_t header_len = le32(len);
      if (file_size - pos - 4 < header_len + 4) fail(pos, "a " + std::to_string(header_len) + "-byte header runs past the file");
      header.assign(4 + header_len + 4, 0);
      std::memcpy(header.data(), len, 4);
      in.read(reinterpret_cast<char*>(header.data() + 4), static_cast<std::streamsize>(header_len + 4));
      const std::uint64_t data_len = le32(header.data() + 4 + header_len);
      if (!in || file_size - pos - 8 - header_len < data_len) fail(pos, std::to_string(data_len) + " bytes of data run past the file");
      Record r;
      r.pos = pos;
      fields(r, header.data() + 4, header_len);
      const int op = r.op();
      records.emplace_back(pos, op);
      if (op == 0x05 || op == 0x04 || op == 0x06 || op == 0x07) {
        data.resize(data_len);
        in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data_len));
        if (!in) fail(pos, "its data cannot be read");
      }
      if (op == 0x07) {
        r.data_len = data_len;
        connectionHeader(r, data.data());
      }
      if (op == 0x03) {
        index_pos = number(r, "index_pos", 8);
        conn_count = number(r, "conn_count", 4);
        chunk_count = number(r, "chunk_count", 4);
        if (index_pos < magic.size() || index_pos > file_size) fail(pos, "the bag header's index position lies outside the file");
      } else if (op == 0x05) {
        chunks[pos] = chunkRecords(r, decompress(r, data));
        last_chunk = pos;
      } else if (op == 0x04) {
        const std::uint64_t count = number(r, "count", 4);
        if (chunks.empty()) fail(pos, "an index before any chunk");
        if (data_len != count * 12) fail(pos, "an index of " + std::to_string(count) + " entries in " + std::to_string(data_len) + " bytes");
        const auto& starts = chunks[last_chunk];
        for (std::uint64_t k = 0; k < count; ++k) {
          if (!starts.count(le32(data.data() + 12 * k + 8))) fail(pos, "an index entry points at no record of its chunk");
        }
      } else if (op == 0x06) {
        chunk_infos.emplace_back(pos, number(r, "chunk_pos", 8));
        if (data_len % 8 != 0) fail(pos, "a chunk info's data is not whole (connection, count) pairs");
      } else if (op != 0x02 && op != 0x07) {
        fail(pos, "a record of unknown op " + std::to_string(op));
      }
      pos += 8 + header_len + data_len;
    }
    for (const auto& [pos, chunk_pos] : chunk_infos) {
      if (!chunks.count(chunk_pos)) fail(pos, "a chunk info points at no chunk");
    }
    // rosbag reads conn_count connection records from index_pos, then chunk_count chunk infos: index_pos must be
    // a record's start (rosbag parsed the middle of a record as a header, past its buffer; found by
    // fuzz_bag_import), and those records must follow it.
    std::size_t k = 0;
    while (k < records.size() && records[k].first != index_pos) ++k;
    if (k == records.size()) fail(index_pos, "the bag header's index position is not a record's start");
    for (std::uint64_t n = 0; n < conn_count + chunk_count; ++n, ++k) {
      const int expected = n < conn_count ? 0x07 : 0x06;
      if (k >= records.size() || records[k].second != expected) {
        fail(index_pos, "the index holds fewer than the bag header's " + std::to_string(conn_count) + " connections and " +
                            std::to_string(chunk_count) + " chunk infos");
      }
    }
  }

 private:
  std::string where_;
};

}  // namespace

void checkBagStructure(const std::filesystem::path& bag) { Checker(bag).run(bag); }

}  // namespace autoland::ros1
