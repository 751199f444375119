#pragma once

#include <map>
#include <string>
#include <vector>

/// The declarations of preprocessed C code, as much as `vmsim ert init` needs of a generated model:
/// typedefs, structures, functions and globals. Not a C compiler: declarations it cannot read
/// (in system headers, say) are skipped, never guessed.
namespace vmsim::ert::c {

/// A declared type: its specifier words (qualifiers removed), pointer levels and array sizes.
struct Type {
  std::vector<std::string> spec;  ///< "unsigned", "int"; "real_T"; "struct", "tag_RTM"
  int pointers = 0;
  bool pointee_const = false;  ///< const T *p (what it points to is const)
  std::vector<long> dims;      ///< array sizes, -1 when not a plain number
  int body = -1;               ///< an inline struct or union body (index into Program::structs)
  bool is_enum = false;
  bool is_function = false;  ///< a function pointer or other declarator it does not follow
  std::string text() const;  ///< as C writes it, roughly: "const real_T *"
};

/// A named member, parameter or variable.
struct Decl {
  std::string name;
  Type type;
  bool bitfield = false;
};

/// A struct or union body.
struct Struct {
  std::string tag;  ///< may be empty
  bool is_union = false;
  std::vector<Decl> members;
};

/// A function declaration or definition.
struct Function {
  std::string name;
  Type ret;
  std::vector<Decl> params;  ///< empty for (void)
  bool variadic = false;
  bool defined = false;  ///< a definition was seen (with its body)
  std::string file;      ///< where it was declared first
};

/// A variable at file scope.
struct Global {
  std::string name;
  Type type;
  bool is_extern = false;
  std::string file;
};

/// Everything read from one preprocessed translation unit.
struct Program {
  std::map<std::string, Type> typedefs;
  std::vector<Struct> structs;
  std::map<std::string, int> tags;  ///< struct tag -> index into structs
  std::map<std::string, Function> functions;
  std::map<std::string, Global> globals;
};

/// Reads the output of `cc -E` (with its line markers). Functions and globals are kept only when
/// declared in a file for which `keep(file)` is true (typedefs and structures from every file).
template <typename Keep>
Program parse(const std::string& preprocessed, Keep keep);

/// What a type is, with typedefs followed.
struct Resolved {
  enum class Kind { kScalar, kStruct, kPointer, kOther };
  Kind kind = Kind::kOther;
  std::string scalar;  ///< kScalar: double, single, int8, uint8, int16, uint16, int32, uint32, boolean,
                       ///< int64, uint64, long double, void
  int body = -1;       ///< kStruct
  std::string why;     ///< kOther: what it is
  std::vector<long> dims;
  std::vector<std::string> names;  ///< the typedef names followed ("boolean_T", ...)
};
Resolved resolve(const Program& p, const Type& t);

/// The parser behind parse(), over the tokens and their files.
Program parse_tokens(const std::string& preprocessed, const std::vector<bool>& keep_file,
                     const std::vector<std::string>& files);
/// The files named by the line markers of `cc -E` output, in order of appearance.
std::vector<std::string> marker_files(const std::string& preprocessed);

template <typename Keep>
Program parse(const std::string& preprocessed, Keep keep) {
  const std::vector<std::string> files = marker_files(preprocessed);
  std::vector<bool> k;
  for (const auto& f : files) k.push_back(keep(f));
  return parse_tokens(preprocessed, k, files);
}

}  // namespace vmsim::ert::c
