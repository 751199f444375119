#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

/// Strict reading of YAML configuration: every error names the file, line, column and key path.
namespace vmsim {

/// A configuration error. what() is "FILE:LINE:COLUMN: KEY.PATH: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One node of a YAML document with its file and key path. Reading a key marks it known; done()
/// then rejects every key of the map that nobody asked for, so a misspelt key never passes
/// silently. Scalars are checked for type and range (the unit is named in the message).
///
/// Other libraries use it to read their own sections (a source kind's or task kind's keys).
class ConfigNode {
 public:
  /// Parses a file; a syntax error is a ConfigError with its line and column.
  static ConfigNode parse_file(const std::string& path);
  /// Parses text, reported as coming from `name`.
  static ConfigNode parse_string(const std::string& text, const std::string& name);

  const std::string& file() const noexcept { return file_; }
  /// Key path from the document root, e.g. "operator.channels.throttle.script[2]".
  const std::string& path() const noexcept { return path_; }
  /// "FILE:LINE:COLUMN: PATH" of this node.
  std::string where() const;
  /// Throws ConfigError("where(): message").
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const noexcept { return node_.IsMap(); }
  bool is_sequence() const noexcept { return node_.IsSequence(); }
  bool is_scalar() const noexcept { return node_.IsScalar(); }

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

  /// This scalar as a finite number in [lo, hi] (unit for the message, "" for none).
  double as_number(double lo, double hi, std::string_view unit) const;
  /// This scalar as an integer in [lo, hi].
  long long as_integer(long long lo, long long hi, std::string_view unit = "") const;
  bool as_bool() const;
  std::string as_string() const;
  /// This scalar, which must be one of `choices`.
  std::string as_choice(std::initializer_list<std::string_view> choices) const;

  /// Shorthands for a key of this map; without a default the key is required.
  double number(std::string_view key, double lo, double hi, std::string_view unit,
                std::optional<double> fallback = std::nullopt) const;
  long long integer(std::string_view key, long long lo, long long hi,
                    std::optional<long long> fallback = std::nullopt) const;
  bool boolean(std::string_view key, std::optional<bool> fallback = std::nullopt) const;
  std::string string(std::string_view key, std::optional<std::string> fallback = std::nullopt) const;
  std::string choice(std::string_view key, std::initializer_list<std::string_view> choices,
                     std::optional<std::string> fallback = std::nullopt) const;

 private:
  ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark);
  ConfigNode child(const YAML::Node& value, std::string path, YAML::Mark mark) const;
  std::string kind() const;
  void require_map() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark mark_;
  std::shared_ptr<std::set<std::string>> known_;
};

}  // namespace vmsim
