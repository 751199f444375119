#include "runtime/ert/ert_config.h"
#include "runtime/core/rates.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace vmsim::ert {
namespace fs = std::filesystem;

namespace {

struct TypeEntry {
  const char* name;
  FieldType type;
  std::size_t size;
};
constexpr TypeEntry kTypes[] = {
    {"double", FieldType::kDouble, 8}, {"single", FieldType::kSingle, 4}, {"int8", FieldType::kInt8, 1},
    {"uint8", FieldType::kUint8, 1},   {"int16", FieldType::kInt16, 2},   {"uint16", FieldType::kUint16, 2},
    {"int32", FieldType::kInt32, 4},   {"uint32", FieldType::kUint32, 4}, {"boolean", FieldType::kBoolean, 1},
};

bool valid_c_name(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

bool valid_signal_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  }
  return true;
}

std::string c_name(const ConfigNode& n, const char* what) {
  const std::string s = n.as_string();
  if (!valid_c_name(s)) n.fail(std::string("'") + s + "' is not a C identifier (" + what + ")");
  return s;
}

// Fields in declaration order; offsets with natural alignment (each scalar aligned to its size),
// the struct padded to its largest member: the layout C compilers use on every vmsim target.
StructLayout read_struct(const ConfigNode& node, std::set<std::string>& signals, bool outputs) {
  StructLayout s;
  if (auto sym = node.get("symbol")) s.symbol = c_name(*sym, "a global of the library, e.g. rtU");
  if (auto sz = node.get("size_symbol")) s.size_symbol = c_name(*sz, "a const size_t of the library");
  std::size_t offset = 0, align = 1;
  std::set<std::string> names;
  for (const auto& f : node.at("fields").items()) {
    Field fld;
    fld.name = c_name(f.at("name"), "the struct's field name");
    if (!names.insert(fld.name).second) f.at("name").fail("a second field named '" + fld.name + "'");
    const std::string type = f.choice("type");
    std::size_t size = 8;
    for (const auto& t : kTypes) {
      if (type == t.name) {
        fld.type = t.type;
        size = t.size;
      }
    }
    fld.signal = f.string("signal", fld.name);
    if (!valid_signal_name(fld.signal))
      f.at("signal").fail("signal name '" + fld.signal + "': use letters, digits, '_' and '.'");
    if (!signals.insert(fld.signal).second) f.fail("a second port with the signal name '" + fld.signal + "'");
    fld.unit = f.string("unit");
    fld.description = f.string("description");
    if (outputs && f.choice("timing") == "step_end") fld.timing = Timing::kStepEnd;
    offset = (offset + size - 1) / size * size;
    fld.offset = offset;
    offset += size;
    if (size > align) align = size;
    s.fields.push_back(std::move(fld));
  }
  s.size = (offset + align - 1) / align * align;
  return s;
}

class EntryReader {
 public:
  EntryReader(const StructLayout& in, const StructLayout& out) : in_(in), out_(out) {}

  EntryPoint read(const ConfigNode& n) const {
    EntryPoint e;
    e.where = n.where();
    if (n.is_scalar()) {
      e.symbol = c_name(n, "a function of the library");
      return e;
    }
    e.symbol = c_name(n.at("symbol"), "a function of the library");
    if (auto a = n.get("args")) {
      if (!a->is_sequence()) a->fail("args: a list, e.g. [instance, inputs, outputs]");
      for (const auto& item : a->items()) e.args.push_back(arg(item));
    }
    if (auto r = n.get("returns")) {
      const std::string v = r->as_string();
      if (v == "instance") {
        e.returns.kind = Return::Kind::kInstance;
      } else if (v.rfind("out.", 0) == 0) {
        e.returns.kind = Return::Kind::kOutField;
        e.returns.field = field(*r, out_, v.substr(4), "outputs");
      } else {
        r->fail("returns: 'instance' (the RT_MODEL pointer) or 'out.FIELD' (an output), got '" + v + "'");
      }
    }
    return e;
  }

 private:
  Arg arg(const ConfigNode& n) const {
    const std::string v = n.as_string();
    Arg a;
    if (v == "instance") {
      a.kind = Arg::Kind::kInstance;
    } else if (v == "inputs") {
      a.kind = Arg::Kind::kInputs;
    } else if (v == "outputs") {
      a.kind = Arg::Kind::kOutputs;
    } else if (v == "tid") {
      a.kind = Arg::Kind::kTid;
    } else if (v.rfind("in.", 0) == 0) {
      a.kind = Arg::Kind::kInValue;
      a.field = field(n, in_, v.substr(3), "inputs");
    } else if (v.rfind("&in.", 0) == 0) {
      a.kind = Arg::Kind::kInPointer;
      a.field = field(n, in_, v.substr(4), "inputs");
    } else if (v.rfind("out.", 0) == 0) {
      a.kind = Arg::Kind::kOutPointer;
      a.field = field(n, out_, v.substr(4), "outputs");
    } else {
      n.fail("unknown argument '" + v +
             "' (instance, inputs, outputs, tid, in.FIELD by value, &in.FIELD or out.FIELD by pointer)");
    }
    return a;
  }

  static int field(const ConfigNode& n, const StructLayout& s, const std::string& name, const char* which) {
    const int i = s.find(name);
    if (i < 0) {
      std::string known;
      for (const auto& f : s.fields) known += (known.empty() ? "" : ", ") + f.name;
      n.fail("no field '" + name + "' under " + which + ".fields (" + (known.empty() ? "none" : known) + ")");
    }
    return i;
  }

  const StructLayout& in_;
  const StructLayout& out_;
};

}  // namespace

std::size_t type_size(FieldType t) noexcept {
  for (const auto& e : kTypes) {
    if (e.type == t) return e.size;
  }
  return 8;
}

const char* type_name(FieldType t) noexcept {
  for (const auto& e : kTypes) {
    if (e.type == t) return e.name;
  }
  return "?";
}

int StructLayout::find(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name || fields[i].signal == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

Schema entry_point_form() {
  Schema e("an entry point with arguments");
  e.key("symbol").string().required().doc("the C function");
  e.key("args")
      .custom("a list of: instance, inputs, outputs, tid, in.FIELD, &in.FIELD, out.FIELD")
      .doc("its arguments in order, each passed as C passes it (table below); default none");
  e.key("returns").string().doc("out.FIELD: the return value goes to that output; instance: create only");
  return e;
}

constexpr const char* kEntryForms = "a function name (void f(void)), or {symbol, args, returns}";

Schema struct_schema(bool outputs) {
  Schema f(outputs ? "one output field" : "one input field");
  f.key("name").string().required().doc("the C field name, in declaration order");
  f.key("type")
      .choice({"double", "single", "int8", "uint8", "int16", "uint16", "int32", "uint32", "boolean"})
      .def("double")
      .doc("its C type: real_T, real32_T, int8_T ... boolean_T");
  f.key("signal").string().doc(
      "the bus name (default: the field name); with a unit suffix, e.g. boom_angle_rad");
  f.key("unit").string().required().doc("its unit (\"1\" for none)");
  f.key("description").string().def("").doc("free text");
  if (outputs) {
    f.key("timing")
        .choice({"tick", "step_end"})
        .def("tick")
        .doc(
            "when the value read after the step belongs to: tick (the tick's time), or step_end (a port the "
            "combined step leaves at the solver's last stage: put on the bus one model step later)");
  }
  Schema s(outputs ? "the root outputs (ExtY)" : "the root inputs (ExtU)");
  s.key("symbol").string().doc(
      std::string("the global structure of the library (") + (outputs ? "rtY, model_Y" : "rtU, model_U") +
      " ...); absent: vmsim owns it and passes it as the argument " + (outputs ? "outputs" : "inputs"));
  s.key("size_symbol").string().doc("a const size_t of the library holding sizeof the structure, checked");
  s.key("fields").list(std::move(f)).required().doc("the fields in declaration order");
  return s;
}

}  // namespace

const Schema& ert_model_schema() {
  static const Schema schema = [] {
    Schema s("an Embedded Coder model's C interface: library, entry points, I/O fields, step (docs/ert.md)");
    s.key("name").string().required().doc(
        "the model's name: task name and writer of its signals (letters, digits, _, .)");
    s.key("description").string().def("").doc("free text");
    s.key("library").string().required().doc(
        "the model's shared library, relative to this file's folder (./libX.so or libX.so), or absolute");
    s.key("base_step_s")
        .number("s", Range::between(1e-7, 1e4))
        .required()
        .doc("the model's fixed (base) step, as generated (Solver pane, Fixed-step size)");
    s.key("solver").string().def("unknown").doc(
        "the solver compiled in (ode3, ode4, ode5, ode14x, discrete ...): shown by validate, not used");
    Schema inst("reusable code: the RT_MODEL instance");
    inst.key("create")
        .custom(kEntryForms, entry_point_form())
        .required()
        .doc("the function returning the RT_MODEL pointer (returns: instance implied)");
    inst.key("destroy")
        .custom(kEntryForms, entry_point_form())
        .doc("frees the instance after terminate (e.g. the C++ bridge's delete); argument instance implied");
    s.key("instance").map(std::move(inst)).doc("reusable code (absent: the model keeps its data in globals)");
    Schema ep("the model's entry points");
    ep.key("initialize").custom(kEntryForms, entry_point_form()).required().doc("model_initialize");
    ep.key("step")
        .custom(kEntryForms, entry_point_form())
        .doc("one rate, the combined output and update (\"Single output/update function\" on)");
    ep.key("output")
        .custom(kEntryForms, entry_point_form())
        .doc("one rate, with update: \"Single output/update function\" off");
    ep.key("update").custom(kEntryForms, entry_point_form()).doc("with output");
    Schema rate("one rate of a multitasking model");
    rate.key("period_s")
        .number("s", Range::between(1e-7, 1e6))
        .required()
        .doc("its period, a whole multiple of base_step_s");
    rate.key("step")
        .custom(kEntryForms, entry_point_form())
        .required()
        .doc("its step: model_stepN, or model_step with args [tid]");
    ep.key("rates")
        .list(std::move(rate))
        .doc("multi-rate: one step per rate, fastest first; the first period is base_step_s");
    ep.key("terminate").custom(kEntryForms, entry_point_form()).doc("model_terminate (optional)");
    s.key("entry_points")
        .map(std::move(ep))
        .required()
        .doc("initialize, then exactly one of step, output + update, or rates; terminate");
    s.key("inputs").map(struct_schema(false)).doc("the root inputs");
    s.key("outputs").map(struct_schema(true)).doc("the root outputs");
    return s;
  }();
  return schema;
}

namespace {
Config read_config(const ConfigNode& parsed, const std::string& path);
}  // namespace

Config load_config(const std::string& path) { return read_config(ConfigNode::parse_file(path), path); }

Config parse_config(const std::string& yaml_text, const std::string& path) {
  return read_config(ConfigNode::parse_string(yaml_text, path), path);
}

namespace {

Config read_config(const ConfigNode& parsed, const std::string& path) {
  if (!parsed.is_map())
    parsed.fail("an ERT model config is a map (name, library, base_step_s, entry_points ...)");
  const ConfigNode root = parsed.bind(ert_model_schema());
  Config c;
  c.file = path;
  c.name = root.string("name");
  if (!valid_signal_name(c.name)) root.at("name").fail("a model name uses letters, digits, '_' and '.'");
  c.description = root.string("description");
  fs::path lib = root.string("library");
  c.library_where = root.at("library").where();
  // Absolute: "./libX.so" normalised would be "libX.so", which dlopen() looks for on the system's
  // library path instead of in this folder.
  if (lib.is_relative()) lib = fs::absolute(fs::path(path).parent_path() / lib);
  c.library = lib.lexically_normal().string();
  c.solver = root.string("solver");
  c.base_step_s = root.number("base_step_s");

  std::set<std::string> signals;
  if (auto in = root.get("inputs")) c.inputs = read_struct(*in, signals, false);
  if (auto out = root.get("outputs")) c.outputs = read_struct(*out, signals, true);

  const EntryReader reader(c.inputs, c.outputs);
  const ConfigNode ep = root.at("entry_points");
  if (auto inst = root.get("instance")) {
    c.create = reader.read(inst->at("create"));
    if (c.create.returns.kind == Return::Kind::kVoid) c.create.returns.kind = Return::Kind::kInstance;
    if (c.create.returns.kind != Return::Kind::kInstance)
      inst->at("create").fail("the create function returns the instance (RT_MODEL pointer)");
    if (auto d = inst->get("destroy")) {
      c.destroy = reader.read(*d);
      if (c.destroy.args.empty()) c.destroy.args.push_back({Arg::Kind::kInstance, -1});
    }
  }
  c.initialize = reader.read(ep.at("initialize"));
  if (auto t = ep.get("terminate")) c.terminate = reader.read(*t);
  const bool has_step = ep.has("step"), has_rates = ep.has("rates");
  const bool has_split = ep.has("output") || ep.has("update");
  if (int(has_step) + int(has_rates) + int(has_split) != 1) {
    ep.fail(
        "name the step as exactly one of: step (one rate), output + update (\"Single output/update "
        "function\" off), or rates (one step function per rate)");
  }
  if (has_split) {
    c.output = reader.read(ep.at("output"));
    c.update = reader.read(ep.at("update"));
    c.rates.push_back({c.base_step_s, {}, 1});
  } else if (has_step) {
    c.rates.push_back({c.base_step_s, reader.read(ep.at("step")), 1});
  } else {
    const ConfigNode rn = ep.at("rates");
    for (const auto& r : rn.items()) {
      Rate rate;
      const ConfigNode pn = r.at("period_s");
      rate.period_s = r.number("period_s");
      const long n = whole_ratio(rate.period_s, c.base_step_s);
      if (n == 0) {
        std::ostringstream os;
        os << "a rate's period must be a whole multiple of base_step_s (" << c.base_step_s << " s)";
        pn.fail(os.str());
      }
      rate.ratio = static_cast<int>(n);
      if (c.rates.empty() && rate.ratio != 1)
        pn.fail("the first rate is the base rate: its period is base_step_s");
      if (!c.rates.empty() && rate.ratio <= c.rates.back().ratio)
        pn.fail("list the rates fastest first, each slower than the one before");
      rate.step = reader.read(r.at("step"));
      c.rates.push_back(std::move(rate));
    }
    if (c.rates.empty()) rn.fail("list at least the base rate");
  }
  // An instance argument needs something that provides it.
  auto check_instance = [&](const EntryPoint& e) {
    for (const auto& a : e.args) {
      if (a.kind == Arg::Kind::kInstance && !c.create.present())
        throw ConfigError(
            e.where + ": argument 'instance' needs instance.create (the function returning the RT_MODEL)");
    }
  };
  for (const auto* e : {&c.initialize, &c.output, &c.update, &c.terminate, &c.destroy}) check_instance(*e);
  for (const auto& r : c.rates) check_instance(r.step);
  bool step_end = false;
  for (const auto& f : c.outputs.fields) step_end = step_end || f.timing == Timing::kStepEnd;
  if (step_end && !has_step && !has_rates) {
    throw ConfigError(root.at("outputs").where() +
                      ": timing: step_end is for the combined step (entry_points.step); with output + "
                      "update the outputs are read between the two, at the tick's time");
  }
  return c;
}

}  // namespace

}  // namespace vmsim::ert
