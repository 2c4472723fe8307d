#include "rosbag/mcap.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include "rosbag/bag_error.h"

namespace tacsim::rosbag {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::uint8_t kOpHeader = 0x01, kOpFooter = 0x02, kOpSchema = 0x03, kOpChannel = 0x04,
                       kOpMessage = 0x05, kOpChunk = 0x06, kOpDataEnd = 0x0F;
// a chunk may not claim more than this once decompressed (the reader holds one chunk at a time;
// rosbag2 writes chunks of about a megabyte, larger only around one large message)
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 28;
// nor more than its codec can expand its bytes to: an LZ4 sequence yields at most 255 bytes per
// input byte, a zstd RLE block 128 KiB from 4 bytes (plus a frame header either way)
constexpr std::uint64_t kMaxLz4Ratio = 256, kMaxZstdRatio = 32768, kFrameSlack = 64;

// a bounded little-endian cursor over one record's content; `what` names the record for errors
class Cursor {
 public:
  Cursor(const std::string& file, const char* what, const std::uint8_t* p, std::size_t n,
         std::uint64_t file_offset)
      : file_(file), what_(what), p_(p), n_(n), offset_(file_offset) {}

  std::uint16_t U16() { return static_cast<std::uint16_t>(Le(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Le(4)); }
  std::uint64_t U64() { return Le(8); }
  std::string String() {
    const std::uint32_t len = U32();
    const std::uint8_t* s = Take(len, "string");
    return std::string(reinterpret_cast<const char*>(s), len);
  }
  const std::uint8_t* Take(std::uint64_t len, const char* field) {
    if (len > n_ - pos_) {
      Fail(std::string(field) + " of " + std::to_string(len) + " bytes runs past the record's end");
    }
    const std::uint8_t* s = p_ + pos_;
    pos_ += static_cast<std::size_t>(len);
    return s;
  }
  std::size_t Left() const { return n_ - pos_; }
  [[noreturn]] void Fail(const std::string& why) const {
    throw BagError(file_ + ": MCAP " + what_ + " record at byte " + std::to_string(offset_) + ": " +
                   why);
  }

 private:
  std::uint64_t Le(int bytes) {
    const std::uint8_t* b = Take(static_cast<std::uint64_t>(bytes), "field");
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | b[i];
    return v;
  }
  const std::string& file_;
  const char* what_;
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  std::uint64_t offset_;
};

std::uint64_t LoadLe64(const std::uint8_t* b) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | b[i];
  return v;
}

class Reader {
 public:
  Reader(const std::string& name, const std::function<void(const McapChannel&)>& on_channel,
         const std::function<void(const McapMessage&)>& on_message)
      : name_(name), on_channel_(on_channel), on_message_(on_message) {}

  void Read(const std::uint8_t* bytes, std::size_t size) {
    if (size < 8 || !std::equal(kMagic, kMagic + 8, bytes)) {
      throw BagError(name_ + ": not an MCAP file (no leading magic 0x89 MCAP0)");
    }
    std::size_t pos = 8;
    bool first = true;
    bool in_data = true;
    for (;;) {
      if (size - pos < 9) {
        throw BagError(name_ + ": MCAP file ends at byte " + std::to_string(size) +
                       " before its Footer record (truncated)");
      }
      const std::uint8_t op = bytes[pos];
      const std::uint64_t len = LoadLe64(bytes + pos + 1);
      const std::size_t content = pos + 9;
      if (len > size - content) {
        throw BagError(name_ + ": MCAP record (opcode 0x" + Hex(op) + ") at byte " +
                       std::to_string(pos) + " of " + std::to_string(len) +
                       " bytes runs past the file's end at byte " + std::to_string(size) +
                       " (truncated)");
      }
      if (first && op != kOpHeader) {
        throw BagError(name_ + ": MCAP file does not start with a Header record");
      }
      first = false;
      const std::size_t n = static_cast<std::size_t>(len);
      if (op == kOpFooter) {
        if (size - (content + n) < 8 || !std::equal(kMagic, kMagic + 8, bytes + content + n)) {
          throw BagError(name_ +
                         ": MCAP Footer record is not followed by the closing magic "
                         "(truncated)");
        }
        return;
      }
      if (op == kOpDataEnd) in_data = false;
      if (in_data) Record(op, bytes + content, n, pos, false);
      pos = content + n;
    }
  }

 private:
  static std::string Hex(std::uint8_t op) {
    const char* digits = "0123456789abcdef";
    return std::string{digits[op >> 4], digits[op & 15]};
  }

  // one record of the data section or of a chunk
  void Record(std::uint8_t op, const std::uint8_t* p, std::size_t n, std::uint64_t at,
              bool in_chunk) {
    switch (op) {
      case kOpSchema: {
        Cursor c(name_, "Schema", p, n, at);
        const std::uint16_t id = c.U16();
        std::string schema_name = c.String();
        c.String();  // encoding (ros2msg, ...)
        c.Take(c.U32(), "schema data");
        if (id == 0) c.Fail("schema id 0 is reserved");
        schemas_[id] = std::move(schema_name);
        break;
      }
      case kOpChannel: {
        Cursor c(name_, "Channel", p, n, at);
        McapChannel ch;
        ch.id = c.U16();
        const std::uint16_t schema = c.U16();
        ch.topic = c.String();
        ch.message_encoding = c.String();
        if (schema != 0) {
          auto s = schemas_.find(schema);
          if (s == schemas_.end()) {
            c.Fail("channel " + ch.topic + " refers to schema " + std::to_string(schema) +
                   ", not declared before it");
          }
          ch.schema_name = s->second;
        }
        auto [it, added] = channels_.emplace(ch.id, ch);
        if (added) on_channel_(it->second);
        break;
      }
      case kOpMessage: {
        Cursor c(name_, "Message", p, n, at);
        const std::uint16_t channel = c.U16();
        c.U32();  // sequence
        McapMessage m;
        m.log_time_ns = c.U64();
        c.U64();  // publish time
        auto ch = channels_.find(channel);
        if (ch == channels_.end()) {
          c.Fail("message on channel " + std::to_string(channel) + ", not declared before it");
        }
        m.topic = &ch->second.topic;
        m.message_encoding = &ch->second.message_encoding;
        m.schema_name = &ch->second.schema_name;
        m.size = c.Left();
        m.data = c.Take(m.size, "message data");
        on_message_(m);
        break;
      }
      case kOpChunk:
        if (in_chunk) {
          throw BagError(name_ + ": MCAP Chunk record nested in a chunk at byte " +
                         std::to_string(at));
        }
        Chunk(p, n, at);
        break;
      default:  // Header, indexes, attachments, metadata, statistics, ...: not needed
        break;
    }
  }

  void Chunk(const std::uint8_t* p, std::size_t n, std::uint64_t at) {
    Cursor c(name_, "Chunk", p, n, at);
    c.U64();  // message start time
    c.U64();  // message end time
    const std::uint64_t uncompressed_size = c.U64();
    const std::uint32_t crc = c.U32();
    const std::string compression = c.String();
    const std::uint64_t records_size = c.U64();
    const std::uint8_t* records = c.Take(records_size, "chunk records");
    if (uncompressed_size > kMaxChunkBytes) {
      c.Fail("uncompressed size of " + std::to_string(uncompressed_size) +
             " bytes exceeds the reader's limit of " + std::to_string(kMaxChunkBytes));
    }
    const std::size_t out_size = static_cast<std::size_t>(uncompressed_size);
    std::unique_ptr<std::uint8_t[]> owned;
    const std::uint8_t* out = records;
    if (compression.empty()) {
      if (records_size != uncompressed_size) {
        c.Fail("uncompressed chunk of " + std::to_string(records_size) +
               " bytes declares an uncompressed size of " + std::to_string(uncompressed_size));
      }
    } else if (compression == "zstd") {
      if (uncompressed_size > records_size * kMaxZstdRatio + kFrameSlack) {
        c.Fail("declares " + std::to_string(uncompressed_size) + " bytes from " +
               std::to_string(records_size) + " zstd bytes, more than zstd can expand to");
      }
      const unsigned long long framed = ZSTD_getFrameContentSize(records, records_size);
      if (framed == ZSTD_CONTENTSIZE_ERROR) c.Fail("zstd: not a zstd frame");
      if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != uncompressed_size) {
        c.Fail("zstd frame holds " + std::to_string(framed) + " bytes, the chunk declares " +
               std::to_string(uncompressed_size));
      }
      owned.reset(new std::uint8_t[out_size > 0 ? out_size : 1]);
      const std::size_t got =
          ZSTD_decompress(owned.get(), out_size, records, static_cast<std::size_t>(records_size));
      if (ZSTD_isError(got)) {
        c.Fail(std::string("zstd: ") + ZSTD_getErrorName(got));
      }
      if (got != out_size) {
        c.Fail("zstd data holds " + std::to_string(got) + " bytes, the chunk declares " +
               std::to_string(out_size));
      }
      out = owned.get();
    } else if (compression == "lz4") {
      if (uncompressed_size > records_size * kMaxLz4Ratio + kFrameSlack) {
        c.Fail("declares " + std::to_string(uncompressed_size) + " bytes from " +
               std::to_string(records_size) + " lz4 bytes, more than lz4 can expand to");
      }
      owned.reset(new std::uint8_t[out_size > 0 ? out_size : 1]);
      Lz4(c, records, static_cast<std::size_t>(records_size), owned.get(), out_size);
      out = owned.get();
    } else {
      c.Fail("unsupported compression '" + compression + "' (supported: none, zstd, lz4)");
    }
    if (crc != 0 && Crc32(out, out_size) != crc) {
      c.Fail("CRC of the uncompressed records does not match (corrupt)");
    }
    std::size_t pos = 0;
    while (pos < out_size) {
      if (out_size - pos < 9) c.Fail("records end inside a record header");
      const std::uint8_t op = out[pos];
      const std::uint64_t len = LoadLe64(out + pos + 1);
      if (len > out_size - pos - 9) {
        c.Fail("inner record of " + std::to_string(len) + " bytes runs past the chunk's end");
      }
      Record(op, out + pos + 9, static_cast<std::size_t>(len), at, true);
      pos += 9 + static_cast<std::size_t>(len);
    }
  }

  static void Lz4(Cursor& c, const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                  std::size_t out_size) {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      c.Fail("lz4: cannot create a decompression context");
    }
    std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> guard(
        ctx, &LZ4F_freeDecompressionContext);
    std::size_t in_pos = 0, out_pos = 0;
    for (;;) {
      std::size_t src = in_size - in_pos;
      std::size_t dst = out_size - out_pos;
      const std::size_t hint =
          LZ4F_decompress(ctx, out + out_pos, &dst, in + in_pos, &src, nullptr);
      if (LZ4F_isError(hint)) c.Fail(std::string("lz4: ") + LZ4F_getErrorName(hint));
      in_pos += src;
      out_pos += dst;
      if (hint == 0) break;  // frame complete
      if (src == 0 && dst == 0) {
        c.Fail("lz4 frame ends early or holds more than the declared " + std::to_string(out_size) +
               " bytes");
      }
    }
    if (out_pos != out_size) {
      c.Fail("lz4 data holds " + std::to_string(out_pos) + " bytes, the chunk declares " +
             std::to_string(out_size));
    }
  }

  const std::string& name_;
  const std::function<void(const McapChannel&)>& on_channel_;
  const std::function<void(const McapMessage&)>& on_message_;
  std::map<std::uint16_t, std::string> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
};

}  // namespace

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  // zlib's CRC-32 is MCAP's (IEEE 802.3, reflected), several bytes a step: a byte-wise table was
  // a seventh of writing a run's run.mcap
  uLong value = crc;
  while (size > 0) {
    const uInt step = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    value = crc32(value, data, step);
    data += step;
    size -= step;
  }
  return static_cast<std::uint32_t>(value);
}

void ReadMcap(const std::string& name, const std::uint8_t* bytes, std::size_t size,
              const std::function<void(const McapChannel&)>& on_channel,
              const std::function<void(const McapMessage&)>& on_message) {
  Reader(name, on_channel, on_message).Read(bytes, size);
}

void ReadMcapFile(const std::string& path,
                  const std::function<void(const McapChannel&)>& on_channel,
                  const std::function<void(const McapMessage&)>& on_message) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw BagError(path + ": cannot open the file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw BagError(path + ": cannot read the file");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw BagError(path + ": cannot read the file");
  }
  ReadMcap(path, bytes.data(), bytes.size(), on_channel, on_message);
}

}  // namespace tacsim::rosbag
