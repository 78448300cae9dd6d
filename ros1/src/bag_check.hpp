// A bag's structure checked before rosbag opens it (`autoland dataset import-bag`). rosbag trusts every length
// and offset it reads: a corrupt one is allocated (up to 4 GiB) or followed outside its buffer. Found by
// fuzz_bag_import; docs/reliability.md.
#pragma once

#include <filesystem>

namespace autoland::ros1 {

// The most a chunk may hold uncompressed (its "size" field, which rosbag allocates to decompress into).
inline constexpr unsigned kMaxBagChunkBytes = 512u << 20;

// Walks the bag (format 2.0, the ROS wiki's Bags/Format/2.0): every record's header and data lengths fit in
// the file or chunk that holds them; every header field fits in its header; each chunk decompresses (none,
// bz2 or lz4) to exactly its size, within kMaxBagChunkBytes, into whole records; every index entry points at a
// record of its chunk, every chunk-info record at a chunk, and the bag header's index position into the
// file. Throws std::runtime_error, one line naming the file and the byte, at the first that does not.
void checkBagStructure(const std::filesystem::path& bag);

}  // namespace autoland::ros1
