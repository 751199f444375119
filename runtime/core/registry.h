#pragma once

#include <any>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"

namespace vmsim {

/// A kind of block that a configuration file can name: which category it belongs to (operator
/// sources, tasks, automation modes ...), its name, what it does, the schema of its section and
/// the factory that builds it.
struct BlockKind {
  std::string category;
  std::string name;
  std::string description;
  Schema schema;
  std::any factory;        ///< a std::function of the category's factory type
  std::string rate_class;  ///< kinds that build tasks: the rate class they run at by default
};

/// What a category of kinds is, for messages and `vmsim schema`.
struct BlockCategory {
  std::string name;   ///< "source", "task", "automation" ...
  std::string title;  ///< "operator source kind"
  std::string where;  ///< where a file names a kind: "operator.sources.NAME.kind"
};

/// The one registry of self-describing blocks. Every block registers here with its schema; the
/// loaders look kinds up by category and name, and docs and `vmsim schema` are printed from it.
/// The factory type is the category's (the scenario layer defines them); add() and factory()
/// must agree on it. Register before loading; not thread-safe.
class Registry {
 public:
  /// Declares a category (once).
  void add_category(BlockCategory category);
  /// Adds a kind; a second kind of the same category and name replaces the first.
  template <typename Factory>
  BlockKind& add(std::string category, std::string name, std::string description, Schema schema,
                 Factory factory) {
    return add_kind(BlockKind{std::move(category), std::move(name), std::move(description), std::move(schema),
                              std::any(std::move(factory)), ""});
  }

  /// The kind, or nullptr.
  const BlockKind* find(std::string_view category, std::string_view name) const noexcept;
  /// The kind; fails at `where` naming the category's kinds and the closest name when unknown.
  const BlockKind& require(const ConfigNode& where, std::string_view category, std::string_view name) const;
  /// The factory of a kind, as the type it was registered with.
  template <typename Factory>
  static const Factory& factory(const BlockKind& kind) {
    return std::any_cast<const Factory&>(kind.factory);
  }

  const BlockCategory* category(std::string_view name) const noexcept;
  std::vector<const BlockCategory*> categories() const;
  /// The kinds of a category, by name; of every category when empty.
  std::vector<const BlockKind*> kinds(std::string_view category = {}) const;
  /// "name: description" lines per category, for help texts.
  std::string describe() const;

 private:
  BlockKind& add_kind(BlockKind kind);
  std::vector<BlockCategory> categories_;
  std::map<std::pair<std::string, std::string>, BlockKind> kinds_;  // node-based: references stay valid
};

}  // namespace vmsim
