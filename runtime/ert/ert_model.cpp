#include "runtime/ert/ert_model.h"

#include <dlfcn.h>
#include <ffi.h>
#include <link.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

// AddressSanitizer: GCC names it with a macro, clang 14 with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define VMSIM_ERT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VMSIM_ERT_ASAN 1
#endif
#endif
#ifdef VMSIM_ERT_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace vmsim::ert {

namespace {

// The size of the object a symbol of `symbol_size` bytes at p holds. clang's AddressSanitizer
// counts the redzone it puts after each global of an instrumented library in the symbol's size:
// there the object is the part before its first poisoned byte.
std::size_t object_size(const void* p, std::size_t symbol_size) noexcept {
#ifdef VMSIM_ERT_ASAN
  auto* b = static_cast<char*>(const_cast<void*>(p));
  if (const void* first = __asan_region_is_poisoned(b, symbol_size))
    return static_cast<std::size_t>(static_cast<const char*>(first) - b);
#else
  (void)p;
#endif
  return symbol_size;
}

// Libraries opened by models in this process: handle -> (model, keeps its data in globals).
struct Open {
  std::string model;
  bool globals;
  int users;
};
std::mutex g_open_mutex;
std::map<void*, Open>& open_libraries() {
  static std::map<void*, Open> m;
  return m;
}

ffi_type* ffi_of(FieldType t) noexcept {
  switch (t) {
    case FieldType::kDouble:
      return &ffi_type_double;
    case FieldType::kSingle:
      return &ffi_type_float;
    case FieldType::kInt8:
      return &ffi_type_sint8;
    case FieldType::kUint8:
    case FieldType::kBoolean:
      return &ffi_type_uint8;
    case FieldType::kInt16:
      return &ffi_type_sint16;
    case FieldType::kUint16:
      return &ffi_type_uint16;
    case FieldType::kInt32:
      return &ffi_type_sint32;
    case FieldType::kUint32:
      return &ffi_type_uint32;
  }
  return &ffi_type_double;
}

template <typename T>
T saturate(double v) noexcept {
  if (std::isnan(v)) return T(0);
  const double r = std::nearbyint(v);
  if (r <= static_cast<double>(std::numeric_limits<T>::min())) return std::numeric_limits<T>::min();
  if (r >= static_cast<double>(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
  return static_cast<T>(r);
}

template <typename T>
void put(unsigned char* p, T v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

template <typename T>
double get(const unsigned char* p) noexcept {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

void store(unsigned char* p, FieldType t, double v) noexcept {
  switch (t) {
    case FieldType::kDouble:
      return put(p, v);
    case FieldType::kSingle:
      return put(p, static_cast<float>(v));
    case FieldType::kInt8:
      return put(p, saturate<std::int8_t>(v));
    case FieldType::kUint8:
      return put(p, saturate<std::uint8_t>(v));
    case FieldType::kInt16:
      return put(p, saturate<std::int16_t>(v));
    case FieldType::kUint16:
      return put(p, saturate<std::uint16_t>(v));
    case FieldType::kInt32:
      return put(p, saturate<std::int32_t>(v));
    case FieldType::kUint32:
      return put(p, saturate<std::uint32_t>(v));
    case FieldType::kBoolean:
      return put(p, static_cast<unsigned char>(v != 0.0 ? 1 : 0));
  }
}

double load(const unsigned char* p, FieldType t) noexcept {
  switch (t) {
    case FieldType::kDouble:
      return get<double>(p);
    case FieldType::kSingle:
      return get<float>(p);
    case FieldType::kInt8:
      return get<std::int8_t>(p);
    case FieldType::kUint8:
      return get<std::uint8_t>(p);
    case FieldType::kInt16:
      return get<std::int16_t>(p);
    case FieldType::kUint16:
      return get<std::uint16_t>(p);
    case FieldType::kInt32:
      return get<std::int32_t>(p);
    case FieldType::kUint32:
      return get<std::uint32_t>(p);
    case FieldType::kBoolean:
      return get<unsigned char>(p) != 0 ? 1.0 : 0.0;
  }
  return 0.0;
}

}  // namespace

struct ErtModel::Call {
  void (*fn)(void) = nullptr;
  ffi_cif cif{};
  std::vector<ffi_type*> types;
  std::vector<void*> values;
  std::vector<void*> pointers;  // storage of the pointer arguments
  int tid = 0;
  Return ret;
  FieldType ret_type = FieldType::kDouble;
};

ErtModel::ErtModel(Config config) : config_(std::move(config)) {
  const std::string who = config_.file + ": model '" + config_.name + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(config_.library, ec)) {
    throw std::runtime_error(config_.library_where + ": no file " + config_.library +
                             " (a relative library is relative to the folder of " + config_.file + ")");
  }
  // RTLD_LOCAL: the library's symbols (its rtU, rtY, rt_nonfinite ...) do not enter the process's
  // global scope, so another model's copies never bind to them. RTLD_NOW: missing symbols fail here.
  handle_ = dlopen(config_.library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* e = dlerror();
    throw std::runtime_error(who + ": cannot load " + config_.library + ": " + (e ? e : "unknown error"));
  }
  {
    std::lock_guard lock(g_open_mutex);
    auto& open = open_libraries();
    if (auto it = open.find(handle_); it != open.end() && (it->second.globals || config_.uses_globals())) {
      const std::string other = it->second.model;
      dlclose(handle_);
      handle_ = nullptr;
      throw std::runtime_error(who + ": " + config_.library + " is already loaded by model '" + other +
                               "' and keeps its data in globals, which two instances would share; "
                               "build a second copy of the library, or generate reusable code");
    }
    ++open.try_emplace(handle_, Open{config_.name, config_.uses_globals(), 0}).first->second.users;
  }
  try {
    in_ = locate(config_.inputs, in_owned_, "inputs");
    out_ = locate(config_.outputs, out_owned_, "outputs");
    if (config_.create.present()) create_ = prepare(config_.create, 0);
    if (config_.destroy.present()) destroy_ = prepare(config_.destroy, 0);
    initialize_ = prepare(config_.initialize, 0);
    if (config_.output.present()) output_ = prepare(config_.output, 0);
    if (config_.update.present()) update_ = prepare(config_.update, 0);
    if (config_.terminate.present()) terminate_ = prepare(config_.terminate, 0);
    for (std::size_t i = 0; i < config_.rates.size(); ++i) {
      const auto& r = config_.rates[i];
      if (r.step.present()) steps_.push_back(prepare(r.step, static_cast<int>(i)));
      ratios_.push_back(r.ratio);
    }
  } catch (...) {
    release();
    throw;
  }
}

ErtModel::~ErtModel() {
  terminate();
  release();
}

void ErtModel::release() noexcept {
  {
    std::lock_guard lock(g_open_mutex);
    auto& open = open_libraries();
    if (auto it = open.find(handle_); it != open.end() && --it->second.users == 0) open.erase(it);
  }
  dlclose(handle_);
}

void* ErtModel::symbol(const char* name) const noexcept { return dlsym(handle_, name); }

unsigned char* ErtModel::locate(const StructLayout& s, std::vector<double>& owned, const char* what) {
  if (!s.size_symbol.empty()) {
    const void* sz = dlsym(handle_, s.size_symbol.c_str());
    if (sz == nullptr) {
      throw std::runtime_error(config_.file + ": " + what + ".size_symbol: no '" + s.size_symbol + "' in " +
                               config_.library);
    }
    std::size_t actual = 0;
    std::memcpy(&actual, sz, sizeof actual);
    if (actual != s.size) {
      throw std::runtime_error(config_.file + ": " + what + ": the library's " + s.size_symbol + " says " +
                               std::to_string(actual) + " bytes but the fields listed make " +
                               std::to_string(s.size) +
                               " bytes: a field is missing, extra or of the wrong type");
    }
  }
  if (s.symbol.empty()) {
    owned.assign((s.size + sizeof(double) - 1) / sizeof(double) + 1, 0.0);
    return reinterpret_cast<unsigned char*>(owned.data());
  }
  void* p = dlsym(handle_, s.symbol.c_str());
  if (p == nullptr) {
    throw std::runtime_error(config_.file + ": " + what + ".symbol: no global '" + s.symbol + "' in " +
                             config_.library + " (is it exported? see docs/ert.md, \"Isolation\")");
  }
  // The symbol table knows the object's size: a field missing or of the wrong type shows here.
  Dl_info info{};
  void* entry = nullptr;
  const bool found = dladdr1(p, &info, &entry, RTLD_DL_SYMENT) != 0;
  const auto* sym = static_cast<const ElfW(Sym)*>(entry);
  const std::size_t size = found && sym != nullptr ? object_size(p, sym->st_size) : 0;
  if (size != 0 && size != s.size) {
    throw std::runtime_error(config_.file + ": " + what + ": '" + s.symbol + "' is " + std::to_string(size) +
                             " bytes in " + config_.library + " but the fields listed make " +
                             std::to_string(s.size) +
                             " bytes: a field is missing, extra or of the wrong type");
  }
  return static_cast<unsigned char*>(p);
}

std::unique_ptr<ErtModel::Call> ErtModel::prepare(const EntryPoint& e, int tid) {
  auto c = std::make_unique<Call>();
  dlerror();
  void* p = dlsym(handle_, e.symbol.c_str());
  if (p == nullptr) {
    throw std::runtime_error(e.where + ": no function '" + e.symbol + "' in " + config_.library +
                             " (exported? see docs/ert.md, \"Isolation\")");
  }
  std::memcpy(&c->fn, &p, sizeof p);
  c->tid = tid;
  const std::size_t n = e.args.size();
  c->types.resize(n);
  c->values.resize(n);
  c->pointers.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Arg& a = e.args[i];
    c->types[i] = &ffi_type_pointer;
    c->values[i] = &c->pointers[i];
    switch (a.kind) {
      case Arg::Kind::kInstance:
        c->values[i] = &instance_;
        break;
      case Arg::Kind::kInputs:
        c->pointers[i] = in_;
        break;
      case Arg::Kind::kOutputs:
        c->pointers[i] = out_;
        break;
      case Arg::Kind::kTid:
        c->types[i] = &ffi_type_sint;
        c->values[i] = &c->tid;
        break;
      case Arg::Kind::kInValue: {
        const Field& f = config_.inputs.fields[static_cast<std::size_t>(a.field)];
        c->types[i] = ffi_of(f.type);
        c->values[i] = in_ + f.offset;  // libffi reads the argument from the input buffer
        break;
      }
      case Arg::Kind::kInPointer:
        c->pointers[i] = in_ + config_.inputs.fields[static_cast<std::size_t>(a.field)].offset;
        break;
      case Arg::Kind::kOutPointer:
        c->pointers[i] = out_ + config_.outputs.fields[static_cast<std::size_t>(a.field)].offset;
        break;
    }
  }
  c->ret = e.returns;
  ffi_type* rtype = &ffi_type_void;
  if (e.returns.kind == Return::Kind::kInstance) rtype = &ffi_type_pointer;
  if (e.returns.kind == Return::Kind::kOutField) {
    c->ret_type = config_.outputs.fields[static_cast<std::size_t>(e.returns.field)].type;
    rtype = ffi_of(c->ret_type);
  }
  if (ffi_prep_cif(&c->cif, FFI_DEFAULT_ABI, static_cast<unsigned>(n), rtype,
                   n ? c->types.data() : nullptr) != FFI_OK) {
    throw std::runtime_error(e.where + ": libffi cannot prepare a call of '" + e.symbol + "'");
  }
  return c;
}

void ErtModel::invoke(Call& c) noexcept {
  union {
    ffi_arg u;
    ffi_sarg s;
    double d;
    float f;
    void* p;
  } r;
  r.u = 0;
  ffi_call(&c.cif, c.fn, &r, c.values.data());
  if (c.ret.kind == Return::Kind::kInstance) {
    instance_ = r.p;
  } else if (c.ret.kind == Return::Kind::kOutField) {
    unsigned char* dst = out_ + config_.outputs.fields[static_cast<std::size_t>(c.ret.field)].offset;
    // libffi widens integral results to a full ffi_arg; every supported type fits a double exactly.
    double v = 0.0;
    switch (c.ret_type) {
      case FieldType::kDouble:
        v = r.d;
        break;
      case FieldType::kSingle:
        v = static_cast<double>(r.f);
        break;
      case FieldType::kInt8:
      case FieldType::kInt16:
      case FieldType::kInt32:
        v = static_cast<double>(static_cast<std::int32_t>(r.s));
        break;
      case FieldType::kUint8:
      case FieldType::kBoolean:
      case FieldType::kUint16:
      case FieldType::kUint32:
        v = static_cast<double>(static_cast<std::uint32_t>(r.u));
        break;
    }
    store(dst, c.ret_type, v);
  }
}

void ErtModel::initialize() {
  if (initialized_) return;
  if (create_) {
    invoke(*create_);
    if (instance_ == nullptr) {
      throw std::runtime_error(config_.file + ": model '" + config_.name + "': " + config_.create.symbol +
                               "() returned no instance");
    }
  }
  invoke(*initialize_);
  base_steps_ = 0;
  initialized_ = true;
}

void ErtModel::terminate() noexcept {
  if (!initialized_) return;
  if (terminate_) invoke(*terminate_);
  if (destroy_) invoke(*destroy_);
  if (create_) instance_ = nullptr;  // freed by terminate or destroy
  initialized_ = false;
}

void ErtModel::output_phase() noexcept {
  if (output_) {
    invoke(*output_);
    return;
  }
  invoke(*steps_[0]);
  for (std::size_t i = 1; i < steps_.size(); ++i) {
    if (base_steps_ % static_cast<std::uint64_t>(ratios_[i]) == 0) invoke(*steps_[i]);
  }
}

void ErtModel::update_phase() noexcept {
  if (update_) invoke(*update_);
  ++base_steps_;
}

void ErtModel::set_input(int field, double value) noexcept {
  const Field& f = config_.inputs.fields[static_cast<std::size_t>(field)];
  store(in_ + f.offset, f.type, value);
}

double ErtModel::input(int field) const noexcept {
  const Field& f = config_.inputs.fields[static_cast<std::size_t>(field)];
  return load(in_ + f.offset, f.type);
}

double ErtModel::output(int field) const noexcept {
  const Field& f = config_.outputs.fields[static_cast<std::size_t>(field)];
  return load(out_ + f.offset, f.type);
}

}  // namespace vmsim::ert
