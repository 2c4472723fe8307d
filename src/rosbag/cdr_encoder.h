#pragma once
// CDR encoder (XCDR1, the counterpart of cdr.h): the 4-byte encapsulation header, primitives
// aligned to their size (at most 8) relative to the first byte after it, strings and sequences,
// in either byte order. Used to write bags (sqlite_writer.h) and by the tests.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tacsim::rosbag {

class CdrEncoder {
 public:
  explicit CdrEncoder(bool little_endian = true);

  template <typename T>
  CdrEncoder& Put(T value) {
    const std::size_t n = sizeof(T);
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &value, n);
    const bool swap = little_ != HostIsLittleEndian();
    for (std::size_t i = 0; i < n; ++i) bytes_.push_back(swap ? b[n - 1 - i] : b[i]);
    return *this;
  }
  CdrEncoder& String(const std::string& text);  ///< uint32 length with the NUL, bytes, NUL
  CdrEncoder& F64Sequence(const std::vector<double>& values);
  CdrEncoder& StringSequence(const std::vector<std::string>& values);
  const std::vector<std::uint8_t>& Bytes() const { return bytes_; }

 private:
  static bool HostIsLittleEndian() {
    const std::uint16_t one = 1;
    std::uint8_t first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  bool little_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace tacsim::rosbag
