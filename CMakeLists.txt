cmake_minimum_required(VERSION 3.25)
project(vmsim VERSION 0.1.0 DESCRIPTION "Real-time simulator of large vehicle manipulators" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VMSIM_WERROR "Treat warnings on project code as errors" ON)
set(VMSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(VMSIM_BUILD_TESTS "Build the tests" ON)
option(VMSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer harnesses of the input parsers (tests/fuzz, docs/fuzzing.md): clang only. The parsing
# libraries get coverage instrumentation (-fsanitize=fuzzer-no-link); the generated models, the
# viewer and the tests themselves do not.
option(VMSIM_FUZZ "Build the libFuzzer harnesses (clang) and instrument the parsing libraries" OFF)
if(VMSIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VMSIM_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, or use the asan preset")
endif()
# The Python module links the static libraries into a shared object: they are position independent.
# Sanitizer builds leave it out (Debian's python3 does not load an ASan or TSan runtime first).
if(VMSIM_SANITIZE)
  set(_vmsim_python_default OFF)
else()
  set(_vmsim_python_default ON)
endif()
option(VMSIM_BUILD_PYTHON "Build the Python module vmsim (docs/python.md)" ${_vmsim_python_default})
if(VMSIM_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# --- flags for project code ----------------------------------------------------------------------
add_library(vmsim_warnings INTERFACE)
# GCC and clang (the `asan` preset) share most warnings; -Wduplicated-cond and -Wlogical-op are
# GCC's alone (clang has no such options and would fail on them under -Werror).
target_compile_options(vmsim_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -Wmisleading-indentation "$<$<CXX_COMPILER_ID:GNU>:-Wduplicated-cond;-Wlogical-op>"
  $<$<BOOL:${VMSIM_WERROR}>:-Werror>)

if(VMSIM_SANITIZE)
  add_compile_options(-fsanitize=${VMSIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VMSIM_SANITIZE})
endif()

# Generated model code: the same warnings, always optimised (straight-line numerics are slow at -O0).
# With AVX2 (x86-64-v3, any x86 PC since 2013) the lane groups and the angles' sines and cosines
# run four lanes at a time; "auto" uses them when the building machine has them, "none" keeps the baseline.
set(VMSIM_GENERATED_ARCH "auto" CACHE STRING "Target for generated model code: auto, none, or a -march value")
if(VMSIM_GENERATED_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        VMSIM_HOST_HAS_X86_64_V3)
  set(_vmsim_march $<$<BOOL:${VMSIM_HOST_HAS_X86_64_V3}>:-march=x86-64-v3>)
elseif(VMSIM_GENERATED_ARCH STREQUAL "none")
  set(_vmsim_march "")
else()
  set(_vmsim_march -march=${VMSIM_GENERATED_ARCH})
endif()
add_library(vmsim_generated_flags INTERFACE)
target_link_libraries(vmsim_generated_flags INTERFACE vmsim_warnings)
# GCC does not schedule before register allocation on x86 by default. The models' derivatives are
# one basic block of thousands of instructions whose chains (mass matrix, its factorisation,
# forces) are independent: scheduling with register pressure in view interleaves them. Measure
# its effect with FLAGS_A="" tests/bench/ab_derivatives.sh HEAD (codegen_in/README.md). The two
# options are GCC's (clang's machine scheduler runs before register allocation anyway, and clang
# rejects them as unsupported optimisation flags).
# -ffp-contract=off: no multiply is fused into an add unless the code says so. Contraction fuses a
# product only where all its uses are adds, which differs between a model's scalar form (where
# values cross into and out of lane groups) and its batched form (where they do not): with it off,
# both perform the same operations and each batched instance equals its scalar run bit for bit,
# and GCC 12 and Clang 14 build models that compute the same numbers (2000 plant steps). It costs the plant's derivatives 1.11-1.13x
# (docs/benchmarks.md, "Batched forms").
# Under ASan and UBSan the generated models stay uninstrumented: straight-line arithmetic on arrays
# whose indices the generator fixes (the release tests check every function's results), whose
# instrumentation made clang take 74 s instead of 4.5 s for the batched plant alone and slowed every
# simulating test.
if(VMSIM_SANITIZE MATCHES "address|undefined")
  target_compile_options(vmsim_generated_flags INTERFACE -fno-sanitize=all)
endif()
target_compile_options(vmsim_generated_flags INTERFACE -O2 -fno-math-errno -ffp-contract=off
                                                       "$<$<CXX_COMPILER_ID:GNU>:-fschedule-insns;-fsched-pressure>"
                                                       ${_vmsim_march})
# glibc's vector math library computes the models' sines and cosines four at a time on AVX2
# (vmsim_model.h, detail::sin_cos); without it, or on other targets, the scalar std::sin and std::cos.
find_library(VMSIM_LIBMVEC mvec)
if(VMSIM_LIBMVEC)
  target_compile_definitions(vmsim_generated_flags INTERFACE VMSIM_LIBMVEC)
  target_link_libraries(vmsim_generated_flags INTERFACE ${VMSIM_LIBMVEC})
endif()

# --- the model generator --------------------------------------------------------------------------
# A normal build needs no Python: generated/ is checked in. `regenerate` rewrites it from codegen_in/.
find_program(VMSIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(VMSIM_GENERATE ${CMAKE_CURRENT_SOURCE_DIR}/codegen_in/generate.py)
if(VMSIM_PYTHON)
  add_custom_target(regenerate
    COMMAND ${VMSIM_PYTHON} ${VMSIM_GENERATE}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Regenerating generated/ from codegen_in/ (Debian's python3-sympy)"
    USES_TERMINAL)
else()
  add_custom_target(regenerate COMMAND ${CMAKE_COMMAND} -E echo "regenerate needs /usr/bin/python3 with python3-sympy (run ci/setup)" COMMAND false)
endif()

add_subdirectory(generated)
add_subdirectory(runtime)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hal/CMakeLists.txt)
  add_subdirectory(hal)
endif()
# The live viewer (optional: SDL2, Dear ImGui, OpenGL), after runtime/dds which it uses.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/viewer/CMakeLists.txt)
  add_subdirectory(runtime/viewer)
endif()

# The Python module, after every library whose kinds it registers.
if(VMSIM_BUILD_PYTHON)
  add_subdirectory(runtime/python)
endif()

# Coverage instrumentation for the fuzzers: the libraries whose code parses or checks input. Not
# the generated models (straight-line numerics that no input steers, and the costliest code the
# other tests run), nor the viewer's program (its configuration reader in vmsim_viewer_core is), the
# command-line front ends or the tests.
if(VMSIM_FUZZ)
  foreach(lib vmsim_core vmsim_runtime vmsim_kinds vmsim_hal_replay vmsim_hal_human vmsim_hal vmsim_hal_kinds
              vmsim_hal_cli vmsim_ert vmsim_dds vmsim_shared vmsim_control vmsim_fmi_description vmsim_fmi_import
              vmsim_viewer_core)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()

if(VMSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
