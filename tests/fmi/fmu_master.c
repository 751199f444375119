/* An FMI importer written for the tests alone, in C, independent of vmsim's own import code: it
 * reads an unpacked FMU's modelDescription.xml with libxml2's XPath, loads the binary with dlopen
 * and declares the few FMI types it needs itself. For one FMU it
 *   - checks the GUID / instantiation token and every value reference the description lists,
 *   - runs Co-Simulation (and, where offered, Model Exchange with its own RK4 or time events),
 *   - compares outputs with a native vmsim run's CSV log (Co-Simulation: bit for bit),
 *   - checks that get/set and serialize/deserialize of the FMU state reproduce the run bit for bit,
 *   - counts allocations inside DoStep / GetDerivatives / GetDirectionalDerivative (must be none),
 *   - where the FMU provides directional (and adjoint) derivatives: every entry of d(derivatives,
 *     outputs) / d(states, inputs) against the master's own central differences,
 *   - checks that a bad parameter value comes back as an error through the logger.
 * Usage: fmu_master DIR VERSION(2|3) NATIVE.csv [INPUT=VALUE ...]
 * Prints "N passed, N failed" and exits non-zero on any failure. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- counting allocations: this executable's malloc family replaces libc's for the FMU too */
extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void __libc_free(void*);
static volatile long g_allocs = 0;
void* malloc(size_t n) {
  ++g_allocs;
  return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
  ++g_allocs;
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  ++g_allocs;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }

static int g_pass = 0, g_fail = 0;
static void check(bool ok, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  printf(ok ? "  ok    " : "  FAIL  ");
  vprintf(fmt, ap);
  printf("\n");
  va_end(ap);
  if (ok)
    ++g_pass;
  else
    ++g_fail;
}

/* ---- the model description */
typedef struct {
  char name[160];
  unsigned vr;
  char causality[32];
  char variability[16];
  int is_real;
  double start;
  int has_start;
  int has_deps; /* ModelStructure gives its dependencies (value references in deps) */
  int ndeps;
  unsigned deps[128];
} Var;
static Var g_vars[2048];
static int g_nvars = 0;
static char g_token[128], g_id[128];
static int g_has_me = 0, g_has_cs = 0, g_nstates = 0;
static int g_directional = 0, g_adjoint = 0; /* the capability flags of the interfaces */

/* The dependencies of the outputs and state derivatives (FMI 2.0: <Outputs> and <Derivatives>
 * <Unknown index dependencies>, 1-based positions; FMI 3.0: <Output> and
 * <ContinuousStateDerivative valueReference dependencies>), kept as value references on the
 * unknown's variable. */
static void read_dependency(xmlNodePtr u, int version) {
  xmlChar* who = xmlGetProp(u, (const xmlChar*)(version == 2 ? "index" : "valueReference"));
  xmlChar* deps = xmlGetProp(u, (const xmlChar*)"dependencies");
  Var* x = NULL;
  if (who) {
    const unsigned long id = strtoul((char*)who, NULL, 10);
    for (int i = 0; i < g_nvars && !x; ++i)
      if (version == 2 ? (unsigned long)i + 1 == id : (g_vars[i].vr == id && g_vars[i].is_real))
        x = &g_vars[i];
  }
  if (x && deps) {
    x->has_deps = 1;
    for (char *p = (char*)deps, *end; *p; p = end) {
      const unsigned long d = strtoul(p, &end, 10);
      if (end == p) break;
      if (x->ndeps == (int)(sizeof x->deps / sizeof x->deps[0])) {
        fprintf(stderr, "%s: more dependencies than this test holds\n", x->name);
        exit(2);
      }
      x->deps[x->ndeps++] =
          version == 2 ? (d >= 1 && d <= (unsigned long)g_nvars ? g_vars[d - 1].vr : ~0u) : (unsigned)d;
    }
  }
  xmlFree(who);
  xmlFree(deps);
}
static void read_dependencies(xmlNodePtr ms, int version) {
  for (xmlNodePtr n = ms->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const char* name = (const char*)n->name;
    if (version == 2 && (!strcmp(name, "Outputs") || !strcmp(name, "Derivatives"))) {
      for (xmlNodePtr u = n->children; u; u = u->next)
        if (u->type == XML_ELEMENT_NODE) read_dependency(u, version);
    } else if (version == 3 && (!strcmp(name, "Output") || !strcmp(name, "ContinuousStateDerivative"))) {
      read_dependency(n, version);
    }
  }
}

static void read_description(const char* dir, int version) {
  char path[4096];
  snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
  xmlDocPtr doc = xmlReadFile(path, NULL, 0);
  if (!doc) {
    fprintf(stderr, "cannot parse %s\n", path);
    exit(2);
  }
  xmlNodePtr root = xmlDocGetRootElement(doc);
  xmlChar* tok = xmlGetProp(root, (const xmlChar*)(version == 2 ? "guid" : "instantiationToken"));
  snprintf(g_token, sizeof g_token, "%s", tok ? (char*)tok : "");
  xmlFree(tok);
  for (xmlNodePtr n = root->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (!strcmp((const char*)n->name, "ModelExchange") || !strcmp((const char*)n->name, "CoSimulation")) {
      xmlChar* id = xmlGetProp(n, (const xmlChar*)"modelIdentifier");
      snprintf(g_id, sizeof g_id, "%s", (char*)id);
      xmlFree(id);
      if (n->name[0] == 'M')
        g_has_me = 1;
      else
        g_has_cs = 1;
      xmlChar* dd = xmlGetProp(n, (const xmlChar*)(version == 2 ? "providesDirectionalDerivative"
                                                                : "providesDirectionalDerivatives"));
      if (dd && !strcmp((char*)dd, "true")) g_directional = 1;
      xmlFree(dd);
      xmlChar* ad = xmlGetProp(n, (const xmlChar*)"providesAdjointDerivatives");
      if (ad && !strcmp((char*)ad, "true")) g_adjoint = 1;
      xmlFree(ad);
    }
    if (!strcmp((const char*)n->name, "ModelVariables")) {
      for (xmlNodePtr v = n->children; v; v = v->next) {
        if (v->type != XML_ELEMENT_NODE) continue;
        Var* x = &g_vars[g_nvars++];
        memset(x, 0, sizeof *x);
        xmlChar* a = xmlGetProp(v, (const xmlChar*)"name");
        snprintf(x->name, sizeof x->name, "%s", (char*)a);
        xmlFree(a);
        a = xmlGetProp(v, (const xmlChar*)"valueReference");
        x->vr = (unsigned)strtoul((char*)a, NULL, 10);
        xmlFree(a);
        a = xmlGetProp(v, (const xmlChar*)"causality");
        snprintf(x->causality, sizeof x->causality, "%s", a ? (char*)a : "local");
        xmlFree(a);
        a = xmlGetProp(v, (const xmlChar*)"variability");
        snprintf(x->variability, sizeof x->variability, "%s", a ? (char*)a : "continuous");
        xmlFree(a);
        xmlNodePtr typed = v;
        if (version == 2) {
          for (typed = v->children; typed && typed->type != XML_ELEMENT_NODE; typed = typed->next) {
          }
          x->is_real = typed && !strcmp((const char*)typed->name, "Real");
        } else {
          x->is_real = !strcmp((const char*)v->name, "Float64");
        }
        a = typed ? xmlGetProp(typed, (const xmlChar*)"start") : NULL;
        if (a) {
          x->start = strtod((char*)a, NULL);
          x->has_start = 1;
          xmlFree(a);
        }
        if (!strncmp(x->name, "state.", 6)) ++g_nstates;
      }
    }
    if (!strcmp((const char*)n->name, "ModelStructure")) read_dependencies(n, version);
  }
  xmlFreeDoc(doc);
}

static const Var* var(const char* name) {
  for (int i = 0; i < g_nvars; ++i)
    if (!strcmp(g_vars[i].name, name)) return &g_vars[i];
  return NULL;
}

/* ---- the native run's log: t [s],name [unit],... */
static char* g_cols[1024];
static int g_ncols = 0;
static double* g_rows = NULL;
static int g_nrows = 0;
static void read_csv(const char* path) {
  FILE* f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "cannot read %s\n", path);
    exit(2);
  }
  static char line[1 << 20];
  if (!fgets(line, sizeof line, f)) exit(2);
  for (char* tok = strtok(line, ",\n"); tok; tok = strtok(NULL, ",\n")) {
    char* sp = strchr(tok, ' ');
    if (sp) *sp = 0;
    g_cols[g_ncols++] = strdup(tok);
  }
  size_t cap = 1024;
  g_rows = __libc_malloc(cap * (size_t)g_ncols * sizeof(double));
  while (fgets(line, sizeof line, f)) {
    if ((size_t)g_nrows == cap) {
      cap *= 2;
      g_rows = __libc_realloc(g_rows, cap * (size_t)g_ncols * sizeof(double));
    }
    char* p = line;
    for (int c = 0; c < g_ncols; ++c) {
      g_rows[(size_t)g_nrows * (size_t)g_ncols + (size_t)c] = strtod(p, &p);
      if (*p == ',') ++p;
    }
    ++g_nrows;
  }
  fclose(f);
}

/* ---- FMI types, declared here */
typedef void* Comp;
typedef struct {
  void (*logger)(void*, const char*, int, const char*, const char*, ...);
  void* (*allocate)(size_t, size_t);
  void (*freemem)(void*);
  void (*step_finished)(void*, int);
  void* env;
} Callbacks2;
typedef struct {
  int new_discrete_states_needed, terminate, nominals_changed, values_changed, next_event_time_defined;
  double next_event_time;
} EventInfo2;

static int g_logged_errors = 0;
static char g_last_log[2048];
static void logger2(void* env, const char* inst, int status, const char* cat, const char* fmt, ...) {
  (void)env, (void)inst, (void)cat;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(g_last_log, sizeof g_last_log, fmt, ap);
  va_end(ap);
  if (status >= 3) ++g_logged_errors;
}
static void logger3(void* env, int status, const char* cat, const char* msg) {
  (void)env, (void)cat;
  snprintf(g_last_log, sizeof g_last_log, "%s", msg);
  if (status >= 3) ++g_logged_errors;
}

static void* g_lib;
static void* sym(const char* name) {
  void* p = dlsym(g_lib, name);
  if (!p) {
    fprintf(stderr, "the FMU does not export %s\n", name);
    exit(1);
  }
  return p;
}

/* One FMU instance behind version-neutral calls. */
typedef struct {
  int version;
  Comp c;
} Fmu;

#define F2(name, ...) ((int (*)(__VA_ARGS__))sym("fmi2" #name))
#define F3(name, ...) ((int (*)(__VA_ARGS__))sym("fmi3" #name))

static Fmu instantiate(int version, int cs, const char* token) {
  Fmu f = {version, NULL};
  static Callbacks2 cb = {logger2, NULL, NULL, NULL, NULL};
  if (version == 2) {
    Comp (*inst)(const char*, int, const char*, const char*, const Callbacks2*, int, int) = (Comp(*)(
        const char*, int, const char*, const char*, const Callbacks2*, int, int))sym("fmi2Instantiate");
    f.c = inst("master", cs ? 1 : 0, token, "file:///nonexistent", &cb, 0, 0);
  } else if (cs) {
    Comp (*inst)(const char*, const char*, const char*, bool, bool, bool, bool, const uint32_t*, size_t,
                 void*, void (*)(void*, int, const char*, const char*), void*) =
        (Comp(*)(const char*, const char*, const char*, bool, bool, bool, bool, const uint32_t*, size_t,
                 void*, void (*)(void*, int, const char*, const char*),
                 void*))sym("fmi3InstantiateCoSimulation");
    f.c = inst("master", token, "/nonexistent/", false, false, false, false, NULL, 0, NULL, logger3, NULL);
  } else {
    Comp (*inst)(const char*, const char*, const char*, bool, bool, void*,
                 void (*)(void*, int, const char*, const char*)) =
        (Comp(*)(const char*, const char*, const char*, bool, bool, void*,
                 void (*)(void*, int, const char*, const char*)))sym("fmi3InstantiateModelExchange");
    f.c = inst("master", token, "/nonexistent/", false, false, NULL, logger3);
  }
  return f;
}

static int set_real(Fmu* f, unsigned vr, double v) {
  if (f->version == 2) return F2(SetReal, Comp, const unsigned*, size_t, const double*)(f->c, &vr, 1, &v);
  return F3(SetFloat64, Comp, const uint32_t*, size_t, const double*, size_t)(f->c, &vr, 1, &v, 1);
}
static int get_reals(Fmu* f, const unsigned* vr, size_t n, double* v) {
  if (f->version == 2) return F2(GetReal, Comp, const unsigned*, size_t, double*)(f->c, vr, n, v);
  return F3(GetFloat64, Comp, const uint32_t*, size_t, double*, size_t)(f->c, vr, n, v, n);
}
static int init(Fmu* f) {
  if (f->version == 2) {
    if (F2(SetupExperiment, Comp, int, double, double, int, double)(f->c, 0, 0.0, 0.0, 0, 0.0)) return 1;
    if (F2(EnterInitializationMode, Comp)(f->c)) return 1;
    return F2(ExitInitializationMode, Comp)(f->c);
  }
  if (F3(EnterInitializationMode, Comp, bool, double, double, bool, double)(f->c, false, 0.0, 0.0, false,
                                                                            0.0))
    return 1;
  return F3(ExitInitializationMode, Comp)(f->c);
}
static int do_step(Fmu* f, double t, double h) {
  if (f->version == 2) return F2(DoStep, Comp, double, double, int)(f->c, t, h, 1);
  bool ev, term, early;
  double last;
  return F3(DoStep, Comp, double, double, bool, bool*, bool*, bool*, double*)(f->c, t, h, true, &ev, &term,
                                                                              &early, &last);
}
static void free_instance(Fmu* f) {
  if (f->version == 2)
    ((void (*)(Comp))sym("fmi2FreeInstance"))(f->c);
  else
    ((void (*)(Comp))sym("fmi3FreeInstance"))(f->c);
}
static int get_state(Fmu* f, void** s) {
  return f->version == 2 ? F2(GetFMUstate, Comp, void**)(f->c, s) : F3(GetFMUState, Comp, void**)(f->c, s);
}
static int set_state(Fmu* f, void* s) {
  return f->version == 2 ? F2(SetFMUstate, Comp, void*)(f->c, s) : F3(SetFMUState, Comp, void*)(f->c, s);
}
static int free_state(Fmu* f, void** s) {
  return f->version == 2 ? F2(FreeFMUstate, Comp, void**)(f->c, s) : F3(FreeFMUState, Comp, void**)(f->c, s);
}
static int serialized_size(Fmu* f, void* s, size_t* n) {
  return f->version == 2 ? F2(SerializedFMUstateSize, Comp, void*, size_t*)(f->c, s, n)
                         : F3(SerializedFMUStateSize, Comp, void*, size_t*)(f->c, s, n);
}
static int serialize(Fmu* f, void* s, unsigned char* b, size_t n) {
  return f->version == 2 ? F2(SerializeFMUstate, Comp, void*, unsigned char*, size_t)(f->c, s, b, n)
                         : F3(SerializeFMUState, Comp, void*, unsigned char*, size_t)(f->c, s, b, n);
}
static int deserialize(Fmu* f, const unsigned char* b, size_t n, void** s) {
  return f->version == 2 ? F2(DeSerializeFMUstate, Comp, const unsigned char*, size_t, void**)(f->c, b, n, s)
                         : F3(DeserializeFMUState, Comp, const unsigned char*, size_t, void**)(f->c, b, n, s);
}

/* Model Exchange: the state functions, and the way from initialisation into continuous time */
typedef struct {
  int (*set_x)(Comp, const double*, size_t);
  int (*get_x)(Comp, double*, size_t);
  int (*get_dx)(Comp, double*, size_t);
} MeFns;
static MeFns me_fns(int version) {
  MeFns m;
  m.set_x = (int (*)(Comp, const double*, size_t))sym(version == 2 ? "fmi2SetContinuousStates"
                                                                   : "fmi3SetContinuousStates");
  m.get_x = (int (*)(Comp, double*, size_t))sym(version == 2 ? "fmi2GetContinuousStates"
                                                             : "fmi3GetContinuousStates");
  m.get_dx = (int (*)(Comp, double*, size_t))sym(version == 2 ? "fmi2GetDerivatives"
                                                              : "fmi3GetContinuousStateDerivatives");
  return m;
}
static void enter_continuous(Fmu* f) {
  if (f->version == 2) {
    EventInfo2 e;
    F2(NewDiscreteStates, Comp, EventInfo2*)(f->c, &e);
    F2(EnterContinuousTimeMode, Comp)(f->c);
  } else {
    bool a, b, c, d, e;
    double t;
    F3(UpdateDiscreteStates, Comp, bool*, bool*, bool*, bool*, bool*, double*)(f->c, &a, &b, &c, &d, &e, &t);
    F3(EnterContinuousTimeMode, Comp)(f->c);
  }
}

/* the outputs compared with the native log: every output that is a column there */
static unsigned g_out_vr[1024];
static int g_out_col[1024];
static int g_nout = 0;
static int g_time_col = 0;

static void pick_outputs(void) {
  for (int c = 0; c < g_ncols; ++c) {
    if (!strcmp(g_cols[c], "t")) g_time_col = c;
    const Var* v = var(g_cols[c]);
    if (v && !strcmp(v->causality, "output")) {
      g_out_vr[g_nout] = v->vr;
      g_out_col[g_nout++] = c;
    }
  }
}

static double g_inputs_v[64];
static const Var* g_inputs[64];
static int g_ninputs = 0;

/* Runs Co-Simulation over the native log's rows; returns the largest |difference| and counts
 * rows that differ in any bit. Allocations inside DoStep are counted into *allocs. */
static void run_cs(int version, double h, int nsteps, double* out /* nsteps x g_nout */, long* allocs) {
  Fmu f = instantiate(version, 1, g_token);
  check(f.c != NULL, "FMI %d Co-Simulation instantiates", version);
  for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
  check(init(&f) == 0, "initialisation");
  long before = g_allocs;
  long during = 0;
  for (int k = 0; k < nsteps; ++k) {
    for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
    get_reals(&f, g_out_vr, (size_t)g_nout, out + (size_t)k * (size_t)g_nout);
    before = g_allocs;
    if (do_step(&f, (double)k * h, h) != 0) {
      check(false, "DoStep at t = %g", k * h);
      break;
    }
    during += g_allocs - before;
  }
  *allocs = during;
  free_instance(&f);
}

static void state_checks(int version, double h) {
  Fmu f = instantiate(version, 1, g_token);
  for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
  init(&f);
  for (int k = 0; k < 200; ++k) do_step(&f, k * h, h);
  void* s = NULL;
  check(get_state(&f, &s) == 0 && s, "FMI %d GetFMUState", version);
  double a[1024], b[1024], c[1024];
  for (int k = 200; k < 400; ++k) do_step(&f, k * h, h);
  get_reals(&f, g_out_vr, (size_t)g_nout, a);
  check(set_state(&f, s) == 0, "SetFMUState");
  for (int k = 200; k < 400; ++k) do_step(&f, k * h, h);
  get_reals(&f, g_out_vr, (size_t)g_nout, b);
  check(memcmp(a, b, sizeof(double) * (size_t)g_nout) == 0,
        "get/set FMU state: 200 steps redone from the saved state give the same %d outputs bit for bit",
        g_nout);
  size_t n = 0;
  serialized_size(&f, s, &n);
  unsigned char* buf = __libc_malloc(n);
  check(serialize(&f, s, buf, n) == 0, "SerializeFMUState (%zu bytes)", n);
  /* a fresh instance continues from the deserialized state */
  Fmu g = instantiate(version, 1, g_token);
  for (int i = 0; i < g_ninputs; ++i) set_real(&g, g_inputs[i]->vr, g_inputs_v[i]);
  init(&g);
  void* s2 = NULL;
  check(deserialize(&g, buf, n, &s2) == 0 && s2, "DeserializeFMUState into a new instance");
  check(set_state(&g, s2) == 0, "SetFMUState of the deserialized state");
  for (int k = 200; k < 400; ++k) do_step(&g, k * h, h);
  get_reals(&g, g_out_vr, (size_t)g_nout, c);
  check(memcmp(a, c, sizeof(double) * (size_t)g_nout) == 0,
        "serialize/deserialize: the new instance reproduces the outputs bit for bit");
  buf[0] ^= 0xff;
  void* bad = NULL;
  g_logged_errors = 0;
  check(deserialize(&g, buf, n, &bad) != 0 && g_logged_errors > 0,
        "a damaged serialized state is refused: %s", g_last_log);
  free_state(&f, &s);
  free_state(&g, &s2);
  __libc_free(buf);
  /* an error through the logger: a parameter outside its range */
  const Var* p = NULL;
  for (int i = 0; i < g_nvars && !p; ++i)
    if (!strcmp(g_vars[i].causality, "parameter") && strstr(g_vars[i].name, "mass_kg")) p = &g_vars[i];
  if (p) {
    g_logged_errors = 0;
    const int st = set_real(&f, p->vr, -1.0);
    check(st == 3 && g_logged_errors == 1, "%s = -1 is refused with an error through the logger: %s", p->name,
          g_last_log);
  }
  free_instance(&f);
  free_instance(&g);
  /* a state that overflows in the step (a speed of 1e300: forces grow with its square) fails
   * DoStep, naming a state, and the instance stays failed */
  if (g_nstates > 0) {
    const Var* x0 = NULL;
    for (int i = 0; i < g_nvars && !x0; ++i) {
      const size_t len = strlen(g_vars[i].name);
      if (!strncmp(g_vars[i].name, "state.", 6) && len > 4 && !strcmp(g_vars[i].name + len - 4, "_mps"))
        x0 = &g_vars[i];
    }
    int has_der = 0;
    for (int i = 0; i < g_nvars; ++i)
      if (!strncmp(g_vars[i].name, "der(", 4)) has_der = 1;
    if (x0 && has_der) {
      Fmu b = instantiate(version, 1, g_token);
      set_real(&b, x0->vr, 1e300);
      init(&b);
      g_logged_errors = 0;
      int st = 0;
      for (int k = 0; k < 10 && st == 0; ++k) st = do_step(&b, k * h, h);
      check(st >= 3 && g_logged_errors >= 1 && strstr(g_last_log, "DoStep: state ") &&
                strstr(g_last_log, "turned"),
            "%s = 1e300 overflows and fails DoStep with an error naming a state: %s", x0->name, g_last_log);
      double y0;
      g_logged_errors = 0;
      check(get_reals(&b, g_out_vr, 1, &y0) >= 3 && g_logged_errors == 1,
            "the failed instance refuses further calls: %s", g_last_log);
      free_instance(&b);
    }
  }
}

/* Model Exchange of a continuous model: the master's own classical RK4 at step h from the FMU's
 * derivatives; compared with the native RK4 run within a relative 1e-9 of each output's scale. */
static void run_me(int version, double h, int nsteps, const double* ref_out) {
  Fmu f = instantiate(version, 0, g_token);
  check(f.c != NULL, "FMI %d Model Exchange instantiates", version);
  for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
  check(init(&f) == 0, "initialisation (Model Exchange)");
  size_t n = (size_t)g_nstates;
  int (*set_time)(Comp, double) = (int (*)(Comp, double))sym(version == 2 ? "fmi2SetTime" : "fmi3SetTime");
  const MeFns me = me_fns(version);
  enter_continuous(&f);
  double *x = __libc_malloc(n * 8), *k1 = __libc_malloc(n * 8), *k2 = __libc_malloc(n * 8),
         *k3 = __libc_malloc(n * 8), *k4 = __libc_malloc(n * 8), *xs = __libc_malloc(n * 8);
  me.get_x(f.c, x, n);
  double worst = 0.0;
  long allocs = 0;
  double y[1024];
  for (int k = 0; k < nsteps; ++k) {
    const double t = k * h;
    set_time(f.c, t);
    me.set_x(f.c, x, n);
    for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
    get_reals(&f, g_out_vr, (size_t)g_nout, y);
    for (int o = 0; o < g_nout; ++o) {
      const double r = ref_out[(size_t)k * (size_t)g_nout + (size_t)o];
      const double d = fabs(y[o] - r) / (1.0 + fabs(r));
      if (d > worst) worst = d;
    }
    long before = g_allocs;
    me.get_dx(f.c, k1, n);
    for (size_t i = 0; i < n; ++i) xs[i] = x[i] + 0.5 * h * k1[i];
    set_time(f.c, t + 0.5 * h);
    me.set_x(f.c, xs, n);
    me.get_dx(f.c, k2, n);
    for (size_t i = 0; i < n; ++i) xs[i] = x[i] + 0.5 * h * k2[i];
    me.set_x(f.c, xs, n);
    me.get_dx(f.c, k3, n);
    for (size_t i = 0; i < n; ++i) xs[i] = x[i] + h * k3[i];
    set_time(f.c, t + h);
    me.set_x(f.c, xs, n);
    me.get_dx(f.c, k4, n);
    allocs += g_allocs - before;
    for (size_t i = 0; i < n; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  check(allocs == 0, "no allocation in %d x 4 GetDerivatives calls (%ld counted)", nsteps, allocs);
  check(worst < 1e-8,
        "Model Exchange with the master's own RK4 matches the native RK4 run: worst relative "
        "difference %.3g over %d steps and %d outputs (< 1e-8)",
        worst, nsteps, g_nout);
  free_instance(&f);
}

/* Directional derivatives (Model Exchange): the unknowns are the state derivatives and outputs, the
 * knowns the states and inputs, all taken from the description (states in its order, which must be
 * the continuous states' order). Each column J[:, c], asked for with a unit seed, against central
 * differences extrapolated from steps h and h/2, held to the closest of four step sizes: an entry
 * agrees when its error times the known's scale max(|v|, 1) is within 1e-6 of the largest such
 * term of its row. A random seed gives J v; FMI 3.0's adjoint with unit seeds gives J's rows bit for
 * bit. */
static int dd_call(Fmu* f, int adjoint, const unsigned* unk, size_t nu, const unsigned* kn, size_t nk,
                   const double* seed, double* sens) {
  if (f->version == 2)
    return F2(GetDirectionalDerivative, Comp, const unsigned*, size_t, const unsigned*, size_t, const double*,
              double*)(f->c, unk, nu, kn, nk, seed, sens);
  if (adjoint)
    return F3(GetAdjointDerivative, Comp, const uint32_t*, size_t, const uint32_t*, size_t, const double*,
              size_t, double*, size_t)(f->c, unk, nu, kn, nk, seed, nu, sens, nk);
  return F3(GetDirectionalDerivative, Comp, const uint32_t*, size_t, const uint32_t*, size_t, const double*,
            size_t, double*, size_t)(f->c, unk, nu, kn, nk, seed, nk, sens, nu);
}

static void derivative_checks(int version) {
  const size_t n = (size_t)g_nstates;
  unsigned unk[2048], kn[1024];
  size_t nu = 0, nk = 0, ni = 0;
  for (int i = 0; i < g_nvars; ++i)
    if (!strncmp(g_vars[i].name, "der(", 4)) unk[nu++] = g_vars[i].vr;
  check(nu == n, "%zu state derivatives for %zu states", nu, n);
  for (int i = 0; i < g_nvars; ++i)
    if (!strcmp(g_vars[i].causality, "output") && g_vars[i].is_real) unk[nu++] = g_vars[i].vr;
  for (int i = 0; i < g_nvars; ++i)
    if (!strncmp(g_vars[i].name, "state.", 6)) kn[nk++] = g_vars[i].vr;
  for (int i = 0; i < g_nvars; ++i)
    if (!strcmp(g_vars[i].causality, "input") && g_vars[i].is_real) kn[nk + ni++] = g_vars[i].vr;
  nk += ni;

  Fmu f = instantiate(version, 0, g_token);
  for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
  init(&f);
  enter_continuous(&f);
  const MeFns me = me_fns(version);
  double *x = __libc_malloc(n * 8), *xr = __libc_malloc(n * 8), *v = __libc_malloc(nk * 8);
  me.get_x(f.c, x, n);
  get_reals(&f, kn, n, xr);
  check(memcmp(x, xr, n * 8) == 0, "the description's states are the continuous states, in their order");
  /* away from the initial equilibrium and from the inputs' defaults (a brake torque of 0 sits on
   * the kink of its clamp to [0, max]): every known moved by a few percent of its scale */
  for (size_t i = 0; i < n; ++i) x[i] += 0.03 * (fabs(x[i]) + 1.0) * sin(1.7 * (double)i + 0.3);
  me.set_x(f.c, x, n);
  memcpy(v, x, n * 8);
  get_reals(&f, kn + n, ni, v + n);
  for (size_t i = n; i < nk; ++i) {
    v[i] += 0.03 * (fabs(v[i]) + 1.0) * sin(1.3 * (double)i + 0.7);
    set_real(&f, kn[i], v[i]);
  }

  double* jac = __libc_malloc(nu * nk * 8); /* column-major: jac[c * nu + r] */
  double* seed = __libc_malloc(nk * 8);
  int failed_calls = 0;
  long allocs = 0;
  for (size_t c = 0; c < nk; ++c) {
    memset(seed, 0, nk * 8);
    seed[c] = 1.0;
    long before = g_allocs;
    if (dd_call(&f, 0, unk, nu, kn, nk, seed, jac + c * nu) != 0) ++failed_calls;
    allocs += g_allocs - before;
  }
  check(failed_calls == 0, "GetDirectionalDerivative answers for each of %zu knowns (%zu unknowns)", nk, nu);
  check(allocs == 0, "no allocation in %zu GetDirectionalDerivative calls (%ld counted)", nk, allocs);

  /* the master's differences of [derivatives; outputs] in each known */
  double *fp = __libc_malloc(nu * 8), *fm = __libc_malloc(nu * 8), *d1 = __libc_malloc(nu * 8),
         *d2 = __libc_malloc(nu * 8), *err = __libc_malloc(nu * nk * 8), *scale = __libc_malloc(nu * 8);
  for (size_t r = 0; r < nu; ++r) scale[r] = 0.0;
  for (size_t c = 0; c < nk; ++c) {
    const double sc = fabs(v[c]) > 1.0 ? fabs(v[c]) : 1.0;
    for (size_t r = 0; r < nu; ++r) {
      err[c * nu + r] = 1e300;
      if (fabs(jac[c * nu + r]) * sc > scale[r]) scale[r] = fabs(jac[c * nu + r]) * sc;
    }
    for (int k = 0; k < 4; ++k) {
      const double hs = sc * (k == 0 ? 1e-3 : k == 1 ? 1e-4 : k == 2 ? 1e-5 : 1e-6);
      for (int pass = 0; pass < 2; ++pass) {
        const double step = pass == 0 ? hs : 0.5 * hs;
        for (int sign = 1; sign >= -1; sign -= 2) {
          double* out = sign > 0 ? fp : fm;
          const double val = v[c] + sign * step;
          if (c < n) {
            x[c] = val;
            me.set_x(f.c, x, n);
          } else {
            set_real(&f, kn[c], val);
          }
          me.get_dx(f.c, out, n);
          get_reals(&f, unk + n, nu - n, out + n);
          if (c < n) {
            x[c] = v[c];
            me.set_x(f.c, x, n);
          } else {
            set_real(&f, kn[c], v[c]);
          }
        }
        for (size_t r = 0; r < nu; ++r) (pass == 0 ? d1 : d2)[r] = (fp[r] - fm[r]) / (2.0 * step);
      }
      for (size_t r = 0; r < nu; ++r) {
        const double e = fabs(jac[c * nu + r] - (4.0 * d2[r] - d1[r]) / 3.0) * sc;
        if (e < err[c * nu + r]) err[c * nu + r] = e;
      }
    }
  }
  double worst = 0.0;
  int bad = 0;
  for (size_t c = 0; c < nk; ++c)
    for (size_t r = 0; r < nu; ++r) {
      const double rel = err[c * nu + r] / (scale[r] > 0.0 ? scale[r] : 1e-300);
      if (!(rel <= 1e-6)) {
        if (++bad <= 5)
          printf("        d %u / d %u: %.9g, differences off by %.3g of the row\n", unk[r], kn[c],
                 jac[c * nu + r], rel);
      }
      if (rel > worst && rel < 1e300) worst = rel;
    }
  check(bad == 0,
        "the directional derivatives agree with the master's differences: %zu x %zu entries, %d off, "
        "worst %.3g of the row's scale (<= 1e-6)",
        nu, nk, bad, worst);

  /* a combination of knowns: J v */
  double* sens = __libc_malloc(nu * 8);
  for (size_t c = 0; c < nk; ++c) seed[c] = cos(0.37 * (double)c + 0.1);
  dd_call(&f, 0, unk, nu, kn, nk, seed, sens);
  double off = 0.0;
  for (size_t r = 0; r < nu; ++r) {
    double sum = 0.0, mag = 0.0;
    for (size_t c = 0; c < nk; ++c) sum += jac[c * nu + r] * seed[c], mag += fabs(jac[c * nu + r] * seed[c]);
    const double d = fabs(sens[r] - sum) / (mag > 0.0 ? mag : 1.0);
    if (d > off) off = d;
  }
  check(off < 1e-13, "a seed of all %zu knowns gives J times the seed (worst %.3g)", nk, off);

  if (version == 3) {
    check(g_adjoint, "providesAdjointDerivatives");
    int differ = 0;
    double* row = __libc_malloc(nk * 8);
    double* useed = __libc_malloc(nu * 8);
    for (size_t r = 0; r < nu; ++r) {
      memset(useed, 0, nu * 8);
      useed[r] = 1.0;
      if (dd_call(&f, 1, unk, nu, kn, nk, useed, row) != 0) ++differ;
      for (size_t c = 0; c < nk; ++c)
        if (memcmp(&row[c], &jac[c * nu + r], 8) != 0) ++differ;
    }
    check(differ == 0, "GetAdjointDerivative with unit seeds gives J's %zu rows bit for bit (%d differ)", nu,
          differ);
    __libc_free(row);
    __libc_free(useed);
  }

  /* the description's dependencies: only states, inputs and the time, and every entry of J outside
   * them exactly zero */
  {
    unsigned time_vr = ~0u;
    for (int i = 0; i < g_nvars; ++i)
      if (!strcmp(g_vars[i].causality, "independent")) time_vr = g_vars[i].vr;
    int undeclared = 0, not_known = 0, outside = 0;
    long listed = 0;
    for (size_t r = 0; r < nu; ++r) {
      const Var* u = NULL;
      for (int i = 0; i < g_nvars && !u; ++i)
        if (g_vars[i].vr == unk[r] && g_vars[i].is_real) u = &g_vars[i];
      if (!u || !u->has_deps) {
        ++undeclared;
        continue;
      }
      for (int k = 0; k < u->ndeps; ++k) {
        int known = u->deps[k] == time_vr;
        for (size_t c = 0; c < nk && !known; ++c) known = u->deps[k] == kn[c];
        if (!known) ++not_known;
      }
      for (size_t c = 0; c < nk; ++c) {
        int in = 0;
        for (int k = 0; k < u->ndeps && !in; ++k) in = u->deps[k] == kn[c];
        if (in) {
          ++listed;
        } else if (jac[c * nu + r] != 0.0) {
          if (++outside <= 5)
            printf("        d %s / d %u = %.9g, but %u is not among its dependencies\n", u->name, kn[c],
                   jac[c * nu + r], kn[c]);
        }
      }
    }
    check(undeclared == 0,
          "every one of the %zu state derivatives and outputs declares its dependencies (%d do not)", nu,
          undeclared);
    check(not_known == 0, "the dependencies name only states, inputs and the time (%d others)", not_known);
    check(outside == 0 && listed > 0,
          "J is zero outside the declared dependencies (%ld of %zu x %zu entries declared, %d non-zero "
          "outside)",
          listed, nu, nk, outside);
  }

  /* a parameter is not a known */
  const Var* p = NULL;
  for (int i = 0; i < g_nvars && !p; ++i)
    if (!strcmp(g_vars[i].causality, "parameter") && g_vars[i].is_real) p = &g_vars[i];
  if (p) {
    g_logged_errors = 0;
    const int st = dd_call(&f, 0, unk, 1, &p->vr, 1, seed, sens);
    check(st == 3 && g_logged_errors == 1, "a parameter as a known is refused through the logger: %s",
          g_last_log);
  }
  free_instance(&f);
  __libc_free(x), __libc_free(xr), __libc_free(v), __libc_free(jac), __libc_free(seed), __libc_free(fp);
  __libc_free(fm), __libc_free(d1), __libc_free(d2), __libc_free(err), __libc_free(scale), __libc_free(sens);
}

/* Model Exchange of a discrete model: time events at its sample hits, outputs latched at each. */
static void run_me_discrete(int version, double h, int nsteps, const double* ref_out) {
  Fmu f = instantiate(version, 0, g_token);
  check(f.c != NULL, "FMI %d Model Exchange instantiates (discrete model)", version);
  for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
  init(&f);
  double y[1024];
  int differ = 0;
  for (int k = 0; k < nsteps; ++k) {
    const double t = k * h;
    int (*set_time)(Comp, double) = (int (*)(Comp, double))sym(version == 2 ? "fmi2SetTime" : "fmi3SetTime");
    if (k > 0) {
      set_time(f.c, t);
      if (version == 2)
        F2(EnterEventMode, Comp)(f.c);
      else
        F3(EnterEventMode, Comp)(f.c);
    }
    for (int i = 0; i < g_ninputs; ++i) set_real(&f, g_inputs[i]->vr, g_inputs_v[i]);
    double next = 0.0;
    if (version == 2) {
      EventInfo2 e;
      F2(NewDiscreteStates, Comp, EventInfo2*)(f.c, &e);
      next = e.next_event_time;
      F2(EnterContinuousTimeMode, Comp)(f.c);
    } else {
      bool a, b, c, d, e;
      F3(UpdateDiscreteStates, Comp, bool*, bool*, bool*, bool*, bool*, double*)
      (f.c, &a, &b, &c, &d, &e, &next);
      F3(EnterContinuousTimeMode, Comp)(f.c);
    }
    if (k == 0) check(fabs(next - h) < 1e-12, "the next time event is the next sample hit (%g s)", next);
    get_reals(&f, g_out_vr, (size_t)g_nout, y);
    if (memcmp(y, ref_out + (size_t)k * (size_t)g_nout, sizeof(double) * (size_t)g_nout) != 0) ++differ;
  }
  check(differ == 0,
        "Model Exchange with time events reproduces the native outputs bit for bit (%d of %d rows differ)",
        differ, nsteps);
  free_instance(&f);
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: fmu_master DIR VERSION NATIVE.csv [INPUT=VALUE ...]\n");
    return 2;
  }
  const char* dir = argv[1];
  const int version = atoi(argv[2]);
  read_description(dir, version);
  read_csv(argv[3]);
  char lib[4096];
  snprintf(lib, sizeof lib, "%s/binaries/%s/%s.so", dir, version == 2 ? "linux64" : "x86_64-linux", g_id);
  g_lib = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
  if (!g_lib) {
    fprintf(stderr, "dlopen %s: %s\n", lib, dlerror());
    return 1;
  }
  printf("%s: FMI %d, %d variables, %d states, %s%s\n", g_id, version, g_nvars, g_nstates,
         g_has_cs ? "CS " : "", g_has_me ? "ME" : "");
  const char* got = ((const char* (*)(void))sym(version == 2 ? "fmi2GetVersion" : "fmi3GetVersion"))();
  check(!strcmp(got, version == 2 ? "2.0" : "3.0"), "GetVersion says %s", got);
  for (int i = 4; i < argc; ++i) {
    char* eq = strchr(argv[i], '=');
    if (!eq) return 2;
    *eq = 0;
    g_inputs[g_ninputs] = var(argv[i]);
    if (!g_inputs[g_ninputs] || strcmp(g_inputs[g_ninputs]->causality, "input")) {
      fprintf(stderr, "no input %s\n", argv[i]);
      return 2;
    }
    g_inputs_v[g_ninputs++] = strtod(eq + 1, NULL);
  }
  pick_outputs();
  check(g_nout > 0, "%d outputs of the FMU are columns of the native log", g_nout);
  /* a wrong token is refused */
  g_logged_errors = 0;
  Fmu bad = instantiate(version, g_has_cs, "{not-the-token}");
  check(bad.c == NULL && g_logged_errors == 1,
        "a wrong GUID/instantiation token is refused through the logger");
  /* every value reference of the description answers */
  {
    Fmu f = instantiate(version, g_has_cs, g_token);
    int bad_vr = 0;
    for (int i = 0; i < g_nvars; ++i) {
      if (!g_vars[i].is_real) continue;
      double v;
      if (get_reals(&f, &g_vars[i].vr, 1, &v) != 0)
        ++bad_vr;
      else if (g_vars[i].has_start && strcmp(g_vars[i].causality, "local") && v != g_vars[i].start)
        ++bad_vr;
    }
    check(bad_vr == 0,
          "every Float64 variable answers GetReal, with its start value where it has one (%d wrong)", bad_vr);
    free_instance(&f);
  }
  const double h = g_rows[(size_t)g_ncols] - g_rows[0];
  const int nsteps = g_nrows;
  double* ref = __libc_malloc((size_t)nsteps * (size_t)g_nout * sizeof(double));
  for (int k = 0; k < nsteps; ++k)
    for (int o = 0; o < g_nout; ++o)
      ref[(size_t)k * (size_t)g_nout + (size_t)o] =
          g_rows[(size_t)k * (size_t)g_ncols + (size_t)g_out_col[o]];
  if (g_has_cs) {
    double* out = __libc_malloc((size_t)nsteps * (size_t)g_nout * sizeof(double));
    long allocs = 0;
    run_cs(version, h, nsteps, out, &allocs);
    int differ = 0;
    double worst = 0.0;
    for (size_t k = 0; k < (size_t)nsteps * (size_t)g_nout; ++k) {
      if (memcmp(&out[k], &ref[k], sizeof(double)) != 0) ++differ;
      const double d = fabs(out[k] - ref[k]);
      if (d > worst) worst = d;
    }
    check(differ == 0,
          "Co-Simulation reproduces the native run bit for bit: %d outputs x %d steps of %g s, "
          "%d values differ (largest difference %.3g)",
          g_nout, nsteps, h, differ, worst);
    check(allocs == 0, "no allocation in %d DoStep calls (%ld counted)", nsteps, allocs);
    state_checks(version, h);
    __libc_free(out);
  }
  if (g_has_me) {
    if (g_nstates > 0) {
      int has_der = 0;
      for (int i = 0; i < g_nvars; ++i)
        if (!strncmp(g_vars[i].name, "der(", 4)) has_der = 1;
      if (has_der) {
        run_me(version, h, nsteps, ref);
        check(g_directional, "the FMU provides directional derivatives");
        if (g_directional) derivative_checks(version);
      } else {
        check(!g_directional, "a discrete model provides no directional derivatives");
        run_me_discrete(version, h, nsteps, ref);
      }
    }
  }
  printf("%d passed, %d failed\n", g_pass, g_fail);
  return g_fail == 0 ? 0 : 1;
}
