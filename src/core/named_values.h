#pragma once
// Name tables: the one source of the names of an enum (or of an enum-like string parameter). A
// table is a constexpr std::array of rows next to the enum, each with at least
//   value  the enum value (rows of a string-only choice, NamedChoice, have none)
//   name   the spelling in scenario files, logs and messages
//   doc    a one-line description ("" when the name says it all)
// Parsing, ToString, the validation's list of valid values, the did-you-mean suggestions and the
// `tacsim keys` descriptions all read the table through the helpers below, so a new value is one
// new row.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tacsim {

/// A row of an enum's name table.
template <typename E>
struct NamedValue {
  E value;
  const char* name;
  const char* doc;
};

/// A row of a string-typed parameter's table of allowed values.
struct NamedChoice {
  const char* name;
  const char* doc;
};

/// The row named `name` (exact spelling), or nullptr.
template <typename Row, std::size_t N>
constexpr const Row* FindByName(const std::array<Row, N>& table, std::string_view name) {
  for (const Row& row : table) {
    if (name == row.name) return &row;
  }
  return nullptr;
}

/// The row of `value`, or nullptr.
template <typename Row, std::size_t N, typename E>
constexpr const Row* FindByValue(const std::array<Row, N>& table, E value) {
  for (const Row& row : table) {
    if (row.value == value) return &row;
  }
  return nullptr;
}

/// The value named `name`, nullopt for an unknown name.
template <typename Row, std::size_t N>
constexpr std::optional<decltype(Row::value)> ValueOf(const std::array<Row, N>& table,
                                                      std::string_view name) {
  const Row* row = FindByName(table, name);
  if (row == nullptr) return std::nullopt;
  return row->value;
}

/// True when the rows' values are 0, 1, ..., N - 1 in order (static_assert it next to a table
/// whose values index arrays, so a value without a row, or a row out of order, does not compile).
template <typename Row, std::size_t N>
constexpr bool RowsAreIndexed(const std::array<Row, N>& table) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(table[i].value) != i) return false;
  }
  return true;
}

/// True when `name` is a row's name.
template <typename Row, std::size_t N>
constexpr bool IsNameOf(const std::array<Row, N>& table, std::string_view name) {
  return FindByName(table, name) != nullptr;
}

/// The name of `value`, "?" when no row has it.
template <typename Row, std::size_t N, typename E>
constexpr const char* NameOf(const std::array<Row, N>& table, E value) {
  const Row* row = FindByValue(table, value);
  return row != nullptr ? row->name : "?";
}

/// The names in table order (for the validation's list and ClosestMatch).
template <typename Row, std::size_t N>
std::vector<std::string> NamesOf(const std::array<Row, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const Row& row : table) names.emplace_back(row.name);
  return names;
}

namespace internal {

// the rows as `append` writes each, `separator` between them and `last_separator` before the last
template <typename Row, std::size_t N, typename Append>
std::string JoinRows(const std::array<Row, N>& table, std::string_view separator,
                     std::string_view last_separator, Append append) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += i + 1 == N ? last_separator : separator;
    append(table[i], &text);
  }
  return text;
}

}  // namespace internal

/// "a | b | c" (the separator is the caller's: ", " in messages, " | " in key descriptions).
template <typename Row, std::size_t N>
std::string JoinNames(const std::array<Row, N>& table, std::string_view separator = " | ") {
  return internal::JoinRows(table, separator, separator,
                            [](const Row& row, std::string* text) { *text += row.name; });
}

/// "a, b or c" (for a sentence).
template <typename Row, std::size_t N>
std::string JoinNamesOr(const std::array<Row, N>& table) {
  return internal::JoinRows(table, ", ", " or ",
                            [](const Row& row, std::string* text) { *text += row.name; });
}

/// "a (doc of a) | b | c (doc of c)": each name with its description, if any.
template <typename Row, std::size_t N>
std::string JoinNamesWithDocs(const std::array<Row, N>& table, std::string_view separator = " | ") {
  return internal::JoinRows(table, separator, separator, [](const Row& row, std::string* text) {
    *text += row.name;
    if (row.doc[0] != '\0') {
      *text += " (";
      *text += row.doc;
      *text += ")";
    }
  });
}

}  // namespace tacsim
