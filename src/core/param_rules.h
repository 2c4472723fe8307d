#pragma once
// The rules a parameter struct's values must keep, written once per struct as a function over a
// RuleCheck:
//   void CheckRules(const EstimatorParams& p, RuleCheck* r) { r->Positive("k_scale", ...); }
// Two readers share them: the scenario validation reports every broken rule at its file position
// (with did-you-mean for a choice), and the onboard constructors refuse the first one.

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/named_values.h"

namespace tacsim {

/// One broken rule.
struct RuleViolation {
  std::string key;      ///< key path with the check's prefix, e.g. "estimator.k_scale"
  std::string message;  ///< what is wrong, e.g. "must be > 0, got -1"
  /// for a value outside a name table: the value and the table's names (did-you-mean)
  std::string value;
  std::vector<std::string> choices;
  /// where to show it when `key` is not in the file: other key paths, in order (a rule between
  /// two keys, or a missing key shown at its section)
  std::vector<std::string> shown_at;
};

class RuleCheck {
 public:
  /// `prefix` goes before every key ("estimator.").
  explicit RuleCheck(std::string prefix = {}) : prefix_(std::move(prefix)) {}

  void Positive(const char* key, double value);     ///< finite and > 0
  void NonNegative(const char* key, double value);  ///< finite and >= 0
  void Finite(const char* key, double value);
  void InHalfOpenRange(const char* key, double value, double min, double max);  ///< [min, max)
  void InOpenRange(const char* key, double value, double min, double max);      ///< (min, max)
  void InRange(const char* key, double value, double min, double max);          ///< [min, max]
  /// an odd integer in [min, max]; `note` follows the range ("(1 = off)")
  void OddInRange(const char* key, int value, int min, int max, const char* note);
  void UnitSign(const char* key, int value);  ///< 1 or -1
  /// a name of `table` (rows with a `name`)
  template <typename Row, std::size_t N>
  void OneOf(const char* key, const std::string& value, const std::array<Row, N>& table) {
    if (IsNameOf(table, value)) return;
    Choice(key, value, NamesOf(table), JoinNames(table, ", "));
  }
  /// a rule of the struct's own: `message` when `holds` is false; `shown_at`: keys (relative,
  /// "" for the section itself) where a file shows it when `key` is not in the file
  void Require(bool holds, const char* key, std::string message,
               std::initializer_list<const char*> shown_at = {});

  /// A nested struct's rules (its CheckRules, found by argument-dependent lookup), its keys
  /// under `name` ("mocap.", "[2].").
  template <typename Params>
  void Nested(const std::string& name, const Params& params) {
    RuleCheck section(prefix_ + name);
    CheckRules(params, &section);
    violations_.insert(violations_.end(), section.violations_.begin(), section.violations_.end());
  }
  /// Throws std::invalid_argument with FirstMessage() when a rule is broken (the onboard
  /// constructors' use).
  void ThrowIfBroken() const;

  const std::vector<RuleViolation>& violations() const { return violations_; }
  /// "key: message" of the first broken rule, "" when none
  std::string FirstMessage() const;

 private:
  void Fail(const char* key, std::string message);
  void Choice(const char* key, const std::string& value, std::vector<std::string> names,
              const std::string& listed);

  std::string prefix_;
  std::vector<RuleViolation> violations_;
};

}  // namespace tacsim
