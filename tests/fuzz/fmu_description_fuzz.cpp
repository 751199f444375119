// Fuzzes the reader of an FMU's modelDescription.xml (FMI 2.0 and 3.0; libxml2 underneath): XML
// text -> the variables, interfaces and states vmsim's `kind: fmu` task trusts. Nothing is loaded.
// Besides crashes, a description that is accepted but inconsistent (no interface, two variables
// of one name, a start value of a type outside its variables) is a finding.

#include <cstddef>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "runtime/fmi/import/description.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vmsim::fmi::Description d = vmsim::fmi::parse_description(text, "/fuzz/modelDescription.xml");
    if (d.fmi_major != 2 && d.fmi_major != 3)
      vmsim::fuzz::finding("fmu_description", "accepted another FMI version");
    if (d.cs_identifier.empty() && d.me_identifier.empty())
      vmsim::fuzz::finding("fmu_description", "accepted without an interface");
    std::set<std::string> names;
    for (const auto& v : d.variables) {
      if (!names.insert(v.name).second)
        vmsim::fuzz::finding("fmu_description", "two variables named " + v.name);
      if (d.fmi_major == 2 &&
          (v.type != vmsim::fmi::VarType::kFloat64 && v.type != vmsim::fmi::VarType::kInt32 &&
           v.type != vmsim::fmi::VarType::kBoolean && v.type != vmsim::fmi::VarType::kString))
        vmsim::fuzz::finding("fmu_description", "an FMI 2.0 variable of an FMI 3.0 type");
      if (d.find(v.name) == nullptr) vmsim::fuzz::finding("fmu_description", "find() misses " + v.name);
    }
    if (d.token.empty() && text.find("guid=\"\"") == std::string::npos &&
        text.find("instantiationToken=\"\"") == std::string::npos)
      vmsim::fuzz::finding("fmu_description", "accepted without a token");
  } catch (const std::runtime_error& e) {
    vmsim::fuzz::expect_clean("fmu_description", e.what(), text);
  }
  return 0;
}
