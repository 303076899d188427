// SPDX-License-Identifier: MIT
#pragma once

// A violated rule of a config field, as every Validate() in the project returns it: typed, so
// the reader that knows where a config came from (a file and line, a `--set` option) prefixes
// the key path once and names the origin; nothing parses messages back into keys.

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dgap {

/// `Config` is `T` or `const T`: the constraint of a VisitFields(Config& c, visit) overload,
/// which serves reading (mutable) and writing (const) the same field list.
template <class Config, class T>
concept ConfigOf = std::is_same_v<std::remove_const_t<Config>, T>;

struct Violation {
  std::string key;   ///< key path below the validated config ("robot.radius")
  std::string rule;  ///< what the value must be ("must be > 0")
  std::string got;   ///< the value found, as text ("-1"); empty when the rule relates two keys

  bool operator==(const Violation&) const = default;
};

using Violations = std::vector<Violation>;

/// A field's value as a violation's "got" text (booleans as true/false).
template <class T>
std::string ValueText(const T& value) {
  std::ostringstream text;
  if constexpr (std::is_same_v<T, bool>) {
    text << (value ? "true" : "false");
  } else {
    text << value;
  }
  return text.str();
}

/// Appends {key, rule, ValueText(value)} to `out` when `ok` is false.
template <class T>
void Require(bool ok, std::string_view key, std::string_view rule, const T& value,
             Violations* out) {
  if (!ok) out->push_back({std::string(key), std::string(rule), ValueText(value)});
}

/// The rule and the value: "must be > 0 (got -1)", or the rule alone without a value.
inline std::string Described(const Violation& v) {
  return v.rule + (v.got.empty() ? "" : " (got " + v.got + ")");
}

/// The one wording: "key: must be > 0 (got -1)".
inline std::string ToString(const Violation& v) { return v.key + ": " + Described(v); }

/// @throws std::invalid_argument "invalid <what> config:" and one violation a line, unless
/// `violations` is empty (the constructors' check of a config their callers validated).
inline void ThrowIfInvalid(std::string_view what, const Violations& violations) {
  if (violations.empty()) return;
  std::string message = "invalid " + std::string(what) + " config:";
  for (const Violation& v : violations) message += "\n  " + ToString(v);
  throw std::invalid_argument(message);
}

/// `violations` of a config that sits at `section` of a larger one: "section.key" (unchanged
/// for an empty section).
inline Violations Prefixed(std::string_view section, Violations violations) {
  if (section.empty()) return violations;
  for (Violation& v : violations) v.key = std::string(section) + "." + v.key;
  return violations;
}

/// Appends `more` to `out`.
inline void Append(Violations more, Violations* out) {
  for (Violation& v : more) out->push_back(std::move(v));
}

}  // namespace dgap
