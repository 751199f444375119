#include "runtime/scenario/kinds.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "runtime/core/names.h"
#include "runtime/core/rates.h"

namespace vmsim {
namespace {

// The default rate classes. Budgets are [A] assumptions sized for the 2 kHz base period (500 us).
struct DefaultClass {
  const char* name;
  double hz;
  double budget_us;
  const char* description;
};
constexpr DefaultClass kDefaultClasses[] = {
    {"plant", 2000, 250, "continuous models (the vehicle, the plant)"},
    {"controller", 1000, 50, "discrete models and machine controllers (the arm controller, drive)"},
    {"operator", 100, 50,
     "the operator task, which polls every operator source (devices, the simulated human)"},
    {"reference", 100, 20, "scripted references and the road task"},
    {"automation", 100, 200, "the automation"},
    {"publish", 100, 100, "DDS publishing (an observer)"},
    {"log", 100, 50, "logs (an observer; a log's decimation sets its own rate)"},
};

std::string hz_text(double hz) {
  std::ostringstream os;
  os << hz;
  return os.str();
}

}  // namespace

RateTable::RateTable(double base_rate_hz) : base_hz_(base_rate_hz) {
  for (const auto& d : kDefaultClasses) {
    Class c;
    c.name = d.name;
    c.hz = d.hz;
    c.spec.divisor = std::max(1, static_cast<int>(std::lround(base_rate_hz / d.hz)));
    c.spec.budget_s = d.budget_us * 1e-6;
    c.description = d.description;
    classes_.push_back(std::move(c));
  }
}

const RateTable::Class* RateTable::find(std::string_view name) const noexcept {
  for (const auto& c : classes_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const RateTable::Class& RateTable::require(const ConfigNode& where, std::string_view name) const {
  if (const Class* c = find(name)) return *c;
  std::string known;
  std::vector<std::string_view> names;
  for (const auto& c : classes_) {
    known += (known.empty() ? "" : ", ") + c.name;
    names.emplace_back(c.name);
  }
  where.fail("unknown rate class '" + std::string(name) + "'" + did_you_mean(name, names) +
             " (known: " + known + ")");
}

const Schema& RateTable::rates_schema() {
  static const Schema s = [] {
    Schema k("the rate classes: named default rates that tasks take unless their section gives `rate:`");
    for (const auto& d : kDefaultClasses) {
      k.key(d.name)
          .custom("Hz, or {hz, budget_us, priority}")
          .def(hz_text(d.hz))
          .doc(std::string(d.description) + "; budget " + hz_text(d.budget_us) + " us [A]");
    }
    return k;
  }();
  return s;
}

const Schema& RateTable::rate_schema() {
  static const Schema s = [] {
    Schema k("a task's own rate (the map form of `rate:`)");
    k.key("class").string().doc("the rate class to start from (default: the kind's class)");
    k.key("hz").number("Hz", Range::above(0)).doc("the rate; it must divide the base rate");
    k.key("period_s")
        .number("s", Range::above(0))
        .doc("the period instead of hz; a multiple of the base period");
    k.key("budget_us")
        .number("us", Range::between(0, 1e7))
        .doc("execution-time budget per run; over it is counted");
    k.key("priority")
        .integer(Range::between(-1000, 1000))
        .doc("order among tasks of the same rate (higher first)");
    return k;
  }();
  return s;
}

TaskSpec RateTable::read_rate(const ConfigNode& node, TaskSpec spec) const {
  const ConfigNode n = node.bind(rate_schema());
  const auto hz = n.get("hz");
  const auto period = n.get("period_s");
  if (hz && period) period->fail("give hz or period_s, not both");
  try {
    if (hz) spec.divisor = rate_divisor(hz->as_number(), base_hz_);
    if (period) spec.divisor = rate_divisor(1.0 / period->as_number(), base_hz_);
  } catch (const std::invalid_argument& e) {
    (hz ? *hz : *period).fail(e.what());
  }
  if (auto b = n.get("budget_us")) spec.budget_s = b->as_number() * 1e-6;
  if (auto p = n.get("priority")) spec.priority = static_cast<int>(n.integer("priority"));
  return spec;
}

void RateTable::configure(const ConfigNode& rates) {
  for (const auto& [name, node] : rates.entries()) {
    const Class& known = require(node, name);
    Class& c = classes_[static_cast<std::size_t>(&known - classes_.data())];
    if (node.is_scalar()) {
      try {
        c.spec.divisor = rate_divisor(node.as_number(Range::above(0), "Hz"), base_hz_);
      } catch (const std::invalid_argument& e) {
        node.fail(e.what());
      }
    } else {
      if (node.is_map() && (node.has("class") || node.has("period_s")))
        node.fail("a rate class is given as {hz, budget_us, priority}");
      c.spec = read_rate(node, c.spec);
    }
    c.hz = base_hz_ / c.spec.divisor;
  }
}

TaskSpec RateTable::resolve(const std::optional<ConfigNode>& rate, std::string_view default_class) const {
  const Class* dflt = find(default_class);
  if (dflt == nullptr) throw std::logic_error("no rate class '" + std::string(default_class) + "'");
  if (!rate) return dflt->spec;
  if (rate->is_scalar()) {
    const std::string text = rate->as_string();
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (!text.empty() && *end == '\0') {
      TaskSpec spec = dflt->spec;
      try {
        spec.divisor = rate_divisor(rate->as_number(Range::above(0), "Hz"), base_hz_);
      } catch (const std::invalid_argument& e) {
        rate->fail(e.what());
      }
      return spec;
    }
    return require(*rate, text).spec;
  }
  if (!rate->is_map())
    rate->fail("expected a rate class, a number of Hz, or {class | hz | period_s, budget_us, priority}");
  TaskSpec spec = dflt->spec;
  if (auto c = rate->get("class")) spec = require(*c, c->as_string()).spec;
  return read_rate(*rate, spec);
}

TaskSpec BuildContext::rate() const { return rate(rate_class); }

void BuildContext::claim(const std::string& key, const std::string& value, const ConfigNode& where) const {
  const auto [it, first] = claims->emplace(key, std::make_pair(value, where.where()));
  if (!first && it->second.first != value)
    where.fail(key + " is already used with another configuration at " + it->second.second +
               "; one run has one configuration per " + key.substr(0, key.rfind(' ')));
}

TaskSpec BuildContext::rate(std::string_view default_class) const {
  if (rates == nullptr) throw std::logic_error("BuildContext without a rate table");
  std::optional<ConfigNode> r;
  if (section && section->is_map()) r = section->get("rate");
  return rates->resolve(r, default_class);
}

const TaskSpec& BuildContext::class_rate(std::string_view name) const {
  if (rates == nullptr) throw std::logic_error("BuildContext without a rate table");
  const RateTable::Class* c = rates->find(name);
  if (c == nullptr)
    throw std::invalid_argument("no rate class '" + std::string(name) + "' in the rate table");
  return c->spec;
}

std::string BuildContext::path(const std::string& relative) const {
  std::filesystem::path p = relative;
  if (p.is_relative() && !scenario_dir.empty()) p = std::filesystem::path(scenario_dir) / p;
  return p.string();
}

InputSource parse_input_source(const ConfigNode& node, const std::string& unit) {
  InputSource src;
  if (node.is_map()) {
    static const Schema wired = [] {
      Schema k;
      k.key("signal").string().required().doc("the bus signal");
      k.key("gain").number("", Range::between(-1e12, 1e12)).def(1.0).doc("input = gain * signal + offset");
      k.key("offset").custom("a number in the input's unit").doc("added after the gain");
      return k;
    }();
    const ConfigNode n = node.bind(wired);
    src.signal = n.string("signal");
    src.gain = n.number("gain");
    if (auto o = n.get("offset")) src.offset = o->as_number(-1e12, 1e12, unit);
    return src;
  }
  if (!node.is_scalar()) node.fail(std::string("expected ") + kInputSourceForms);
  const std::string s = node.as_string();
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  if (!s.empty() && *end == '\0') {
    src.held = true;
    src.value = node.as_number(-1e300, 1e300, unit);
  } else {
    src.signal = s;
  }
  return src;
}

void add_rate_key(Schema& schema, const std::string& default_class, std::string description) {
  FieldBuilder f = schema.key("rate");
  f.custom(kRateForms, RateTable::rate_schema()).see("rate").doc(std::move(description));
  if (!default_class.empty()) f.def(default_class);
}

void declare_scenario_categories(Registry& registry) {
  registry.add_category({category::kBlock, "scenario block", "a section of the scenario"});
  registry.add_category({category::kSource, "operator source kind", "operator.sources.NAME.kind"});
  registry.add_category({category::kController, "controller", "controller.NAME"});
  registry.add_category({category::kAutomation, "automation mode", "automation.mode"});
  registry.add_category({category::kTask, "task kind", "tasks[].kind"});
  registry.add_category({category::kLog, "log kind", "outputs.logs[].kind"});
  registry.add_category({category::kFile, "configuration file", "a file of its own"});
}

namespace {

Schema with_common_keys(const char* category, const std::string& name, const std::string& rate_class,
                        Schema own) {
  Schema s(own.description());
  const std::string cat = category;
  if (cat == category::kTask) {
    s.key("kind").string().required().doc("the task kind: " + name);
  } else if (cat == category::kAutomation) {
    s.key("mode").string().required().doc("the automation mode: " + name);
  } else if (cat == category::kLog) {
    s.key("kind").string().def(name).doc(
        "the log kind; without it, the file's extension chooses: .mat mat, .mcap mcap, any other csv");
  }
  s.include(own);
  if (!rate_class.empty() && own.find("rate") == nullptr) {
    add_rate_key(s, rate_class, "how often the task runs; the rate divides the base rate");
  }
  return s;
}

}  // namespace

void add_task_kind(Registry& registry, const char* category, std::string name, std::string description,
                   std::string rate_class, Schema schema, TaskFactory factory) {
  Schema s = with_common_keys(category, name, rate_class, std::move(schema));
  BlockKind& k = registry.add(category, name, std::move(description), std::move(s), std::move(factory));
  k.rate_class = std::move(rate_class);
}

void add_source_kind(Registry& registry, std::string name, std::string description, Schema schema,
                     SourceFactory factory) {
  Schema s(schema.description());
  s.key("kind").string().required().doc("the operator source kind: " + name);
  s.include(schema);
  registry.add(category::kSource, std::move(name), std::move(description), std::move(s), std::move(factory));
}

}  // namespace vmsim
