# Embedded Coder (ERT) models in the runtime (issue 9, docs/ert.md): the adapter that loads a
# model's shared library (dlopen RTLD_LOCAL) and calls its entry points as its YAML config
# describes them (libffi), the scenario task kind `ert`, `vmsim ert init` (which reads a generated
# folder with c_decls and builds it), and the compat headers in compat/.
find_library(VMSIM_FFI_LIBRARY ffi REQUIRED)
find_path(VMSIM_FFI_INCLUDE ffi.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)

add_library(vmsim_ert STATIC ert_config.cpp ert_model.cpp ert_task.cpp ert_init.cpp c_decls.cpp extension.cpp
            kinds.cpp)
target_include_directories(vmsim_ert PRIVATE ${VMSIM_FFI_INCLUDE})
# `vmsim ert init` builds models against the compat headers of this source tree.
target_compile_definitions(vmsim_ert PRIVATE VMSIM_ERT_COMPAT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/compat")
target_link_libraries(vmsim_ert PUBLIC vmsim_runtime PRIVATE ${VMSIM_FFI_LIBRARY} ${CMAKE_DL_LIBS} CLI11::CLI11
                      vmsim_warnings)
# GCC 12 under -fsanitize warns about std::regex's own internals (-Wmaybe-uninitialized inside
# libstdc++'s std::function, a false positive); ert_init reads generated C with std::regex.
if(VMSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(ert_init.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
vmsim_add_kinds(TARGET vmsim_ert HEADER runtime/ert/kinds.h FUNCTION vmsim::ert::register_kinds)
vmsim_add_extension(NAME ert TARGET vmsim_ert)

include(${CMAKE_CURRENT_SOURCE_DIR}/VmsimErtModel.cmake)
