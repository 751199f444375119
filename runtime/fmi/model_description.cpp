#include "runtime/fmi/model_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "runtime/fmi/layout.h"

namespace vmsim::fmi {

namespace {

std::string esc(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

bool mul(BaseUnit& u, const std::string& tok, int sign) {
  std::string name = tok;
  int power = 1;
  if (auto k = tok.find('^'); k != std::string::npos) {
    name = tok.substr(0, k);
    try {
      size_t used = 0;
      power = std::stoi(tok.substr(k + 1), &used);
      if (used != tok.size() - k - 1) return false;
    } catch (...) {
      return false;
    }
  }
  power *= sign;
  BaseUnit b;
  if (name == "1") return true;
  if (name == "kg")
    b.kg = 1;
  else if (name == "g")
    b.kg = 1, b.factor = 1e-3;
  else if (name == "m")
    b.m = 1;
  else if (name == "mm")
    b.m = 1, b.factor = 1e-3;
  else if (name == "km")
    b.m = 1, b.factor = 1e3;
  else if (name == "s")
    b.s = 1;
  else if (name == "ms")
    b.s = 1, b.factor = 1e-3;
  else if (name == "us")
    b.s = 1, b.factor = 1e-6;
  else if (name == "min")
    b.s = 1, b.factor = 60.0;
  else if (name == "h")
    b.s = 1, b.factor = 3600.0;
  else if (name == "A")
    b.A = 1;
  else if (name == "K")
    b.K = 1;
  else if (name == "mol")
    b.mol = 1;
  else if (name == "cd")
    b.cd = 1;
  else if (name == "rad")
    b.rad = 1;
  else if (name == "deg")
    b.rad = 1, b.factor = M_PI / 180.0;
  else if (name == "N")
    b.kg = 1, b.m = 1, b.s = -2;
  else if (name == "kN")
    b.kg = 1, b.m = 1, b.s = -2, b.factor = 1e3;
  else if (name == "Pa")
    b.kg = 1, b.m = -1, b.s = -2;
  else if (name == "bar")
    b.kg = 1, b.m = -1, b.s = -2, b.factor = 1e5;
  else if (name == "J")
    b.kg = 1, b.m = 2, b.s = -2;
  else if (name == "W")
    b.kg = 1, b.m = 2, b.s = -3;
  else if (name == "kW")
    b.kg = 1, b.m = 2, b.s = -3, b.factor = 1e3;
  else if (name == "V")
    b.kg = 1, b.m = 2, b.s = -3, b.A = -1;
  else if (name == "Hz")
    b.s = -1;
  else if (name == "L")
    b.m = 3, b.factor = 1e-3;
  else if (name == "rpm")
    b.rad = 1, b.s = -1, b.factor = 2.0 * M_PI / 60.0;
  else
    return false;
  u.kg += power * b.kg, u.m += power * b.m, u.s += power * b.s, u.A += power * b.A, u.K += power * b.K;
  u.mol += power * b.mol, u.cd += power * b.cd, u.rad += power * b.rad;
  u.factor *= std::pow(b.factor, power);
  return true;
}

bool product(BaseUnit& u, std::string s, int sign) {
  if (!s.empty() && s.front() == '(') {
    if (s.back() != ')') return false;
    s = s.substr(1, s.size() - 2);
  }
  std::istringstream in(s);
  std::string tok;
  bool any = false;
  while (in >> tok) {
    if (!mul(u, tok, sign)) return false;
    any = true;
  }
  return any;
}

std::string derivative_unit(const std::string& u) {
  if (u.empty() || u == "1") return "1/s";
  const auto slash = u.find('/');
  if (slash == std::string::npos) return u + "/s";
  const std::string num_part = u.substr(0, slash), den = u.substr(slash + 1);
  if (den == "s") return num_part + "/s^2";
  if (den.size() > 2 && den.compare(0, 2, "s^") == 0 && den.find(' ') == std::string::npos)
    return num_part + "/s^" + std::to_string(std::stoi(den.substr(2)) + 1);
  if (den.front() == '(') return num_part + "/" + den.substr(0, den.size() - 1) + " s)";
  return num_part + "/(" + den + " s)";
}

struct Var {
  std::string name, description, causality, variability, initial, unit, type = "Real";
  std::uint32_t vr = 0;
  std::optional<double> start, min, max;
  std::optional<std::uint32_t> derivative_of;  // index (FMI 2.0, 1-based) or value reference (3.0)
  std::string declared_type;
  enum Role { kOther, kOutput, kDerivative, kState } role = kOther;
};

std::vector<Var> variables(const gen::ModelInfo& m, const Interfaces& ifs) {
  std::vector<Var> v;
  const bool cont = m.kind == gen::ModelKind::kContinuous;
  const std::string var_c = cont ? "continuous" : "discrete";
  {
    Var t;
    t.name = "time";
    t.vr = kVrTime;
    t.causality = "independent";
    t.variability = "continuous";
    t.unit = "s";
    t.description = "simulation time";
    v.push_back(t);
  }
  std::vector<double> p(static_cast<size_t>(m.num_param_slots)), x(static_cast<size_t>(m.num_states));
  for (int i = 0; i < m.num_params; ++i) p[static_cast<size_t>(i)] = m.params[i].default_value;
  m.update_derived(p.data());
  m.initial_states(p.data(), x.data());
  const size_t first_state = v.size();
  for (int i = 0; i < m.num_states; ++i) {
    Var s;
    s.name = state_variable_name(m.states[i].name);
    s.vr = kVrState + static_cast<std::uint32_t>(i);
    s.causality = "local";
    s.variability = var_c;
    s.initial = "approx";
    s.start = x[static_cast<size_t>(i)];
    s.unit = m.states[i].unit;
    s.description = std::string("state: ") + m.states[i].description +
                    " (its start value is computed from the parameters unless it is set)";
    s.role = Var::kState;
    v.push_back(s);
  }
  if (cont) {
    for (int i = 0; i < m.num_states; ++i) {
      Var d;
      d.name = derivative_variable_name(m.states[i].name);
      d.vr = kVrDerivative + static_cast<std::uint32_t>(i);
      d.causality = "local";
      d.variability = "continuous";
      d.unit = derivative_unit(m.states[i].unit);
      d.description = std::string("time derivative of ") + m.states[i].description;
      d.derivative_of =
          static_cast<std::uint32_t>(first_state + static_cast<size_t>(i));  // position, fixed later
      d.role = Var::kDerivative;
      v.push_back(d);
    }
  }
  for (int i = 0; i < m.num_inputs; ++i) {
    Var s;
    s.name = m.inputs[i].name;
    s.vr = kVrInput + static_cast<std::uint32_t>(i);
    s.causality = "input";
    s.variability = "continuous";
    s.start = m.default_inputs[i];
    s.unit = m.inputs[i].unit;
    s.description = m.inputs[i].description;
    v.push_back(s);
  }
  for (int i = 0; i < m.num_outputs; ++i) {
    Var s;
    s.name = m.outputs[i].name;
    s.vr = kVrOutput + static_cast<std::uint32_t>(i);
    s.causality = "output";
    s.variability = var_c;
    s.unit = m.outputs[i].unit;
    s.description = m.outputs[i].description;
    s.role = Var::kOutput;
    v.push_back(s);
  }
  for (int i = 0; i < m.num_params; ++i) {
    const gen::ParamInfo& pi = m.params[i];
    Var s;
    s.name = pi.name;
    s.vr = kVrParam + static_cast<std::uint32_t>(i);
    s.causality = "parameter";
    s.variability = "tunable";
    s.start = pi.default_value;
    s.unit = pi.unit;
    // FMI's min and max include their ends: an excluded end becomes the next double inside the range
    if (std::isfinite(pi.min_value))
      s.min = pi.min_exclusive ? std::nextafter(pi.min_value, gen::kInfinity) : pi.min_value;
    if (std::isfinite(pi.max_value))
      s.max = pi.max_exclusive ? std::nextafter(pi.max_value, -gen::kInfinity) : pi.max_value;
    s.description = std::string(pi.description) + " (source: " + pi.source + ")";
    v.push_back(s);
  }
  if (ifs.co_simulation && cont) {
    Var s;
    s.name = "solver";
    s.vr = kVrSolver;
    s.type = "Enumeration";
    s.declared_type = "Solver";
    s.causality = "structural";
    s.variability = "fixed";
    s.start = kDefaultSolver;
    s.description = "Co-Simulation: the fixed-step integrator of DoStep";
    v.push_back(s);
    Var h;
    h.name = "solver_step_s";
    h.vr = kVrSolverStep;
    h.causality = "structural";
    h.variability = "fixed";
    h.start = kDefaultSolverStep;
    h.unit = "s";
    h.min = 1e-9;
    h.max = 1.0;
    h.description =
        "Co-Simulation: the integrator's largest step; a communication step is cut into equal sub-steps of "
        "at most this";
    v.push_back(h);
  }
  // A unit of no single SI form (a lane group's "N or N m") goes into the description instead
  for (Var& x2 : v)
    if (!x2.unit.empty() && !parse_unit(x2.unit)) {
      x2.description += " [" + x2.unit + "]";
      x2.unit.clear();
    }
  std::set<std::string> names;
  for (const Var& x2 : v)
    if (!names.insert(x2.name).second)
      throw std::invalid_argument("model " + std::string(m.name) + ": two FMU variables are named '" +
                                  x2.name + "'");
  return v;
}

std::string unit_definitions(const std::vector<Var>& vars) {
  std::set<std::string> units;
  for (const Var& v : vars)
    if (!v.unit.empty()) units.insert(v.unit);
  std::ostringstream o;
  o << "  <UnitDefinitions>\n";
  for (const std::string& u : units) {
    const auto b = parse_unit(u);
    if (!b)
      throw std::invalid_argument("unit '" + u + "': not a unit the FMU export can express in SI base units");
    o << "    <Unit name=\"" << esc(u) << "\"><BaseUnit";
    auto e = [&](const char* n, int x) {
      if (x) o << ' ' << n << "=\"" << x << '"';
    };
    e("kg", b->kg), e("m", b->m), e("s", b->s), e("A", b->A), e("K", b->K), e("mol", b->mol), e("cd", b->cd);
    e("rad", b->rad);
    if (b->factor != 1.0) o << " factor=\"" << num(b->factor) << '"';
    o << "/></Unit>\n";
  }
  o << "  </UnitDefinitions>\n";
  return o.str();
}

void header(std::ostringstream& o, const gen::ModelInfo& m, const DescriptionOptions& d,
            const std::string& token) {
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<fmiModelDescription fmiVersion=\"" << (d.fmi_version == 2 ? "2.0" : "3.0") << "\" modelName=\""
    << m.name << "\" " << (d.fmi_version == 2 ? "guid" : "instantiationToken") << "=\"" << token
    << "\" description=\"" << esc(m.description) << "\" generationTool=\"" << esc(d.generation_tool)
    << "\" variableNamingConvention=\"structured\"";
  if (d.fmi_version == 2) o << " numberOfEventIndicators=\"0\"";
  o << ">\n";
}

}  // namespace

std::optional<BaseUnit> parse_unit(const std::string& unit) {
  BaseUnit u;
  if (unit.empty()) return u;
  const auto slash = unit.find('/');
  if (slash == std::string::npos) {
    if (!product(u, unit, 1)) return std::nullopt;
    return u;
  }
  if (unit.find('/', slash + 1) != std::string::npos) return std::nullopt;
  std::string num_part = unit.substr(0, slash), den = unit.substr(slash + 1);
  while (!num_part.empty() && num_part.back() == ' ') num_part.pop_back();
  while (!den.empty() && den.front() == ' ') den.erase(den.begin());
  if (!product(u, num_part, 1) || !product(u, den, -1)) return std::nullopt;
  return u;
}

std::string model_description(const gen::ModelInfo& m, const DescriptionOptions& d) {
  if (d.fmi_version != 2 && d.fmi_version != 3) throw std::invalid_argument("FMI version must be 2 or 3");
  if (!d.interfaces.co_simulation && !d.interfaces.model_exchange)
    throw std::invalid_argument("an FMU needs Co-Simulation, Model Exchange or both");
  std::vector<Var> vars = variables(m, d.interfaces);
  const std::string token = instantiation_token(m, d.fmi_version);
  const bool cont = m.kind == gen::ModelKind::kContinuous;
  const bool me = d.interfaces.model_exchange;
  const char* dd = d.directional_derivatives ? "true" : "false";
  std::ostringstream o;
  header(o, m, d, token);
  if (d.fmi_version == 2) {
    auto sources = [&] {
      if (d.source_files.empty()) return std::string();
      std::string s = "      <SourceFiles>\n";
      for (const auto& f : d.source_files)
        if (f.size() > 4 && f.compare(f.size() - 4, 4, ".cpp") == 0)
          s += "        <File name=\"" + esc(f) + "\"/>\n";
      return s + "      </SourceFiles>\n";
    };
    if (me)
      o << "  <ModelExchange modelIdentifier=\"" << m.name
        << "\" completedIntegratorStepNotNeeded=\"true\" canNotUseMemoryManagementFunctions=\"true\""
           " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\""
        << dd << "\">\n"
        << sources() << "  </ModelExchange>\n";
    if (d.interfaces.co_simulation)
      o << "  <CoSimulation modelIdentifier=\"" << m.name
        << "\" canHandleVariableCommunicationStepSize=\"true\" canNotUseMemoryManagementFunctions=\"true\""
           " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\""
        << dd << "\">\n"
        << sources() << "  </CoSimulation>\n";
  } else {
    if (me)
      o << "  <ModelExchange modelIdentifier=\"" << m.name
        << "\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\""
        << dd << "\" providesAdjointDerivatives=\"" << dd << "\" needsCompletedIntegratorStep=\"false\"/>\n";
    if (d.interfaces.co_simulation)
      o << "  <CoSimulation modelIdentifier=\"" << m.name
        << "\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\""
        << dd << "\" providesAdjointDerivatives=\"" << dd
        << "\" canHandleVariableCommunicationStepSize=\"true\" hasEventMode=\"false\"/>\n";
  }
  o << unit_definitions(vars);
  const bool solver = d.interfaces.co_simulation && cont;
  if (solver) {
    o << "  <TypeDefinitions>\n";
    o << (d.fmi_version == 2 ? "    <SimpleType name=\"Solver\">\n      <Enumeration>\n"
                             : "    <EnumerationType name=\"Solver\">\n");
    static const char* docs[] = {"explicit Euler, order 1",
                                 "Heun, order 2",
                                 "Bogacki-Shampine, order 3",
                                 "classical Runge-Kutta, order 4",
                                 "Dormand-Prince, order 5, fixed step",
                                 "linearly implicit Rosenbrock ROS2, order 2, L-stable"};
    for (int i = 0; i < kNumSolvers; ++i)
      o << (d.fmi_version == 2 ? "        " : "      ") << "<Item name=\"" << kSolverNames[i] << "\" value=\""
        << i + 1 << "\" description=\"" << docs[i] << "\"/>\n";
    o << (d.fmi_version == 2 ? "      </Enumeration>\n    </SimpleType>\n" : "    </EnumerationType>\n");
    o << "  </TypeDefinitions>\n";
  }
  o << "  <LogCategories>\n"
       "    <Category name=\"logStatusError\" description=\"errors\"/>\n"
       "    <Category name=\"logStatusWarning\" description=\"warnings\"/>\n"
       "    <Category name=\"logAll\" description=\"everything else the FMU reports\"/>\n"
       "  </LogCategories>\n";
  const double step = cont ? kDefaultSolverStep : m.baked_step_s;
  o << "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"" << num(step) << "\"/>\n";
  o << "  <ModelVariables>\n";
  // FMI 2.0 refers to variables by their 1-based position, FMI 3.0 by value reference
  std::map<std::uint32_t, size_t> position;
  for (size_t i = 0; i < vars.size(); ++i) position[vars[i].vr] = i + 1;
  for (const Var& v : vars) {
    std::string causality = v.causality;
    if (causality == "structural") causality = d.fmi_version == 2 ? "parameter" : "structuralParameter";
    auto attrs = [&](std::ostringstream& s) {
      if (v.type == "Enumeration") s << " declaredType=\"" << v.declared_type << '"';
      if (!v.unit.empty()) s << " unit=\"" << esc(v.unit) << '"';
      if (v.min) s << " min=\"" << num(*v.min) << '"';
      if (v.max) s << " max=\"" << num(*v.max) << '"';
      if (v.start)
        s << " start=\""
          << (v.type == "Enumeration" ? std::to_string(static_cast<int>(*v.start)) : num(*v.start)) << '"';
      if (v.derivative_of)
        s << " derivative=\"" << (d.fmi_version == 2 ? *v.derivative_of + 1 : vars[*v.derivative_of].vr)
          << '"';
    };
    std::ostringstream a;
    attrs(a);
    if (d.fmi_version == 2) {
      o << "    <ScalarVariable name=\"" << esc(v.name) << "\" valueReference=\"" << v.vr
        << "\" description=\"" << esc(v.description) << "\" causality=\"" << causality << "\" variability=\""
        << v.variability << '"';
      if (!v.initial.empty()) o << " initial=\"" << v.initial << '"';
      if (v.causality == "parameter" || v.causality == "structural") o << " initial=\"exact\"";
      o << "><" << v.type << a.str() << "/></ScalarVariable>\n";
    } else {
      o << "    <" << (v.type == "Real" ? "Float64" : "Enumeration") << " name=\"" << esc(v.name)
        << "\" valueReference=\"" << v.vr << "\" description=\"" << esc(v.description) << "\" causality=\""
        << causality << "\" variability=\"" << v.variability << '"';
      if (!v.initial.empty()) o << " initial=\"" << v.initial << '"';
      o << a.str() << "/>\n";
    }
  }
  o << "  </ModelVariables>\n";
  o << "  <ModelStructure>\n";
  auto ref = [&](size_t i) {
    return d.fmi_version == 2 ? "index=\"" + std::to_string(i + 1) + "\""
                              : "valueReference=\"" + std::to_string(vars[i].vr) + "\"";
  };
  std::vector<size_t> outs, ders, init;
  for (size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].role == Var::kOutput) outs.push_back(i);
    if (vars[i].role == Var::kDerivative && me) ders.push_back(i);
    if (vars[i].role == Var::kOutput ||
        (me && (vars[i].role == Var::kDerivative || vars[i].role == Var::kState)))
      init.push_back(i);
  }
  // What each output and derivative depends on among the knowns (the states, the inputs and the
  // time): the generated Jacobian's pattern, as 1-based positions (FMI 2.0) or value references
  // (FMI 3.0), ascending. Without a pattern (discrete models) the attribute is left out: "depends
  // on every known".
  const gen::JacobianPattern* pat = m.jacobian_pattern;
  std::vector<size_t> known;  // the pattern's column -> position in vars: the states, then the inputs
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].role == Var::kState) known.push_back(i);
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].causality == "input") known.push_back(i);
  size_t time_at = 0;  // the independent variable
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].causality == "independent") time_at = i;
  auto deps = [&](const int* begin, const int* columns, size_t row) {
    std::vector<std::uint32_t> ids;
    auto id = [&](size_t i) { return d.fmi_version == 2 ? static_cast<std::uint32_t>(i + 1) : vars[i].vr; };
    if (pat->time_dependent) ids.push_back(id(time_at));
    for (int k = begin[row]; k < begin[row + 1]; ++k)
      ids.push_back(id(known[static_cast<size_t>(columns[k])]));
    std::sort(ids.begin(), ids.end());
    std::string s = " dependencies=\"";
    for (size_t k = 0; k < ids.size(); ++k) s += (k > 0 ? " " : "") + std::to_string(ids[k]);
    return s + '"';
  };
  auto out_deps = [&](size_t n) { return pat ? deps(pat->y_begin, pat->y_columns, n) : std::string(); };
  auto der_deps = [&](size_t n) { return pat ? deps(pat->dx_begin, pat->dx_columns, n) : std::string(); };
  if (d.fmi_version == 2) {
    if (!outs.empty()) {
      o << "    <Outputs>\n";
      for (size_t n = 0; n < outs.size(); ++n)
        o << "      <Unknown " << ref(outs[n]) << out_deps(n) << "/>\n";
      o << "    </Outputs>\n";
    }
    if (!ders.empty()) {
      o << "    <Derivatives>\n";
      for (size_t n = 0; n < ders.size(); ++n)
        o << "      <Unknown " << ref(ders[n]) << der_deps(n) << "/>\n";
      o << "    </Derivatives>\n";
    }
    if (!init.empty()) {
      o << "    <InitialUnknowns>\n";
      for (size_t i : init) o << "      <Unknown " << ref(i) << "/>\n";
      o << "    </InitialUnknowns>\n";
    }
  } else {
    for (size_t n = 0; n < outs.size(); ++n) o << "    <Output " << ref(outs[n]) << out_deps(n) << "/>\n";
    for (size_t n = 0; n < ders.size(); ++n)
      o << "    <ContinuousStateDerivative " << ref(ders[n]) << der_deps(n) << "/>\n";
    for (size_t i : init) o << "    <InitialUnknown " << ref(i) << "/>\n";
  }
  o << "  </ModelStructure>\n";
  o << "</fmiModelDescription>\n";
  (void)position;
  return o.str();
}

std::string build_description(const gen::ModelInfo& m, const std::vector<std::string>& cpp_files,
                              const std::vector<std::string>& include_dirs) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiBuildDescription fmiVersion=\"3.0\">\n";
  o << "  <BuildConfiguration modelIdentifier=\"" << m.name
    << "\" description=\"C++20; needs the Eigen 3 headers; see sources/README.md\">\n";
  o << "    <SourceFileSet language=\"C++20\" compilerOptions=\"-O2 -fvisibility=hidden\">\n";
  for (const auto& f : cpp_files) o << "      <SourceFile name=\"" << esc(f) << "\"/>\n";
  for (const auto& i : include_dirs) o << "      <IncludeDirectory name=\"" << esc(i) << "\"/>\n";
  o << "    </SourceFileSet>\n";
  o << "    <Library name=\"eigen3\" external=\"true\" description=\"Eigen 3 linear algebra headers\"/>\n";
  o << "  </BuildConfiguration>\n</fmiBuildDescription>\n";
  return o.str();
}

}  // namespace vmsim::fmi
