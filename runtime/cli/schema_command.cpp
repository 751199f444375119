// `vmsim schema`: the keys of every scenario block, printed from the schemas the blocks declare.
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/cli/commands.h"
#include "runtime/core/names.h"
#include "runtime/scenario/loader.h"

namespace vmsim::cli {
namespace {

struct Named {
  std::string name, title;
  const Schema* schema;
};

// The scenario's own sections besides the registry's kinds.
std::vector<Named> sections() {
  return {{"scenario", "the scenario file's top-level keys", &scenario_schema()},
          {"rates", "the rate classes (rates:)", &RateTable::rates_schema()},
          {"rate", "a task's own rate, the map form of rate:", &RateTable::rate_schema()},
          {"realtime", "real-time options (realtime:)", &realtime_schema()},
          {"outputs", "outputs (outputs:)", &outputs_schema()}};
}

void print(const std::string& heading, const std::string& description, const Schema& schema, bool markdown) {
  if (markdown) {
    std::printf("%s", schema.markdown().c_str());
    return;
  }
  std::printf("%s: %s\n\n%s", heading.c_str(), description.c_str(), schema.text(2).c_str());
}

int list_all(const Registry& reg) {
  std::printf("Scenario sections (vmsim schema NAME):\n");
  for (const auto& s : sections()) std::printf("  %-22s %s\n", s.name.c_str(), s.title.c_str());
  for (const auto* c : reg.categories()) {
    std::printf("\n%ss (%s):\n", c->title.c_str(), c->where.c_str());
    for (const auto* k : reg.kinds(c->name))
      std::printf("  %-22s %s\n", k->name.c_str(), k->description.c_str());
  }
  std::printf(
      "\n`vmsim schema NAME` prints a block's keys: type, unit, range, default, meaning; --markdown as a "
      "table.\n");
  return kExitOk;
}

}  // namespace

int print_schema(const Registry& reg, const std::string& name, bool markdown) {
  if (name.empty()) return list_all(reg);
  // "category/kind" picks one of two kinds of the same name (the dds task and the dds source).
  std::string cat, kind = name;
  if (const auto slash = name.find('/'); slash != std::string::npos) {
    cat = name.substr(0, slash);
    kind = name.substr(slash + 1);
  }
  for (const auto& s : sections()) {
    if (cat.empty() && s.name == kind) {
      print(s.name, s.title, *s.schema, markdown);
      return kExitOk;
    }
  }
  std::vector<const BlockKind*> found;
  for (const auto* k : reg.kinds(cat)) {
    if (k->name == kind) found.push_back(k);
  }
  if (found.empty() && cat.empty() && reg.category(kind) != nullptr) {
    for (const auto* k : reg.kinds(kind))
      std::printf("  %-22s %s\n", k->name.c_str(), k->description.c_str());
    return kExitOk;
  }
  if (found.empty()) {
    const std::vector<Named> secs = sections();  // the names below point into it
    std::vector<std::string_view> names;
    for (const auto& s : secs) names.emplace_back(s.name);
    for (const auto* k : reg.kinds()) names.emplace_back(k->name);
    std::fprintf(stderr, "vmsim schema: no block '%s'%s (`vmsim schema` lists them)\n", name.c_str(),
                 did_you_mean(kind, names).c_str());
    return kExitUsage;
  }
  if (found.size() > 1 && markdown) {
    std::fprintf(stderr, "vmsim schema: '%s' names %zu kinds; give CATEGORY/%s (e.g. %s/%s)\n", name.c_str(),
                 found.size(), kind.c_str(), found[0]->category.c_str(), kind.c_str());
    return kExitUsage;
  }
  for (size_t i = 0; i < found.size(); ++i) {
    const BlockKind* k = found[i];
    const BlockCategory* c = reg.category(k->category);
    if (i > 0) std::printf("\n");
    print(k->name + " (" + (c != nullptr ? c->title + ", " + c->where : k->category) + ")", k->description,
          k->schema, markdown);
  }
  return kExitOk;
}

}  // namespace vmsim::cli
