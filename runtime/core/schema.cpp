#include "runtime/core/schema.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool dimensionless(std::string_view unit) { return unit.empty() || unit == "1"; }

std::string with_unit(std::string s, std::string_view unit) {
  if (!dimensionless(unit)) s += " " + std::string(unit);
  return s;
}

// Markdown table cells must not contain '|' or line breaks.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// An integer's range with its ends written out in full (0x1FFFFFFF is no 5.36871e+08).
std::string integer_range(const Range& r) {
  auto n = [](double v) { return std::to_string(static_cast<long long>(v)); };
  if (r.unbounded()) return "any";
  if (std::isinf(r.hi)) return (r.lo_open ? "> " : ">= ") + n(r.lo);
  if (std::isinf(r.lo)) return (r.hi_open ? "< " : "<= ") + n(r.hi);
  return std::string(r.lo_open ? "(" : "[") + n(r.lo) + ", " + n(r.hi) + (r.hi_open ? ")" : "]");
}

}  // namespace

bool Range::contains(double v) const noexcept {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

bool Range::unbounded() const noexcept { return std::isinf(lo) && std::isinf(hi); }

std::string Range::text(std::string_view unit) const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  std::string s;
  if (lo_inf && hi_inf) return "any";
  if (hi_inf) {
    s = (lo_open ? "> " : ">= ") + num(lo);
  } else if (lo_inf) {
    s = (hi_open ? "< " : "<= ") + num(hi);
  } else {
    s = std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
  return with_unit(s, unit);
}

std::string Field::type_text() const {
  const std::string t = own_type_text();
  return see.empty() ? t : t + " (`vmsim schema " + see + "`)";
}

std::string Field::own_type_text() const {
  switch (type) {
    case ValueType::kNumber:
      return range.unbounded() ? with_unit("number", unit) : "number, " + range.text(unit);
    case ValueType::kInteger:
      return range.unbounded() ? "integer" : "integer, " + integer_range(range);
    case ValueType::kBool:
      return "true or false";
    case ValueType::kString:
      return "string";
    case ValueType::kChoice: {
      std::string s = "one of ";
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case ValueType::kMap:
      return "map";
    case ValueType::kList:
      return "list of maps";
    case ValueType::kEntries:
      return "map: " + forms;
    case ValueType::kCustom:
      return forms;
  }
  return "?";
}

std::string Field::default_text() const {
  if (const auto* d = std::get_if<double>(&default_value)) {
    return type == ValueType::kInteger ? std::to_string(static_cast<long long>(*d)) : num(*d);
  }
  if (const auto* i = std::get_if<long long>(&default_value)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&default_value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&default_value)) return *s;
  return "";
}

Field& FieldBuilder::f() const { return schema_->fields_[index_]; }

FieldBuilder& FieldBuilder::number(std::string unit, Range range) {
  f().type = ValueType::kNumber;
  f().unit = std::move(unit);
  f().range = range;
  return *this;
}
FieldBuilder& FieldBuilder::integer(Range range) {
  f().type = ValueType::kInteger;
  f().range = range;
  return *this;
}
FieldBuilder& FieldBuilder::boolean() {
  f().type = ValueType::kBool;
  return *this;
}
FieldBuilder& FieldBuilder::string() {
  f().type = ValueType::kString;
  return *this;
}
FieldBuilder& FieldBuilder::choice(std::vector<std::string> choices) {
  f().type = ValueType::kChoice;
  f().choices = std::move(choices);
  return *this;
}
FieldBuilder& FieldBuilder::map(Schema keys) {
  f().type = ValueType::kMap;
  f().schema = std::make_shared<const Schema>(std::move(keys));
  return *this;
}
FieldBuilder& FieldBuilder::list(Schema element) {
  f().type = ValueType::kList;
  f().schema = std::make_shared<const Schema>(std::move(element));
  return *this;
}
FieldBuilder& FieldBuilder::entries(std::string forms) {
  f().type = ValueType::kEntries;
  f().forms = std::move(forms);
  return *this;
}
FieldBuilder& FieldBuilder::entries(std::string forms, Schema values) {
  entries(std::move(forms));
  f().schema = std::make_shared<const Schema>(std::move(values));
  return *this;
}
FieldBuilder& FieldBuilder::custom(std::string forms) {
  f().type = ValueType::kCustom;
  f().forms = std::move(forms);
  return *this;
}
FieldBuilder& FieldBuilder::custom(std::string forms, Schema map_form) {
  custom(std::move(forms));
  f().schema = std::make_shared<const Schema>(std::move(map_form));
  return *this;
}
FieldBuilder& FieldBuilder::see(std::string name) {
  f().see = std::move(name);
  return *this;
}
FieldBuilder& FieldBuilder::required() {
  f().required = true;
  return *this;
}
FieldBuilder& FieldBuilder::doc(std::string description) {
  f().description = std::move(description);
  return *this;
}

FieldBuilder& FieldBuilder::set_default(Field::Value v) {
  Field& fld = f();
  const bool ok =
      (std::holds_alternative<bool>(v) && fld.type == ValueType::kBool) ||
      (std::holds_alternative<std::string>(v) &&
       (fld.type == ValueType::kString || fld.type == ValueType::kChoice || fld.type == ValueType::kCustom));
  if (!ok) throw std::logic_error("schema: key '" + fld.key + "': default of the wrong type");
  if (fld.type == ValueType::kChoice) {
    bool found = false;
    for (const auto& c : fld.choices) found = found || c == std::get<std::string>(v);
    if (!found) throw std::logic_error("schema: key '" + fld.key + "': default is not one of its choices");
  }
  fld.default_value = std::move(v);
  return *this;
}

FieldBuilder& FieldBuilder::set_default_number(double d, long long i) {
  Field& fld = f();
  if (fld.type == ValueType::kNumber) {
    if (!fld.range.contains(d))
      throw std::logic_error("schema: key '" + fld.key + "': default outside its range");
    fld.default_value = d;
  } else if (fld.type == ValueType::kInteger) {
    if (!fld.range.contains(static_cast<double>(i)))
      throw std::logic_error("schema: key '" + fld.key + "': default outside its range");
    fld.default_value = i;
  } else {
    throw std::logic_error("schema: key '" + fld.key + "': a number default for a key that is no number");
  }
  return *this;
}

FieldBuilder Schema::key(std::string name) {
  for (const auto& f : fields_) {
    if (f.key == name) throw std::logic_error("schema: key '" + name + "' declared twice");
  }
  Field f;
  f.key = std::move(name);
  fields_.push_back(std::move(f));
  return FieldBuilder(*this, fields_.size() - 1);
}

Schema& Schema::include(const Schema& other) {
  for (const auto& f : other.fields_) {
    if (find(f.key) != nullptr) throw std::logic_error("schema: key '" + f.key + "' declared twice");
    fields_.push_back(f);
  }
  if (other.other_) {
    if (other_) throw std::logic_error("schema: two descriptions of the keys that are data");
    other_ = other.other_;
  }
  return *this;
}

Schema& Schema::other_keys(std::string name, std::string forms, std::string description) {
  Field f;
  f.key = std::move(name);
  f.type = ValueType::kCustom;
  f.forms = std::move(forms);
  f.description = std::move(description);
  other_ = std::move(f);
  return *this;
}

Schema& Schema::other_keys(std::string name, std::string forms, std::string description, Schema values) {
  other_keys(std::move(name), std::move(forms), std::move(description));
  other_->schema = std::make_shared<const Schema>(std::move(values));
  return *this;
}

const Field* Schema::find(std::string_view key) const noexcept {
  for (const auto& f : fields_) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

std::vector<std::string_view> Schema::keys() const {
  std::vector<std::string_view> out;
  for (const auto& f : fields_) out.emplace_back(f.key);
  return out;
}

std::string Schema::text(int indent) const {
  std::ostringstream os;
  const std::string pad(static_cast<size_t>(indent), ' ');
  std::vector<const Field*> all;
  for (const auto& f : fields_) all.push_back(&f);
  if (other_) all.push_back(&*other_);
  for (const Field* fp : all) {
    const Field& f = *fp;
    std::string head = pad + f.key;
    if (f.type == ValueType::kList) head += "[]";
    os << head;
    const std::string type = f.type_text();
    os << std::string(head.size() < 28 ? 28 - head.size() : 1, ' ') << type;
    if (f.required) {
      os << ", required";
    } else if (!f.default_text().empty()) {
      os << ", default " << f.default_text();
    }
    os << "\n";
    if (!f.description.empty()) os << pad << "    " << f.description << "\n";
    if (!f.see.empty()) continue;
    if (f.schema && f.type != ValueType::kEntries && f.type != ValueType::kCustom)
      os << f.schema->text(indent + 2);
    if (f.schema && (f.type == ValueType::kEntries || f.type == ValueType::kCustom)) {
      os << pad << "  each value:\n" << f.schema->text(indent + 4);
    }
  }
  return os.str();
}

void Schema::markdown_rows(const std::string& prefix, std::string& out) const {
  std::vector<const Field*> all;
  for (const auto& f : fields_) all.push_back(&f);
  if (other_) all.push_back(&*other_);
  for (const Field* fp : all) {
    const Field& f = *fp;
    const std::string name = prefix + f.key;
    std::string def = f.required ? "required" : f.default_text();
    if (!f.required && !def.empty()) def = "`" + def + "`";
    out += "| `" + name + (f.type == ValueType::kList ? "[]" : "") + "` | " + cell(f.type_text()) + " | " +
           cell(def) + " | " + cell(f.description) + " |\n";
    if (!f.schema || !f.see.empty()) continue;
    if (f.type == ValueType::kList) {
      f.schema->markdown_rows(name + "[].", out);
    } else if (f.type == ValueType::kEntries || f.type == ValueType::kCustom) {
      f.schema->markdown_rows(name + (f.type == ValueType::kEntries ? ".NAME." : "."), out);
    } else {
      f.schema->markdown_rows(name + ".", out);
    }
  }
}

std::string Schema::markdown() const {
  std::string out = "| Key | Type | Default | Meaning |\n|---|---|---|---|\n";
  markdown_rows("", out);
  return out;
}

}  // namespace vmsim
