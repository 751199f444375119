#include "runtime/blocks/log_file.h"

#include <string>
#include <system_error>

namespace vmsim {

std::filesystem::path log_output_path(const ConfigNode& node, const BuildContext& ctx) {
  const ConfigNode key = node.at("file");
  const std::string file = key.as_string();
  if (file.empty() || file.find('/') != std::string::npos) key.fail(kLogFileDoc);
  if (file == "." || file == "..") key.fail("'" + file + "' is a folder, not a file name");
  if (file == "summary.json" || file == "checkpoint.vmsimckp")
    key.fail("'" + file + "' is a file the run writes itself; give the log another name");
  if (file.size() > 5 && file.ends_with(".part"))
    key.fail("a name ending in .part is how an unfinished log is kept; give the log another name");
  const auto out_path = std::filesystem::path(ctx.out_dir) / file;
  if (std::error_code ec; std::filesystem::is_directory(out_path, ec))
    key.fail("'" + out_path.string() + "' is a folder; a log needs a file of that name");
  return out_path;
}

void add_log_keys(Schema& s) {
  s.key("file").string().required().doc(kLogFileDoc);
  s.key("signals")
      .custom("a signal name or shell glob, or a list of them (\"*\" logs everything)")
      .required()
      .doc("the columns after t [s], in the bus's order for each pattern");
  add_decimation_key(s);
}

void add_decimation_key(Schema& s) {
  s.key("decimation").integer(Range::between(1, 100000000)).doc("base ticks per row (instead of rate)");
}

TaskSpec log_rate(const ConfigNode& node, const BuildContext& ctx) {
  TaskSpec spec = ctx.rate();
  if (auto dec = node.get("decimation")) {
    if (node.has("rate") && node.get("rate")) dec->fail("give decimation or rate, not both");
    spec.divisor = static_cast<int>(node.integer("decimation"));
  }
  return spec;
}

std::string log_task_name(const BuildContext& ctx) {
  return ctx.index == 0 ? "log" : "log" + std::to_string(ctx.index + 1);
}

LogSection read_log_section(const ConfigNode& node, const BuildContext& ctx) {
  LogSection l;
  l.path = log_output_path(node, ctx);
  const ConfigNode sig = node.at("signals");
  if (sig.is_scalar()) {
    l.patterns.push_back(sig.as_string());
  } else {
    for (const auto& s : sig.items()) l.patterns.push_back(s.as_string());
  }
  if (l.patterns.empty()) sig.fail("list at least one signal (or \"*\" for all)");
  l.spec = log_rate(node, ctx);
  l.threaded = ctx.mode != RunMode::kSil;
  l.name = log_task_name(ctx);
  return l;
}

}  // namespace vmsim
