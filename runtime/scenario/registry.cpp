#include "runtime/scenario/registry.h"

#include <stdexcept>

#include "runtime/scenario/replay_source.h"

namespace vmsim {

const TaskSpec& BuildContext::rate(const std::string& rate_class) const {
  const auto it = rates.find(rate_class);
  if (it == rates.end()) throw std::invalid_argument("no rate class '" + rate_class + "' in the rate table");
  return it->second;
}

void Registry::add_source_kind(const std::string& kind, const std::string& description, SourceFactory f) {
  sources_[kind] = {description, std::move(f)};
}
void Registry::add_task_kind(const std::string& kind, const std::string& description, TaskFactory f) {
  tasks_[kind] = {description, std::move(f)};
}
void Registry::add_automation(const std::string& mode, const std::string& description, TaskFactory f) {
  automation_[mode] = {description, std::move(f)};
}

const SourceFactory* Registry::source_kind(std::string_view kind) const {
  const auto it = sources_.find(kind);
  return it == sources_.end() ? nullptr : &it->second.factory;
}
const TaskFactory* Registry::task_kind(std::string_view kind) const {
  const auto it = tasks_.find(kind);
  return it == tasks_.end() ? nullptr : &it->second.factory;
}
const TaskFactory* Registry::automation(std::string_view mode) const {
  const auto it = automation_.find(mode);
  return it == automation_.end() ? nullptr : &it->second.factory;
}

std::vector<std::string> Registry::source_kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, e] : sources_) out.push_back(k);
  return out;
}
std::vector<std::string> Registry::task_kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, e] : tasks_) out.push_back(k);
  return out;
}

std::string Registry::describe() const {
  std::string s = "operator source kinds:\n";
  for (const auto& [k, e] : sources_) s += "  " + k + ": " + e.description + "\n";
  s += "task kinds:\n";
  if (tasks_.empty()) s += "  (none in this build)\n";
  for (const auto& [k, e] : tasks_) s += "  " + k + ": " + e.description + "\n";
  s += "automation modes: none (built in)";
  for (const auto& [k, e] : automation_) s += ", " + k;
  s += "\n";
  return s;
}

Registry& default_registry() {
  static Registry r = [] {
    Registry reg;
    reg.add_source_kind("replay", "replays a recorded operator-input CSV log (keys: file, offset_s)",
                        make_replay_source);
    return reg;
  }();
  return r;
}

}  // namespace vmsim
