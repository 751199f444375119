// Fuzzes the Embedded Coder (ERT) model config: YAML text -> the ert-model schema, fields and their
// C layout, entry points and their argument lists, rates. Nothing is loaded (no dlopen). Besides
// crashes, a config that is accepted but inconsistent (a field outside its struct, an argument
// naming no field, rates out of order) is a finding: the adapter would trust it.

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/core/config_node.h"
#include "runtime/ert/ert_config.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using vmsim::ert::Arg;
using vmsim::ert::Config;
using vmsim::ert::EntryPoint;
using vmsim::ert::Return;
using vmsim::ert::StructLayout;

void check_layout(const StructLayout& s) {
  for (const auto& f : s.fields) {
    const std::size_t n = vmsim::ert::type_size(f.type);
    if (n == 0 || f.offset % n != 0 || f.offset + n > s.size)
      vmsim::fuzz::finding("ert_config", "field " + f.name + " lies outside its struct or is misaligned");
  }
}

bool names_field(int field, const StructLayout& s) {
  return field >= 0 && static_cast<std::size_t>(field) < s.fields.size();
}

void check_entry(const EntryPoint& e, const Config& c) {
  if (!e.present()) return;
  for (const auto& a : e.args) {
    const bool in = a.kind == Arg::Kind::kInValue || a.kind == Arg::Kind::kInPointer;
    if ((in && !names_field(a.field, c.inputs)) ||
        (a.kind == Arg::Kind::kOutPointer && !names_field(a.field, c.outputs)))
      vmsim::fuzz::finding("ert_config", e.symbol + ": an argument names no field");
  }
  if (e.returns.kind == Return::Kind::kOutField && !names_field(e.returns.field, c.outputs))
    vmsim::fuzz::finding("ert_config", e.symbol + ": returns into no field");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Config c = vmsim::ert::parse_config(text, "/fuzz/model/model.yaml");
    check_layout(c.inputs);
    check_layout(c.outputs);
    for (const auto* e : {&c.create, &c.destroy, &c.initialize, &c.output, &c.update, &c.terminate})
      check_entry(*e, c);
    if (!c.initialize.present())
      vmsim::fuzz::finding("ert_config", "accepted without an initialize function");
    if (c.rates.empty() || !(c.base_step_s > 0.0))
      vmsim::fuzz::finding("ert_config", "accepted without a rate");
    for (std::size_t i = 0; i < c.rates.size(); ++i) {
      check_entry(c.rates[i].step, c);
      if (i > 0 && c.rates[i].ratio <= c.rates[i - 1].ratio)
        vmsim::fuzz::finding("ert_config", "rates accepted out of order");
    }
  } catch (const vmsim::ConfigError& e) {
    vmsim::fuzz::expect_clean("ert_config", e.what(), text);
  }
  return 0;
}
