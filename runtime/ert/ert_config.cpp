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
StructLayout read_struct(const ConfigNode& node, std::set<std::string>& signals) {
  StructLayout s;
  if (auto sym = node.get("symbol")) s.symbol = c_name(*sym, "a global of the library, e.g. rtU");
  if (auto sz = node.get("size_symbol")) s.size_symbol = c_name(*sz, "a const size_t of the library");
  const ConfigNode fields = node.at("fields");
  std::size_t offset = 0, align = 1;
  std::set<std::string> names;
  for (const auto& f : fields.items()) {
    Field fld;
    fld.name = c_name(f.at("name"), "the struct's field name");
    if (!names.insert(fld.name).second) f.at("name").fail("a second field named '" + fld.name + "'");
    std::string type = f.choice(
        "type", {"double", "single", "int8", "uint8", "int16", "uint16", "int32", "uint32", "boolean"},
        "double");
    std::size_t size = 8;
    for (const auto& t : kTypes) {
      if (type == t.name) {
        fld.type = t.type;
        size = t.size;
      }
    }
    fld.signal = f.string("signal", fld.name);
    if (!valid_signal_name(fld.signal))
      f.fail("signal name '" + fld.signal + "': use letters, digits, '_' and '.'");
    if (!signals.insert(fld.signal).second) f.fail("a second port with the signal name '" + fld.signal + "'");
    fld.unit = f.string("unit");
    fld.description = f.string("description", "");
    f.done();
    offset = (offset + size - 1) / size * size;
    fld.offset = offset;
    offset += size;
    if (size > align) align = size;
    s.fields.push_back(std::move(fld));
  }
  s.size = (offset + align - 1) / align * align;
  node.done();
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
    n.done();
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

Config load_config(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  if (!root.is_map())
    root.fail("an ERT model config is a map (name, library, base_step_s, entry_points ...)");
  Config c;
  c.file = path;
  c.name = root.string("name");
  if (!valid_signal_name(c.name)) root.at("name").fail("a model name uses letters, digits, '_' and '.'");
  c.description = root.string("description", "");
  fs::path lib = root.string("library");
  if (lib.is_relative()) lib = fs::path(path).parent_path() / lib;
  c.library = lib.lexically_normal().string();
  c.solver = root.string("solver", "unknown");
  c.base_step_s = root.number("base_step_s", 1e-7, 1e4, "s");

  std::set<std::string> signals;
  if (auto in = root.get("inputs")) c.inputs = read_struct(*in, signals);
  if (auto out = root.get("outputs")) c.outputs = read_struct(*out, signals);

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
    inst->done();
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
      rate.period_s = pn.as_number(1e-7, 1e6, "s");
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
      r.done();
      c.rates.push_back(std::move(rate));
    }
    if (c.rates.empty()) rn.fail("list at least the base rate");
  }
  ep.done();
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
  root.done();
  return c;
}

}  // namespace vmsim::ert
