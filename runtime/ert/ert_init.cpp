#include "runtime/ert/ert_init.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "runtime/core/rates.h"
#include "runtime/ert/c_decls.h"
#include "runtime/ert/ert_config.h"
#include "runtime/ert/ert_model.h"
#include "runtime/ert/ert_task.h"

extern char** environ;

namespace vmsim::ert {
namespace fs = std::filesystem;

std::string default_compat_dir() { return VMSIM_ERT_COMPAT_DIR; }

namespace {

// ---------------------------------------------------------------- files and commands

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw InitRefusal("cannot read " + p.string());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) throw InitBuildError("cannot write " + p.string());
}

// Comments replaced by blanks (line breaks kept), strings and characters left alone.
std::string strip_comments(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"' || s[i] == '\'') {
      const char q = s[i];
      for (++i; i < s.size() && s[i] != q && s[i] != '\n'; ++i) {
        if (s[i] == '\\') ++i;
      }
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t e = s.find("*/", i + 2);
      const std::size_t end = e == std::string::npos ? s.size() : e + 2;
      for (std::size_t k = i; k < end; ++k) {
        if (out[k] != '\n') out[k] = ' ';
      }
      i = end - 1;
    } else if (s.compare(i, 2, "//") == 0) {
      for (; i < s.size() && s[i] != '\n'; ++i) out[i] = ' ';
    }
  }
  return out;
}

std::string quote(const std::string& a) {
  if (!a.empty() &&
      a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
          std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string command_text(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + quote(a);
  return s;
}

struct Ran {
  int status = -1;
  std::string out, err;
};

// Runs argv (PATH searched) with stdout and stderr captured.
Ran run_command(const std::vector<std::string>& argv) {
  Ran r;
  char out_name[] = "/tmp/vmsim_ert_init_out_XXXXXX";
  char err_name[] = "/tmp/vmsim_ert_init_err_XXXXXX";
  const int out_fd = mkstemp(out_name), err_fd = mkstemp(err_name);
  if (out_fd < 0 || err_fd < 0) throw InitBuildError("cannot create a temporary file in /tmp");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out_fd, 1);
  posix_spawn_file_actions_adddup2(&fa, err_fd, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out_fd);
  close(err_fd);
  if (rc == 0) {
    int st = 0;
    if (waitpid(pid, &st, 0) == pid) r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.out = read_text(out_name);
    r.err = read_text(err_name);
  }
  unlink(out_name);
  unlink(err_name);
  if (rc != 0)
    throw InitBuildError("cannot run " + argv[0] + ": " + std::strerror(rc) + " (set $CC or --cc)");
  return r;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> w;
  std::istringstream is(s);
  for (std::string x; is >> x;) w.push_back(x);
  return w;
}

// defines.txt: NAME or NAME=VALUE, one per line or separated by blanks, with or without -D.
std::vector<std::string> read_defines(const fs::path& p) {
  std::vector<std::string> d;
  std::istringstream is(read_text(p));
  for (std::string line; std::getline(is, line);) {
    for (std::string w : words(line)) {
      if (w[0] == '#') break;
      if (w.rfind("-D", 0) == 0) w = w.substr(2);
      if (!w.empty()) d.push_back(w);
    }
  }
  return d;
}

std::string define_value(const std::vector<std::string>& defines, const std::string& name) {
  for (const auto& d : defines) {
    if (d.rfind(name + "=", 0) == 0) return d.substr(name.size() + 1);
  }
  return {};
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

// A number written in C ("0.005", "5.0E-3", "((real_T)0.1)", "MSD_STEP_SIZE" with its macro).
bool c_number(std::string e, const std::map<std::string, std::string>& macros, double& v, int depth = 0) {
  static const std::regex cast(R"(\(\s*(real_T|time_T|real64_T|double|float|real32_T)\s*\))");
  e = std::regex_replace(e, cast, " ");
  std::string t;
  for (char c : e) {
    if (c != '(' && c != ')' && !std::isspace(static_cast<unsigned char>(c))) t += c;
  }
  if (t.empty()) return false;
  if (std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_') {
    auto it = macros.find(t);
    return depth < 8 && it != macros.end() && c_number(it->second, macros, v, depth + 1);
  }
  while (!t.empty() && (t.back() == 'F' || t.back() == 'f' || t.back() == 'L' || t.back() == 'l'))
    t.pop_back();
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0' && std::isfinite(v);
}

// The body of a function definition in C text (comments kept or not), or "".
std::string function_body(const std::string& text, const std::string& name) {
  const std::regex head("\\b" + name + "\\s*\\(");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), head); it != std::sregex_iterator(); ++it) {
    std::size_t i = static_cast<std::size_t>(it->position() + it->length()), depth = 1;
    for (; i < text.size() && depth > 0; ++i) {
      if (text[i] == '(') ++depth;
      if (text[i] == ')') --depth;
    }
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size() || text[i] != '{') continue;
    const std::size_t b = i;
    depth = 0;
    for (; i < text.size(); ++i) {
      if (text[i] == '{') ++depth;
      if (text[i] == '}' && --depth == 0) return text.substr(b, i + 1 - b);
    }
  }
  return {};
}

// ---------------------------------------------------------------- the model's interface

struct FieldOut {
  std::string name, type, comment;  // C name, config type, Simulink path
};

struct ArgOut {
  std::string text;  // instance, inputs, outputs, tid, in.x, &in.x, out.x
};

struct EntryOut {
  std::string symbol;
  std::vector<std::string> args;
  std::string returns;
  bool present() const { return !symbol.empty(); }
  std::string yaml() const {
    if (args.empty() && returns.empty()) return symbol;
    std::string s = "{symbol: " + symbol;
    if (!args.empty()) {
      s += ", args: [";
      for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
      s += "]";
    }
    if (!returns.empty()) s += ", returns: " + returns;
    return s + "}";
  }
};

std::string yaml_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// When the last stage of a fixed-step solver that runs the output code falls in its step.
std::string stage_time(const std::string& solver) {
  if (solver == "ode3") return "t + 0.75 h";
  if (solver == "ode2" || solver == "ode4" || solver == "ode5" || solver == "ode8") return "t + h";
  return "within the step";
}

class Reader {
 public:
  Reader(const InitOptions& o, InitResult& res) : o_(o), res_(res) {}

  void run() {
    locate();
    flags();
    analyse();
    sources();
    build();
    write_yaml();
    write_scenario();
    check();
  }

 private:
  [[noreturn]] void refuse(const std::string& why) const { throw InitRefusal(dir_.string() + ": " + why); }

  // The folder, the model's name and its files.
  void locate() {
    std::error_code ec;
    dir_ = fs::absolute(o_.dir).lexically_normal();
    if (dir_.has_filename() == false) dir_ = dir_.parent_path();
    if (!fs::is_directory(dir_, ec))
      throw InitRefusal(o_.dir + ": no such folder (give the generated folder, model_ert_rtw)");
    has_defines_txt_ = fs::exists(dir_ / "defines.txt");
    if (has_defines_txt_) defines_ = read_defines(dir_ / "defines.txt");
    for (const auto& d : o_.defines) defines_.push_back(d);
    model_ = o_.model.empty() ? define_value(defines_, "MODEL") : o_.model;
    if (model_.empty()) {
      std::vector<std::string> found, cpp;
      for (const auto& e : fs::directory_iterator(dir_)) {
        if (e.path().extension() != ".h") continue;
        const std::string stem = e.path().stem().string();
        const bool c = fs::exists(dir_ / (stem + ".c")), cxx = fs::exists(dir_ / (stem + ".cpp"));
        if (!c && !cxx) continue;
        const std::string h = read_text(e.path());
        if (h.find(stem + "_initialize") != std::string::npos || h.find("class " + stem) != std::string::npos)
          (c ? found : cpp).push_back(stem);
      }
      std::sort(found.begin(), found.end());
      if (found.empty() && !cpp.empty()) model_ = cpp.front();
      if (found.size() == 1) model_ = found.front();
      if (found.size() > 1) {
        std::string list;
        for (const auto& f : found) list += (list.empty() ? "" : ", ") + f;
        refuse("the code of several models (" + list + "): give the one to take with --model NAME");
      }
      if (model_.empty())
        refuse(
            "no Embedded Coder model here: no MODEL.h next to MODEL.c declaring MODEL_initialize (and no "
            "defines.txt naming it); give the folder model_ert_rtw the build wrote, or --model NAME");
    }
    res_.model = model_;
    header_ = dir_ / (model_ + ".h");
    source_ = dir_ / (model_ + ".c");
    if (fs::exists(dir_ / (model_ + ".cpp")) || (fs::exists(header_) && [&] {
          const std::string h = strip_comments(read_text(header_));
          return std::regex_search(h, std::regex("\\bclass\\s+\\w+"));
        }())) {
      refuse(
          "model '" + model_ +
          "' has the C++ class interface (Code interface packaging: C++ class): its methods have mangled "
          "names and its objects a size only the compiler knows, so vmsim calls them through a few lines of "
          "extern \"C\" bridge compiled into its library (docs/ert.md, \"C++ class interface\", with "
          "vmsim_ert_bridge.h), described by hand like tests/ert/fixtures/integ/model.yaml; or generate C "
          "code (Nonreusable or Reusable function), which vmsim ert init reads");
    }
    if (!fs::exists(header_) || !fs::exists(source_))
      refuse("no " + model_ + ".h and " + model_ + ".c here (the model named by " +
             (o_.model.empty() ? "defines.txt" : "--model") + ")");
  }

  void flags() {
    includes_.push_back(dir_);
    for (const auto& d : o_.include_dirs) includes_.push_back(fs::absolute(d).lexically_normal());
    const fs::path shared = (dir_.parent_path() / "slprj" / "ert" / "_sharedutils").lexically_normal();
    if (fs::is_directory(shared) &&
        std::find(includes_.begin(), includes_.end(), shared) == includes_.end()) {
      includes_.push_back(shared);
      res_.notes.push_back("shared utilities: " + shared.string());
    }
    compat_ = fs::absolute(o_.compat_dir.empty() ? default_compat_dir() : o_.compat_dir);
    if (!fs::exists(compat_ / "rtw_solver.h"))
      throw InitRefusal("vmsim's compat headers are not in " + compat_.string() + " (give --compat DIR)");
    for (const auto& d : includes_) cflags_.push_back("-I" + d.string());
    cflags_.push_back("-I" + compat_.string());
    for (const auto& d : defines_) cflags_.push_back("-D" + d);
    std::string cc = o_.cc;
    if (cc.empty() && std::getenv("CC") != nullptr) cc = std::getenv("CC");
    if (cc.empty()) cc = "cc";
    cc_ = words(cc);
    if (!defines_.empty())
      res_.notes.push_back("defines (" + std::string(has_defines_txt_ ? "defines.txt" : "") +
                           (has_defines_txt_ && !o_.defines.empty() ? " and " : "") +
                           (o_.defines.empty() ? "" : "-D") + "): " + std::to_string(defines_.size()) +
                           " -D flags");
  }

  Ran compiler(std::vector<std::string> args) const {
    std::vector<std::string> argv = cc_;
    argv.insert(argv.end(), args.begin(), args.end());
    return run_command(argv);
  }

  bool own_file(const std::string& f) const { return fs::path(f).lexically_normal().parent_path() == dir_; }

  c::Resolved resolve(const c::Type& t) const { return c::resolve(prog_, t); }

  bool is_rtmodel(const c::Type& t) const {
    if (t.pointers != 1 || t.spec.empty()) return false;
    const std::string& n = t.spec.size() == 2 ? t.spec[1] : t.spec[0];
    return n.rfind("RT_MODEL", 0) == 0 || n.rfind("tag_RTM", 0) == 0;
  }

  // ExtU / ExtY and the like: the root I/O structure types of this model.
  std::string io_type(const c::Type& t) const {
    if (t.spec.size() != 1) return {};
    const std::string& n = t.spec[0];
    if (n == "ExtU" || n == "ExtU_" + model_ + "_T") return "ExtU";
    if (n == "ExtY" || n == "ExtY_" + model_ + "_T") return "ExtY";
    return {};
  }

  std::string port_name(std::string n) const {
    for (const std::string& p :
         {std::string("arg_"), model_ + "_U_", model_ + "_Y_", std::string("rtU_"), std::string("rtY_")}) {
      if (n.rfind(p, 0) == 0 && n.size() > p.size()) return n.substr(p.size());
    }
    return n;
  }

  // A scalar config type of a field or argument, or a refusal naming it.
  std::string scalar(const c::Type& t, const std::string& what) const {
    const c::Resolved r = resolve(t);
    const bool complex = !r.names.empty() && r.names.front().rfind("creal", 0) == 0;
    if (r.kind == c::Resolved::Kind::kStruct && complex)
      refuse(what + " is complex (" + r.names.front() +
             "): vmsim takes real scalar ports (docs/ert.md, \"Limits\"); split it into its real and "
             "imaginary parts in the model (Complex to Real-Imag)");
    if (r.kind == c::Resolved::Kind::kStruct)
      refuse(what +
             " is a structure (a bus port): vmsim takes scalar ports (docs/ert.md, \"Limits\"); make "
             "the bus' elements root ports of their own");
    if (r.kind != c::Resolved::Kind::kScalar) refuse(what + " is " + (r.why.empty() ? "a pointer" : r.why));
    static const std::set<std::string> ok = {"double", "single", "int8",   "uint8",  "int16",
                                             "uint16", "int32",  "uint32", "boolean"};
    if (ok.count(r.scalar) == 0u) {
      std::string type = t.text();
      refuse(what + " is of type " + type + " (" + r.scalar +
             "): vmsim's ports are double, single, 8-, 16- and 32-bit integers and boolean; convert it in "
             "the model");
    }
    return r.scalar;
  }

  // The fields of ExtU or ExtY, arrays as NAME_0, NAME_1 ...
  std::vector<FieldOut> struct_fields(const std::string& type_name, const char* what) {
    const auto td = prog_.typedefs.find(type_name);
    const c::Resolved r = resolve(td->second);
    if (r.kind != c::Resolved::Kind::kStruct) refuse(type_name + " is no structure");
    const c::Struct& st = prog_.structs[static_cast<std::size_t>(r.body)];
    if (st.is_union) refuse(type_name + " is a union");
    // the Simulink path of each field, from its comment in MODEL.h
    std::map<std::string, std::string> paths;
    const std::string raw = read_text(header_);
    const std::regex end("\\}\\s*" + type_name + "\\s*;");
    std::smatch em;
    if (std::regex_search(raw, em, end)) {
      const std::size_t stop = static_cast<std::size_t>(em.position());
      const std::size_t start = raw.rfind('{', stop);
      const std::string region = raw.substr(start == std::string::npos ? 0 : start, stop - start);
      const std::regex line(R"((\w+)\s*(?:\[[^\]]*\])*\s*;\s*/\*\s*('[^']*'))");
      for (auto it = std::sregex_iterator(region.begin(), region.end(), line); it != std::sregex_iterator();
           ++it)
        paths[(*it)[1]] = (*it)[2];
    }
    std::vector<FieldOut> out;
    for (const auto& mem : st.members) {
      const std::string what_f = std::string(what) + " field '" + mem.name + "' of " + type_name;
      if (mem.bitfield) refuse(what_f + " is a bit field");
      c::Type elem = mem.type;
      elem.dims.clear();
      const std::string type = scalar(elem, what_f);
      std::vector<long> dims = mem.type.dims;
      const c::Resolved r2 = resolve(mem.type);
      dims = r2.dims;
      long n = 1;
      for (long d : dims) {
        if (d <= 0) refuse(what_f + " is an array of a size init cannot read");
        n *= d;
      }
      if (dims.empty()) {
        out.push_back({mem.name, type, paths[mem.name]});
      } else {
        for (long k = 0; k < n; ++k)
          out.push_back(
              {mem.name + "_" + std::to_string(k), type, paths[mem.name] + " [" + std::to_string(k) + "]"});
        res_.checks.push_back(what_f + " is a vector of " + std::to_string(n) + ": listed as " + mem.name +
                              "_0 .. " + mem.name + "_" + std::to_string(n - 1) +
                              " (contiguous, so the layout matches)");
      }
    }
    return out;
  }

  // The arguments of an entry point as the config spells them; fields of by-value and pointer
  // arguments are added to the owned inputs and outputs.
  EntryOut entry(const c::Function& f, bool is_step) {
    EntryOut e;
    e.symbol = f.name;
    if (f.variadic) refuse(f.name + "() takes a variable argument list");
    for (const auto& p : f.params) {
      const std::string what = "argument '" + p.name + "' of " + f.name + "()";
      if (is_rtmodel(p.type)) {
        e.args.push_back("instance");
        continue;
      }
      c::Type pointee = p.type;
      if (p.type.pointers == 1) {
        pointee.pointers = 0;
        const std::string io = io_type(pointee);
        if (io == "ExtU" || io == "ExtY") {
          e.args.push_back(io == "ExtU" ? "inputs" : "outputs");
          (io == "ExtU" ? in_by_arg_ : out_by_arg_) = true;
          if (io == "ExtY" && is_step) y_param_ = p.name;
          continue;
        }
      }
      if (!p.type.dims.empty() || p.type.pointers > 1) refuse(what + " is an array or a pointer to pointers");
      if (p.type.pointers == 0 && is_step && (p.name == "tid" || p.name == "tid_arg")) {
        e.args.push_back("tid");
        continue;
      }
      const std::string type = scalar(pointee, what);
      const std::string port = port_name(p.name);
      if (p.type.pointers == 0) {
        add_arg_field(in_args_, port, type, what);
        e.args.push_back("in." + port);
      } else if (p.type.pointee_const) {
        add_arg_field(in_args_, port, type, what);
        e.args.push_back("&in." + port);
      } else {
        add_arg_field(out_args_, port, type, what);
        e.args.push_back("out." + port);
      }
      custom_args_ = true;
    }
    const c::Resolved r = resolve(f.ret);
    if (!(r.kind == c::Resolved::Kind::kScalar && r.scalar == "void")) {
      const std::string type = scalar(f.ret, "the return value of " + f.name + "()");
      // the outport it is: the last "Outport: '<Root>/NAME'" comment before the function's return
      std::string port = f.name + "_return";
      const std::string body = function_body(raw_c_, f.name);
      const std::size_t ret = body.rfind("return");
      const std::regex outport(R"(Outport: '<Root>/([A-Za-z_]\w*)')");
      std::string before = body.substr(0, ret == std::string::npos ? body.size() : ret);
      bool named = false;
      for (auto it = std::sregex_iterator(before.begin(), before.end(), outport);
           it != std::sregex_iterator(); ++it) {
        port = (*it)[1];
        named = true;
      }
      add_arg_field(out_args_, port, type, "the return value of " + f.name + "()");
      e.returns = "out." + port;
      custom_args_ = true;
      res_.checks.push_back("the return value of " + f.name + "() is the output '" + port + "'" +
                            (named ? " (from its Outport comment)" : ": name it as its outport"));
    }
    return e;
  }

  void add_arg_field(std::vector<FieldOut>& v, const std::string& name, const std::string& type,
                     const std::string& what) {
    for (const auto& f : v) {
      if (f.name == name) {
        if (f.type != type) refuse(what + ": '" + name + "' appears twice with different types");
        return;
      }
    }
    v.push_back({name, type, ""});
  }

  const c::Function* fn(const std::string& name) const {
    auto it = prog_.functions.find(name);
    if (it == prog_.functions.end() || fs::path(it->second.file).filename() != header_.filename())
      return nullptr;
    return &it->second;
  }

  void analyse() {
    // the model's declarations, from the preprocessed source
    std::vector<std::string> args = cflags_;
    args.insert(args.end(), {"-E", source_.string()});
    const Ran pre = compiler(args);
    if (pre.status != 0)
      throw InitBuildError(
          "the preprocessor fails on " + source_.string() + " (" + command_text(cc_) + " -E ...):\n" +
          pre.err +
          "A header from MATLAB (simstruc.h ...) or the shared utilities folder: add its folder "
          "with --include DIR; a -D flag: --define NAME[=VALUE].");
    prog_ = c::parse(pre.out, [this](const std::string& f) { return own_file(f); });
    args = cflags_;
    args.insert(args.end(), {"-dM", "-E", source_.string()});
    const Ran mac = compiler(args);
    std::istringstream ms(mac.out);
    for (std::string line; std::getline(ms, line);) {
      if (line.rfind("#define ", 0) != 0) continue;
      const std::string rest = line.substr(8);
      const std::size_t sp = rest.find(' ');
      if (sp == std::string::npos || rest.find('(') < sp) continue;
      macros_[rest.substr(0, sp)] = rest.substr(sp + 1);
    }
    raw_c_ = read_text(source_);
    code_c_ = strip_comments(raw_c_);

    // entry points
    const c::Function* init = fn(model_ + "_initialize");
    if (init == nullptr)
      refuse(model_ + ".h declares no " + model_ +
             "_initialize(): a customized initialize function is not "
             "read; name it " +
             model_ + "_initialize or write the YAML by hand");
    initialize_ = entry(*init, false);
    if (const c::Function* t = fn(model_ + "_terminate")) terminate_ = entry(*t, false);
    const bool reusable =
        std::find(initialize_.args.begin(), initialize_.args.end(), "instance") != initialize_.args.end();
    if (const c::Function* cr = fn(model_)) {
      if (cr->params.empty() && is_rtmodel(cr->ret)) create_ = cr->name;
    }
    if (reusable && create_.empty())
      refuse(
          "reusable code without a function that allocates the model (RT_MODEL): the caller would have to "
          "allocate it and its data, whose sizes only the model's headers know; turn on \"Use dynamic "
          "memory allocation for model initialization\" (then " +
          model_ +
          "() allocates it), or write a "
          "create function and describe it by hand (instance.create)");
    std::vector<const c::Function*> rate_steps;
    for (int k = 0;; ++k) {
      const c::Function* s = fn(model_ + "_step" + std::to_string(k));
      if (s == nullptr) break;
      rate_steps.push_back(s);
    }
    const c::Function* step = fn(model_ + "_step");
    const c::Function* output = fn(model_ + "_output");
    const c::Function* update = fn(model_ + "_update");
    bool step_tid = false;
    if (step != nullptr) {
      for (const auto& p : step->params)
        step_tid = step_tid || (p.type.pointers == 0 && (p.name == "tid" || p.name == "tid_arg"));
    }
    if (rate_steps.size() >= 2) {
      for (const auto* s : rate_steps) steps_.push_back(entry(*s, true));
      shape_ = "multitasking, one " + model_ + "_stepN() per rate";
    } else if (step != nullptr && step_tid) {
      shape_ = "multitasking, " + model_ + "_step(tid) for every rate";
      const EntryOut e = entry(*step, true);
      steps_.push_back(e);  // repeated per rate below
      tid_step_ = true;
    } else if (output != nullptr && update != nullptr) {
      output_ = entry(*output, true);
      update_ = entry(*update, true);
      shape_ = "single rate, " + model_ + "_output() and " + model_ +
               "_update() (\"Single output/update function\" off)";
      if (step != nullptr)
        res_.notes.push_back(model_ +
                             "_step() exists too: the split form is taken (outputs of the major step)");
    } else if (step != nullptr) {
      steps_.push_back(entry(*step, true));
      shape_ = "single rate, the combined " + model_ + "_step() (\"Single output/update function\" on)";
      combined_ = true;
    } else {
      // a customized step (Function prototype control): the one other function of MODEL.h
      std::vector<const c::Function*> others;
      static const std::set<std::string> known = {"_initialize", "_terminate", "_derivatives", "_output",
                                                  "_update"};
      for (const auto& [name, f] : prog_.functions) {
        if (fs::path(f.file).filename() != header_.filename() || !f.defined || name == model_) continue;
        bool k = false;
        for (const auto& suffix : known) k = k || name == model_ + suffix;
        if (!k) others.push_back(&f);
      }
      if (others.size() != 1) {
        std::string list;
        for (const auto* f : others) list += (list.empty() ? "" : ", ") + f->name + "()";
        refuse(others.empty() ? "no step function in " + model_ + ".h (" + model_ + "_step, " + model_ +
                                    "_stepN, " + model_ + "_output/_update, or a customized one)"
                              : "several functions could be the customized step (" + list +
                                    "): write the YAML by hand (docs/ert.md, \"Config reference\")");
      }
      steps_.push_back(entry(*others.front(), true));
      shape_ = "single rate, the customized step " + others.front()->name + "() (Function prototype control)";
      combined_ = true;
    }
    if (custom_args_) {
      res_.checks.push_back(
          "the arguments of the entry points: by-value and const pointer arguments are taken "
          "as inputs, other pointers as outputs; compare with Configure Model Functions");
    }

    // root I/O
    std::string u_type, y_type;
    for (const auto& entry : prog_.typedefs) {
      c::Type named;
      named.spec = {entry.first};
      if (io_type(named) == "ExtU") u_type = entry.first;
      if (io_type(named) == "ExtY") y_type = entry.first;
    }
    for (const auto& [name, g] : prog_.globals) {
      if (!g.is_extern || fs::path(g.file).filename() != header_.filename() || g.type.pointers != 0) continue;
      const std::string io = io_type(g.type);
      if (io == "ExtU") u_symbol_ = name;
      if (io == "ExtY") y_symbol_ = name;
    }
    if (!u_type.empty() && (!u_symbol_.empty() || in_by_arg_)) inputs_ = struct_fields(u_type, "input");
    if (!y_type.empty() && (!y_symbol_.empty() || out_by_arg_)) outputs_ = struct_fields(y_type, "output");
    if ((!u_type.empty() && u_symbol_.empty() && !in_by_arg_) ||
        (!y_type.empty() && y_symbol_.empty() && !out_by_arg_))
      refuse("the root I/O structures (" + (u_type.empty() ? y_type : u_type) +
             ") are neither globals nor arguments of the entry points: with reusable code choose \"Pass "
             "root-level I/O as: Structure reference\" (or Individual arguments)");
    if (!inputs_.empty() && !in_args_.empty()) refuse("inputs both in " + u_type + " and as arguments");
    if (!outputs_.empty() && !out_args_.empty()) refuse("outputs both in " + y_type + " and as arguments");
    if (inputs_.empty()) inputs_ = in_args_;
    if (outputs_.empty()) outputs_ = out_args_;
    std::set<std::string> names;
    for (const auto& f : inputs_) names.insert(f.name);
    for (const auto& f : outputs_) {
      if (names.count(f.name) != 0u)
        refuse("'" + f.name +
               "' is an input and an output: give one of them a signal name of its own in the YAML");
    }
    interface_ = create_.empty() ? (custom_args_ ? "C, customized entry points" : "C, globals")
                                 : "C, reusable (" + model_ + "() allocates the instance)";

    // solver and step
    const std::regex solver_re(R"re(rtsiSetSolverName\s*\([^,]*,\s*"([^"]*)")re");
    std::smatch sm;
    solver_ = "discrete";
    if (std::regex_search(code_c_, sm, solver_re)) {
      const std::string s = sm[1];
      if (s.rfind("ode", 0) == 0 || s == "FixedStepAuto") solver_ = s;
    }
    double h = 0.0;
    std::string where;
    const std::regex step_re(R"(\bstepSize0\s*=\s*([^;=][^;]*);)");
    const std::regex fixed_re(R"(rtsiSetFixedStepSize\s*\([^,]*,\s*([^;]*)\)\s*;)");
    if (std::regex_search(code_c_, sm, step_re) && c_number(sm[1], macros_, h)) {
      where = "Timing.stepSize0 in " + model_ + ".c";
    } else if (std::regex_search(code_c_, sm, fixed_re) && c_number(sm[1], macros_, h)) {
      where = "rtsiSetFixedStepSize in " + model_ + ".c";
    }
    // subrates: the rate scheduler's counters, TID[i] > N-1 -> every N base steps
    std::map<int, int> ratio;
    const std::regex tid_re(R"(TID\s*\[\s*(\d+)\s*\]\s*\)*\s*>\s*\(?\s*(\d+))");
    for (auto it = std::sregex_iterator(code_c_.begin(), code_c_.end(), tid_re); it != std::sregex_iterator();
         ++it)
      ratio[std::stoi((*it)[1])] = std::stoi((*it)[2]) + 1;
    const std::regex st_re(R"(Sample time: \[\s*([0-9.eE+-]+)s)");
    std::vector<double> sample_times;
    for (auto it = std::sregex_iterator(raw_c_.begin(), raw_c_.end(), st_re); it != std::sregex_iterator();
         ++it)
      sample_times.push_back(std::stod((*it)[1]));
    if (h == 0.0 && !ratio.empty() && !sample_times.empty()) {
      h = *std::min_element(sample_times.begin(), sample_times.end()) / ratio.begin()->second;
      where = "the rate scheduler in " + model_ + ".c (Sample time " + fmt(sample_times.front()) +
              " s every " + std::to_string(ratio.begin()->second) + " base steps)";
    }
    if (o_.step_s > 0) {
      if (h > 0 && whole_ratio(h, o_.step_s) != 1)
        refuse("--step " + fmt(o_.step_s) + " s, but " + where + " says " + fmt(h) + " s");
      if (h == 0) {
        where = "--step";
        res_.checks.push_back(
            "base_step_s is the --step given (the code does not state it): it must be the "
            "Solver pane's fixed-step size");
      }
      h = o_.step_s;
    }
    if (h <= 0)
      refuse("the model's fixed step is not in " + model_ +
             ".c (no Timing.stepSize0, rtsiSetFixedStepSize or rate scheduler, as in discrete models without "
             "time): give it with --step SECONDS (Solver pane: Fixed-step size)");
    step_ = h;
    res_.notes.push_back("step " + fmt(step_) + " s (" + where + "), solver " + solver_ + " compiled in");
    const std::size_t nrates = tid_step_ ? ratio.size() + 1 : std::max<std::size_t>(steps_.size(), 1);
    if (steps_.size() >= 2 || tid_step_) {
      if (tid_step_ && ratio.empty())
        refuse(model_ + "_step(tid) but no rate scheduler (TID counters) in " + model_ + ".c");
      periods_.push_back(step_);
      for (std::size_t k = 1; k < nrates; ++k) {
        auto it = ratio.find(static_cast<int>(k));
        if (it == ratio.end())
          refuse("the period of rate " + std::to_string(k) + " is not in the rate scheduler of " + model_ +
                 ".c: write entry_points.rates by hand");
        periods_.push_back(step_ * it->second);
      }
      if (tid_step_) steps_.resize(nrates, steps_.front());
      std::string p;
      for (double v : periods_) p += (p.empty() ? "" : ", ") + fmt(v) + " s";
      res_.notes.push_back("rates: " + p);
    }

    // which outputs the combined step leaves at the solver's last stage
    if (combined_ && solver_.rfind("ode", 0) == 0 && solver_ != "ode1" && steps_.size() == 1) {
      const std::string body = strip_comments(function_body(raw_c_, steps_.front().symbol));
      stage_ports_ = stage_ports(body);
      if (!stage_ports_.empty()) {
        std::string list;
        for (const auto& p : stage_ports_) list += (list.empty() ? "" : ", ") + p;
        res_.checks.push_back(
            "outputs computed in the solver's stages too (" + list +
            "): with the combined step they hold "
            "the values of the " +
            solver_ + " solver's last stage when the step returns (" + stage_time(solver_) +
            "), not those of the tick, so they are marked timing: step_end (on the bus one step later, at "
            "the time they belong to); for outputs of the tick's time generate the code with \"Single "
            "output/update function\" off (docs/ert.md, \"Timing\")");
      }
    }
  }

  // Output fields assigned outside every `if (... MajorTimeStep ...)` block of the step's body.
  std::vector<std::string> stage_ports(const std::string& body) const {
    std::vector<std::string> ports;
    std::vector<bool> guarded;  // per open block: under a major-step condition
    bool pending_major = false;
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (body.compare(i, 2, "if") == 0 &&
          (i == 0 || !std::isalnum(static_cast<unsigned char>(body[i - 1]))) && i + 2 < body.size() &&
          !std::isalnum(static_cast<unsigned char>(body[i + 2]))) {
        std::size_t j = body.find('(', i);
        std::size_t depth = 0, k = j;
        for (; k < body.size(); ++k) {
          if (body[k] == '(') ++depth;
          if (body[k] == ')' && --depth == 0) break;
        }
        const std::string cond = body.substr(j, k - j);
        pending_major =
            cond.find("MajorTimeStep") != std::string::npos && cond.find('!') == std::string::npos;
        i = k;
        continue;
      }
      if (body[i] == '{') {
        const bool outer = !guarded.empty() && guarded.back();
        guarded.push_back(outer || pending_major);
        pending_major = false;
        continue;
      }
      if (body[i] == '}') {
        if (!guarded.empty()) guarded.pop_back();
        continue;
      }
      if (body[i] == ';') pending_major = false;
      for (const auto& f : outputs_) {
        const bool under = !guarded.empty() && guarded.back();
        if (under) break;
        for (const std::string& sym : {y_symbol_, y_param_}) {
          if (sym.empty()) continue;
          for (const std::string sep : {".", "->"}) {
            const std::string lhs = sym + sep + f.name;
            if (body.compare(i, lhs.size(), lhs) != 0) continue;
            if (i > 0 && (std::isalnum(static_cast<unsigned char>(body[i - 1])) || body[i - 1] == '_'))
              continue;
            std::size_t k = i + lhs.size();
            while (k < body.size() && std::isspace(static_cast<unsigned char>(body[k]))) ++k;
            if (k + 1 < body.size() && body[k] == '=' && body[k + 1] != '=' &&
                std::find(ports.begin(), ports.end(), f.name) == ports.end())
              ports.push_back(f.name);
          }
        }
      }
    }
    return ports;
  }

  // The C files of the library: MODEL.c, MODEL_data.c, every .c whose header the model includes
  // (and theirs), then the file of each function the link finds missing.
  void sources() {
    static const std::set<std::string> mains = {"ert_main.c", "main.c", "rt_main.c", "grt_main.c",
                                                "classic_main.c"};
    auto add = [&](const fs::path& p) {
      const fs::path n = p.lexically_normal();
      if (std::find(srcs_.begin(), srcs_.end(), n) == srcs_.end()) srcs_.push_back(n);
    };
    add(source_);
    if (fs::exists(dir_ / (model_ + "_data.c"))) add(dir_ / (model_ + "_data.c"));
    for (std::size_t i = 0; i < srcs_.size(); ++i) {
      std::vector<std::string> args = cflags_;
      args.insert(args.end(), {"-MM", srcs_[i].string()});
      const Ran dep = compiler(args);
      if (dep.status != 0) throw InitBuildError("the dependencies of " + srcs_[i].string() + ":\n" + dep.err);
      for (std::string w : words(dep.out)) {
        if (w == "\\" || w.back() == ':') continue;
        const fs::path h(w);
        if (h.extension() != ".h") continue;
        const fs::path c = fs::absolute(h).replace_extension(".c");
        if (fs::exists(c) && !under(c, compat_) && mains.count(c.filename().string()) == 0u) add(c);
      }
    }
    for (const auto& d : includes_) {
      for (const auto& e : fs::directory_iterator(d)) {
        if (e.path().extension() == ".c" && mains.count(e.path().filename().string()) == 0u)
          candidates_.push_back(e.path());
        if (e.path().extension() == ".c" && mains.count(e.path().filename().string()) != 0u && d == dir_)
          res_.notes.push_back("left out: " + e.path().filename().string() +
                               " (an example main program; vmsim is the main program)");
      }
    }
  }

  static bool under(const fs::path& p, const fs::path& dir) {
    const std::string a = p.lexically_normal().string(), b = dir.lexically_normal().string();
    return a.rfind(b, 0) == 0;
  }

  std::vector<std::string> exports() const {
    std::vector<std::string> e;
    auto add = [&](const std::string& s) {
      if (!s.empty() && std::find(e.begin(), e.end(), s) == e.end()) e.push_back(s);
    };
    add(create_);
    add(initialize_.symbol);
    add(output_.symbol);
    add(update_.symbol);
    for (const auto& s : steps_) add(s.symbol);
    add(terminate_.symbol);
    add(u_symbol_);
    add(y_symbol_);
    return e;
  }

  void build() {
    out_ = fs::absolute(o_.out.empty() ? dir_ : fs::path(o_.out)).lexically_normal();
    fs::create_directories(out_);
    lib_ = out_ / ("lib" + model_ + ".so");
    yaml_ = out_ / (model_ + ".yaml");
    scenario_ = out_ / (model_ + "_scenario.yaml");
    for (const auto& f : {yaml_, scenario_}) {
      if (fs::exists(f) && !o_.force)
        throw InitRefusal(f.string() +
                          " exists (edited by you?): give --force to overwrite it, or --out DIR");
    }
    const fs::path map = out_ / (model_ + ".exports.map");
    std::string text = "{\n  global:\n";
    for (const auto& s : exports()) text += "    " + s + ";\n";
    write_text(map, text + "  local: *;\n};\n");
    for (int attempt = 0; attempt < 50; ++attempt) {
      std::vector<std::string> args = {"-shared", "-fPIC", "-O2", "-Werror=implicit-function-declaration"};
      args.insert(args.end(), cflags_.begin(), cflags_.end());
      for (const auto& s : srcs_) args.push_back(s.string());
      args.insert(args.end(), {"-o", lib_.string(), "-Wl,--version-script=" + map.string(), "-Wl,-Bsymbolic",
                               "-Wl,--no-undefined", "-lm"});
      std::vector<std::string> argv = cc_;
      argv.insert(argv.end(), args.begin(), args.end());
      res_.command = command_text(argv);
      const Ran b = run_command(argv);
      if (b.status == 0) return;
      // a function defined in a file of its name (an S-function's registration, a utility): add it
      const std::regex undef("undefined reference to `([A-Za-z_]\\w*)'");
      std::set<std::string> missing;
      for (auto it = std::sregex_iterator(b.err.begin(), b.err.end(), undef); it != std::sregex_iterator();
           ++it)
        missing.insert((*it)[1]);
      bool added = false;
      for (const auto& m : missing) {
        for (const auto& c : candidates_) {
          if (c.stem() == m && std::find(srcs_.begin(), srcs_.end(), c.lexically_normal()) == srcs_.end()) {
            srcs_.push_back(c.lexically_normal());
            res_.notes.push_back("added " + c.filename().string() + ": it defines " + m +
                                 "(), which the model calls");
            added = true;
          }
        }
      }
      if (!added) {
        std::string hint;
        if (!missing.empty()) {
          hint = "\nNo file of the folder is named after ";
          for (const auto& m : missing) hint += m + " ";
          hint +=
              "(an S-function's source, a utility of the shared utilities folder?): add its folder with "
              "--include DIR.";
        }
        throw InitBuildError("building " + lib_.string() + " failed:\n" + res_.command + "\n" + b.err + hint);
      }
    }
  }

  std::string field_line(const FieldOut& f, bool output) const {
    std::string s = "    - {name: " + f.name + ", type: " + f.type + ", unit: \"1\"";
    const bool stage =
        output && std::find(stage_ports_.begin(), stage_ports_.end(), f.name) != stage_ports_.end();
    if (stage) s += ", timing: step_end";
    s += "}";
    std::string comment = "  # CHECK unit";
    if (!f.comment.empty()) comment += "; " + f.comment;
    if (stage) comment += "; computed in the solver's stages too";
    return s + comment + "\n";
  }

  void write_yaml() {
    std::ostringstream y;
    y << "# " << model_ << ": written by `vmsim ert init` from " << dir_.string() << "\n"
      << "# (" << interface_ << "; " << shape_ << "). Check the lines marked CHECK; the keys are those of\n"
      << "# `vmsim schema ert-model` (docs/ert.md). The library was built with:\n#   " << res_.command << "\n"
      << "name: " << model_ << "\n"
      << "description: " << yaml_string("Embedded Coder model " + model_ + " (" + interface_ + ")") << "\n"
      << "library: ./" << lib_.filename().string() << "\n"
      << "solver: " << solver_ << "\n"
      << "base_step_s: " << fmt(step_) << "\n";
    if (!create_.empty()) y << "instance:\n  create: " << create_ << "\n";
    y << "entry_points:\n  initialize: " << initialize_.yaml() << "\n";
    if (output_.present()) {
      y << "  output: " << output_.yaml() << "\n  update: " << update_.yaml() << "\n";
    } else if (periods_.empty()) {
      y << "  step: " << steps_.front().yaml() << "\n";
    } else {
      y << "  rates:\n";
      for (std::size_t k = 0; k < periods_.size(); ++k)
        y << "    - {period_s: " << fmt(periods_[k]) << ", step: " << steps_[k].yaml() << "}\n";
    }
    if (terminate_.present()) y << "  terminate: " << terminate_.yaml() << "\n";
    auto io = [&](const char* key, const std::string& symbol, const std::vector<FieldOut>& fields, bool out) {
      if (fields.empty()) return;
      y << key << ":\n";
      if (!symbol.empty()) y << "  symbol: " << symbol << "\n";
      y << "  fields:\n";
      for (const auto& f : fields) y << field_line(f, out);
    };
    io("inputs", u_symbol_, inputs_, false);
    io("outputs", y_symbol_, outputs_, true);
    write_text(yaml_, y.str());
    res_.yaml = yaml_.string();
    res_.library = lib_.string();
    for (const auto& s : srcs_) res_.sources.push_back(s.string());
    res_.checks.insert(
        res_.checks.begin(),
        "units: each field's unit is \"1\" (the code does not carry units): give each its unit, "
        "and a port without a unit suffix a signal name with one (signal: boom_angle_rad)");
  }

  void write_scenario() {
    std::string rate = rate_for_step(step_, o_.base_rate_hz);
    std::ostringstream s;
    s << "# Starter scenario for the Embedded Coder model " << model_
      << ", written by `vmsim ert init`: the\n"
      << "# model alone, its inputs held at 0, its outputs logged at its rate. `vmsim validate -v` shows "
         "the\n"
      << "# wiring; `vmsim run` writes the log to out/" << model_
      << "/ (relative to the working directory).\n"
      << "scenario: " << model_ << "\n"
      << "description: " << yaml_string("the Embedded Coder model " + model_ + " alone (vmsim ert init)")
      << "\n"
      << "duration_s: " << fmt(o_.duration_s) << "\n"
      << "base_rate_hz: " << fmt(o_.base_rate_hz) << "\n"
      << "model: []\n"
      << "tasks:\n"
      << "  - kind: ert\n"
      << "    config: " << yaml_.filename().string() << "\n";
    if (rate.empty()) {
      res_.checks.push_back("no rate of the " + fmt(o_.base_rate_hz) +
                            " Hz base rate has a period that is a whole "
                            "multiple of the step " +
                            fmt(step_) +
                            " s: the scenario runs it at the base rate, "
                            "which vmsim refuses; change base_rate_hz or generate the model at another step");
      rate = fmt(o_.base_rate_hz);
    }
    s << "    rate: " << rate << "             # the model's step " << fmt(step_ * 1e3)
      << " ms: one step per run\n";
    if (!inputs_.empty()) {
      s << "    inputs:                 # a number holds the input; or a bus signal, or {signal, gain, "
           "offset}\n";
      for (const auto& f : inputs_) s << "      " << f.name << ": 0\n";
    }
    if (!outputs_.empty()) {
      s << "outputs:\n  logs:\n    - file: " << model_ << ".csv\n      signals: [";
      for (std::size_t i = 0; i < outputs_.size(); ++i) s << (i ? ", " : "") << outputs_[i].name;
      s << "]\n      rate: " << rate << "\n";
    }
    write_text(scenario_, s.str());
    res_.scenario = scenario_.string();
    res_.notes.insert(res_.notes.begin(), "model " + model_ + ": " + interface_ + "; " + shape_);
  }

  // The YAML against the library, as `vmsim validate` checks it: symbols, struct sizes.
  void check() {
    try {
      ErtModel m(load_config(yaml_.string()));
    } catch (const std::exception& e) {
      throw InitBuildError(std::string("the YAML written does not match the library: ") + e.what() +
                           "\nCorrect " + yaml_.string() + " by hand (docs/ert.md, \"Config reference\").");
    }
  }

  const InitOptions& o_;
  InitResult& res_;
  fs::path dir_, header_, source_, compat_, out_, lib_, yaml_, scenario_;
  std::string model_;
  std::vector<std::string> defines_, cflags_, cc_;
  std::vector<fs::path> includes_, srcs_, candidates_;
  c::Program prog_;
  std::map<std::string, std::string> macros_;
  std::string raw_c_, code_c_;
  EntryOut initialize_, terminate_, output_, update_;
  std::vector<EntryOut> steps_;
  std::vector<double> periods_;
  std::string create_, u_symbol_, y_symbol_, y_param_, interface_, shape_, solver_;
  bool has_defines_txt_ = false;
  bool in_by_arg_ = false, out_by_arg_ = false, custom_args_ = false, combined_ = false, tid_step_ = false;
  std::vector<FieldOut> inputs_, outputs_, in_args_, out_args_;
  std::vector<std::string> stage_ports_;
  double step_ = 0.0;
};

}  // namespace

InitResult init_model(const InitOptions& o) {
  InitResult r;
  Reader(o, r).run();
  return r;
}

}  // namespace vmsim::ert
