# Embedded Coder (ERT) models in the runtime (issue 9, docs/ert.md): the adapter that loads a
# model's shared library (dlopen RTLD_LOCAL) and calls its entry points as its YAML config
# describes them (libffi), the scenario task kind `ert`, and the compat headers in compat/.
find_library(VMSIM_FFI_LIBRARY ffi REQUIRED)
find_path(VMSIM_FFI_INCLUDE ffi.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)

add_library(vmsim_ert STATIC ert_config.cpp ert_model.cpp ert_task.cpp extension.cpp kinds.cpp)
target_include_directories(vmsim_ert PRIVATE ${VMSIM_FFI_INCLUDE})
target_link_libraries(vmsim_ert PUBLIC vmsim_runtime PRIVATE ${VMSIM_FFI_LIBRARY} ${CMAKE_DL_LIBS} vmsim_warnings)
vmsim_add_kinds(TARGET vmsim_ert HEADER runtime/ert/kinds.h FUNCTION vmsim::ert::register_kinds)
vmsim_add_extension(NAME ert TARGET vmsim_ert)

include(${CMAKE_CURRENT_SOURCE_DIR}/VmsimErtModel.cmake)
