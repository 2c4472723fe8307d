#pragma once
// The reader's failure modes (docs/rosbag.md, "Bad input"), one bad input each, with the exact
// one-line message the reader gives: made under `dir` from the rosbag2 test bags
// (tests/data/rosbag2) and from MCAP files written from the specification (mcap_test_file.h).
// failure_modes_test.cc expects each message from the library, bag_cli_test.cc from `tacsim bag`
// with exit status 2.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rosbag/bag_writer.h"
#include "rosbag/mcap_test_file.h"
#include "rosbag/messages.h"

namespace tacsim::rosbag::test {

/// How a failure shows: opening and scanning the bag (`bag info`), or decoding `topic`'s first
/// message (`bag echo BAG TOPIC`) with the decoder of `type` ("" for the raw payload's CDR check).
struct BadBag {
  std::string mode;  ///< the failure mode, as docs/rosbag.md's table names it
  std::string path;  ///< what is opened: a bag folder or one storage file
  std::string topic, type;
  std::string message;  ///< the exact what() of the BagError
};

inline std::string DataBag(const std::string& storage, const std::string& name) {
  return std::string(TACSIM_SOURCE_DIR) + "/tests/data/rosbag2/" + storage + "/" + name;
}

inline std::vector<std::uint8_t> FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void PutFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// a copy of a test bag's folder whose metadata.yaml has `from` replaced by `to`
inline std::string BagWithMetadata(const std::string& dir, const std::string& storage,
                                   const std::string& name, const std::string& from,
                                   const std::string& to) {
  namespace fs = std::filesystem;
  const std::string copy = dir + "/" + name + "_" + storage;
  fs::copy(DataBag(storage, name), copy, fs::copy_options::recursive);
  std::ifstream in(copy + "/metadata.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find(from), from.size(), to);
  std::ofstream(copy + "/metadata.yaml") << text;
  return copy;
}

// a bag of `storage` with one std_msgs/msg/String message on /chatter whose payload is `cdr`
inline std::string BagWithPayload(const std::string& dir, const std::string& storage,
                                  const std::vector<std::uint8_t>& cdr) {
  const std::string folder = dir + "/payload_" + storage;
  const std::unique_ptr<BagWriter> bag = MakeBagWriter(folder, storage);
  bag->AddTopic("/chatter", msg::String::kType);
  bag->Write("/chatter", 1000, cdr);
  bag->Close();
  return folder;
}

/// Every failure mode's bad input, made under `dir` (an empty folder).
inline std::vector<BadBag> MakeBadBags(const std::string& dir) {
  std::vector<BadBag> bags;
  // truncated: the talker bag's MCAP file cut at byte 6000 (in a Schema record); its sqlite3 file
  // halved
  {
    const std::string path = dir + "/truncated.mcap";
    auto bytes = FileBytes(DataBag("mcap", "talker") + "/talker.mcap");
    bytes.resize(6000);
    PutFile(path, bytes);
    bags.push_back({"truncated file (MCAP)", path, "", "",
                    path + ": MCAP record (opcode 0x03) at byte 5315 of 5883 bytes runs past the "
                           "file's end at byte 6000 (truncated)"});
  }
  {
    const std::string path = dir + "/truncated.db3";
    auto bytes = FileBytes(DataBag("sqlite3", "talker") + "/talker.db3");
    bytes.resize(bytes.size() / 2);
    PutFile(path, bytes);
    bags.push_back({"truncated file (sqlite3)", path, "", "",
                    path + ": SQLite database of 14336 bytes, its header counts 7 pages of 4096 "
                           "bytes (truncated)"});
  }
  // corrupt: a chunk's records that do not match its CRC (a flipped payload byte in an
  // uncompressed chunk; a flipped stored CRC of a zstd chunk); an SQLite header's page size
  for (const std::string compression : {"", "zstd"}) {
    const std::string path = dir + "/corrupt_crc" + (compression.empty() ? "" : "_zstd") + ".mcap";
    auto bytes = McapWithChunk(compression, true, 3);
    const std::uint64_t chunk = ChunkOffset(bytes);
    if (compression.empty()) {
      bytes[bytes.size() - 8 - 29 - 13 - 9 - 2] ^= 0x01;  // in the last message's payload
    } else {
      bytes[chunk + 9 + 24] ^= 0x01;  // uncompressed_crc
    }
    PutFile(path, bytes);
    bags.push_back({"corrupt chunk CRC (MCAP" + std::string(compression.empty() ? ")" : ", zstd)"),
                    path, "", "",
                    path + ": MCAP Chunk record at byte " + std::to_string(chunk) +
                        ": CRC of the uncompressed records does not match (corrupt)"});
  }
  {
    const std::string path = dir + "/corrupt.db3";
    auto bytes = FileBytes(DataBag("sqlite3", "talker") + "/talker.db3");
    bytes[16] = 0x03;  // page size 768: not a power of two
    bytes[17] = 0x00;
    PutFile(path, bytes);
    bags.push_back({"corrupt file (sqlite3)", path, "", "",
                    path + ": SQLite header gives an invalid page size 768 (corrupt)"});
  }
  // an unknown storage id; a whole-file compressed bag; a chunk compression the reader lacks
  {
    const std::string bag = BagWithMetadata(dir, "sqlite3", "talker", "storage_identifier: sqlite3",
                                            "storage_identifier: rosbag_v1");
    bags.push_back({"unknown storage id", bag, "", "",
                    bag + "/metadata.yaml: unknown storage id 'rosbag_v1' (supported: sqlite3, "
                          "mcap)"});
  }
  {
    std::string bag = BagWithMetadata(dir, "mcap", "talker", "compression_format: ''",
                                      "compression_format: zstd");
    const std::string meta = bag + "/metadata.yaml";
    std::ifstream in(meta);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("compression_mode: ''"), 20, "compression_mode: FILE");
    std::ofstream(meta) << text;
    bags.push_back({"compressed bag (metadata.yaml)", bag, "", "",
                    meta + ": compressed bag (compression_format 'zstd', compression_mode 'FILE') "
                           "is not supported; decompress it with ros2 bag convert"});
  }
  {
    const std::string path = dir + "/brotli.mcap";
    const auto bytes = McapWithChunk("brotli", true, 3);
    PutFile(path, bytes);
    bags.push_back({"unsupported chunk compression (MCAP)", path, "", "",
                    path + ": MCAP Chunk record at byte " + std::to_string(ChunkOffset(bytes)) +
                        ": unsupported compression 'brotli' (supported: none, zstd, lz4)"});
  }
  // a CDR encapsulation other than plain CDR (0x0002: parameter-list CDR, big-endian)
  for (const std::string storage : {"sqlite3", "mcap"}) {
    const std::vector<std::uint8_t> pl_cdr = {0x00, 0x02, 0x00, 0x00, 1, 0, 0, 0, 0};
    const std::string bag = BagWithPayload(dir, storage, pl_cdr);
    const std::string file =
        bag + "/payload_" + storage + "_0" + (storage == "mcap" ? ".mcap" : ".db3");
    bags.push_back({"CDR encapsulation other than plain CDR (" + storage + ")", bag, "/chatter",
                    msg::String::kType,
                    file +
                        ": topic /chatter: message at log time 1000 ns: CDR encapsulation 0x0002 "
                        "not supported (only plain CDR: 0x0000 big-endian, 0x0001 little-endian)"});
  }
  // a serialization format other than cdr (rosbag2's own wrong_rmw_test bag)
  for (const std::string storage : {"sqlite3", "mcap"}) {
    const std::string file = DataBag(storage, "wrong_rmw_test") + "/wrong_rmw_test_0" +
                             (storage == "mcap" ? ".mcap" : ".db3");
    bags.push_back({"serialization format other than cdr (" + storage + ")",
                    DataBag(storage, "wrong_rmw_test"), "/test_topic", "",
                    file + ": topic /test_topic: serialization format 'wrong_format', not cdr: "
                           "cannot decode its messages"});
  }
  // a topic of another type than the decoder's: the talker's String topic read as a PointStamped
  for (const std::string storage : {"sqlite3", "mcap"}) {
    const std::string file =
        DataBag(storage, "talker") + "/talker" + (storage == "mcap" ? ".mcap" : ".db3");
    bags.push_back(
        {"topic of an unexpected type (" + storage + ")", DataBag(storage, "talker"), "/topic",
         msg::PointStamped::kType,
         file + ": topic /topic: type std_msgs/msg/String, expected " + msg::PointStamped::kType});
  }
  return bags;
}

}  // namespace tacsim::rosbag::test
