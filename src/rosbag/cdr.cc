#include "rosbag/cdr.h"

#include <cstdio>
#include <cstring>
#include <type_traits>

namespace tacsim::rosbag {

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size < 4) {
    throw CdrError("CDR payload of " + std::to_string(size) +
                   " bytes, shorter than its 4-byte encapsulation header");
  }
  if (data[0] != 0 || data[1] > 1) {
    char id[8];
    std::snprintf(id, sizeof(id), "%02x%02x", data[0], data[1]);
    throw CdrError(std::string("CDR encapsulation 0x") + id +
                   " not supported (only plain CDR: 0x0000 big-endian, 0x0001 little-endian)");
  }
  little_endian_ = data[1] == 1;
  data_ = data + 4;
  size_ = size - 4;
}

void CdrReader::Align(std::size_t n) {
  const std::size_t pad = (n - pos_ % n) % n;
  if (pad > size_ - pos_) {
    throw CdrError("CDR payload ends in the padding at offset " + std::to_string(pos_));
  }
  pos_ += pad;
}

const std::uint8_t* CdrReader::Take(std::size_t n) {
  Align(n > 8 ? 8 : n);
  if (n > size_ - pos_) {
    throw CdrError("CDR payload ends at offset " + std::to_string(size_) + ", reading " +
                   std::to_string(n) + " bytes at offset " + std::to_string(pos_));
  }
  const std::uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

template <typename T>
T CdrReader::Read() {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::uint8_t* p = Take(sizeof(T));
  std::uint8_t b[sizeof(T)];
  const bool host_little = [] {
    const std::uint16_t one = 1;
    std::uint8_t first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }();
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    b[i] = host_little == little_endian_ ? p[i] : p[sizeof(T) - 1 - i];
  }
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

bool CdrReader::Bool() {
  const std::uint8_t v = U8();
  if (v > 1) {
    throw CdrError("CDR boolean of value " + std::to_string(v) + " at offset " +
                   std::to_string(pos_ - 1));
  }
  return v == 1;
}
std::uint8_t CdrReader::U8() { return Read<std::uint8_t>(); }
std::int8_t CdrReader::I8() { return Read<std::int8_t>(); }
char CdrReader::Char() { return static_cast<char>(Read<std::uint8_t>()); }
std::uint16_t CdrReader::U16() { return Read<std::uint16_t>(); }
std::int16_t CdrReader::I16() { return Read<std::int16_t>(); }
std::uint32_t CdrReader::U32() { return Read<std::uint32_t>(); }
std::int32_t CdrReader::I32() { return Read<std::int32_t>(); }
std::uint64_t CdrReader::U64() { return Read<std::uint64_t>(); }
std::int64_t CdrReader::I64() { return Read<std::int64_t>(); }
float CdrReader::F32() { return Read<float>(); }
double CdrReader::F64() { return Read<double>(); }

std::string CdrReader::String() {
  const std::uint32_t n = U32();
  if (n == 0) return {};  // some writers give an empty string no terminating NUL
  if (n > size_ - pos_) {
    throw CdrError("CDR string of " + std::to_string(n) + " bytes at offset " +
                   std::to_string(pos_) + " runs past the payload's end");
  }
  const std::uint8_t* p = data_ + pos_;
  pos_ += n;
  if (p[n - 1] != 0) {
    throw CdrError("CDR string at offset " + std::to_string(pos_ - n) + " lacks its NUL");
  }
  return std::string(reinterpret_cast<const char*>(p), n - 1);
}

std::uint32_t CdrReader::SequenceLength(std::size_t min_element_bytes) {
  const std::uint32_t n = U32();
  if (min_element_bytes > 0 && n > (size_ - pos_) / min_element_bytes) {
    throw CdrError("CDR sequence of " + std::to_string(n) + " elements at offset " +
                   std::to_string(pos_) + " runs past the payload's end");
  }
  return n;
}

std::vector<double> CdrReader::F64Sequence() {
  // the count's padding to 8 is at most 4 bytes: the bound below is checked again per element
  const std::uint32_t n = SequenceLength(8);
  std::vector<double> v;
  v.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) v.push_back(F64());
  return v;
}

std::vector<std::string> CdrReader::StringSequence() {
  const std::uint32_t n = SequenceLength(4);
  std::vector<std::string> v;
  v.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) v.push_back(String());
  return v;
}

}  // namespace tacsim::rosbag
