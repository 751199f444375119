#include "runtime/fmi/export.h"

#include <zip.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/fmi/layout.h"

namespace vmsim::fmi {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string html(const std::string& s) {
  std::string r;
  for (char c : s) r += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return r;
}

std::string documentation(const gen::ModelInfo& m, int version) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << m.name << "</title></head><body>\n";
  o << "<h1>" << m.name << " (vmsim, FMI " << version << ".0)</h1>\n<p>" << html(m.description) << "</p>\n";
  o << "<p>Model sources: " << html(m.sources) << "; " << html(m.generator) << ". States are the variables "
    << "<code>state.NAME</code>; their start values follow the parameters unless set before initialisation. "
    << "Co-Simulation integrates with the structural parameters <code>solver</code> (default rk4) and "
    << "<code>solver_step_s</code> (default 0.5 ms): a communication step is cut into equal sub-steps of at "
       "most "
    << "that step.</p>\n";
  auto table = [&](const char* title, const gen::SignalInfo* s, int n) {
    o << "<h2>" << title << " (" << n
      << ")</h2>\n<table border=\"1\"><tr><th>name</th><th>unit</th><th>description</th></tr>\n";
    for (int i = 0; i < n; ++i)
      o << "<tr><td>" << s[i].name << "</td><td>" << html(s[i].unit) << "</td><td>" << html(s[i].description)
        << "</td></tr>\n";
    o << "</table>\n";
  };
  table("Inputs", m.inputs, m.num_inputs);
  table("Outputs", m.outputs, m.num_outputs);
  table("States", m.states, m.num_states);
  o << "<h2>Parameters (" << m.num_params
    << ")</h2>\n<table border=\"1\"><tr><th>name</th><th>unit</th><th>default</th>"
    << "<th>range</th><th>description</th><th>source</th></tr>\n";
  for (int i = 0; i < m.num_params; ++i) {
    const auto& p = m.params[i];
    char range[96];
    std::snprintf(range, sizeof range, "%c%g, %g%c", p.min_exclusive ? '(' : '[', p.min_value, p.max_value,
                  p.max_exclusive ? ')' : ']');
    o << "<tr><td>" << p.name << "</td><td>" << html(p.unit) << "</td><td>" << p.default_value << "</td><td>"
      << range << "</td><td>" << html(p.description) << "</td><td>" << html(p.source) << "</td></tr>\n";
  }
  o << "</table>\n</body></html>\n";
  return o.str();
}

std::string sources_cmake(const gen::ModelInfo& m, int version, const std::string& define) {
  std::ostringstream o;
  o << "# Rebuilds this FMU's binary from its sources: cmake -S sources -B build && cmake --build build\n"
       "# (C++20, Eigen 3 headers). The result is binaries/"
    << (version == 2 ? "linux64" : "x86_64-linux") << "/" << m.name << ".so of the FMU.\n"
    << "cmake_minimum_required(VERSION 3.16)\nproject(" << m.name << "_fmu LANGUAGES CXX)\n"
    << "set(CMAKE_CXX_STANDARD 20)\nfind_package(Eigen3 REQUIRED NO_MODULE)\n"
    << "add_library(" << m.name << " SHARED\n"
    << "  runtime/fmi/fmu/fmi" << version
    << "_api.cpp runtime/fmi/fmu/fmu_core.cpp runtime/integrate/integrator.cpp\n"
    << "  generated/" << m.name << "/" << m.name << ".cpp"
    << (m.derivatives_batch4 != nullptr ? " generated/" + std::string(m.name) + "/" + m.name + "_batch4.cpp"
                                        : "")
    << (m.jacobian != nullptr ? " generated/" + std::string(m.name) + "/" + m.name + "_jacobian.cpp" : "")
    << " fmu_model.cpp)\n"
    << "set_target_properties(" << m.name << " PROPERTIES PREFIX \"\" CXX_VISIBILITY_PRESET hidden)\n"
    << "target_include_directories(" << m.name
    << " PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/generated)\n"
    << "target_compile_options(" << m.name << " PRIVATE -O2 -fno-math-errno)\n";
  if (!define.empty()) o << "target_compile_definitions(" << m.name << " PRIVATE " << define << ")\n";
  o << "target_link_libraries(" << m.name << " PRIVATE Eigen3::Eigen)\n"
    << "target_link_options(" << m.name
    << " PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)\n";
  return o.str();
}

struct Zip {
  zip_t* z = nullptr;
  std::vector<std::string> keep;  // libzip reads the buffers at zip_close()
  std::string path;
  explicit Zip(const std::string& p) : path(p) {
    int err = 0;
    z = zip_open(p.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    if (!z) {
      zip_error_t e;
      zip_error_init_with_code(&e, err);
      std::string msg = zip_error_strerror(&e);
      zip_error_fini(&e);
      throw std::runtime_error("cannot create " + p + ": " + msg);
    }
    keep.reserve(64);
  }
  ~Zip() {
    if (z) zip_discard(z);
  }
  void add(const std::string& name, std::string data) {
    if (keep.size() == keep.capacity()) throw std::runtime_error("too many files for one FMU");
    keep.push_back(std::move(data));
    const std::string& d = keep.back();
    zip_source_t* s = zip_source_buffer(z, d.data(), d.size(), 0);
    if (!s || zip_file_add(z, name.c_str(), s, ZIP_FL_ENC_UTF_8 | ZIP_FL_OVERWRITE) < 0) {
      if (s) zip_source_free(s);
      throw std::runtime_error("cannot add " + name + " to " + path + ": " + zip_strerror(z));
    }
  }
  void close() {
    if (zip_close(z) < 0) throw std::runtime_error("cannot write " + path + ": " + zip_strerror(z));
    z = nullptr;
  }
};

}  // namespace

std::vector<std::string> fmu_source_files(const gen::ModelInfo& m, int v) {
  const std::string n = m.name;
  std::vector<std::string> files{"runtime/fmi/abi/fmi" + std::to_string(v) + ".h",
                                 "runtime/fmi/layout.h",
                                 "runtime/fmi/fmu/fmu_core.h",
                                 "runtime/fmi/fmu/fmu_core.cpp",
                                 "runtime/fmi/fmu/fmi" + std::to_string(v) + "_api.cpp",
                                 "runtime/fmi/fmu/exports.map",
                                 "runtime/integrate/integrator.h",
                                 "runtime/integrate/integrator.cpp",
                                 "generated/vmsim_model.h",
                                 "generated/vmsim_lanes.h",
                                 "generated/" + n + "/" + n + ".h",
                                 "generated/" + n + "/" + n + ".cpp"};
  // the model's other sources, which its info() names
  if (m.derivatives_batch4 != nullptr) files.push_back("generated/" + n + "/" + n + "_batch4.cpp");
  if (m.jacobian != nullptr) files.push_back("generated/" + n + "/" + n + "_jacobian.cpp");
  return files;
}

void export_fmu(const gen::ModelInfo& m, const ExportOptions& o) {
  const int v = o.fmi_version;
  std::string variant = "all", define;
  if (v == 2) {
    variant = o.interfaces.co_simulation && o.interfaces.model_exchange ? "both"
              : o.interfaces.co_simulation                              ? "cs"
                                                                        : "me";
    define = variant == "cs" ? "VMSIM_FMI2_NO_ME" : variant == "me" ? "VMSIM_FMI2_NO_CS" : "";
  }
  if (o.binary_dir.empty() || o.source_dir.empty())
    throw std::invalid_argument(
        "FMU export: the folders of the FMU binaries and of their sources are needed");
  const fs::path bin_dir = o.binary_dir;
  const fs::path binary =
      bin_dir / ("fmi" + std::to_string(v) + "-" + variant) / (std::string(m.name) + ".so");
  if (!fs::exists(binary))
    throw std::runtime_error("no FMU binary " + binary.string() +
                             ": build it first (cmake --build <build dir> --target vmsim_fmu_binaries_" +
                             std::string(m.name) + ")");
  const fs::path src = o.source_dir;

  DescriptionOptions d;
  d.fmi_version = v;
  d.interfaces = o.interfaces;
  d.generation_tool = "vmsim " VMSIM_VERSION;
  d.directional_derivatives = m.jacobian != nullptr;  // the generated Jacobians
  std::vector<std::string> files = fmu_source_files(m, v);
  files.push_back("fmu_model.cpp");
  d.source_files = files;
  const std::string xml = model_description(m, d);

  const std::string part = o.output + ".part";
  {
    Zip z(part);
    z.add("modelDescription.xml", xml);
    z.add(std::string("binaries/") + (v == 2 ? "linux64/" : "x86_64-linux/") + m.name + ".so",
          read_file(binary));
    for (const auto& f : fmu_source_files(m, v)) z.add("sources/" + f, read_file(src / f));
    std::string binding = read_file(src / "runtime/fmi/fmu/fmu_model.cpp.in");
    for (std::string::size_type k; (k = binding.find("@VMSIM_FMU_MODEL@")) != std::string::npos;)
      binding.replace(k, 17, m.name);
    z.add("sources/fmu_model.cpp", binding);
    z.add("sources/CMakeLists.txt", sources_cmake(m, v, define));
    if (v == 3) {
      std::vector<std::string> cpp;
      for (const auto& f : files)
        if (f.size() > 4 && f.compare(f.size() - 4, 4, ".cpp") == 0) cpp.push_back(f);
      z.add("sources/buildDescription.xml", build_description(m, cpp, {".", "generated"}));
    }
    z.add("documentation/index.html", documentation(m, v));
    z.close();
  }
  std::error_code ec;
  fs::rename(part, o.output, ec);
  if (ec) throw std::runtime_error("cannot rename " + part + " to " + o.output + ": " + ec.message());
}

}  // namespace vmsim::fmi
