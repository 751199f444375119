#include "runtime/scenario/config_node.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace vmsim {
namespace {

// "[lo, hi] unit"; dimensionless ("1" or "") values get no unit.
std::string range(double lo, double hi, std::string_view unit) {
  std::ostringstream os;  // (not string concatenation: GCC 12 -O3 warns falsely, -Wrestrict)
  os << "[" << lo << ", " << hi << "]";
  if (!unit.empty() && unit != "1") os << " " << unit;
  return os.str();
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      mark_(mark),
      known_(std::make_shared<std::set<std::string>>()) {}

ConfigNode ConfigNode::parse_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    YAML::Mark m = root.Mark();
    if (m.line < 0) m = YAML::Mark();
    return ConfigNode(root, name, "", m);
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": YAML syntax error: " << e.msg;
    throw ConfigError(os.str());
  }
}

ConfigNode ConfigNode::parse_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ConfigError(path + ": cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_string(ss.str(), path);
}

std::string ConfigNode::where() const {
  std::ostringstream os;
  os << file_ << ":" << mark_.line + 1 << ":" << mark_.column + 1 << ": "
     << (path_.empty() ? "(top level)" : path_);
  return os.str();
}

void ConfigNode::fail(const std::string& message) const { throw ConfigError(where() + ": " + message); }

std::string ConfigNode::kind() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  return "'" + node_.Scalar() + "'";
}

void ConfigNode::require_map() const {
  if (!node_.IsMap()) fail("expected a map of keys, got " + kind());
}

ConfigNode ConfigNode::child(const YAML::Node& value, std::string path, YAML::Mark mark) const {
  YAML::Mark m = value.Mark();
  if (m.line < 0) m = mark;
  return ConfigNode(value, file_, std::move(path), m);
}

bool ConfigNode::has(std::string_view key) const {
  require_map();
  known_->insert(std::string(key));
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return true;
  }
  return false;
}

std::optional<ConfigNode> ConfigNode::get(std::string_view key) const {
  require_map();
  known_->insert(std::string(key));
  const std::string p = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return child(it->second, p, it->first.Mark());
  }
  return std::nullopt;
}

ConfigNode ConfigNode::at(std::string_view key) const {
  auto c = get(key);
  if (!c) fail("missing key '" + std::string(key) + "'");
  return *c;
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + kind());
  std::vector<ConfigNode> out;
  size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i) {
    out.push_back(child(*it, path_ + "[" + std::to_string(i) + "]", mark_));
  }
  return out;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  require_map();
  std::vector<std::pair<std::string, ConfigNode>> out;
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string p = path_.empty() ? k : path_ + "." + k;
    if (!seen.insert(k).second) child(it->first, p, it->first.Mark()).fail("duplicate key '" + k + "'");
    known_->insert(k);
    out.emplace_back(k, child(it->second, p, it->first.Mark()));
  }
  return out;
}

void ConfigNode::done() const {
  require_map();
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const std::string p = path_.empty() ? k : path_ + "." + k;
    const ConfigNode key = child(it->first, p, it->first.Mark());
    if (!seen.insert(k).second) key.fail("duplicate key '" + k + "'");
    if (known_->count(k) == 0) {
      std::string known;
      for (const auto& n : *known_) known += (known.empty() ? "" : ", ") + n;
      key.fail("unknown key '" + k + "'" + (known.empty() ? std::string() : " (known here: " + known + ")"));
    }
  }
}

double ConfigNode::as_number(double lo, double hi, std::string_view unit) const {
  if (!node_.IsScalar()) fail("expected a number, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    fail("expected a number, got '" + s + "'");
  if (v < lo || v > hi) {
    fail(s + " is out of range: must be in " + range(lo, hi, unit));
  }
  return v;
}

long long ConfigNode::as_integer(long long lo, long long hi, std::string_view unit) const {
  if (!node_.IsScalar()) fail("expected an integer, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size()) fail("expected an integer, got '" + s + "'");
  if (v < lo || v > hi) {
    fail(s + " is out of range: must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
         (unit.empty() || unit == "1" ? "" : " " + std::string(unit)));
  }
  return v;
}

bool ConfigNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail("expected true or false, got " + kind());
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + kind());
  return node_.Scalar();
}

std::string ConfigNode::as_choice(std::initializer_list<std::string_view> choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  std::string list;
  for (auto c : choices) {
    if (node_.IsScalar() && s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail("expected one of " + list + ", got " + kind());
}

double ConfigNode::number(std::string_view key, double lo, double hi, std::string_view unit,
                          std::optional<double> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_number(lo, hi, unit);
  return *fallback;
}

long long ConfigNode::integer(std::string_view key, long long lo, long long hi,
                              std::optional<long long> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_integer(lo, hi);
  return *fallback;
}

bool ConfigNode::boolean(std::string_view key, std::optional<bool> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_bool();
  return *fallback;
}

std::string ConfigNode::string(std::string_view key, std::optional<std::string> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_string();
  return *fallback;
}

std::string ConfigNode::choice(std::string_view key, std::initializer_list<std::string_view> choices,
                               std::optional<std::string> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_choice(choices);
  return *fallback;
}

}  // namespace vmsim
