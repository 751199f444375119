#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/core/schema.h"

/// Strict reading of YAML configuration: every error names the file, line, column and key path.
namespace vmsim {

/// A configuration error. what() is "FILE:LINE:COLUMN: KEY.PATH: message" (or "--set KEY=VALUE:
/// KEY.PATH: message" for a value given on the command line); its parts are also fields, for
/// programs that report errors in their own form (the Python module's ScenarioError).
class ConfigError : public std::runtime_error {
 public:
  /// Where the fault is. A part that is not known stays empty (no position, no key path).
  struct Place {
    std::string file;                ///< the file read (for a --set value: the file it applies to)
    bool has_position = false;       ///< line and column are known
    int line = 0;                    ///< 1-based
    int column = 0;                  ///< 1-based
    std::optional<std::string> key;  ///< the key path ("" the top level), when the fault has one
    std::string origin;              ///< "--set KEY=VALUE" for a value given as an override, else empty
  };

  /// An error at a place: what() is built from it as described above.
  ConfigError(Place place, std::string message);
  /// An error with a text of its own (no parts known but the message, which is the whole text).
  explicit ConfigError(const std::string& what);

  const Place& place() const noexcept { return place_; }
  const std::string& file() const noexcept { return place_.file; }
  /// 0 when has_position() is false.
  int line() const noexcept { return place_.line; }
  int column() const noexcept { return place_.column; }
  bool has_position() const noexcept { return place_.has_position; }
  /// The key path, or nullptr when the fault has none.
  const std::string* key() const noexcept { return place_.key ? &*place_.key : nullptr; }
  const std::string& origin() const noexcept { return place_.origin; }
  /// The text after the place: what is wrong.
  const std::string& message() const noexcept { return message_; }

  /// "FILE:LINE:COLUMN: KEY.PATH" of a place, as what() starts ("--set KEY=VALUE: KEY.PATH" for an
  /// override; parts that are unknown are left out).
  static std::string format_place(const Place& place);

 private:
  Place place_;
  std::string message_;
};

/// The largest configuration file (a scenario, a rig file) read whole: 16 MiB.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{16} << 20;
/// The largest recorded log a replay reads: 1 GiB.
inline constexpr std::uintmax_t kMaxReplayBytes = std::uintmax_t{1} << 30;

/// Checks that `path` names a regular file of at most `max_bytes` before anything reads it (not a
/// folder, a device such as /dev/zero, or a pipe). Throws ConfigError naming the file and what it
/// is instead; `what` says what the file was to be ("scenario file", "rig file", ...).
void check_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what);
/// check_input_file(), then the whole file as text (at most `max_bytes` even if it grows).
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what);

/// One node of a YAML document with its file and key path. Reading a key marks it known; done()
/// then rejects every key of the map that nobody asked for, so a misspelt key never passes
/// silently. Scalars are checked for type and range (the unit is named in the message).
///
/// A node bound to a Schema (bind()) is checked against it as a whole: unknown keys (with the
/// closest known ones), missing required keys, types, ranges and choices, in nested maps and lists
/// too. Its keys are then read with the short getters (number("k"), integer("k"), string("k") ...)
/// that take the unit, range and default from the schema, so a key is described once.
class ConfigNode {
 public:
  /// Parses a file; a syntax error is a ConfigError with its line and column. `overrides` are
  /// "KEY=VALUE" assignments applied before anything reads the document: KEY a dotted path with
  /// list indices (`model[0].params.boom_mass_kg`, `operator.sources.human.delay_s`), VALUE YAML
  /// (a number, a word, `[a, b]`, `{k: v}`). Missing maps on the way are created; list items must
  /// exist, except that a key ending in `[+]` appends an item (`outputs.logs[+]={file: run.mcap}`),
  /// creating the list if there is none. An error in a value names the assignment instead of a line of the
  /// file. The file must be a regular file of at most kMaxConfigBytes (check_input_file(); `what` names it in
  /// the messages: "scenario file", "rig file" ...).
  static ConfigNode parse_file(const std::string& path, const std::vector<std::string>& overrides = {},
                               const std::string& what = "configuration file");
  /// Parses text, reported as coming from `name`.
  static ConfigNode parse_string(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides = {});

  const std::string& file() const noexcept { return file_; }
  /// Key path from the document root, e.g. "operator.channels.throttle.script[2]".
  const std::string& path() const noexcept { return path_; }
  /// "FILE:LINE:COLUMN: PATH" of this node ("--set KEY=VALUE: PATH" for an override).
  std::string where() const;
  /// Throws ConfigError("where(): message").
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const noexcept { return node_.IsMap(); }
  bool is_sequence() const noexcept { return node_.IsSequence(); }
  bool is_scalar() const noexcept { return node_.IsScalar(); }
  /// The YAML value as text (a scalar's text; maps and lists in flow style), for describing.
  std::string text() const;

  /// True when the map has the key (and marks it known).
  bool has(std::string_view key) const;
  /// The value of a required key (fails when missing or when this is not a map).
  ConfigNode at(std::string_view key) const;
  /// The value of an optional key.
  std::optional<ConfigNode> get(std::string_view key) const;
  /// The elements of a sequence (fails when this is not one).
  std::vector<ConfigNode> items() const;
  /// The entries of a free-form map (keys are data, e.g. parameter names): all become known.
  std::vector<std::pair<std::string, ConfigNode>> entries() const;
  /// Fails on the first key of this map that was not asked for, listing the known ones; also on
  /// duplicate keys.
  void done() const;

  /// Checks this map against `schema` (recursively through its maps and lists) and returns it
  /// bound to it: children of bound nodes are bound to their part of the schema.
  ConfigNode bind(const Schema& schema) const;
  /// The schema this map is bound to, or nullptr; the field this value is, or nullptr.
  const Schema* schema() const noexcept { return schema_; }
  const Field* field() const noexcept { return field_; }

  /// This scalar as a finite number in [lo, hi] (unit for the message, "" for none).
  double as_number(double lo, double hi, std::string_view unit) const;
  /// This scalar as a finite number in `range`.
  double as_number(const Range& range, std::string_view unit) const;
  /// This scalar as a number in the range of its field (bound nodes).
  double as_number() const;
  /// This scalar as an integer in [lo, hi]: decimal, or hexadecimal with 0x (0x18FF0133).
  long long as_integer(long long lo, long long hi, std::string_view unit = "") const;
  bool as_bool() const;
  std::string as_string() const;
  /// This scalar, which must be one of `choices`.
  std::string as_choice(std::initializer_list<std::string_view> choices) const;
  std::string as_choice(const std::vector<std::string>& choices) const;

  /// Shorthands for a key of this map; without a default the key is required.
  double number(std::string_view key, double lo, double hi, std::string_view unit,
                std::optional<double> fallback = std::nullopt) const;
  long long integer(std::string_view key, long long lo, long long hi,
                    std::optional<long long> fallback = std::nullopt) const;
  std::string choice(std::string_view key, std::initializer_list<std::string_view> choices,
                     std::optional<std::string> fallback = std::nullopt) const;

  /// Keys of a bound map, read as the schema declares them: the value, or the declared default
  /// when the key is absent. A key without a default that is absent fails as missing.
  double number(std::string_view key) const;
  long long integer(std::string_view key) const;
  std::string choice(std::string_view key) const;
  /// On a bound map with `fallback` unset: the schema's default; otherwise as number() above.
  bool boolean(std::string_view key, std::optional<bool> fallback = std::nullopt) const;
  std::string string(std::string_view key, std::optional<std::string> fallback = std::nullopt) const;

 private:
  struct Override {
    YAML::Node node;
    std::string origin;
  };
  using Overrides = std::vector<Override>;

  ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark);
  ConfigNode child(const YAML::Node& value, std::string path, YAML::Mark mark, const Field* field) const;
  std::string kind() const;
  void require_map() const;
  const Field& schema_field(std::string_view key, ValueType type) const;
  void check(const Schema& schema) const;
  /// f(key, key node, value, path, mark) for every key of this map, failing on a duplicate key.
  template <typename F>
  void each_key(F&& f) const;
  void check_value(const Field& field) const;
  [[noreturn]] void fail_unknown_key(const std::string& key, const ConfigNode& where,
                                     std::vector<std::string_view> known) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark mark_;
  std::string origin_;  // "--set KEY=VALUE" for an override (and everything in it), else empty
  std::shared_ptr<std::set<std::string>> known_;
  std::shared_ptr<const Overrides> overrides_;
  const Schema* schema_ = nullptr;
  const Field* field_ = nullptr;
};

}  // namespace vmsim
