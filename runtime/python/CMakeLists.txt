# The Python module `vmsim` (docs/python.md): pybind11 from Debian (python3-pybind11) for Debian's
# /usr/bin/python3. In the build tree it is build/<preset>/python/vmsim (PYTHONPATH=build/<preset>/python);
# `cmake --install` puts it where that Python finds it.
set(Python3_EXECUTABLE /usr/bin/python3)
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "vmsim: no Python module (needs python3-dev and python3-pybind11; run ci/setup)")
  return()
endif()

set(VMSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the build tree's PYTHONPATH for vmsim")
pybind11_add_module(vmsim_python MODULE module.cpp)
set_target_properties(vmsim_python PROPERTIES OUTPUT_NAME _vmsim LIBRARY_OUTPUT_DIRECTORY ${VMSIM_PYTHON_DIR}/vmsim)
target_include_directories(vmsim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_python PRIVATE vmsim_runtime vmsim_kinds vmsim_shared vmsim_warnings)

# The package's Python files next to the native part; log_formats.py is the MAT and MCAP reader
# plot_log.py uses too (one file, in runtime/tools).
set(_py_files ${CMAKE_CURRENT_SOURCE_DIR}/vmsim/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/vmsim/env.py
              ${PROJECT_SOURCE_DIR}/runtime/tools/log_formats.py)
set(_py_out "")
foreach(f IN LISTS _py_files)
  get_filename_component(_name ${f} NAME)
  add_custom_command(OUTPUT ${VMSIM_PYTHON_DIR}/vmsim/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${VMSIM_PYTHON_DIR}/vmsim/${_name}
    DEPENDS ${f})
  list(APPEND _py_out ${VMSIM_PYTHON_DIR}/vmsim/${_name})
endforeach()
add_custom_target(vmsim_python_files ALL DEPENDS ${_py_out})
add_dependencies(vmsim_python vmsim_python_files)

set(VMSIM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the vmsim package, under the prefix (Debian's Python looks there)")
install(TARGETS vmsim_python LIBRARY DESTINATION ${VMSIM_PYTHON_INSTALL_DIR}/vmsim)
install(FILES ${_py_files} DESTINATION ${VMSIM_PYTHON_INSTALL_DIR}/vmsim)
