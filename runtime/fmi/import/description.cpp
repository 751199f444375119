#include "runtime/fmi/import/description.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>

namespace vmsim::fmi {

const char* var_type_name(VarType t) noexcept {
  switch (t) {
    case VarType::kFloat64:
      return "Float64";
    case VarType::kFloat32:
      return "Float32";
    case VarType::kInt8:
      return "Int8";
    case VarType::kUInt8:
      return "UInt8";
    case VarType::kInt16:
      return "Int16";
    case VarType::kUInt16:
      return "UInt16";
    case VarType::kInt32:
      return "Int32";
    case VarType::kUInt32:
      return "UInt32";
    case VarType::kInt64:
      return "Int64";
    case VarType::kUInt64:
      return "UInt64";
    case VarType::kBoolean:
      return "Boolean";
    case VarType::kString:
      return "String";
    case VarType::kBinary:
      return "Binary";
    case VarType::kClock:
      return "Clock";
  }
  return "?";
}

bool on_bus(VarType t) noexcept {
  return t != VarType::kString && t != VarType::kBinary && t != VarType::kClock;
}

const char* causality_name(Causality c) noexcept {
  switch (c) {
    case Causality::kParameter:
      return "parameter";
    case Causality::kCalculatedParameter:
      return "calculatedParameter";
    case Causality::kStructuralParameter:
      return "structuralParameter";
    case Causality::kInput:
      return "input";
    case Causality::kOutput:
      return "output";
    case Causality::kLocal:
      return "local";
    case Causality::kIndependent:
      return "independent";
  }
  return "?";
}

const Variable* Description::find(const std::string& name) const noexcept {
  for (const auto& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

namespace {

using Node = const xmlNode*;

std::string name_of(Node n) { return reinterpret_cast<const char*>(n->name); }

std::optional<std::string> attr(Node n, const char* key) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(key));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::vector<Node> children(Node n, const char* name = nullptr) {
  std::vector<Node> out;
  for (Node c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && (!name || name_of(c) == name)) out.push_back(c);
  return out;
}

Node child(Node n, const char* name) {
  auto c = children(n, name);
  return c.empty() ? nullptr : c.front();
}

class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void fail(Node n, const std::string& what) const {
    throw std::runtime_error(where_ + ":" + std::to_string(n ? xmlGetLineNo(n) : 0) + ": " + what);
  }
  std::string need(Node n, const char* key) const {
    auto v = attr(n, key);
    if (!v) fail(n, "<" + name_of(n) + "> has no attribute " + key);
    return *v;
  }
  std::uint32_t vr(Node n) const {
    const std::string s = need(n, "valueReference");
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v > 0xffffffffULL || s[0] == '-')
      fail(n, "valueReference=\"" + s + "\" is not an unsigned 32-bit number");
    return static_cast<std::uint32_t>(v);
  }
  bool flag(Node n, const char* key) const {
    auto v = attr(n, key);
    if (!v) return false;
    if (*v == "true" || *v == "1") return true;
    if (*v == "false" || *v == "0") return false;
    fail(n, std::string(key) + "=\"" + *v + "\" is not a boolean (true or false)");
  }
  Causality causality(Node n) const {
    const std::string c = attr(n, "causality").value_or("local");
    static const std::map<std::string, Causality> kNames{
        {"parameter", Causality::kParameter},
        {"calculatedParameter", Causality::kCalculatedParameter},
        {"structuralParameter", Causality::kStructuralParameter},
        {"input", Causality::kInput},
        {"output", Causality::kOutput},
        {"local", Causality::kLocal},
        {"independent", Causality::kIndependent}};
    auto it = kNames.find(c);
    if (it == kNames.end()) fail(n, "causality=\"" + c + "\" is not one of the standard's");
    return it->second;
  }

 private:
  std::string where_;
};

void read_range(Node n, Variable& v) {
  if (auto lo = attr(n, "min")) v.min = std::strtod(lo->c_str(), nullptr);
  if (auto hi = attr(n, "max")) v.max = std::strtod(hi->c_str(), nullptr);
}

// The range of each enumeration type's item values (FMI 2.0 SimpleType/Enumeration, FMI 3.0
// EnumerationType).
std::map<std::string, std::pair<double, double>> enum_ranges(Node root) {
  std::map<std::string, std::pair<double, double>> ranges;
  Node defs = child(root, "TypeDefinitions");
  if (!defs) return ranges;
  for (Node t : children(defs)) {
    auto name = attr(t, "name");
    if (!name) continue;
    Node items = name_of(t) == "SimpleType"        ? child(t, "Enumeration")
                 : name_of(t) == "EnumerationType" ? t
                                                   : nullptr;
    if (!items) continue;
    bool any = false;
    double lo = 0.0, hi = 0.0;
    for (Node it : children(items, "Item")) {
      auto v = attr(it, "value");
      if (!v) continue;
      const double x = std::strtod(v->c_str(), nullptr);
      lo = any ? std::min(lo, x) : x;
      hi = any ? std::max(hi, x) : x;
      any = true;
    }
    if (any) ranges[*name] = {lo, hi};
  }
  return ranges;
}

// Enumerations without min/max of their own take their type's items' range.
void enum_range(const std::map<std::string, std::pair<double, double>>& ranges, Node typed, Variable& v) {
  if (!v.enumeration) return;
  auto dt = attr(typed, "declaredType");
  if (!dt) return;
  auto it = ranges.find(*dt);
  if (it == ranges.end()) return;
  if (!v.min) v.min = it->second.first;
  if (!v.max) v.max = it->second.second;
}

// The unit of each declared type (FMI 2.0 SimpleType/Real, FMI 3.0 Float64Type ...).
std::map<std::string, std::string> type_units(Node root) {
  std::map<std::string, std::string> units;
  Node defs = child(root, "TypeDefinitions");
  if (!defs) return units;
  for (Node t : children(defs)) {
    auto name = attr(t, "name");
    if (!name) continue;
    if (name_of(t) == "SimpleType") {  // FMI 2.0
      if (Node real = child(t, "Real"))
        if (auto u = attr(real, "unit")) units[*name] = *u;
    } else if (auto u = attr(t, "unit")) {
      units[*name] = *u;
    }
  }
  return units;
}

void read_fmi2(const Reader& rd, Node root, Description& d) {
  const auto units = type_units(root);
  const auto enums = enum_ranges(root);
  Node vars = child(root, "ModelVariables");
  if (!vars) rd.fail(root, "no <ModelVariables>");
  std::vector<int> derivative_of;  // per variable: 1-based index of its state, 0 if none
  for (Node sv : children(vars, "ScalarVariable")) {
    Variable v;
    v.name = rd.need(sv, "name");
    v.vr = rd.vr(sv);
    v.causality = rd.causality(sv);
    v.variability = attr(sv, "variability").value_or("continuous");
    v.description = attr(sv, "description").value_or("");
    v.line = static_cast<int>(xmlGetLineNo(sv));
    auto typed = children(sv);
    if (typed.empty()) rd.fail(sv, "variable '" + v.name + "' has no type element (Real, Integer ...)");
    Node t = typed.front();
    const std::string tn = name_of(t);
    if (tn == "Real") {
      v.type = VarType::kFloat64;
    } else if (tn == "Integer") {
      v.type = VarType::kInt32;
    } else if (tn == "Enumeration") {
      v.type = VarType::kInt32;
      v.enumeration = true;
    } else if (tn == "Boolean") {
      v.type = VarType::kBoolean;
    } else if (tn == "String") {
      v.type = VarType::kString;
    } else {
      rd.fail(t, "variable '" + v.name + "' has the unknown type <" + tn + ">");
    }
    v.start = attr(t, "start");
    read_range(t, v);
    enum_range(enums, t, v);
    v.unit = attr(t, "unit").value_or("");
    if (v.unit.empty())
      if (auto dt = attr(t, "declaredType"); dt && units.count(*dt)) v.unit = units.at(*dt);
    const auto der = attr(t, "derivative");
    derivative_of.push_back(der ? std::atoi(der->c_str()) : 0);
    d.variables.push_back(std::move(v));
  }
  if (Node ms = child(root, "ModelStructure")) {
    if (Node ders = child(ms, "Derivatives")) {
      for (Node u : children(ders, "Unknown")) {
        const int index = std::atoi(rd.need(u, "index").c_str());
        if (index < 1 || index > static_cast<int>(d.variables.size()))
          rd.fail(u, "Derivatives: index=\"" + std::to_string(index) + "\" names no variable");
        const int state = derivative_of[static_cast<std::size_t>(index - 1)];
        d.state_names.push_back(state >= 1 && state <= static_cast<int>(d.variables.size())
                                    ? d.variables[static_cast<std::size_t>(state - 1)].name
                                    : "state " + std::to_string(d.state_names.size()));
      }
    }
  }
  if (auto n = attr(root, "numberOfEventIndicators"))
    d.event_indicators = std::strtoul(n->c_str(), nullptr, 10);
  d.token = rd.need(root, "guid");
}

void read_fmi3(const Reader& rd, Node root, Description& d) {
  const auto units = type_units(root);
  const auto enums = enum_ranges(root);
  Node vars = child(root, "ModelVariables");
  if (!vars) rd.fail(root, "no <ModelVariables>");
  static const std::map<std::string, VarType> kTypes{
      {"Float64", VarType::kFloat64}, {"Float32", VarType::kFloat32}, {"Int8", VarType::kInt8},
      {"UInt8", VarType::kUInt8},     {"Int16", VarType::kInt16},     {"UInt16", VarType::kUInt16},
      {"Int32", VarType::kInt32},     {"UInt32", VarType::kUInt32},   {"Int64", VarType::kInt64},
      {"UInt64", VarType::kUInt64},   {"Boolean", VarType::kBoolean}, {"String", VarType::kString},
      {"Binary", VarType::kBinary},   {"Clock", VarType::kClock},     {"Enumeration", VarType::kInt64}};
  std::map<std::uint32_t, std::string> by_vr;
  std::map<std::uint32_t, std::uint32_t> state_of;  // derivative's vr -> state's vr
  for (Node n : children(vars)) {
    const std::string tn = name_of(n);
    auto it = kTypes.find(tn);
    if (it == kTypes.end()) rd.fail(n, "unknown variable element <" + tn + ">");
    Variable v;
    v.name = rd.need(n, "name");
    v.vr = rd.vr(n);
    v.type = it->second;
    v.enumeration = tn == "Enumeration";
    v.causality = rd.causality(n);
    v.variability =
        attr(n, "variability")
            .value_or(v.type == VarType::kFloat64 || v.type == VarType::kFloat32 ? "continuous" : "discrete");
    v.description = attr(n, "description").value_or("");
    v.line = static_cast<int>(xmlGetLineNo(n));
    if (!children(n, "Dimension").empty())
      rd.fail(n, "variable '" + v.name + "' is an array (<Dimension>): arrays are not supported");
    if (v.type == VarType::kString || v.type == VarType::kBinary) {
      auto starts = children(n, "Start");
      if (!starts.empty()) v.start = attr(starts.front(), "value");
      if (!v.start) v.start = attr(n, "start");
    } else {
      v.start = attr(n, "start");
    }
    read_range(n, v);
    enum_range(enums, n, v);
    v.unit = attr(n, "unit").value_or("");
    if (v.unit.empty())
      if (auto dt = attr(n, "declaredType"); dt && units.count(*dt)) v.unit = units.at(*dt);
    if (auto der = attr(n, "derivative"))
      state_of[v.vr] = static_cast<std::uint32_t>(std::strtoul(der->c_str(), nullptr, 10));
    by_vr[v.vr] = v.name;
    d.variables.push_back(std::move(v));
  }
  if (Node ms = child(root, "ModelStructure")) {
    for (Node u : children(ms, "ContinuousStateDerivative")) {
      const std::uint32_t r = rd.vr(u);
      auto s = state_of.find(r);
      d.state_names.push_back(s != state_of.end() && by_vr.count(s->second)
                                  ? by_vr.at(s->second)
                                  : "state " + std::to_string(d.state_names.size()));
    }
    d.event_indicators = children(ms, "EventIndicator").size();
  }
  d.token = rd.need(root, "instantiationToken");
}

}  // namespace

Description parse_description(const std::string& xml, const std::string& where) {
  const Reader rd(where);
  std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)> doc(
      xmlReadMemory(xml.data(), static_cast<int>(xml.size()), where.c_str(), nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      xmlFreeDoc);
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    throw std::runtime_error(where + ":" + std::to_string(e ? e->line : 0) + ": not well-formed XML" +
                             (e && e->message ? std::string(": ") + e->message : std::string()));
  }
  Node root = xmlDocGetRootElement(doc.get());
  if (!root || name_of(root) != "fmiModelDescription")
    rd.fail(root, "the root element is not <fmiModelDescription>");
  Description d;
  d.fmi_version = rd.need(root, "fmiVersion");
  if (d.fmi_version == "2.0") {
    d.fmi_major = 2;
  } else if (d.fmi_version.rfind("3.", 0) == 0) {
    d.fmi_major = 3;
  } else {
    rd.fail(root, "fmiVersion=\"" + d.fmi_version + "\": vmsim imports FMI 2.0 and 3.0");
  }
  d.model_name = rd.need(root, "modelName");
  d.generation_tool = attr(root, "generationTool").value_or("");
  d.description = attr(root, "description").value_or("");
  if (Node cs = child(root, "CoSimulation")) {
    d.cs_identifier = rd.need(cs, "modelIdentifier");
    d.cs_needs_execution_tool = rd.flag(cs, "needsExecutionTool");
    d.cs_variable_step = rd.flag(cs, "canHandleVariableCommunicationStepSize");
  }
  if (Node me = child(root, "ModelExchange")) {
    d.me_identifier = rd.need(me, "modelIdentifier");
    d.me_needs_execution_tool = rd.flag(me, "needsExecutionTool");
  }
  if (d.cs_identifier.empty() && d.me_identifier.empty())
    rd.fail(root, "neither <CoSimulation> nor <ModelExchange>: no interface vmsim can run");
  if (Node de = child(root, "DefaultExperiment"))
    if (auto s = attr(de, "stepSize")) d.default_step_s = std::strtod(s->c_str(), nullptr);
  if (d.fmi_major == 2) {
    read_fmi2(rd, root, d);
  } else {
    read_fmi3(rd, root, d);
  }
  std::map<std::string, int> seen;
  for (const auto& v : d.variables) {
    auto [it, fresh] = seen.emplace(v.name, v.line);
    if (!fresh)
      throw std::runtime_error(where + ":" + std::to_string(v.line) + ": variable '" + v.name +
                               "' is declared twice (first on line " + std::to_string(it->second) + ")");
  }
  return d;
}

}  // namespace vmsim::fmi
