/* What the FMI 2.0 and 3.0 frames of the test FMUs share: logging, mode checks, the variable table's
 * get and set, and the resource folder. */
#include "test_fmu.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

void fmu_log(Instance* in, Status s, const char* category, const char* fmt, ...) {
  if (!in || !in->log) return;
  if (s == kOK && !in->logging) return; /* debug messages only when asked for; problems always */
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  in->log(in, s, category, msg);
}

Status fmu_error(Instance* in, const char* fmt, ...) {
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  fmu_log(in, kError, "logStatusError", "%s", msg);
  return kError;
}

const char* fmu_mode_name(Mode m) {
  switch (m) {
    case kInstantiated:
      return "the instantiated state";
    case kInitializationMode:
      return "Initialization Mode";
    case kEventMode:
      return "Event Mode";
    case kContinuousTimeMode:
      return "Continuous-Time Mode";
    case kStepMode:
      return "Step Mode";
    case kTerminated:
      return "the terminated state";
  }
  return "an unknown state";
}

bool fmu_allowed(Instance* in, unsigned modes, const char* function) {
  if (!in) return false; /* nothing to log through */
  if (in->mode & modes) return true;
  fmu_error(in, "%s: not allowed in %s", function, fmu_mode_name(in->mode));
  return false;
}

bool fmu_start(Instance* in) {
  memset(in->model, 0, kModel.model_size);
  in->mode = kInstantiated;
  in->time = in->start_time = 0.0;
  if (kModel.start) kModel.start(in);
  return !kModel.instantiate || kModel.instantiate(in);
}

void fmu_calculate(Instance* in) {
  if ((in->mode & (kInstantiated | kInitializationMode)) && kModel.initialize) kModel.initialize(in);
  if (kModel.calculate) kModel.calculate(in);
}

static const char* type_name(VarType t) {
  static const char* const names[] = {"Float32", "Float64", "Int8",   "UInt8",   "Int16",  "UInt16", "Int32",
                                      "UInt32",  "Int64",   "UInt64", "Boolean", "String", "Binary"};
  return names[t];
}

/* the size of one element of the API's array for type t */
static size_t api_size(VarType t, int fmi) {
  switch (t) {
    case kFloat32:
      return sizeof(float);
    case kFloat64:
      return sizeof(double);
    case kInt8:
    case kUInt8:
      return 1;
    case kInt16:
    case kUInt16:
      return 2;
    case kInt32:
    case kUInt32:
      return 4;
    case kInt64:
    case kUInt64:
      return 8;
    case kBoolean:
      return fmi == 2 ? sizeof(int) : sizeof(bool); /* fmi2Boolean is an int, fmi3Boolean a bool */
    case kString:
      return sizeof(const char*);
    case kBinary:
      return sizeof(const uint8_t*);
  }
  return 0;
}

static const Var* find(Instance* in, uint32_t vr, VarType t, const char* function) {
  const Var* other = NULL;
  for (size_t i = 0; i < kModel.n_vars; ++i) {
    const Var* v = &kModel.vars[i];
    if (v->vr != vr) continue;
    if (v->type == t) return v;
    other = v;
  }
  if (other)
    fmu_error(in, "%s: value reference %u is %s, a %s variable", function, (unsigned)vr, other->name,
              type_name(other->type));
  else
    fmu_error(in, "%s: no %s variable has value reference %u", function, type_name(t), (unsigned)vr);
  return NULL;
}

static bool settable(const Instance* in, const Var* v) {
  const unsigned before_init = kInstantiated | kInitializationMode;
  switch (v->kind) {
    case kParameterFixed:
    case kExact:
      return in->mode & before_init;
    case kParameterTunable:
      return in->mode & (before_init | kEventMode | kStepMode);
    case kInput:
      return !(in->mode & kTerminated);
    case kDiscreteInput:
      return !(in->mode & (kTerminated | kContinuousTimeMode));
    case kIndependent:
    case kCalculated:
      return false;
  }
  return false;
}

static int64_t as_int64(VarType t, const void* p) {
  switch (t) {
    case kInt8:
      return *(const int8_t*)p;
    case kUInt8:
      return *(const uint8_t*)p;
    case kInt16:
      return *(const int16_t*)p;
    case kUInt16:
      return *(const uint16_t*)p;
    case kInt32:
      return *(const int32_t*)p;
    case kUInt32:
      return *(const uint32_t*)p;
    case kInt64:
      return *(const int64_t*)p;
    case kUInt64:
      return (int64_t) * (const uint64_t*)p;
    default:
      return 0;
  }
}

Status fmu_get(Instance* in, const uint32_t vr[], size_t n, VarType t, void* values, const char* function) {
  if (!fmu_allowed(in, ~0u, function)) return kError;
  if (n > 0 && (!vr || !values)) return fmu_error(in, "%s: a NULL array", function);
  fmu_calculate(in); /* outputs are functions of the inputs as set now (direct feedthrough) */
  const size_t es = api_size(t, in->fmi);
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], t, function);
    if (!v) return kError;
    char* out = (char*)values + i * es;
    const char* p = (const char*)in->model + v->offset;
    if (v->kind == kIndependent)
      memcpy(out, &in->time, sizeof(double));
    else if (t == kString)
      memcpy(out, &p, sizeof p); /* the string itself: valid until the next call */
    else
      memcpy(out, p, es);
  }
  return kOK;
}

Status fmu_set(Instance* in, const uint32_t vr[], size_t n, VarType t, const void* values,
               const char* function) {
  if (!fmu_allowed(in, ~(unsigned)kTerminated, function)) return kError;
  if (n > 0 && (!vr || !values)) return fmu_error(in, "%s: a NULL array", function);
  const size_t es = api_size(t, in->fmi);
  /* every value checked before any is written: a refused call changes nothing */
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], t, function);
    if (!v) return kError;
    if (!settable(in, v))
      return fmu_error(in, "%s: %s cannot be set in %s", function, v->name, fmu_mode_name(in->mode));
    const void* x = (const char*)values + i * es;
    if (t == kString) {
      const char* s = *(const char* const*)x;
      if (!s) return fmu_error(in, "%s: %s: a NULL string", function, v->name);
      if (strlen(s) + 1 > v->capacity)
        return fmu_error(in, "%s: %s: longer than %zu characters", function, v->name, v->capacity - 1);
    }
    if (v->ranged) {
      const int64_t k = as_int64(t, x);
      if (k < v->min || k > v->max)
        return fmu_error(in, "%s: %s = %lld is outside [%lld, %lld]", function, v->name, (long long)k,
                         (long long)v->min, (long long)v->max);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], t, function);
    char* p = (char*)in->model + v->offset;
    const void* x = (const char*)values + i * es;
    if (t == kString) {
      const char* s = *(const char* const*)x;
      memcpy(p, s, strlen(s) + 1);
    } else if (t == kBoolean && in->fmi == 2) {
      const int b = *(const int*)x != 0; /* any nonzero fmi2Boolean is true; kept as fmi2True */
      memcpy(p, &b, sizeof b);
    } else {
      memcpy(p, x, es);
    }
  }
  return kOK;
}

Status fmu_get_binary(Instance* in, const uint32_t vr[], size_t n, size_t sizes[], const uint8_t* values[]) {
  if (!fmu_allowed(in, ~0u, "fmi3GetBinary")) return kError;
  if (n > 0 && (!vr || !sizes || !values)) return fmu_error(in, "fmi3GetBinary: a NULL array");
  fmu_calculate(in);
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], kBinary, "fmi3GetBinary");
    if (!v) return kError;
    values[i] = (const uint8_t*)in->model + v->offset;
    memcpy(&sizes[i], (const char*)in->model + v->size_offset, sizeof(size_t));
  }
  return kOK;
}

Status fmu_set_binary(Instance* in, const uint32_t vr[], size_t n, const size_t sizes[],
                      const uint8_t* const values[]) {
  if (!fmu_allowed(in, ~(unsigned)kTerminated, "fmi3SetBinary")) return kError;
  if (n > 0 && (!vr || !sizes || !values)) return fmu_error(in, "fmi3SetBinary: a NULL array");
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], kBinary, "fmi3SetBinary");
    if (!v) return kError;
    if (!settable(in, v))
      return fmu_error(in, "fmi3SetBinary: %s cannot be set in %s", v->name, fmu_mode_name(in->mode));
    if (sizes[i] > v->capacity)
      return fmu_error(in, "fmi3SetBinary: %s: %zu bytes, at most %zu", v->name, sizes[i], v->capacity);
    if (sizes[i] > 0 && !values[i]) return fmu_error(in, "fmi3SetBinary: %s: a NULL value", v->name);
  }
  for (size_t i = 0; i < n; ++i) {
    const Var* v = find(in, vr[i], kBinary, "fmi3SetBinary");
    if (sizes[i] > 0) memcpy((char*)in->model + v->offset, values[i], sizes[i]);
    memcpy((char*)in->model + v->size_offset, &sizes[i], sizeof(size_t));
  }
  return kOK;
}

static int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  return tolower((unsigned char)c) - 'a' + 10;
}

/* a folder path ends in '/' (resources are opened as folder + file name); false when it does not fit */
static bool end_with_slash(char* dir, size_t capacity) {
  const size_t k = strlen(dir);
  if (k > 0 && dir[k - 1] == '/') return true;
  if (k + 2 > capacity) return false;
  dir[k] = '/';
  dir[k + 1] = '\0';
  return true;
}

bool fmu_resources_from_uri(Instance* in, const char* uri) {
  in->resources[0] = '\0';
  snprintf(in->resource_location, sizeof in->resource_location, "%s", uri ? uri : "(none)");
  if (!uri) return false;
  const char* p;
  if (strncasecmp(uri, "file://", 7) == 0) {
    p = uri + 7; /* an authority: empty or localhost (RFC 8089) */
    if (strncasecmp(p, "localhost/", 10) == 0) p += 9;
  } else if (strncasecmp(uri, "file:", 5) == 0) {
    p = uri + 5;
  } else {
    return false;
  }
  if (*p != '/') return false; /* no other host's files, no relative paths */
  size_t k = 0;
  for (; *p; ++p) {
    if (k + 1 >= sizeof in->resources) return false;
    if (p[0] == '%' && isxdigit((unsigned char)p[1]) && isxdigit((unsigned char)p[2])) {
      in->resources[k++] = (char)(hex(p[1]) * 16 + hex(p[2]));
      p += 2;
    } else {
      in->resources[k++] = *p;
    }
  }
  in->resources[k] = '\0';
  if (!end_with_slash(in->resources, sizeof in->resources)) {
    in->resources[0] = '\0';
    return false;
  }
  return true;
}

void fmu_resources_from_path(Instance* in, const char* path) {
  snprintf(in->resource_location, sizeof in->resource_location, "%s", path ? path : "(none)");
  in->resources[0] = '\0';
  if (!path || !*path || strlen(path) + 2 > sizeof in->resources) return;
  strcpy(in->resources, path);
  end_with_slash(in->resources, sizeof in->resources);
}

bool fmu_read_resource(Instance* in, const char* file, char* buf, size_t capacity) {
  if (!in->resources[0]) {
    fmu_error(in, "cannot read the resource %s: the resource location '%s' is not a usable folder", file,
              in->resource_location);
    return false;
  }
  char path[sizeof in->resources + 256];
  snprintf(path, sizeof path, "%s%s", in->resources, file);
  FILE* f = fopen(path, "rb");
  if (!f) {
    fmu_error(in, "cannot read the resource %s: %s", path, strerror(errno));
    return false;
  }
  const size_t n = fread(buf, 1, capacity - 1, f);
  const bool bad = ferror(f);
  fclose(f);
  if (bad) {
    fmu_error(in, "cannot read the resource %s: a read error", path);
    return false;
  }
  buf[n] = '\0';
  return true;
}
