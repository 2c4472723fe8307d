#include "core/param_rules.h"

#include <cmath>
#include <stdexcept>

#include "core/number_text.h"

namespace tacsim {

void RuleCheck::Positive(const char* key, double value) {
  if (value > 0.0 && std::isfinite(value)) return;
  Fail(key, std::string(std::isfinite(value) ? "must be > 0" : "must be a finite number > 0") +
                ", got " + FormatNumber(value));
}

void RuleCheck::NonNegative(const char* key, double value) {
  if (value >= 0.0 && std::isfinite(value)) return;
  Fail(key, std::string(std::isfinite(value) ? "must be >= 0" : "must be a finite number >= 0") +
                ", got " + FormatNumber(value));
}

void RuleCheck::Finite(const char* key, double value) {
  if (!std::isfinite(value)) Fail(key, "must be finite, got " + FormatNumber(value));
}

void RuleCheck::InHalfOpenRange(const char* key, double value, double min, double max) {
  if (value >= min && value < max) return;
  Fail(key, "must be in [" + FormatNumber(min) + ", " + FormatNumber(max) + "), got " +
                FormatNumber(value));
}

void RuleCheck::InOpenRange(const char* key, double value, double min, double max) {
  if (value > min && value < max) return;
  Fail(key, "must be in (" + FormatNumber(min) + ", " + FormatNumber(max) + "), got " +
                FormatNumber(value));
}

void RuleCheck::OddInRange(const char* key, int value, int min, int max, const char* note) {
  if (value >= min && value <= max && value % 2 != 0) return;
  Fail(key, "must be an odd number in " + std::to_string(min) + ".." + std::to_string(max) + " " +
                note + ", got " + std::to_string(value));
}

void RuleCheck::UnitSign(const char* key, int value) {
  if (value != 1 && value != -1) Fail(key, "must be 1 or -1, got " + std::to_string(value));
}

void RuleCheck::InRange(const char* key, double value, double min, double max) {
  if (value >= min && value <= max) return;
  Fail(key, "must be in [" + FormatNumber(min) + ", " + FormatNumber(max) + "], got " +
                FormatNumber(value));
}

void RuleCheck::Require(bool holds, const char* key, std::string message,
                        std::initializer_list<const char*> shown_at) {
  if (holds) return;
  Fail(key, std::move(message));
  // "" is the section itself: the prefix without its final dot
  const std::string section =
      !prefix_.empty() && prefix_.back() == '.' ? prefix_.substr(0, prefix_.size() - 1) : prefix_;
  for (const char* place : shown_at) {
    violations_.back().shown_at.push_back(*place == '\0' ? section : prefix_ + place);
  }
}

void RuleCheck::ThrowIfBroken() const {
  if (!violations_.empty()) throw std::invalid_argument(FirstMessage());
}

std::string RuleCheck::FirstMessage() const {
  if (violations_.empty()) return {};
  return violations_.front().key + ": " + violations_.front().message;
}

void RuleCheck::Fail(const char* key, std::string message) {
  violations_.push_back({prefix_ + key, std::move(message), {}, {}, {}});
}

void RuleCheck::Choice(const char* key, const std::string& value, std::vector<std::string> names,
                       const std::string& listed) {
  violations_.push_back({prefix_ + key,
                         "unknown value '" + value + "'; valid values: " + listed,
                         value,
                         std::move(names),
                         {}});
}

}  // namespace tacsim
