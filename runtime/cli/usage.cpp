// Unknown subcommands and options on the command line: what was not understood, and the closest
// spelling the command knows.
#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/cli/commands.h"
#include "runtime/core/names.h"

namespace vmsim::cli {
namespace {

// The deepest subcommand the parse reached (the root when none).
const CLI::App* deepest(const CLI::App* app) {
  for (const CLI::App* sub : app->get_subcommands()) return deepest(sub);
  return app;
}

std::string command_path(const CLI::App* app) {
  std::string path;
  for (; app != nullptr; app = app->get_parent()) {
    const std::string name = app->get_parent() == nullptr ? std::string("vmsim") : app->get_name();
    path = path.empty() ? name : name + " " + path;
  }
  return path;
}

std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app->get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::vector<std::string> subcommand_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app->get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::string hint(std::string_view what, const std::string& name, const std::vector<std::string>& known) {
  const std::vector<std::string_view> views(known.begin(), known.end());
  return "unknown " + std::string(what) + " '" + name + "'" + did_you_mean(name, views);
}

}  // namespace

std::string unknown_argument_message(const CLI::App& root) {
  const CLI::App* app = deepest(&root);
  const std::vector<std::string> rest = app->remaining();
  if (rest.empty()) return {};
  const std::string& first = rest.front();
  std::string text;
  if (first.size() > 1 && first[0] == '-') {
    text = hint("option", first.substr(0, first.find('=')), option_names(app));
  } else if (const auto subs = subcommand_names(app); !subs.empty()) {
    text = hint("subcommand", first, subs);
  } else {
    text = "unexpected argument '" + first + "'";
  }
  return command_path(app) + ": " + text + "; " + command_path(app) + " --help lists what it takes";
}

}  // namespace vmsim::cli
