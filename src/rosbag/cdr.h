#pragma once
// CDR (OMG Common Data Representation, XCDR1 as ROS 2's rmw layers write it) decoder: the 4-byte
// encapsulation header (0x00 0x00 big-endian CDR, 0x00 0x01 little-endian CDR, then two option
// bytes), primitives aligned to their size (at most 8) relative to the first byte after the
// header, strings (uint32 length counting the terminating NUL, the bytes, the NUL) and sequences
// (uint32 element count, then the elements). Every read is bounds-checked: a short or
// malformed payload throws CdrError, never reads past the buffer.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tacsim::rosbag {

class CdrError : public std::runtime_error {
 public:
  explicit CdrError(const std::string& what) : std::runtime_error(what) {}
};

class CdrReader {
 public:
  /// Reads the encapsulation header; throws CdrError on a payload shorter than 4 bytes or a
  /// representation other than plain CDR (e.g. parameter lists or XCDR2).
  CdrReader(const std::uint8_t* data, std::size_t size);

  bool LittleEndian() const { return little_endian_; }
  std::size_t Offset() const { return pos_; }  ///< bytes read after the header
  std::size_t Remaining() const { return size_ - pos_; }

  bool Bool();  ///< one byte, 0 or 1 (any other value is a CdrError)
  std::uint8_t U8();
  std::int8_t I8();
  char Char();
  std::uint16_t U16();
  std::int16_t I16();
  std::uint32_t U32();
  std::int32_t I32();
  std::uint64_t U64();
  std::int64_t I64();
  float F32();
  double F64();
  std::string String();
  /// A sequence's element count, checked against what is left (each element at least
  /// min_element_bytes long).
  std::uint32_t SequenceLength(std::size_t min_element_bytes);
  std::vector<double> F64Sequence();
  std::vector<std::string> StringSequence();

 private:
  void Align(std::size_t n);
  const std::uint8_t* Take(std::size_t n);  // aligned read of n bytes
  template <typename T>
  T Read();

  const std::uint8_t* data_;  // first byte after the encapsulation header
  std::size_t size_;
  std::size_t pos_ = 0;
  bool little_endian_ = true;
};

}  // namespace tacsim::rosbag
