#pragma once
// A tiny CDR encoder for the tests: the 4-byte encapsulation header, then primitives aligned to
// their size (at most 8) relative to the first byte after it, strings and sequences, in either
// byte order; the counterpart of src/rosbag/cdr.h written independently of it.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tacsim::rosbag::test {

class CdrWriter {
 public:
  explicit CdrWriter(bool little_endian) : little_(little_endian) {
    bytes_ = {0x00, static_cast<std::uint8_t>(little_endian ? 0x01 : 0x00), 0x00, 0x00};
  }
  template <typename T>
  CdrWriter& Put(T v) {
    const std::size_t n = sizeof(T);
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, n);  // the test host is little-endian (x86-64, aarch64)
    for (std::size_t i = 0; i < n; ++i) bytes_.push_back(little_ ? b[i] : b[n - 1 - i]);
    return *this;
  }
  CdrWriter& Str(const std::string& s) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
    return *this;
  }
  CdrWriter& Header(std::int32_t sec, std::uint32_t nanosec, const std::string& frame) {
    return Put(sec).Put(nanosec).Str(frame);
  }
  CdrWriter& F64s(const std::vector<double>& v) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    for (double d : v) Put(d);
    return *this;
  }
  const std::vector<std::uint8_t>& Bytes() const { return bytes_; }

 private:
  bool little_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace tacsim::rosbag::test
