#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vmsim_model.h"

/// The modelDescription.xml of a vmsim model as an FMU (FMI 2.0 or 3.0), and its units in SI base units.
namespace vmsim::fmi {

/// Which FMI interfaces an FMU offers.
struct Interfaces {
  bool model_exchange = true;
  bool co_simulation = true;
};

/// A unit as exponents of the SI base units (and rad) with a factor to them: "kg m^2" -> kg 1, m 2.
struct BaseUnit {
  int kg = 0, m = 0, s = 0, A = 0, K = 0, mol = 0, cd = 0, rad = 0;
  double factor = 1.0;
};
/// Reads vmsim's unit notation (products separated by spaces, one '/', parentheses in the
/// denominator, '^n' powers; N, Pa, J, W, bar, L, min, deg and the base units): nullopt when it cannot.
std::optional<BaseUnit> parse_unit(const std::string& unit);

struct DescriptionOptions {
  int fmi_version = 2;  ///< 2 or 3
  Interfaces interfaces;
  std::string generation_tool = "vmsim";
  std::vector<std::string> source_files;  ///< FMI 2.0: listed in <SourceFiles>, relative to sources/
  bool directional_derivatives = false;   ///< provides directional (FMI 3.0: and adjoint) derivatives
};

/// The model description; throws std::invalid_argument naming a unit it cannot read or a name
/// that two variables share.
std::string model_description(const gen::ModelInfo& m, const DescriptionOptions& o);

/// sources/buildDescription.xml of an FMI 3.0 FMU with these C++ files (relative to sources/).
std::string build_description(const gen::ModelInfo& m, const std::vector<std::string>& cpp_files,
                              const std::vector<std::string>& include_dirs);

}  // namespace vmsim::fmi
