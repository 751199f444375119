// The declarations reader behind `vmsim ert init`, on preprocessed C in the forms Embedded Coder
// writes (line markers of `cc -E`, old-style rtwtypes.h typedefs, root I/O structures, prototypes).
#include <gtest/gtest.h>

#include <string>

#include "runtime/ert/c_decls.h"

namespace vmsim::ert::c {
namespace {

const char* kSource =
    "# 1 \"/m/rtwtypes.h\"\n"
    "typedef double real_T;\n"
    "typedef long long int64_T;\n"
    "typedef unsigned char boolean_T;\n"
    "typedef char char_T;\n"
    "typedef char_T byte_T;\n"
    "typedef int int_T;\n"
    "typedef struct { real_T re; real_T im; } creal_T;\n"
    "# 1 \"/usr/include/stdio.h\" 1 3 4\n"
    "extern int printf(const char *__restrict __format, ...) __attribute__((__nothrow__));\n"
    "# 3 \"/m/model.h\" 2\n"
    "typedef struct tag_RTM RT_MODEL;\n"
    "typedef struct {\n"
    "  real_T Force;\n"
    "  boolean_T Enable;\n"
    "  real_T Gains[2 * 3];\n"
    "} ExtU;\n"
    "typedef struct { int64_T big; creal_T z; } ExtY;\n"
    "extern ExtU rtU;\n"
    "extern ExtY rtY;\n"
    "extern void model_initialize(void);\n"
    "extern real_T model_custom(real_T arg_u, const real_T *arg_c, real_T *arg_y, int_T tid);\n"
    "extern RT_MODEL *const rtM;\n"
    "# 5 \"/m/model.c\" 2\n"
    "static void rt_helper(int_T n) { if (n) { return; } }\n"
    "void model_initialize(void) { rtU.Force = 0.0; }\n"
    "real_T model_custom(real_T arg_u, const real_T *arg_c, real_T *arg_y, int_T tid) { return arg_u; }\n";

Program parsed() {
  return parse(kSource, [](const std::string& f) { return f.rfind("/m/", 0) == 0; });
}

TEST(ErtCDecls, FollowsTheFoldersOwnTypedefs) {
  const Program p = parsed();
  const auto& y = p.structs.at(static_cast<std::size_t>(resolve(p, p.typedefs.at("ExtY")).body));
  ASSERT_EQ(y.members.size(), 2u);
  EXPECT_EQ(resolve(p, y.members[0].type).scalar, "int64") << "int64_T as long long";
  EXPECT_EQ(resolve(p, y.members[1].type).kind, Resolved::Kind::kStruct) << "creal_T";
  EXPECT_EQ(resolve(p, y.members[1].type).names.front(), "creal_T");
  Type byte;
  byte.spec = {"byte_T"};
  EXPECT_EQ(resolve(p, byte).scalar, "int8") << "byte_T as char_T";
}

TEST(ErtCDecls, ReadsTheRootInputsInDeclarationOrder) {
  const Program p = parsed();
  const Resolved u = resolve(p, p.typedefs.at("ExtU"));
  ASSERT_EQ(u.kind, Resolved::Kind::kStruct);
  const auto& m = p.structs.at(static_cast<std::size_t>(u.body)).members;
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].name, "Force");
  EXPECT_EQ(resolve(p, m[0].type).scalar, "double");
  EXPECT_EQ(m[1].name, "Enable");
  EXPECT_EQ(resolve(p, m[1].type).scalar, "boolean") << "boolean_T, not unsigned char";
  EXPECT_EQ(m[2].name, "Gains");
  ASSERT_EQ(m[2].type.dims.size(), 1u);
  EXPECT_EQ(m[2].type.dims[0], 6) << "the size expression 2 * 3";
}

TEST(ErtCDecls, KeepsTheModelsFunctionsAndGlobalsWithTheirFiles) {
  const Program p = parsed();
  EXPECT_EQ(p.functions.count("printf"), 0u) << "a system header's declarations are not the model's";
  ASSERT_EQ(p.functions.count("model_custom"), 1u);
  const Function& f = p.functions.at("model_custom");
  EXPECT_TRUE(f.defined);
  EXPECT_EQ(f.file, "/m/model.h") << "where it was declared first";
  ASSERT_EQ(f.params.size(), 4u);
  EXPECT_EQ(f.params[0].name, "arg_u");
  EXPECT_EQ(f.params[0].type.pointers, 0);
  EXPECT_EQ(f.params[1].type.pointers, 1);
  EXPECT_TRUE(f.params[1].type.pointee_const);
  EXPECT_EQ(f.params[2].type.pointers, 1);
  EXPECT_FALSE(f.params[2].type.pointee_const);
  EXPECT_EQ(f.params[3].name, "tid");
  EXPECT_EQ(resolve(p, f.ret).scalar, "double");
  EXPECT_TRUE(p.functions.at("model_initialize").params.empty()) << "(void)";
  EXPECT_EQ(p.functions.count("rt_helper"), 1u);
  ASSERT_EQ(p.globals.count("rtU"), 1u);
  EXPECT_TRUE(p.globals.at("rtU").is_extern);
  EXPECT_EQ(p.globals.at("rtU").type.spec, std::vector<std::string>{"ExtU"});
  ASSERT_EQ(p.globals.count("rtM"), 1u);
  EXPECT_EQ(p.globals.at("rtM").type.pointers, 1);
}

}  // namespace
}  // namespace vmsim::ert::c
