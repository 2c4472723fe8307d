#pragma once
// The one error of the rosbag2 reader: a bag, file or message that cannot be read. what() is one
// line that names the file (and the topic where one is concerned).

#include <stdexcept>
#include <string>

namespace tacsim::rosbag {

class BagError : public std::runtime_error {
 public:
  explicit BagError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tacsim::rosbag
