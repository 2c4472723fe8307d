#pragma once
// Compile-time helpers shared by the scenario archives (reader, writer, reference generator).

#include <string>
#include <type_traits>
#include <utility>

namespace tacsim::internal {

/// True when `T` has `template <typename A> void Serialize(A*)` accepting `Archive`.
template <typename T, typename Archive, typename = void>
struct IsSerializable : std::false_type {};
template <typename T, typename Archive>
struct IsSerializable<T, Archive,
                      std::void_t<decltype(std::declval<T&>().Serialize(std::declval<Archive*>()))>>
    : std::true_type {};

/// Message of the static_assert that fires when a params struct gains a field type that the
/// scenario archives do not support.
#define TACSIM_UNSUPPORTED_FIELD_MESSAGE                                                   \
  "scenario field type not supported: use bool, int, int64_t, double, std::string, "       \
  "std::array<double, N>, std::optional<double>, a struct with Serialize, std::vector of " \
  "such structs, or std::map<std::string, struct> (src/core/serialize.h)"

/// "parent.key", or "key" at the top level.
inline std::string JoinKeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// "parent[index]".
inline std::string IndexKeyPath(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

}  // namespace tacsim::internal
