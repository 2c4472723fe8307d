#include "faults/fault_type.h"

#include <stdexcept>

namespace tacsim::faults {
namespace {

template <typename Row, std::size_t N>
const Row& ParseOrThrow(const std::array<Row, N>& table, const std::string& name,
                        const char* what) {
  const Row* row = FindByName(table, name);
  if (row == nullptr)
    throw std::invalid_argument("unknown " + std::string(what) + " '" + name + "'");
  return *row;
}

}  // namespace

FaultType ParseFaultType(const std::string& name) {
  return ParseOrThrow(kFaultTypes, name, "fault type").value;
}

const char* ToString(FaultType type) { return NameOf(kFaultTypes, type); }

FaultAnchor ParseFaultAnchor(const std::string& name) {
  return ParseOrThrow(kFaultAnchors, name, "fault anchor").value;
}

const char* ToString(FaultAnchor anchor) { return NameOf(kFaultAnchors, anchor); }

FaultBall ParseFaultBall(const std::string& name) {
  return ParseOrThrow(kFaultBalls, name, "fault ball").value;
}

const char* ToString(FaultBall ball) { return NameOf(kFaultBalls, ball); }

bool Includes(FaultBall ball, int index) {
  return ball == FaultBall::kBoth ||
         (index == 0 ? ball == FaultBall::kX19 : ball == FaultBall::kX13);
}

bool IsPerSample(FaultType type) {
  const FaultTypeInfo* row = FindByValue(kFaultTypes, type);
  return row != nullptr && row->per_sample;
}

}  // namespace tacsim::faults
