# vmsim_add_ert_model(<target> SOURCES <model .c files> [INCLUDE_DIRS ...] EXPORTS <symbols>
#                     [DEFINITIONS ...] [DEFINES_FILE defines.txt] [OUTPUT_DIRECTORY dir])
#
# Builds Embedded Coder generated C code into its own shared library for the `ert` task kind
# (docs/ert.md): the model's folder first on the include path (its own rtwtypes.h wins), then
# vmsim's clean-room compat headers (rtw_continuous.h, rtw_solver.h, and rtwtypes.h when the model
# has none); every symbol local except EXPORTS (a linker version script, which does what
# -fvisibility=hidden plus export attributes would, without editing the generated code; compiling
# with -fvisibility=hidden instead would hide the exports too), and -Bsymbolic so the model's references to its own globals never bind to another copy.
# An unknown rtsi*/rtm* macro is an implicit function declaration, which is an error here.
# DEFINITIONS are preprocessor definitions (NAME or NAME=VALUE); DEFINES_FILE reads them from the
# defines.txt Embedded Coder writes next to the code (one per line or separated by blanks, with or
# without -D), which code with S-functions needs (RT ...).
set(VMSIM_ERT_COMPAT_DIR ${CMAKE_CURRENT_LIST_DIR}/compat CACHE INTERNAL "vmsim's ERT compat headers")

function(vmsim_add_ert_model target)
  cmake_parse_arguments(A "" "OUTPUT_DIRECTORY;DEFINES_FILE" "SOURCES;INCLUDE_DIRS;EXPORTS;DEFINITIONS" ${ARGN})
  if(NOT A_SOURCES OR NOT A_EXPORTS)
    message(FATAL_ERROR "vmsim_add_ert_model(${target} SOURCES ... EXPORTS ...)")
  endif()
  if(A_DEFINES_FILE)
    file(STRINGS ${A_DEFINES_FILE} lines)
    foreach(line IN LISTS lines)
      separate_arguments(words UNIX_COMMAND "${line}")
      foreach(w IN LISTS words)
        string(REGEX REPLACE "^-D" "" w "${w}")
        if(w AND NOT w MATCHES "^#")
          list(APPEND A_DEFINITIONS "${w}")
        endif()
      endforeach()
    endforeach()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${A_DEFINES_FILE})
  endif()
  add_library(${target} MODULE ${A_SOURCES})
  target_include_directories(${target} PRIVATE ${A_INCLUDE_DIRS} ${VMSIM_ERT_COMPAT_DIR})
  target_compile_definitions(${target} PRIVATE ${A_DEFINITIONS})
  target_compile_options(${target} PRIVATE -O2 $<$<COMPILE_LANGUAGE:C>:-Werror=implicit-function-declaration>)
  list(JOIN A_EXPORTS ";\n    " syms)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}.exports.map)
  file(WRITE ${script} "{\n  global:\n    ${syms};\n  local: *;\n};\n")
  target_link_options(${target} PRIVATE -Wl,--version-script=${script} -Wl,-Bsymbolic)
  target_link_libraries(${target} PRIVATE m)
  set_target_properties(${target} PROPERTIES LINK_DEPENDS ${script})
  if(A_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${A_OUTPUT_DIRECTORY})
  endif()
endfunction()
