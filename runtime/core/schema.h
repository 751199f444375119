#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

/// Declared configuration schemas: every key a block reads, with its type, unit, range, default
/// and description. ConfigNode::bind() enforces a schema; `vmsim schema` and the key tables in
/// docs/ are printed from it, so the schema is the one place a key is described.
namespace vmsim {

/// The valid values of a number: an interval with closed or open ends (infinite ends are open).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  /// Any finite number.
  static Range all() noexcept { return {}; }
  /// [lo, hi].
  static Range between(double lo, double hi) noexcept { return {lo, hi, false, false}; }
  /// [lo, inf).
  static Range at_least(double lo) noexcept {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  /// (lo, inf).
  static Range above(double lo) noexcept {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  /// (-inf, hi].
  static Range at_most(double hi) noexcept {
    return {-std::numeric_limits<double>::infinity(), hi, false, false};
  }

  bool contains(double v) const noexcept;
  /// "[0, 1]", "(0, 1]", "> 0", ">= 0", "<= 5", "any" with the unit (none for "1" or "").
  std::string text(std::string_view unit = "") const;
  bool unbounded() const noexcept;
};

/// What a key holds.
enum class ValueType {
  kNumber,   ///< a finite number in a Range, with a unit
  kInteger,  ///< an integer in a Range
  kBool,     ///< true or false
  kString,   ///< text
  kChoice,   ///< one of a list of words
  kMap,      ///< a map with keys of its own (Field::schema)
  kList,     ///< a list of maps, each with the keys of Field::schema
  kEntries,  ///< a map whose keys are data (parameter names, channel names ...); Field::forms says what a
             ///< value is
  kCustom    ///< a value of several forms the block reads itself; Field::forms describes them
};

class Schema;

/// One key of a map schema.
struct Field {
  using Value = std::variant<std::monostate, double, long long, bool, std::string>;

  std::string key;
  ValueType type = ValueType::kString;
  std::string description;
  bool required = false;
  std::string unit;                  ///< numbers: "m", "Hz", "1" ...
  Range range;                       ///< numbers and integers
  std::vector<std::string> choices;  ///< kChoice
  Value default_value;               ///< monostate: no default (required, or absent means "not given")
  /// kMap: its keys; kList: each element's keys; kEntries, kCustom: the keys of a value that is a map.
  std::shared_ptr<const Schema> schema;
  std::string forms;  ///< kEntries, kCustom: the forms a value takes, for messages and docs
  std::string see;    ///< a `vmsim schema` name that documents the nested keys instead

  /// "number, [0, 1] m", "one of skip, catch_up, stop", "map", "list of maps" ...
  std::string type_text() const;
  /// The default as a user writes it, or "" when there is none.
  std::string default_text() const;

 private:
  std::string own_type_text() const;
};

/// Fluent declaration of one field: `schema.key("speed_mps").number("m/s",
/// Range::above(0)).def(1.0).doc("...")`.
class FieldBuilder {
 public:
  FieldBuilder(Schema& schema, std::size_t index) noexcept : schema_(&schema), index_(index) {}

  FieldBuilder& number(std::string unit, Range range = Range::all());
  FieldBuilder& integer(Range range = Range::all());
  FieldBuilder& boolean();
  FieldBuilder& string();
  FieldBuilder& choice(std::vector<std::string> choices);
  FieldBuilder& map(Schema keys);
  FieldBuilder& list(Schema element);
  /// A map whose keys are data; `forms` says what each value is; `values`, when given, the keys of
  /// each value (a map).
  FieldBuilder& entries(std::string forms);
  FieldBuilder& entries(std::string forms, Schema values);
  FieldBuilder& custom(std::string forms);
  /// A value of several forms whose map form has the keys of `map_form` (checked when it is a map).
  FieldBuilder& custom(std::string forms, Schema map_form);

  /// The default (after the type): a number, integer, bool or text.
  template <typename T>
  requires std::is_arithmetic_v<T> FieldBuilder& def(T value) {
    if constexpr (std::is_same_v<T, bool>) {
      return set_default(Field::Value(value));
    } else {
      return set_default_number(static_cast<double>(value), static_cast<long long>(value));
    }
  }
  FieldBuilder& def(const char* text) { return set_default(Field::Value(std::string(text))); }
  FieldBuilder& def(std::string text) { return set_default(Field::Value(std::move(text))); }
  FieldBuilder& required();
  /// The nested keys are documented under `vmsim schema NAME`; tables do not repeat them.
  FieldBuilder& see(std::string name);
  FieldBuilder& doc(std::string description);

 private:
  Field& f() const;
  FieldBuilder& set_default(Field::Value v);
  FieldBuilder& set_default_number(double d, long long i);
  Schema* schema_;
  std::size_t index_;
};

/// The keys of a map: a block's configuration section, or a nested map of it.
class Schema {
 public:
  explicit Schema(std::string description = "") : description_(std::move(description)) {}

  /// Declares a key (in the order the docs list them); finish it with the FieldBuilder.
  FieldBuilder key(std::string name);
  /// Adds the fields of another schema (shared keys, e.g. the ones every task has).
  Schema& include(const Schema& other);
  /// Allows keys that are data (a reference's name ...) besides the declared ones: each such
  /// value takes `forms`, and when it is a map, the keys of `values`.
  Schema& other_keys(std::string name, std::string forms, std::string description);
  Schema& other_keys(std::string name, std::string forms, std::string description, Schema values);
  /// The field describing keys that are data, or nullptr when only declared keys are allowed.
  const Field* other() const noexcept { return other_ ? &*other_ : nullptr; }

  const std::string& description() const noexcept { return description_; }
  const std::vector<Field>& fields() const noexcept { return fields_; }
  /// The field of that key, or nullptr.
  const Field* find(std::string_view key) const noexcept;
  /// The keys, for "known here" lists and suggestions.
  std::vector<std::string_view> keys() const;

  /// A plain-text table of the keys (nested maps and lists indented), for `vmsim schema`.
  std::string text(int indent = 0) const;
  /// A Markdown table of the keys (nested keys as `outer.inner`, list elements as `list[].key`).
  std::string markdown() const;

 private:
  friend class FieldBuilder;
  void markdown_rows(const std::string& prefix, std::string& out) const;
  std::string description_;
  std::vector<Field> fields_;
  std::optional<Field> other_;
};

}  // namespace vmsim
