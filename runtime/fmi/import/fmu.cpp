#include "runtime/fmi/import/fmu.h"

#include <dlfcn.h>
#include <zip.h>

#include <cctype>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "runtime/fmi/abi/fmi2.h"
#include "runtime/fmi/abi/fmi3.h"

namespace vmsim::fmi {

namespace fs = std::filesystem;

const char* interface_name(Interface i) noexcept {
  return i == Interface::kCoSimulation ? "Co-Simulation" : "Model Exchange";
}

void FmuLog::add(int status, const char* category, const char* text) noexcept {
  if (status >= 1) {
    std::snprintf(last, sizeof last, "%s%s%s", category && *category ? category : "",
                  category && *category ? ": " : "", text ? text : "");
    last_status = status;
    (status == 1 ? warnings : errors) += 1;
  }
  if (setup) {
    try {
      static const char* kStatus[] = {"ok", "warning", "discard", "error", "fatal", "pending"};
      setup_text += std::string("  [") + kStatus[status >= 0 && status <= 5 ? status : 3] + "] " +
                    (category && *category ? std::string(category) + ": " : std::string()) +
                    (text ? text : "") + "\n";
    } catch (...) {
    }
  }
}

std::string Fmu::failure() const {
  static const char* kStatus[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
  if (!failed_call_) return {};
  char t[64];
  std::snprintf(t, sizeof t, "%.9g", failed_t_);
  std::string s = std::string(failed_call_) + " returned " + (desc_.fmi_major == 2 ? "fmi2" : "fmi3") +
                  kStatus[failed_status_ >= 0 && failed_status_ <= 5 ? failed_status_ : 3] + " at t = " + t +
                  " s";
  if (log_.last[0]) s += std::string(" (the FMU logged: ") + log_.last + ")";
  return s;
}

void Fmu::failed(const char* call, int status, double t_s) noexcept {
  if (failed_call_) return;  // the first failure is the diagnosis
  failed_call_ = call;
  failed_status_ = status;
  failed_t_ = t_s;
}

Fmu::~Fmu() {
  if (lib_) dlclose(lib_);
  if (!dir_.empty()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

namespace {

// ---- unpacking ----------------------------------------------------------------------------------

struct Zip {
  zip_t* z = nullptr;
  ~Zip() {
    if (z) zip_discard(z);
  }
};

Zip open_zip(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such file");
  int err = 0;
  Zip z;
  z.z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!z.z) {
    if (err == ZIP_ER_NOZIP) throw std::runtime_error(path + ": not a zip archive (an FMU is a zip file)");
    zip_error_t e;
    zip_error_init_with_code(&e, err);
    std::string msg = zip_error_strerror(&e);
    zip_error_fini(&e);
    throw std::runtime_error(path + ": cannot open it as a zip archive: " + msg);
  }
  return z;
}

std::string read_entry(const std::string& path, zip_t* z, zip_uint64_t index) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(z, index, 0, &st) < 0) throw std::runtime_error(path + ": " + zip_strerror(z));
  zip_file_t* f = zip_fopen_index(z, index, 0);
  if (!f) throw std::runtime_error(path + ": cannot read " + st.name + ": " + zip_strerror(z));
  std::string data;
  char buf[65536];
  zip_int64_t got;
  while ((got = zip_fread(f, buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(got));
  const bool bad = got < 0;
  zip_fclose(f);
  if (bad) throw std::runtime_error(path + ": cannot read " + st.name + " (corrupt archive)");
  return data;
}

std::string description_text(const std::string& path, zip_t* z) {
  const zip_int64_t i = zip_name_locate(z, "modelDescription.xml", 0);
  if (i < 0)
    throw std::runtime_error(path + ": no modelDescription.xml at the top of the archive (not an FMU)");
  return read_entry(path, z, static_cast<zip_uint64_t>(i));
}

// Extracts every entry below `dir`, refusing names that would leave it.
void unpack(const std::string& path, zip_t* z, const fs::path& dir) {
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    if (!name) throw std::runtime_error(path + ": " + zip_strerror(z));
    const fs::path rel(name);
    bool outside = rel.is_absolute();
    for (const auto& part : rel) outside = outside || part == "..";
    if (outside)
      throw std::runtime_error(path + ": the entry '" + std::string(name) + "' points outside the archive");
    const fs::path target = dir / rel;
    if (!std::string_view(name).empty() && std::string_view(name).back() == '/') {
      fs::create_directories(target);
      continue;
    }
    fs::create_directories(target.parent_path());
    const std::string data = read_entry(path, z, static_cast<zip_uint64_t>(i));
    std::ofstream out(target, std::ios::binary);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    if (!out) throw std::runtime_error("cannot write " + target.string() + " (unpacking " + path + ")");
  }
}

std::string make_temp_dir() {
  std::string tmpl = (fs::temp_directory_path() / "vmsim-fmu-XXXXXX").string();
  if (!mkdtemp(tmpl.data()))
    throw std::runtime_error("cannot create a folder to unpack the FMU in (" + tmpl + ")");
  return tmpl;
}

// ---- value conversions --------------------------------------------------------------------------

template <typename T>
T to_integer(double v) noexcept {
  if (std::isnan(v)) return 0;
  constexpr double lo = static_cast<double>(std::numeric_limits<T>::min());
  // 2^bits of the type (exact in double); values at or above it saturate
  constexpr double hi_excl = 2.0 * static_cast<double>(std::numeric_limits<T>::max() / 2 + 1);
  if (v <= lo) return std::numeric_limits<T>::min();
  const double r = std::round(v);
  if (r >= hi_excl) return std::numeric_limits<T>::max();
  if (r <= lo) return std::numeric_limits<T>::min();
  return static_cast<T>(r);
}

template <typename T>
void store(unsigned char* buf, std::size_t i, T v) noexcept {
  std::memcpy(buf + i * sizeof(T), &v, sizeof(T));
}
template <typename T>
T load(const unsigned char* buf, std::size_t i) noexcept {
  T v;
  std::memcpy(&v, buf + i * sizeof(T), sizeof(T));
  return v;
}

// Doubles into the FMU's representation of `t` (FMI 2.0 Booleans are ints).
void from_doubles(VarType t, int fmi_major, const double* in, std::size_t n, unsigned char* buf) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const double v = in[i];
    switch (t) {
      case VarType::kFloat64:
        store<double>(buf, i, v);
        break;
      case VarType::kFloat32:
        store<float>(buf, i, static_cast<float>(v));
        break;
      case VarType::kInt8:
        store(buf, i, to_integer<std::int8_t>(v));
        break;
      case VarType::kUInt8:
        store(buf, i, to_integer<std::uint8_t>(v));
        break;
      case VarType::kInt16:
        store(buf, i, to_integer<std::int16_t>(v));
        break;
      case VarType::kUInt16:
        store(buf, i, to_integer<std::uint16_t>(v));
        break;
      case VarType::kInt32:
        store(buf, i, to_integer<std::int32_t>(v));
        break;
      case VarType::kUInt32:
        store(buf, i, to_integer<std::uint32_t>(v));
        break;
      case VarType::kInt64:
        store(buf, i, to_integer<std::int64_t>(v));
        break;
      case VarType::kUInt64:
        store(buf, i, to_integer<std::uint64_t>(v));
        break;
      case VarType::kBoolean:
        if (fmi_major == 2) {
          store<fmi2Boolean>(buf, i, v != 0.0 ? fmi2True : fmi2False);
        } else {
          store<fmi3Boolean>(buf, i, v != 0.0);
        }
        break;
      default:
        break;
    }
  }
}

void to_doubles(VarType t, int fmi_major, const unsigned char* buf, std::size_t n, double* out) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    double v = 0.0;
    switch (t) {
      case VarType::kFloat64:
        v = load<double>(buf, i);
        break;
      case VarType::kFloat32:
        v = static_cast<double>(load<float>(buf, i));
        break;
      case VarType::kInt8:
        v = load<std::int8_t>(buf, i);
        break;
      case VarType::kUInt8:
        v = load<std::uint8_t>(buf, i);
        break;
      case VarType::kInt16:
        v = load<std::int16_t>(buf, i);
        break;
      case VarType::kUInt16:
        v = load<std::uint16_t>(buf, i);
        break;
      case VarType::kInt32:
        v = load<std::int32_t>(buf, i);
        break;
      case VarType::kUInt32:
        v = load<std::uint32_t>(buf, i);
        break;
      case VarType::kInt64:
        v = static_cast<double>(load<std::int64_t>(buf, i));
        break;
      case VarType::kUInt64:
        v = static_cast<double>(load<std::uint64_t>(buf, i));
        break;
      case VarType::kBoolean:
        v = fmi_major == 2 ? (load<fmi2Boolean>(buf, i) != 0 ? 1.0 : 0.0)
                           : (load<fmi3Boolean>(buf, i) ? 1.0 : 0.0);
        break;
      default:
        break;
    }
    out[i] = v;
  }
}

void* symbol(void* lib, const std::string& binary, const char* name, bool required) {
  void* p = dlsym(lib, name);
  if (!p && required)
    throw std::runtime_error(binary + " does not export " + name + ", which the standard requires");
  return p;
}

std::string file_uri(const std::string& path) {
  // RFC 8089 with the characters a path may hold percent-encoded
  std::string out = "file://";
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || std::strchr("/-._~", c)) {
      out += static_cast<char>(c);
    } else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", c);
      out += b;
    }
  }
  return out;
}

// ---- FMI 2.0 ------------------------------------------------------------------------------------

// printf-style: the FMU's message is the format of the arguments after it
[[gnu::format(printf, 5, 6)]] void fmi2_logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status,
                                               fmi2String category, fmi2String message, ...) {
  char text[512];
  va_list ap;
  va_start(ap, message);
  if (message) {
    std::vsnprintf(text, sizeof text, message, ap);
  } else {
    text[0] = '\0';
  }
  va_end(ap);
  static_cast<FmuLog*>(env)->add(static_cast<int>(status), category, text);
}
void* fmi2_calloc(std::size_t n, std::size_t size) { return std::calloc(n, size); }
void fmi2_free(void* p) { std::free(p); }

class Fmu2 final : public Fmu {
 public:
  void bind() {
    const bool cs = iface_ == Interface::kCoSimulation;
#define VMSIM_BIND(ret, name, args) name = reinterpret_cast<name##TYPE>(symbol(lib_, binary_, #name, true));
#define VMSIM_BIND_OPT(ret, name, args) \
  name = reinterpret_cast<name##TYPE>(symbol(lib_, binary_, #name, false));
    VMSIM_FMI2_FUNCTIONS(VMSIM_BIND)
    if (cs) {
      VMSIM_FMI2_CS_FUNCTIONS(VMSIM_BIND)
      VMSIM_FMI2_ME_FUNCTIONS(VMSIM_BIND_OPT)
    } else {
      VMSIM_FMI2_ME_FUNCTIONS(VMSIM_BIND)
      VMSIM_FMI2_CS_FUNCTIONS(VMSIM_BIND_OPT)
    }
#undef VMSIM_BIND
#undef VMSIM_BIND_OPT
    const char* v = fmi2GetVersion();
    if (!v || std::string(v) != "2.0")
      throw std::runtime_error(binary_ + ": fmi2GetVersion() gives '" + (v ? v : "(null)") + "', not 2.0");
  }

  ~Fmu2() override { free_instance(); }

  void instantiate(const std::string& name, std::size_t hint) override {
    scratch_.assign(hint + 1, 0);
    log_.instance = name;
    callbacks_ = {fmi2_logger, fmi2_calloc, fmi2_free, nullptr, &log_};
    c_ = fmi2Instantiate(
        name.c_str(), iface_ == Interface::kCoSimulation ? fmi2CoSimulation : fmi2ModelExchange,
        desc_.token.c_str(), file_uri(resources_).c_str(), &callbacks_, fmi2False, fmi2False);
    if (!c_) throw std::runtime_error(setup_error("fmi2Instantiate returned no instance"));
  }
  void enter_initialization(double start_s) override {
    check(fmi2SetupExperiment(c_, fmi2False, 0.0, start_s, fmi2False, 0.0), "fmi2SetupExperiment");
    check(fmi2EnterInitializationMode(c_), "fmi2EnterInitializationMode");
    initialised_ = true;
  }
  void exit_initialization() override {
    check(fmi2ExitInitializationMode(c_), "fmi2ExitInitializationMode");
    log_.setup = false;
  }
  void set_string(std::uint32_t vr, const std::string& value) override {
    const fmi2String s = value.c_str();
    check(fmi2SetString(c_, &vr, 1, &s), "fmi2SetString");
  }
  void set_binary(std::uint32_t, const std::vector<std::uint8_t>&) override {
    throw std::runtime_error("FMI 2.0 has no Binary variables");
  }
  std::string get_string(std::uint32_t vr) override {
    fmi2String s = nullptr;
    if (fmi2GetString(c_, &vr, 1, &s) > fmi2Warning || !s) return {};
    return s;
  }

  bool get(VarType t, const std::uint32_t* vrs, std::size_t n, double* out) noexcept override {
    auto* buf = reinterpret_cast<unsigned char*>(scratch_.data());
    fmi2Status st = fmi2OK;
    switch (t) {
      case VarType::kFloat64:
        st = fmi2GetReal(c_, vrs, n, out);
        return ok(st, "fmi2GetReal");
      case VarType::kInt32:
        st = fmi2GetInteger(c_, vrs, n, reinterpret_cast<fmi2Integer*>(buf));
        break;
      case VarType::kBoolean:
        st = fmi2GetBoolean(c_, vrs, n, reinterpret_cast<fmi2Boolean*>(buf));
        break;
      default:
        return false;
    }
    if (!ok(st, t == VarType::kInt32 ? "fmi2GetInteger" : "fmi2GetBoolean")) return false;
    to_doubles(t, 2, buf, n, out);
    return true;
  }
  bool set(VarType t, const std::uint32_t* vrs, std::size_t n, const double* in) noexcept override {
    auto* buf = reinterpret_cast<unsigned char*>(scratch_.data());
    if (t == VarType::kFloat64) return ok(fmi2SetReal(c_, vrs, n, in), "fmi2SetReal");
    from_doubles(t, 2, in, n, buf);
    if (t == VarType::kInt32)
      return ok(fmi2SetInteger(c_, vrs, n, reinterpret_cast<fmi2Integer*>(buf)), "fmi2SetInteger");
    if (t == VarType::kBoolean)
      return ok(fmi2SetBoolean(c_, vrs, n, reinterpret_cast<fmi2Boolean*>(buf)), "fmi2SetBoolean");
    return false;
  }

  bool do_step(double t, double h, bool& terminate) noexcept override {
    now_ = t;
    const fmi2Status st = fmi2DoStep(c_, t, h, fmi2True);
    terminate = false;
    if (st == fmi2Discard) {
      fmi2Boolean term = fmi2False;
      if (fmi2GetBooleanStatus && fmi2GetBooleanStatus(c_, fmi2Terminated, &term) == fmi2OK && term) {
        terminate = true;
        return true;
      }
    }
    return ok(st, "fmi2DoStep");
  }

  bool set_time(double t) noexcept override {
    now_ = t;
    return ok(fmi2SetTime(c_, t), "fmi2SetTime");
  }
  bool set_states(const double* x, std::size_t n) noexcept override {
    return n == 0 || ok(fmi2SetContinuousStates(c_, x, n), "fmi2SetContinuousStates");
  }
  bool get_states(double* x, std::size_t n) noexcept override {
    return n == 0 || ok(fmi2GetContinuousStates(c_, x, n), "fmi2GetContinuousStates");
  }
  bool derivatives(double* dx, std::size_t n) noexcept override {
    return n == 0 || ok(fmi2GetDerivatives(c_, dx, n), "fmi2GetDerivatives");
  }
  bool event_indicators(double* z, std::size_t n) noexcept override {
    return n == 0 || ok(fmi2GetEventIndicators(c_, z, n), "fmi2GetEventIndicators");
  }
  bool completed_step(bool& enter, bool& terminate) noexcept override {
    fmi2Boolean e = fmi2False, term = fmi2False;
    if (!ok(fmi2CompletedIntegratorStep(c_, fmi2True, &e, &term), "fmi2CompletedIntegratorStep"))
      return false;
    enter = e != fmi2False;
    terminate = term != fmi2False;
    return true;
  }
  bool enter_event_mode() noexcept override { return ok(fmi2EnterEventMode(c_), "fmi2EnterEventMode"); }
  bool update_discrete_states(EventUpdate& u) noexcept override {
    fmi2EventInfo info{};
    if (!ok(fmi2NewDiscreteStates(c_, &info), "fmi2NewDiscreteStates")) return false;
    u.discrete_states_need_update = info.newDiscreteStatesNeeded != fmi2False;
    u.terminate = info.terminateSimulation != fmi2False;
    u.state_values_changed = info.valuesOfContinuousStatesChanged != fmi2False;
    u.next_event_time_defined = info.nextEventTimeDefined != fmi2False;
    u.next_event_time_s = info.nextEventTime;
    return true;
  }
  bool enter_continuous_time_mode() noexcept override {
    return ok(fmi2EnterContinuousTimeMode(c_), "fmi2EnterContinuousTimeMode");
  }
  std::size_t state_count() override { return desc_.state_names.size(); }
  std::size_t event_indicator_count() override { return desc_.event_indicators; }

  void free_instance() noexcept override {
    if (!c_) return;
    if (initialised_) fmi2Terminate(c_);
    fmi2FreeInstance(c_);
    c_ = nullptr;
  }

#define VMSIM_MEMBER(ret, name, args) name##TYPE name = nullptr;
  VMSIM_FMI2_FUNCTIONS(VMSIM_MEMBER)
  VMSIM_FMI2_ME_FUNCTIONS(VMSIM_MEMBER)
  VMSIM_FMI2_CS_FUNCTIONS(VMSIM_MEMBER)
#undef VMSIM_MEMBER

 private:
  bool ok(fmi2Status st, const char* call) noexcept {
    if (st <= fmi2Warning) return true;
    failed(call, static_cast<int>(st), now_);
    return false;
  }
  void check(fmi2Status st, const char* call) {
    if (st > fmi2Warning) {
      static const char* kStatus[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
      throw std::runtime_error(setup_error(std::string(call) + " returned fmi2" + kStatus[st <= 5 ? st : 3]));
    }
  }
  std::string setup_error(const std::string& what) const {
    return path_ + ": " + what +
           (log_.setup_text.empty() ? std::string() : "; the FMU logged:\n" + log_.setup_text);
  }

  fmi2CallbackFunctions callbacks_{};
  fmi2Component c_ = nullptr;
  bool initialised_ = false;
  double now_ = 0.0;
  std::vector<std::uint64_t> scratch_;
};

// ---- FMI 3.0 ------------------------------------------------------------------------------------

void fmi3_logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
  static_cast<FmuLog*>(env)->add(static_cast<int>(status), category, message);
}

class Fmu3 final : public Fmu {
 public:
  void bind() {
    // Every FMU exports all of FMI 3.0's functions; only those of the chosen interface are required.
#define VMSIM_BIND(ret, name, args) name = reinterpret_cast<name##TYPE>(symbol(lib_, binary_, #name, false));
    VMSIM_FMI3_FUNCTIONS(VMSIM_BIND)
#undef VMSIM_BIND
    std::vector<std::pair<const char*, void*>> need{
        {"fmi3GetVersion", reinterpret_cast<void*>(fmi3GetVersion)},
        {"fmi3FreeInstance", reinterpret_cast<void*>(fmi3FreeInstance)},
        {"fmi3EnterInitializationMode", reinterpret_cast<void*>(fmi3EnterInitializationMode)},
        {"fmi3ExitInitializationMode", reinterpret_cast<void*>(fmi3ExitInitializationMode)},
        {"fmi3Terminate", reinterpret_cast<void*>(fmi3Terminate)},
        {"fmi3GetFloat64", reinterpret_cast<void*>(fmi3GetFloat64)},
        {"fmi3SetFloat64", reinterpret_cast<void*>(fmi3SetFloat64)}};
    if (iface_ == Interface::kCoSimulation) {
      need.push_back({"fmi3InstantiateCoSimulation", reinterpret_cast<void*>(fmi3InstantiateCoSimulation)});
      need.push_back({"fmi3DoStep", reinterpret_cast<void*>(fmi3DoStep)});
    } else {
      need.push_back({"fmi3InstantiateModelExchange", reinterpret_cast<void*>(fmi3InstantiateModelExchange)});
      need.push_back({"fmi3EnterEventMode", reinterpret_cast<void*>(fmi3EnterEventMode)});
      need.push_back({"fmi3UpdateDiscreteStates", reinterpret_cast<void*>(fmi3UpdateDiscreteStates)});
      need.push_back({"fmi3EnterContinuousTimeMode", reinterpret_cast<void*>(fmi3EnterContinuousTimeMode)});
      need.push_back({"fmi3CompletedIntegratorStep", reinterpret_cast<void*>(fmi3CompletedIntegratorStep)});
      need.push_back({"fmi3SetTime", reinterpret_cast<void*>(fmi3SetTime)});
      need.push_back({"fmi3SetContinuousStates", reinterpret_cast<void*>(fmi3SetContinuousStates)});
      need.push_back(
          {"fmi3GetContinuousStateDerivatives", reinterpret_cast<void*>(fmi3GetContinuousStateDerivatives)});
      need.push_back({"fmi3GetEventIndicators", reinterpret_cast<void*>(fmi3GetEventIndicators)});
      need.push_back({"fmi3GetContinuousStates", reinterpret_cast<void*>(fmi3GetContinuousStates)});
      need.push_back(
          {"fmi3GetNumberOfEventIndicators", reinterpret_cast<void*>(fmi3GetNumberOfEventIndicators)});
      need.push_back(
          {"fmi3GetNumberOfContinuousStates", reinterpret_cast<void*>(fmi3GetNumberOfContinuousStates)});
    }
    for (const auto& [name, p] : need)
      if (!p)
        throw std::runtime_error(binary_ + " does not export " + name + ", which the standard requires");
    const char* v = fmi3GetVersion();
    if (!v || std::string(v).rfind("3.", 0) != 0)
      throw std::runtime_error(binary_ + ": fmi3GetVersion() gives '" + (v ? v : "(null)") + "', not 3.x");
  }

  ~Fmu3() override { free_instance(); }

  void instantiate(const std::string& name, std::size_t hint) override {
    scratch_.assign(hint + 1, 0);
    log_.instance = name;
    const std::string res = resources_ + "/";
    if (iface_ == Interface::kCoSimulation) {
      i_ = fmi3InstantiateCoSimulation(name.c_str(), desc_.token.c_str(), res.c_str(), false, false, false,
                                       false, nullptr, 0, &log_, fmi3_logger, nullptr);
    } else {
      i_ = fmi3InstantiateModelExchange(name.c_str(), desc_.token.c_str(), res.c_str(), false, false, &log_,
                                        fmi3_logger);
    }
    if (!i_)
      throw std::runtime_error(
          setup_error(std::string(iface_ == Interface::kCoSimulation ? "fmi3InstantiateCoSimulation"
                                                                     : "fmi3InstantiateModelExchange") +
                      " returned no instance"));
  }
  void enter_initialization(double start_s) override {
    check(fmi3EnterInitializationMode(i_, false, 0.0, start_s, false, 0.0), "fmi3EnterInitializationMode");
    initialised_ = true;
  }
  void exit_initialization() override {
    check(fmi3ExitInitializationMode(i_), "fmi3ExitInitializationMode");
    log_.setup = false;
  }
  void set_string(std::uint32_t vr, const std::string& value) override {
    if (!fmi3SetString) throw std::runtime_error(binary_ + " does not export fmi3SetString");
    const fmi3String s = value.c_str();
    check(fmi3SetString(i_, &vr, 1, &s, 1), "fmi3SetString");
  }
  void set_binary(std::uint32_t vr, const std::vector<std::uint8_t>& value) override {
    if (!fmi3SetBinary) throw std::runtime_error(binary_ + " does not export fmi3SetBinary");
    const std::size_t size = value.size();
    const fmi3Binary b = value.data();
    check(fmi3SetBinary(i_, &vr, 1, &size, &b, 1), "fmi3SetBinary");
  }
  std::string get_string(std::uint32_t vr) override {
    fmi3String s = nullptr;
    if (!fmi3GetString || fmi3GetString(i_, &vr, 1, &s, 1) > fmi3Warning || !s) return {};
    return s;
  }

  bool get(VarType t, const std::uint32_t* vrs, std::size_t n, double* out) noexcept override {
    if (t == VarType::kFloat64) return ok(fmi3GetFloat64(i_, vrs, n, out, n), "fmi3GetFloat64");
    auto* buf = reinterpret_cast<unsigned char*>(scratch_.data());
    fmi3Status st = fmi3Error;
    const char* call = "fmi3Get";
    switch (t) {
#define VMSIM_GET(T)                                                                          \
  case VarType::k##T:                                                                         \
    call = "fmi3Get" #T;                                                                      \
    st = fmi3Get##T ? fmi3Get##T(i_, vrs, n, reinterpret_cast<fmi3##T*>(buf), n) : fmi3Error; \
    break;
      VMSIM_GET(Float32)
      VMSIM_GET(Int8)
      VMSIM_GET(UInt8)
      VMSIM_GET(Int16)
      VMSIM_GET(UInt16)
      VMSIM_GET(Int32)
      VMSIM_GET(UInt32)
      VMSIM_GET(Int64)
      VMSIM_GET(UInt64)
      VMSIM_GET(Boolean)
#undef VMSIM_GET
      default:
        return false;
    }
    if (!ok(st, call)) return false;
    to_doubles(t, 3, buf, n, out);
    return true;
  }
  bool set(VarType t, const std::uint32_t* vrs, std::size_t n, const double* in) noexcept override {
    if (t == VarType::kFloat64) return ok(fmi3SetFloat64(i_, vrs, n, in, n), "fmi3SetFloat64");
    auto* buf = reinterpret_cast<unsigned char*>(scratch_.data());
    from_doubles(t, 3, in, n, buf);
    switch (t) {
#define VMSIM_SET(T)                                                                                     \
  case VarType::k##T:                                                                                    \
    return ok(fmi3Set##T ? fmi3Set##T(i_, vrs, n, reinterpret_cast<const fmi3##T*>(buf), n) : fmi3Error, \
              "fmi3Set" #T);
      VMSIM_SET(Float32)
      VMSIM_SET(Int8)
      VMSIM_SET(UInt8)
      VMSIM_SET(Int16)
      VMSIM_SET(UInt16)
      VMSIM_SET(Int32)
      VMSIM_SET(UInt32)
      VMSIM_SET(Int64)
      VMSIM_SET(UInt64)
      VMSIM_SET(Boolean)
#undef VMSIM_SET
      default:
        return false;
    }
  }

  bool do_step(double t, double h, bool& terminate) noexcept override {
    now_ = t;
    fmi3Boolean event = false, term = false, early = false;
    fmi3Float64 last = t;
    const fmi3Status st = fmi3DoStep(i_, t, h, true, &event, &term, &early, &last);
    terminate = term;
    return ok(st, "fmi3DoStep");
  }

  bool set_time(double t) noexcept override {
    now_ = t;
    return ok(fmi3SetTime(i_, t), "fmi3SetTime");
  }
  bool set_states(const double* x, std::size_t n) noexcept override {
    return n == 0 || ok(fmi3SetContinuousStates(i_, x, n), "fmi3SetContinuousStates");
  }
  bool get_states(double* x, std::size_t n) noexcept override {
    return n == 0 || ok(fmi3GetContinuousStates(i_, x, n), "fmi3GetContinuousStates");
  }
  bool derivatives(double* dx, std::size_t n) noexcept override {
    return n == 0 || ok(fmi3GetContinuousStateDerivatives(i_, dx, n), "fmi3GetContinuousStateDerivatives");
  }
  bool event_indicators(double* z, std::size_t n) noexcept override {
    return n == 0 || ok(fmi3GetEventIndicators(i_, z, n), "fmi3GetEventIndicators");
  }
  bool completed_step(bool& enter, bool& terminate) noexcept override {
    fmi3Boolean e = false, term = false;
    if (!ok(fmi3CompletedIntegratorStep(i_, true, &e, &term), "fmi3CompletedIntegratorStep")) return false;
    enter = e;
    terminate = term;
    return true;
  }
  bool enter_event_mode() noexcept override { return ok(fmi3EnterEventMode(i_), "fmi3EnterEventMode"); }
  bool update_discrete_states(EventUpdate& u) noexcept override {
    fmi3Boolean need = false, term = false, nominals = false, values = false, defined = false;
    fmi3Float64 next = 0.0;
    if (!ok(fmi3UpdateDiscreteStates(i_, &need, &term, &nominals, &values, &defined, &next),
            "fmi3UpdateDiscreteStates"))
      return false;
    u.discrete_states_need_update = need;
    u.terminate = term;
    u.state_values_changed = values;
    u.next_event_time_defined = defined;
    u.next_event_time_s = next;
    return true;
  }
  bool enter_continuous_time_mode() noexcept override {
    return ok(fmi3EnterContinuousTimeMode(i_), "fmi3EnterContinuousTimeMode");
  }
  std::size_t state_count() override {
    std::size_t n = 0;
    check(fmi3GetNumberOfContinuousStates(i_, &n), "fmi3GetNumberOfContinuousStates");
    return n;
  }
  std::size_t event_indicator_count() override {
    std::size_t n = 0;
    check(fmi3GetNumberOfEventIndicators(i_, &n), "fmi3GetNumberOfEventIndicators");
    return n;
  }

  void free_instance() noexcept override {
    if (!i_) return;
    if (initialised_) fmi3Terminate(i_);
    fmi3FreeInstance(i_);
    i_ = nullptr;
  }

#define VMSIM_MEMBER(ret, name, args) name##TYPE name = nullptr;
  VMSIM_FMI3_FUNCTIONS(VMSIM_MEMBER)
#undef VMSIM_MEMBER

 private:
  bool ok(fmi3Status st, const char* call) noexcept {
    if (st <= fmi3Warning) return true;
    failed(call, static_cast<int>(st), now_);
    return false;
  }
  void check(fmi3Status st, const char* call) {
    if (st > fmi3Warning) {
      static const char* kStatus[] = {"OK", "Warning", "Discard", "Error", "Fatal"};
      throw std::runtime_error(setup_error(std::string(call) + " returned fmi3" + kStatus[st <= 4 ? st : 3]));
    }
  }
  std::string setup_error(const std::string& what) const {
    return path_ + ": " + what +
           (log_.setup_text.empty() ? std::string() : "; the FMU logged:\n" + log_.setup_text);
  }

  fmi3Instance i_ = nullptr;
  bool initialised_ = false;
  double now_ = 0.0;
  std::vector<std::uint64_t> scratch_;
};

}  // namespace

std::string missing_interface(const Description& d, Interface iface) {
  const std::string& id = iface == Interface::kCoSimulation ? d.cs_identifier : d.me_identifier;
  if (!id.empty()) return {};
  const Interface other =
      iface == Interface::kCoSimulation ? Interface::kModelExchange : Interface::kCoSimulation;
  return std::string("the FMU has no ") + interface_name(iface) + " interface (it has " +
         interface_name(other) + ")";
}

struct FmuLoader {
  static std::unique_ptr<Fmu> open(const std::string& path, Interface iface) {
    Zip z = open_zip(path);
    Description d = parse_description(description_text(path, z.z), path + "/modelDescription.xml");
    return load(path, z, std::move(d), iface);
  }
  static std::unique_ptr<Fmu> open(const std::string& path, Description d, Interface iface) {
    Zip z = open_zip(path);
    return load(path, z, std::move(d), iface);
  }

 private:
  static std::unique_ptr<Fmu> load(const std::string& path, Zip& z, Description d, Interface iface) {
    if (const std::string why = missing_interface(d, iface); !why.empty())
      throw std::runtime_error(path + ": " + why);
    const std::string& id = iface == Interface::kCoSimulation ? d.cs_identifier : d.me_identifier;
    if (iface == Interface::kCoSimulation ? d.cs_needs_execution_tool : d.me_needs_execution_tool)
      throw std::runtime_error(path +
                               ": the FMU needs an execution tool (needsExecutionTool=\"true\"), which "
                               "vmsim cannot provide");
    for (const auto& v : d.variables)
      if (v.type == VarType::kClock)
        throw std::runtime_error(path + "/modelDescription.xml:" + std::to_string(v.line) + ": variable '" +
                                 v.name +
                                 "' is a Clock: clocked FMUs (scheduled execution) are not supported");
    const std::string platform = d.fmi_major == 2 ? "linux64" : "x86_64-linux";
    const std::string entry = "binaries/" + platform + "/" + id + ".so";
    if (zip_name_locate(z.z, entry.c_str(), 0) < 0) {
      std::string have;
      const zip_int64_t n = zip_get_num_entries(z.z, 0);
      for (zip_int64_t i = 0; i < n; ++i) {
        const std::string name = zip_get_name(z.z, static_cast<zip_uint64_t>(i), 0);
        if (name.rfind("binaries/", 0) == 0 && name.size() > 9 && name.back() != '/')
          have += (have.empty() ? "" : ", ") + name;
      }
      throw std::runtime_error(path + ": no binary for this platform (" + entry + ")" +
                               (have.empty()
                                    ? std::string("; the FMU has no binaries") +
                                          (zip_name_locate(z.z, "sources/", 0) >= 0 ? " (only sources)" : "")
                                    : "; it has " + have));
    }
    std::unique_ptr<Fmu> f;
    if (d.fmi_major == 2) {
      f = std::make_unique<Fmu2>();
    } else {
      f = std::make_unique<Fmu3>();
    }
    f->desc_ = std::move(d);
    f->iface_ = iface;
    f->path_ = path;
    f->dir_ = make_temp_dir();
    unpack(path, z.z, f->dir_);
    f->resources_ = (fs::path(f->dir_) / "resources").string();
    f->binary_ = (fs::path(f->dir_) / entry).string();
    f->lib_ = dlopen(f->binary_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!f->lib_) throw std::runtime_error(path + ": cannot load " + entry + ": " + dlerror());
    f->binary_ = path + ":" + entry;  // for messages
    if (auto* f2 = dynamic_cast<Fmu2*>(f.get())) {
      f2->bind();
    } else {
      static_cast<Fmu3*>(f.get())->bind();
    }
    return f;
  }
};

std::unique_ptr<Fmu> Fmu::open(const std::string& path, Interface iface) {
  return FmuLoader::open(path, iface);
}

std::unique_ptr<Fmu> Fmu::open(const std::string& path, Description d, Interface iface) {
  return FmuLoader::open(path, std::move(d), iface);
}

Description Fmu::read_description(const std::string& path) {
  Zip z = open_zip(path);
  return parse_description(description_text(path, z.z), path + "/modelDescription.xml");
}

}  // namespace vmsim::fmi
