// libFuzzer target: the CDR decoder (src/rosbag/cdr.h) and the flight message types of
// src/rosbag/messages.h. The first byte picks the type, the rest is the CDR payload with its
// encapsulation header. Bad input must come back as a CdrError; any other exception, a crash, a
// hang, a leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>

#include "rosbag/cdr.h"
#include "rosbag/messages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace rb = tacsim::rosbag;
  namespace msg = tacsim::rosbag::msg;
  if (size < 1) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  try {
    switch (data[0] % 8) {
      case 0:
        msg::Decode<msg::PointStamped>(p, n);
        break;
      case 1:
        msg::Decode<msg::PoseStamped>(p, n);
        break;
      case 2:
        msg::Decode<msg::Vector3Stamped>(p, n);
        break;
      case 3:
        msg::Decode<msg::JointState>(p, n);
        break;
      case 4:
        msg::Decode<msg::Imu>(p, n);
        break;
      case 5:
        msg::Decode<msg::Bool>(p, n);
        break;
      case 6:
        msg::Decode<msg::String>(p, n);
        break;
      default: {  // every primitive in turn until the payload ends
        rb::CdrReader r(p, n);
        for (;;) {
          r.Bool();
          r.I16();
          r.F64();
          r.String();
          r.U32();
          r.F64Sequence();
          r.StringSequence();
          r.I64();
        }
      }
    }
  } catch (const rb::CdrError&) {
  }
  return 0;
}
