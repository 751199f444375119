#include "runtime/core/registry.h"

#include <stdexcept>

#include "runtime/core/names.h"

namespace vmsim {

void Registry::add_category(BlockCategory c) {
  for (const auto& have : categories_) {
    if (have.name == c.name) throw std::logic_error("registry: category '" + c.name + "' declared twice");
  }
  categories_.push_back(std::move(c));
}

BlockKind& Registry::add_kind(BlockKind kind) {
  if (category(kind.category) == nullptr)
    throw std::logic_error("registry: kind '" + kind.name + "' of an undeclared category '" + kind.category +
                           "'");
  auto key = std::make_pair(kind.category, kind.name);
  auto it = kinds_.insert_or_assign(std::move(key), std::move(kind)).first;
  return it->second;
}

const BlockKind* Registry::find(std::string_view category, std::string_view name) const noexcept {
  for (const auto& [key, k] : kinds_) {
    if (key.first == category && key.second == name) return &k;
  }
  return nullptr;
}

const BlockKind& Registry::require(const ConfigNode& where, std::string_view category,
                                   std::string_view name) const {
  if (const BlockKind* k = find(category, name)) return *k;
  const BlockCategory* c = this->category(category);
  std::vector<std::string_view> names;
  std::string list;
  for (const auto* k : kinds(category)) {
    names.emplace_back(k->name);
    list += (list.empty() ? "" : ", ") + k->name;
  }
  where.fail("unknown " + (c != nullptr ? c->title : std::string(category)) + " '" + std::string(name) +
             "' in this build" + did_you_mean(name, names) + " (" + (list.empty() ? "none" : list) +
             "; `vmsim schema` lists them)");
}

const BlockCategory* Registry::category(std::string_view name) const noexcept {
  for (const auto& c : categories_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<const BlockCategory*> Registry::categories() const {
  std::vector<const BlockCategory*> out;
  for (const auto& c : categories_) out.push_back(&c);
  return out;
}

std::vector<const BlockKind*> Registry::kinds(std::string_view category) const {
  std::vector<const BlockKind*> out;
  for (const auto& c : categories_) {
    if (!category.empty() && c.name != category) continue;
    for (const auto& [key, k] : kinds_) {
      if (key.first == c.name) out.push_back(&k);
    }
  }
  return out;
}

std::string Registry::describe() const {
  std::string s;
  for (const auto& c : categories_) {
    s += c.title + "s (" + c.where + "):\n";
    const auto ks = kinds(c.name);
    if (ks.empty()) s += "  (none in this build)\n";
    for (const auto* k : ks) s += "  " + k->name + ": " + k->description + "\n";
  }
  return s;
}

}  // namespace vmsim
