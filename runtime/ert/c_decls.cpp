#include "runtime/ert/c_decls.h"

#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>

namespace vmsim::ert::c {
namespace {

struct Token {
  std::string text;
  int file = -1;
};

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident(const std::string& s) { return !s.empty() && ident_start(s[0]); }

// "# 12 "file" flags" -> file, else empty.
bool line_marker(const std::string& line, std::string& file) {
  std::size_t i = 0;
  while (i < line.size() && line[i] == ' ') ++i;
  if (i >= line.size() || line[i] != '#') return false;
  ++i;
  while (i < line.size() && line[i] == ' ') ++i;
  if (i >= line.size() || !std::isdigit(static_cast<unsigned char>(line[i]))) return false;
  while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
  while (i < line.size() && line[i] == ' ') ++i;
  if (i >= line.size() || line[i] != '"') return false;
  std::string f;
  for (++i; i < line.size() && line[i] != '"'; ++i) {
    if (line[i] == '\\' && i + 1 < line.size()) ++i;
    f += line[i];
  }
  file = f;
  return true;
}

std::vector<Token> tokenize(const std::string& text, std::vector<std::string>& files) {
  std::vector<Token> out;
  std::map<std::string, int> index;
  int file = -1;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    std::string f;
    if (line_marker(line, f)) {
      auto [it, added] = index.try_emplace(f, static_cast<int>(files.size()));
      if (added) files.push_back(f);
      file = it->second;
      continue;
    }
    std::size_t i = 0;
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i < line.size() && line[i] == '#') continue;  // #pragma and the like
    while (i < line.size()) {
      const char c = line[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (ident_start(c)) {
        std::size_t j = i;
        while (j < line.size() && ident_char(line[j])) ++j;
        out.push_back({line.substr(i, j - i), file});
        i = j;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1])))) {
        std::size_t j = i;
        while (j < line.size() &&
               (ident_char(line[j]) || line[j] == '.' ||
                ((line[j] == '+' || line[j] == '-') && j > i &&
                 (line[j - 1] == 'e' || line[j - 1] == 'E' || line[j - 1] == 'p' || line[j - 1] == 'P'))))
          ++j;
        out.push_back({line.substr(i, j - i), file});
        i = j;
      } else if (c == '"' || c == '\'') {
        std::size_t j = i + 1;
        while (j < line.size() && line[j] != c) {
          if (line[j] == '\\') ++j;
          ++j;
        }
        out.push_back({line.substr(i, std::min(j + 1, line.size()) - i), file});
        i = j + 1;
      } else if (c == '-' && i + 1 < line.size() && line[i + 1] == '>') {
        out.push_back({"->", file});
        i += 2;
      } else if (c == '.' && line.compare(i, 3, "...") == 0) {
        out.push_back({"...", file});
        i += 3;
      } else {
        out.push_back({std::string(1, c), file});
        ++i;
      }
    }
  }
  return out;
}

const std::set<std::string>& base_words() {
  static const std::set<std::string> s = {"void",     "char",     "short",     "int",        "long",
                                          "float",    "double",   "signed",    "unsigned",   "_Bool",
                                          "_Complex", "__int128", "_Float128", "__signed__", "__unsigned"};
  return s;
}

const std::set<std::string>& ignored_words() {
  static const std::set<std::string> s = {
      "const",         "volatile",      "restrict", "__restrict", "__restrict__", "extern",
      "static",        "inline",        "__inline", "__inline__", "register",     "_Noreturn",
      "__extension__", "_Thread_local", "__thread", "auto",       "__const",      "__volatile__"};
  return s;
}

long eval_int(const std::vector<Token>& t, std::size_t b, std::size_t e);

class Parser {
 public:
  Parser(std::vector<Token> toks, const std::vector<bool>& keep, const std::vector<std::string>& files)
      : t_(std::move(toks)), keep_(keep), files_(files) {}

  Program run() {
    while (i_ < t_.size()) {
      const std::size_t start = i_;
      if (!declaration()) {
        i_ = start;
        skip_declaration();
      }
    }
    return std::move(p_);
  }

 private:
  bool at(const char* s) const { return i_ < t_.size() && t_[i_].text == s; }
  bool eat(const char* s) {
    if (!at(s)) return false;
    ++i_;
    return true;
  }
  const std::string& cur() const {
    static const std::string none;
    return i_ < t_.size() ? t_[i_].text : none;
  }

  // Past a balanced (), [] or {} starting at i_.
  void skip_group() {
    const std::string open = cur();
    const std::string close = open == "(" ? ")" : open == "[" ? "]" : "}";
    int depth = 0;
    for (; i_ < t_.size(); ++i_) {
      if (t_[i_].text == open) ++depth;
      if (t_[i_].text == close && --depth == 0) {
        ++i_;
        return;
      }
    }
  }

  // Past one declaration it cannot read: to its ';', or past a function body.
  void skip_declaration() {
    int depth = 0;
    while (i_ < t_.size()) {
      const std::string& s = t_[i_++].text;
      if (s == "(" || s == "[" || s == "{") {
        ++depth;
      } else if (s == ")" || s == "]") {
        --depth;
      } else if (s == "}") {
        if (--depth <= 0) {
          depth = 0;
          if (eat(";")) return;
          if (!is_ident(cur()) && !at("*")) return;  // a body; "} Name;" goes on to its ';'
        }
      } else if (s == ";" && depth <= 0) {
        return;
      }
    }
  }

  void skip_attributes() {
    while (at("__attribute__") || at("__asm__") || at("__asm") || at("asm") || at("__declspec") ||
           at("_Alignas") || at("__aligned__")) {
      ++i_;
      if (at("(")) skip_group();
    }
  }

  // Specifiers and qualifiers; false when there are none.
  bool specifiers(Type& type, bool& is_typedef) {
    bool any = false, base = false;
    for (;;) {
      skip_attributes();
      const std::string& s = cur();
      if (s.empty()) break;
      if (s == "typedef") {
        is_typedef = true;
        ++i_;
        any = true;
      } else if (s == "const" || s == "__const") {
        type.pointee_const = true;
        ++i_;
        any = true;
      } else if (ignored_words().count(s) != 0u) {
        ++i_;
        any = true;
      } else if (s == "struct" || s == "union") {
        const bool is_union = s == "union";
        ++i_;
        skip_attributes();
        std::string tag;
        if (is_ident(cur()) && !at("{")) tag = t_[i_++].text;
        skip_attributes();
        type.spec = {"struct", tag};
        if (at("{")) {
          type.body = struct_body(tag, is_union);
          if (type.body < 0) return false;
        }
        base = any = true;
      } else if (s == "enum") {
        ++i_;
        if (is_ident(cur())) ++i_;
        if (at("{")) skip_group();
        type.is_enum = true;
        type.spec = {"enum"};
        base = any = true;
      } else if (base_words().count(s) != 0u) {
        type.spec.push_back(s);
        ++i_;
        base = any = true;
      } else if (s == "__typeof__" || s == "typeof" || s == "__typeof") {
        ++i_;
        if (at("(")) skip_group();
        type.is_function = true;  // not followed
        base = any = true;
      } else if (is_ident(s) && !base && p_.typedefs.count(s) != 0u) {
        type.spec = {s};
        ++i_;
        base = any = true;
      } else if (is_ident(s) && !base && (i_ + 1 < t_.size()) && is_ident(t_[i_ + 1].text)) {
        // an unknown type name followed by a declarator: keep it (resolved later, or reported)
        type.spec = {s};
        ++i_;
        base = any = true;
      } else {
        break;
      }
    }
    return any;
  }

  int struct_body(const std::string& tag, bool is_union) {
    Struct st;
    st.tag = tag;
    st.is_union = is_union;
    ++i_;  // {
    while (i_ < t_.size() && !at("}")) {
      Type base;
      bool td = false;
      const std::size_t start = i_;
      if (!specifiers(base, td)) {
        i_ = start;
        skip_declaration();
        continue;
      }
      for (;;) {
        Decl d;
        d.type = base;
        if (!declarator(d)) break;
        if (eat(":")) {
          d.bitfield = true;
          while (i_ < t_.size() && !at(",") && !at(";")) ++i_;
        }
        st.members.push_back(std::move(d));
        if (!eat(",")) break;
      }
      if (!eat(";")) {
        i_ = start;
        skip_declaration();
      }
    }
    if (!eat("}")) return -1;
    p_.structs.push_back(std::move(st));
    const int idx = static_cast<int>(p_.structs.size()) - 1;
    if (!tag.empty()) p_.tags[tag] = idx;
    return idx;
  }

  // One declarator: pointers, a name (or a parenthesised declarator), array sizes or parameters.
  bool declarator(Decl& d, std::vector<Decl>* params = nullptr, bool* variadic = nullptr,
                  bool* is_function = nullptr) {
    while (at("*") || at("const") || at("volatile") || at("restrict") || at("__restrict") ||
           at("__restrict__") || at("__const")) {
      if (at("*")) ++d.type.pointers;
      ++i_;
      skip_attributes();
    }
    skip_attributes();
    if (at("(")) {
      // (*fp)(args) or (name): a function pointer or a parenthesised name; not followed further
      ++i_;
      Decl inner;
      if (!declarator(inner)) return false;
      if (!eat(")")) return false;
      d.name = inner.name;
      d.type.is_function = true;
      while (at("(") || at("[")) skip_group();
      skip_attributes();
      return true;
    }
    if (is_ident(cur()) && base_words().count(cur()) == 0) d.name = t_[i_++].text;
    skip_attributes();
    while (at("[")) {
      const std::size_t b = i_ + 1;
      skip_group();
      d.type.dims.push_back(eval_int(t_, b, i_ - 1));
    }
    if (at("(")) {
      if (is_function != nullptr) *is_function = true;
      if (params == nullptr) {
        skip_group();
        d.type.is_function = true;
      } else if (!parameters(*params, *variadic)) {
        return false;
      }
    }
    skip_attributes();
    return true;
  }

  bool parameters(std::vector<Decl>& params, bool& variadic) {
    ++i_;  // (
    if (at("void") && i_ + 1 < t_.size() && t_[i_ + 1].text == ")") {
      i_ += 2;
      return true;
    }
    while (i_ < t_.size() && !at(")")) {
      if (eat("...")) {
        variadic = true;
        continue;
      }
      Decl d;
      bool td = false;
      if (!specifiers(d.type, td)) return false;
      if (!declarator(d)) return false;
      params.push_back(std::move(d));
      if (!eat(",")) break;
    }
    return eat(")");
  }

  bool declaration() {
    if (eat(";")) return true;
    if (at("_Static_assert") || at("__asm__") || at("asm")) return false;
    const int file = t_[i_].file;
    const bool keep =
        file >= 0 && static_cast<std::size_t>(file) < keep_.size() && keep_[static_cast<std::size_t>(file)];
    Type base;
    bool is_typedef = false, is_extern = false;
    for (std::size_t k = i_; k < t_.size() && k < i_ + 4; ++k)
      is_extern = is_extern || t_[k].text == "extern";
    if (!specifiers(base, is_typedef)) return false;
    for (;;) {
      Decl d;
      d.type = base;
      std::vector<Decl> params;
      bool variadic = false, is_function = false;
      if (!declarator(d, &params, &variadic, &is_function)) return false;
      if (is_typedef) {
        if (!d.name.empty()) p_.typedefs[d.name] = d.type;
      } else if (is_function && !d.name.empty()) {
        Function f;
        f.name = d.name;
        f.ret = d.type;
        f.params = std::move(params);
        f.variadic = variadic;
        f.file = file >= 0 ? files_[static_cast<std::size_t>(file)] : "";
        const bool body = at("{");
        if (body) skip_group();
        if (keep) {
          auto [it, added] = p_.functions.try_emplace(f.name, f);
          it->second.defined = it->second.defined || body;
        }
        if (body) return true;  // a definition ends the declaration
      } else if (!d.name.empty() && keep) {
        Global g;
        g.name = d.name;
        g.type = d.type;
        g.is_extern = is_extern;
        g.file = file >= 0 ? files_[static_cast<std::size_t>(file)] : "";
        p_.globals.try_emplace(g.name, g);
      }
      if (eat("=")) {
        int depth = 0;
        for (; i_ < t_.size(); ++i_) {
          const std::string& s = t_[i_].text;
          if (s == "(" || s == "{" || s == "[") ++depth;
          if (s == ")" || s == "}" || s == "]") --depth;
          if (depth == 0 && (s == "," || s == ";")) break;
        }
      }
      if (!eat(",")) break;
    }
    return eat(";");
  }

  std::vector<Token> t_;
  const std::vector<bool>& keep_;
  const std::vector<std::string>& files_;
  std::size_t i_ = 0;
  Program p_;
};

// A small integer expression: numbers, + - * /, parentheses; -1 when it is anything else.
long eval_int(const std::vector<Token>& t, std::size_t b, std::size_t e) {
  std::size_t i = b;
  bool ok = true;
  std::function<long()> expr, term, factor;
  factor = [&]() -> long {
    if (i >= e) {
      ok = false;
      return 0;
    }
    if (t[i].text == "(") {
      ++i;
      const long v = expr();
      if (i < e && t[i].text == ")") {
        ++i;
      } else {
        ok = false;
      }
      return v;
    }
    if (t[i].text == "-") {
      ++i;
      return -factor();
    }
    char* end = nullptr;
    const long v = std::strtol(t[i].text.c_str(), &end, 0);
    std::string rest(end);
    for (char& c : rest) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (end == t[i].text.c_str() || (rest != "" && rest != "u" && rest != "l" && rest != "ul" &&
                                     rest != "lu" && rest != "ll" && rest != "ull")) {
      ok = false;
      return 0;
    }
    ++i;
    return v;
  };
  term = [&]() -> long {
    long v = factor();
    while (ok && i < e && (t[i].text == "*" || t[i].text == "/")) {
      const bool mul = t[i++].text == "*";
      const long r = factor();
      if (!mul && r == 0) ok = false;
      v = mul ? v * r : (r != 0 ? v / r : 0);
    }
    return v;
  };
  expr = [&]() -> long {
    long v = term();
    while (ok && i < e && (t[i].text == "+" || t[i].text == "-")) {
      const bool add = t[i++].text == "+";
      const long r = term();
      v = add ? v + r : v - r;
    }
    return v;
  };
  const long v = expr();
  return ok && i == e ? v : -1;
}

std::string scalar_of(const std::vector<std::string>& words) {
  int longs = 0;
  bool is_unsigned = false, is_signed = false;
  std::string base;
  for (const auto& w : words) {
    if (w == "long") {
      ++longs;
    } else if (w == "unsigned" || w == "__unsigned") {
      is_unsigned = true;
    } else if (w == "signed" || w == "__signed__") {
      is_signed = true;
    } else {
      base = w;
    }
  }
  (void)is_signed;
  if (base == "void") return "void";
  if (base == "_Bool") return "boolean";
  if (base == "float") return "single";
  if (base == "double") return longs > 0 ? "long double" : "double";
  if (base == "_Complex" || base == "__int128" || base == "_Float128") return "unsupported " + base;
  if (base == "char") return is_unsigned ? "uint8" : "int8";
  if (base == "short") return is_unsigned ? "uint16" : "int16";
  if (longs > 0) return is_unsigned ? "uint64" : "int64";  // LP64: long and long long are 64 bits
  if (base == "int" || base.empty()) return is_unsigned ? "uint32" : "int32";
  return "unsupported " + base;
}

}  // namespace

std::string Type::text() const {
  std::string s = pointee_const ? "const " : "";
  for (std::size_t i = 0; i < spec.size(); ++i) s += (i ? " " : "") + spec[i];
  if (pointers > 0) s += " " + std::string(static_cast<std::size_t>(pointers), '*');
  return s;
}

std::vector<std::string> marker_files(const std::string& preprocessed) {
  std::vector<std::string> files;
  std::set<std::string> seen;
  std::size_t pos = 0;
  while (pos < preprocessed.size()) {
    std::size_t end = preprocessed.find('\n', pos);
    if (end == std::string::npos) end = preprocessed.size();
    std::string f;
    if (line_marker(preprocessed.substr(pos, end - pos), f) && seen.insert(f).second) files.push_back(f);
    pos = end + 1;
  }
  return files;
}

Program parse_tokens(const std::string& preprocessed, const std::vector<bool>& keep_file,
                     const std::vector<std::string>& files) {
  std::vector<std::string> order;
  std::vector<Token> toks = tokenize(preprocessed, order);
  // The tokenizer numbers files by first appearance, as marker_files() does.
  Parser parser(std::move(toks), keep_file, files);
  (void)order;
  return parser.run();
}

Resolved resolve(const Program& p, const Type& t) {
  Resolved r;
  Type cur = t;
  std::vector<long> dims = t.dims;
  int pointers = t.pointers;
  for (int guard = 0; guard < 64; ++guard) {
    if (cur.is_function) {
      r.why = "a function pointer";
      return r;
    }
    if (pointers > 0) {
      r.kind = Resolved::Kind::kPointer;
      r.dims = dims;
      return r;
    }
    if (cur.body >= 0 || (cur.spec.size() == 2 && cur.spec[0] == "struct")) {
      int body = cur.body;
      if (body < 0) {
        auto it = p.tags.find(cur.spec[1]);
        if (it == p.tags.end()) {
          r.why = "struct " + cur.spec[1] + ", whose members are not declared";
          return r;
        }
        body = it->second;
      }
      r.kind = Resolved::Kind::kStruct;
      r.body = body;
      r.dims = dims;
      return r;
    }
    if (cur.is_enum) {
      r.kind = Resolved::Kind::kScalar;
      r.scalar = "int32";  // an enumeration has the size of int
      r.dims = dims;
      return r;
    }
    if (cur.spec.size() == 1 && base_words().count(cur.spec[0]) == 0) {
      auto it = p.typedefs.find(cur.spec[0]);
      if (it == p.typedefs.end()) {
        r.why = "the type " + cur.spec[0] + ", which is not declared";
        return r;
      }
      r.names.push_back(cur.spec[0]);
      if (cur.spec[0] == "boolean_T") {
        r.kind = Resolved::Kind::kScalar;
        r.scalar = "boolean";
        r.dims = dims;
        return r;
      }
      cur = it->second;
      pointers += cur.pointers;
      dims.insert(dims.end(), cur.dims.begin(), cur.dims.end());
      continue;
    }
    r.kind = Resolved::Kind::kScalar;
    r.scalar = scalar_of(cur.spec);
    r.dims = dims;
    return r;
  }
  r.why = "a typedef chain too long to follow";
  return r;
}

}  // namespace vmsim::ert::c
