#include "rosbag/cdr_encoder.h"

namespace tacsim::rosbag {

CdrEncoder::CdrEncoder(bool little_endian) : little_(little_endian) {
  bytes_ = {0x00, static_cast<std::uint8_t>(little_endian ? 0x01 : 0x00), 0x00, 0x00};
}

CdrEncoder& CdrEncoder::String(const std::string& text) {
  Put<std::uint32_t>(static_cast<std::uint32_t>(text.size() + 1));
  bytes_.insert(bytes_.end(), text.begin(), text.end());
  bytes_.push_back(0);
  return *this;
}

CdrEncoder& CdrEncoder::F64Sequence(const std::vector<double>& values) {
  Put<std::uint32_t>(static_cast<std::uint32_t>(values.size()));
  for (double v : values) Put(v);
  return *this;
}

CdrEncoder& CdrEncoder::StringSequence(const std::vector<std::string>& values) {
  Put<std::uint32_t>(static_cast<std::uint32_t>(values.size()));
  for (const std::string& v : values) String(v);
  return *this;
}

}  // namespace tacsim::rosbag
