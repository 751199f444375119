#include "runtime/core/config_node.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "runtime/core/names.h"
#include "runtime/core/work_count.h"

namespace vmsim {
namespace {

// One step of a --set key path: a map key, or a list index.
struct PathStep {
  std::string key;  // empty for an index
  long index = -1;
};

// An error in a --set assignment itself (not in a value the schema checks).
[[noreturn]] void override_error(const std::string& file, const std::string& origin, std::string why) {
  ConfigError::Place p;
  p.file = file;
  p.origin = origin;
  throw ConfigError(std::move(p), std::move(why));
}

constexpr long kAppend = -2;  // PathStep index of "[+]"

std::vector<PathStep> parse_key_path(const std::string& key, const std::string& file,
                                     const std::string& origin) {
  std::vector<PathStep> steps;
  size_t i = 0;
  auto bad = [&](const std::string& why) { override_error(file, origin, why); };
  while (i < key.size()) {
    if (key[i] == '[') {
      const size_t close = key.find(']', i);
      if (close == std::string::npos) bad("'[' without ']' in the key");
      const std::string n = key.substr(i + 1, close - i - 1);
      if (n == "+") {  // appends an item: the last step only
        if (close + 1 != key.size()) bad("'[+]' appends to a list: it ends the key");
        steps.push_back({"", kAppend});
        break;
      }
      char* end = nullptr;
      const long v = std::strtol(n.c_str(), &end, 10);
      if (n.empty() || *end != '\0' || v < 0) bad("a list index is a number >= 0, not '" + n + "'");
      steps.push_back({"", v});
      i = close + 1;
      if (i < key.size() && key[i] == '.') ++i;
      continue;
    }
    size_t j = i;
    while (j < key.size() && key[j] != '.' && key[j] != '[') ++j;
    if (j == i) bad("empty key in '" + key + "'");
    steps.push_back({key.substr(i, j - i), -1});
    i = j;
    if (i < key.size() && key[i] == '.') {
      ++i;
      if (i == key.size()) bad("the key ends with '.'");
    }
  }
  if (steps.empty()) bad("no key before '='");
  return steps;
}

// Applies one KEY=VALUE to the document; returns the node that now holds VALUE.
YAML::Node apply_override(YAML::Node root, const std::string& assignment, const std::string& file) {
  const std::string origin = "--set " + assignment;
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) override_error(file, origin, "expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const std::vector<PathStep> steps = parse_key_path(key, file, origin);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    override_error(file, origin, "the value is not valid YAML: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) override_error(file, origin, "no value after '='");
  YAML::Node cur = root;
  std::string path;
  for (size_t s = 0; s < steps.size(); ++s) {
    const PathStep& st = steps[s];
    const bool last = s + 1 == steps.size();
    if (st.index == kAppend) {
      if (cur.IsNull() || !cur.IsDefined() || (cur.IsMap() && cur.size() == 0)) {
        cur = YAML::Node(YAML::NodeType::Sequence);  // a list created by the assignment
      }
      if (!cur.IsSequence()) {
        override_error(file, origin, (path.empty() ? "the top level" : path) + " is not a list to append to");
      }
      cur.push_back(value);
      return cur[cur.size() - 1];
    }
    if (st.index >= 0) {
      if (!cur.IsSequence()) {
        override_error(file, origin,
                       (path.empty() ? "the top level" : path) + " is not a list, so it has no item [" +
                           std::to_string(st.index) + "]");
      }
      if (static_cast<size_t>(st.index) >= cur.size()) {
        override_error(file, origin,
                       path + " has " + std::to_string(cur.size()) + " item(s); [" +
                           std::to_string(st.index) + "] is not one of them");
      }
      path += "[" + std::to_string(st.index) + "]";
      if (last) {
        cur[static_cast<size_t>(st.index)] = value;
        return cur[static_cast<size_t>(st.index)];
      }
      cur.reset(cur[static_cast<size_t>(st.index)]);
      continue;
    }
    if (cur.IsNull() || !cur.IsDefined()) cur = YAML::Node(YAML::NodeType::Map);
    if (!cur.IsMap()) {
      override_error(file, origin,
                     (path.empty() ? "the top level" : path) + " is " +
                         (cur.IsSequence() ? "a list (give an index, e.g. " + path + "[0])" : "not a map") +
                         ", so it has no key '" + st.key + "'");
    }
    path += (path.empty() ? "" : ".") + st.key;
    if (last) {
      cur[st.key] = value;
      return cur[st.key];
    }
    if (!cur[st.key]) cur[st.key] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[st.key];
    cur.reset(next);
  }
  return {};
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      mark_(mark),
      known_(std::make_shared<std::set<std::string>>()) {}

ConfigNode ConfigNode::parse_string(const std::string& text, const std::string& name,
                                    const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ConfigError::Place p;
    p.file = name;
    p.has_position = true;
    p.line = e.mark.line + 1;
    p.column = e.mark.column + 1;
    throw ConfigError(std::move(p), "YAML syntax error: " + e.msg);
  }
  auto applied = std::make_shared<Overrides>();
  for (const auto& a : overrides) {
    if (!root.IsMap()) override_error(name, "--set " + a, name + " is not a map of keys");
    applied->push_back({apply_override(root, a, name), "--set " + a});
  }
  YAML::Mark m = root.Mark();
  if (m.line < 0) m = YAML::Mark();
  ConfigNode n(root, name, "", m);
  n.overrides_ = std::move(applied);
  return n;
}

void check_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  ConfigError::Place p;
  p.file = path;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw ConfigError(std::move(p), "cannot open the file");
  if (ec) throw ConfigError(std::move(p), "cannot open the file: " + ec.message());
  if (fs::is_directory(st)) throw ConfigError(std::move(p), "is a folder, not a " + what);
  if (!fs::is_regular_file(st))
    throw ConfigError(std::move(p),
                      "is not a regular file (a device, a pipe or a socket); a " + what + " must be one");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw ConfigError(std::move(p), "is " + std::to_string(size) + " bytes; a " + what + " has at most " +
                                        std::to_string(max_bytes) + " bytes");
  }
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  check_input_file(path, max_bytes, what);
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    ConfigError::Place p;
    p.file = path;
    throw ConfigError(std::move(p), "cannot open the file: " + std::string(std::strerror(errno)));
  }
  std::string text;
  char buf[1 << 16];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    text.append(buf, static_cast<size_t>(f.gcount()));
    if (text.size() > max_bytes) {
      ConfigError::Place p;
      p.file = path;
      throw ConfigError(std::move(p), "grew past " + std::to_string(max_bytes) + " bytes while being read");
    }
  }
  return text;
}

ConfigNode ConfigNode::parse_file(const std::string& path, const std::vector<std::string>& overrides,
                                  const std::string& what) {
  return parse_string(read_input_file(path, kMaxConfigBytes, what), path, overrides);
}

ConfigError::ConfigError(Place place, std::string message)
    : std::runtime_error(format_place(place) + ": " + message),
      place_(std::move(place)),
      message_(std::move(message)) {}

ConfigError::ConfigError(const std::string& what) : std::runtime_error(what), message_(what) {}

std::string ConfigError::format_place(const Place& p) {
  std::ostringstream os;
  if (!p.origin.empty()) {
    os << p.origin;
  } else {
    os << p.file;
    if (p.has_position) os << ":" << p.line << ":" << p.column;
  }
  if (p.key) os << ": " << (p.key->empty() ? "(top level)" : *p.key);
  return os.str();
}

namespace {

ConfigError::Place place_of(const std::string& file, const std::string& path, const YAML::Mark& mark,
                            const std::string& origin) {
  ConfigError::Place p;
  p.file = file;
  p.key = path;
  p.origin = origin;
  if (origin.empty()) {
    p.has_position = true;
    p.line = mark.line + 1;
    p.column = mark.column + 1;
  }
  return p;
}

}  // namespace

std::string ConfigNode::where() const {
  return ConfigError::format_place(place_of(file_, path_, mark_, origin_));
}

void ConfigNode::fail(const std::string& message) const {
  throw ConfigError(place_of(file_, path_, mark_, origin_), message);
}

std::string ConfigNode::kind() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  return "'" + node_.Scalar() + "'";
}

std::string ConfigNode::text() const {
  if (node_.IsScalar()) return node_.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node_;
  return e.c_str();
}

void ConfigNode::require_map() const {
  if (!node_.IsMap()) fail("expected a map of keys, got " + kind());
}

ConfigNode ConfigNode::child(const YAML::Node& value, std::string path, YAML::Mark mark,
                             const Field* field) const {
  YAML::Mark m = value.Mark();
  if (m.line < 0) m = mark;
  ConfigNode c(value, file_, std::move(path), m);
  c.overrides_ = overrides_;
  c.origin_ = origin_;
  if (c.origin_.empty() && overrides_) {
    for (const auto& o : *overrides_) {
      if (o.node.is(value)) c.origin_ = o.origin;
    }
  }
  c.field_ = field;
  if (field != nullptr &&
      (field->type == ValueType::kMap || (field->type == ValueType::kCustom && value.IsMap())))
    c.schema_ = field->schema.get();
  return c;
}

bool ConfigNode::has(std::string_view key) const {
  require_map();
  known_->insert(std::string(key));
  std::uint64_t steps = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    ++steps;
    if (it->first.Scalar() == key) {
      count_lookup_steps(steps);
      return true;
    }
  }
  count_lookup_steps(steps);
  return false;
}

std::optional<ConfigNode> ConfigNode::get(std::string_view key) const {
  require_map();
  known_->insert(std::string(key));
  const std::string p = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  const Field* f = schema_ != nullptr ? schema_->find(key) : nullptr;
  std::uint64_t steps = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    ++steps;
    if (it->first.Scalar() == key) {
      count_lookup_steps(steps);
      return child(it->second, p, it->first.Mark(), f);
    }
  }
  count_lookup_steps(steps);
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
  const Schema* element =
      field_ != nullptr && field_->type == ValueType::kList ? field_->schema.get() : nullptr;
  size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i) {
    ConfigNode c = child(*it, path_ + "[" + std::to_string(i) + "]", mark_, nullptr);
    c.schema_ = element;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  require_map();
  std::vector<std::pair<std::string, ConfigNode>> out;
  std::set<std::string> seen;
  const Schema* values =
      field_ != nullptr && field_->type == ValueType::kEntries ? field_->schema.get() : nullptr;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string p = path_.empty() ? k : path_ + "." + k;
    if (!seen.insert(k).second)
      child(it->first, p, it->first.Mark(), nullptr).fail("duplicate key '" + k + "'");
    known_->insert(k);
    const Field* declared = schema_ != nullptr ? schema_->find(k) : nullptr;
    const Field* other = schema_ != nullptr && declared == nullptr ? schema_->other() : nullptr;
    ConfigNode c = child(it->second, p, it->first.Mark(), declared);
    if (values != nullptr) c.schema_ = values;
    if (other != nullptr && other->schema && c.is_map()) c.schema_ = other->schema.get();
    out.emplace_back(k, std::move(c));
  }
  return out;
}

void ConfigNode::fail_unknown_key(const std::string& key, const ConfigNode& where,
                                  std::vector<std::string_view> known) const {
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + std::string(n);
  std::string msg = "unknown key '" + key + "'";
  if (!known.empty()) msg += did_you_mean(key, known) + " (known here: " + list + ")";
  where.fail(msg);
}

template <typename F>
void ConfigNode::each_key(F&& f) const {
  require_map();
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const std::string p = path_.empty() ? k : path_ + "." + k;
    const ConfigNode key = child(it->first, p, it->first.Mark(), nullptr);
    if (!seen.insert(k).second) key.fail("duplicate key '" + k + "'");
    f(k, key, it->second, p, it->first.Mark());
  }
}

void ConfigNode::done() const {
  each_key(
      [&](const std::string& k, const ConfigNode& key, const YAML::Node&, const std::string&, YAML::Mark) {
        if (known_->count(k) == 0 &&
            (schema_ == nullptr || (schema_->find(k) == nullptr && schema_->other() == nullptr))) {
          std::vector<std::string_view> known(known_->begin(), known_->end());
          if (schema_ != nullptr) known = schema_->keys();
          fail_unknown_key(k, key, known);
        }
      });
}

ConfigNode ConfigNode::bind(const Schema& schema) const {
  ConfigNode b = *this;
  b.schema_ = &schema;
  b.check(schema);
  return b;
}

void ConfigNode::check(const Schema& schema) const {
  std::set<std::string> seen;
  each_key([&](const std::string& k, const ConfigNode& key, const YAML::Node& v, const std::string& p,
               YAML::Mark m) {
    seen.insert(k);
    const Field* f = schema.find(k);
    if (f == nullptr) f = schema.other();
    if (f == nullptr) fail_unknown_key(k, key, schema.keys());
    const ConfigNode value = child(v, p, m, f);
    if (f != schema.other()) {
      value.check_value(*f);
    } else if (f->schema && value.is_map()) {
      value.check(*f->schema);
    }
  });
  for (const auto& f : schema.fields()) {
    if (f.required && seen.count(f.key) == 0) fail("missing key '" + f.key + "' (" + f.type_text() + ")");
  }
}

void ConfigNode::check_value(const Field& f) const {
  switch (f.type) {
    case ValueType::kNumber:
      (void)as_number(f.range, f.unit);
      break;
    case ValueType::kInteger: {
      const long long lo = std::isinf(f.range.lo) ? std::numeric_limits<long long>::min()
                                                  : static_cast<long long>(std::ceil(f.range.lo));
      const long long hi = std::isinf(f.range.hi) ? std::numeric_limits<long long>::max()
                                                  : static_cast<long long>(std::floor(f.range.hi));
      (void)as_integer(lo, hi);
      break;
    }
    case ValueType::kBool:
      (void)as_bool();
      break;
    case ValueType::kString:
      (void)as_string();
      break;
    case ValueType::kChoice:
      (void)as_choice(f.choices);
      break;
    case ValueType::kMap:
      check(*f.schema);
      break;
    case ValueType::kList:
      for (const auto& item : items()) {
        if (!item.is_map()) item.fail("expected a map of keys, got " + item.kind());
        if (f.schema) item.check(*f.schema);
      }
      break;
    case ValueType::kEntries:
      for (const auto& [k, v] : entries()) {
        if (f.schema && v.is_map()) v.check(*f.schema);
      }
      break;
    case ValueType::kCustom:
      if (f.schema && is_map()) check(*f.schema);  // the map form; other forms the block reads itself
      break;
  }
}

double ConfigNode::as_number(const Range& r, std::string_view unit) const {
  if (!node_.IsScalar()) fail("expected a number, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    fail("expected a number, got '" + s + "'");
  if (!r.contains(v)) {
    const bool closed = !r.lo_open && !r.hi_open && std::isfinite(r.lo) && std::isfinite(r.hi);
    fail(s + " is out of range: must be " + (closed ? "in " : "") + r.text(unit));
  }
  return v;
}

double ConfigNode::as_number(double lo, double hi, std::string_view unit) const {
  return as_number(Range::between(lo, hi), unit);
}

double ConfigNode::as_number() const {
  if (field_ == nullptr || field_->type != ValueType::kNumber)
    throw std::logic_error("ConfigNode::as_number(): " + path_ + " is not a number field of a schema");
  return as_number(field_->range, field_->unit);
}

long long ConfigNode::as_integer(long long lo, long long hi, std::string_view unit) const {
  if (!node_.IsScalar()) fail("expected an integer, got " + kind());
  const std::string& s = node_.Scalar();
  // Decimal, or hexadecimal with 0x as YAML 1.2 writes it (CAN identifiers, USB ids); a leading
  // 0 is no octal prefix.
  const size_t digits = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  const bool hex =
      s.size() > digits + 2 && s[digits] == '0' && (s[digits + 1] == 'x' || s[digits + 1] == 'X');
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, hex ? 16 : 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    fail("expected an integer, got '" + s + "'");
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
  std::vector<std::string> c;
  for (auto s : choices) c.emplace_back(s);
  return as_choice(c);
}

std::string ConfigNode::as_choice(const std::vector<std::string>& choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  std::string list;
  std::vector<std::string_view> views;
  for (const auto& c : choices) {
    if (node_.IsScalar() && s == c) return s;
    list += (list.empty() ? "" : ", ") + c;
    views.emplace_back(c);
  }
  fail("expected one of " + list + ", got " + kind() + (node_.IsScalar() ? did_you_mean(s, views) : ""));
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

std::string ConfigNode::choice(std::string_view key, std::initializer_list<std::string_view> choices,
                               std::optional<std::string> fallback) const {
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_choice(choices);
  return *fallback;
}

const Field& ConfigNode::schema_field(std::string_view key, ValueType type) const {
  const Field* f = schema_ != nullptr ? schema_->find(key) : nullptr;
  if (f == nullptr || f->type != type) {
    throw std::logic_error("ConfigNode: '" + std::string(key) + "' at " + path_ +
                           " is read as a schema key, but the schema does not declare it so");
  }
  return *f;
}

double ConfigNode::number(std::string_view key) const {
  const Field& f = schema_field(key, ValueType::kNumber);
  if (auto c = get(key)) return c->as_number(f.range, f.unit);
  if (const auto* d = std::get_if<double>(&f.default_value)) return *d;
  fail("missing key '" + std::string(key) + "' (" + f.type_text() + ")");
}

long long ConfigNode::integer(std::string_view key) const {
  const Field& f = schema_field(key, ValueType::kInteger);
  if (auto c = get(key)) {
    const long long lo = std::isinf(f.range.lo) ? std::numeric_limits<long long>::min()
                                                : static_cast<long long>(std::ceil(f.range.lo));
    const long long hi = std::isinf(f.range.hi) ? std::numeric_limits<long long>::max()
                                                : static_cast<long long>(std::floor(f.range.hi));
    return c->as_integer(lo, hi);
  }
  if (const auto* d = std::get_if<long long>(&f.default_value)) return *d;
  fail("missing key '" + std::string(key) + "' (" + f.type_text() + ")");
}

std::string ConfigNode::choice(std::string_view key) const {
  const Field& f = schema_field(key, ValueType::kChoice);
  if (auto c = get(key)) return c->as_choice(f.choices);
  if (const auto* d = std::get_if<std::string>(&f.default_value)) return *d;
  fail("missing key '" + std::string(key) + "' (" + f.type_text() + ")");
}

bool ConfigNode::boolean(std::string_view key, std::optional<bool> fallback) const {
  if (!fallback && schema_ != nullptr) {
    const Field& f = schema_field(key, ValueType::kBool);
    if (const auto* d = std::get_if<bool>(&f.default_value)) fallback = *d;
  }
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_bool();
  return *fallback;
}

std::string ConfigNode::string(std::string_view key, std::optional<std::string> fallback) const {
  if (!fallback && schema_ != nullptr) {
    const Field& f = schema_field(key, ValueType::kString);
    if (const auto* d = std::get_if<std::string>(&f.default_value)) fallback = *d;
  }
  if (auto c = fallback ? get(key) : std::optional<ConfigNode>(at(key))) return c->as_string();
  return *fallback;
}

}  // namespace vmsim
