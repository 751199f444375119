// Fuzzes the reader of C declarations behind `vmsim ert init` (runtime/ert/c_decls.h): the output
// of `cc -E` for an Embedded Coder model's sources, line markers included, read into typedefs,
// structures, functions and globals, and every declared type resolved through its typedefs as the
// generated wrapper's layout needs. Findings: a crash, sanitizer report or hang (deeply nested
// declarators, typedef cycles), and a resolved type that points outside the structures read or
// names no scalar.

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/ert/c_decls.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace c = vmsim::ert::c;

void check(const c::Program& p, const c::Type& t) {
  const c::Resolved r = c::resolve(p, t);
  (void)t.text();
  switch (r.kind) {
    case c::Resolved::Kind::kStruct:
      if (r.body < 0 || static_cast<std::size_t>(r.body) >= p.structs.size())
        vmsim::fuzz::finding("c_decls", "a structure type resolved to body " + std::to_string(r.body) +
                                            " of " + std::to_string(p.structs.size()));
      break;
    case c::Resolved::Kind::kScalar:
      if (r.scalar.empty()) vmsim::fuzz::finding("c_decls", "a scalar type resolved to no scalar");
      break;
    case c::Resolved::Kind::kOther:
      if (r.why.empty()) vmsim::fuzz::finding("c_decls", "an unreadable type without a reason");
      break;
    case c::Resolved::Kind::kPointer:
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const c::Program p = c::parse(text, [](const std::string&) { return true; });
  for (const auto& [name, t] : p.typedefs) check(p, t);
  for (const auto& s : p.structs)
    for (const auto& m : s.members) check(p, m.type);
  for (const auto& [name, f] : p.functions) {
    check(p, f.ret);
    for (const auto& a : f.params) check(p, a.type);
  }
  for (const auto& [name, g] : p.globals) check(p, g.type);
  return 0;
}
