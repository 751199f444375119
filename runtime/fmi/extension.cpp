// The FMI library's part of the `vmsim` command: `vmsim fmu export`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "runtime/cli/extension.h"
#include "runtime/cli/install_paths.h"
#include "runtime/fmi/export.h"
#include "runtime/model/model_instance.h"

namespace {

struct ExportArgs {
  std::string model;
  int fmi = 2;
  std::string interface_set = "both";
  vmsim::fmi::ExportOptions o;
};

int run_export(const ExportArgs& a) {
  const vmsim::gen::ModelInfo* m = vmsim::find_model(a.model);
  if (!m) {
    std::string names;
    for (const auto* x : vmsim::builtin_models()) names += std::string(names.empty() ? "" : ", ") + x->name;
    std::cerr << "vmsim fmu export: no model '" << a.model << "' in this build (models: " << names << ")\n";
    return 2;
  }
  vmsim::fmi::ExportOptions o = a.o;
  // An installation has share/vmsim/fmu/sources; the build tree exports from its source tree.
  const std::string share = vmsim::cli::share_dir() + "/fmu";
  if (o.binary_dir.empty()) o.binary_dir = share + "/binaries";
  if (o.source_dir.empty())
    o.source_dir = std::filesystem::is_directory(share + "/sources") ? share + "/sources" : VMSIM_SOURCE_DIR;
  o.fmi_version = a.fmi;
  o.interfaces.co_simulation = a.interface_set != "me";
  o.interfaces.model_exchange = a.interface_set != "cs";
  if (o.output.empty()) o.output = std::string(m->name) + ".fmu";
  try {
    vmsim::fmi::export_fmu(*m, o);
  } catch (const std::exception& e) {
    std::cerr << "vmsim fmu export: " << e.what() << "\n";
    return 1;
  }
  std::cout << "fmu: " << o.output << " (" << m->name << ", FMI " << a.fmi << ".0, "
            << (a.interface_set == "both" ? "Co-Simulation and Model Exchange"
                : a.interface_set == "cs" ? "Co-Simulation"
                                          : "Model Exchange")
            << ")\n";
  return 0;
}

}  // namespace

void vmsim_extension_fmi(vmsim::Extension& ext) {
  auto* fmu = ext.app.add_subcommand("fmu", "FMI: export a generated model as an FMU (docs/fmi.md)");
  fmu->require_subcommand(1);
  auto args = std::make_shared<ExportArgs>();
  auto* ex = fmu->add_subcommand("export", "write a generated model as an FMU (FMI 2.0 or 3.0)");
  ex->add_option("MODEL", args->model, "the generated model (vmsim models lists them)")->required();
  ex->add_option("--fmi", args->fmi, "FMI version: 2 or 3")->check(CLI::IsMember({2, 3}))->default_val(2);
  ex->add_option("--interface", args->interface_set, "cs (Co-Simulation), me (Model Exchange) or both")
      ->check(CLI::IsMember({"cs", "me", "both"}))
      ->default_val("both");
  ex->add_option("-o,--output", args->o.output, "the FMU file to write (default MODEL.fmu)");
  ex->add_option("--binaries", args->o.binary_dir,
                 "folder of the built FMU binaries (default: share/vmsim/fmu/binaries next to this vmsim)");
  ex->add_option(
      "--sources", args->o.source_dir,
      "the tree the FMU's sources/ come from (default: share/vmsim/fmu/sources next to this vmsim, "
      "else the source tree it was built from)");
  ext.add_command(ex, [args] { return run_export(*args); });
}
