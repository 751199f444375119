# FMI: vmsim's generated models as FMUs (FMI 2.0 and 3.0, Model Exchange and Co-Simulation) and
# FMUs as scenario tasks (docs/fmi.md). No FMI library is packaged for Debian: the C interface is
# declared in abi/ from the standard; zips are written and read with Debian's libzip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VMSIM_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

pkg_check_modules(VMSIM_LIBZIP REQUIRED IMPORTED_TARGET libzip)

# ---- import, in every build: the `fmu` task kind and the model description's reader (fuzzed) -----
add_library(vmsim_fmi_description STATIC import/description.cpp)
target_include_directories(vmsim_fmi_description PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_fmi_description PUBLIC PkgConfig::VMSIM_LIBXML2 PRIVATE vmsim_warnings)
add_library(vmsim_fmi_import STATIC import/fmu.cpp import/fmu_task.cpp)
target_link_libraries(vmsim_fmi_import PUBLIC vmsim_runtime vmsim_fmi_description PRIVATE PkgConfig::VMSIM_LIBZIP
                      ${CMAKE_DL_LIBS} vmsim_warnings)
vmsim_add_kinds(TARGET vmsim_fmi_import HEADER runtime/fmi/import/fmu_task.h FUNCTION vmsim::fmi::register_kinds)
# Export only outside the sanitizer builds (runtime/CMakeLists.txt).
if(VMSIM_SANITIZE)
  return()
endif()

# ---- the FMU binaries: one shared library per model, FMI version and interface set --------------
# Everything inside an FMU is position-independent and hidden; the version script and the
# visibility attributes export the fmi2*/fmi3* functions only. libstdc++ and libgcc are linked
# statically so that the FMU loads into tools that bring their own (MATLAB, Python).
# In share/vmsim/fmu/binaries of the build tree as of an installation: `vmsim fmu export` finds
# them relative to itself (runtime/cli/install_paths.h).
set(VMSIM_FMU_BINARY_DIR ${CMAKE_BINARY_DIR}/share/vmsim/fmu/binaries)
set_property(GLOBAL PROPERTY VMSIM_FMU_BINARY_DIR ${VMSIM_FMU_BINARY_DIR})  # for tests/fmi
add_library(vmsim_fmu_common OBJECT fmu/fmu_core.cpp ${PROJECT_SOURCE_DIR}/runtime/integrate/integrator.cpp)
# the integrator exactly as the runtime compiles it (runtime/CMakeLists.txt), for identical results
set_source_files_properties(${PROJECT_SOURCE_DIR}/runtime/integrate/integrator.cpp PROPERTIES
                            COMPILE_OPTIONS "-fvect-cost-model=dynamic")
set_target_properties(vmsim_fmu_common PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(vmsim_fmu_common PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(vmsim_fmu_common PRIVATE Eigen3::Eigen vmsim_warnings)

set(_fmi_api_variants "2:both:" "2:cs:VMSIM_FMI2_NO_ME" "2:me:VMSIM_FMI2_NO_CS" "3:all:")
foreach(v IN LISTS _fmi_api_variants)
  string(REPLACE ":" ";" parts "${v}")
  list(GET parts 0 ver)
  list(GET parts 1 ifs)
  list(LENGTH parts np)
  add_library(vmsim_fmu_api${ver}_${ifs} OBJECT fmu/fmi${ver}_api.cpp)
  if(np GREATER 2)
    list(GET parts 2 def)
    if(def)
      target_compile_definitions(vmsim_fmu_api${ver}_${ifs} PRIVATE ${def})
    endif()
  endif()
  set_target_properties(vmsim_fmu_api${ver}_${ifs} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(vmsim_fmu_api${ver}_${ifs} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(vmsim_fmu_api${ver}_${ifs} PRIVATE vmsim_warnings)
endforeach()

get_target_property(_vmsim_model_libs vmsim_generated INTERFACE_LINK_LIBRARIES)
set(VMSIM_FMU_MODELS "")
foreach(lib IN LISTS _vmsim_model_libs)
  string(REGEX REPLACE "^vmsim_model_" "" m "${lib}")
  list(APPEND VMSIM_FMU_MODELS ${m})
  set(VMSIM_FMU_MODEL ${m})
  configure_file(fmu/fmu_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/fmu_model_${m}.cpp @ONLY)
  # The model's own objects (position independent: generated/CMakeLists.txt), built once for the
  # runtime and every FMU; the FMUs' version script keeps their symbols inside.
  add_library(vmsim_fmu_model_${m} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/fmu_model_${m}.cpp)
  set_target_properties(vmsim_fmu_model_${m} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                        VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(vmsim_fmu_model_${m} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(vmsim_fmu_model_${m} PRIVATE vmsim_generated_flags Eigen3::Eigen)
  set(_bins "")
  foreach(v IN LISTS _fmi_api_variants)
    string(REPLACE ":" ";" parts "${v}")
    list(GET parts 0 ver)
    list(GET parts 1 ifs)
    set(t vmsim_fmu_${m}_fmi${ver}_${ifs})
    add_library(${t} SHARED $<TARGET_OBJECTS:vmsim_fmu_api${ver}_${ifs}> $<TARGET_OBJECTS:vmsim_fmu_common>
                            $<TARGET_OBJECTS:vmsim_fmu_model_${m}> $<TARGET_OBJECTS:${lib}>)
    set_target_properties(${t} PROPERTIES PREFIX "" OUTPUT_NAME ${m} LINKER_LANGUAGE CXX
                          LIBRARY_OUTPUT_DIRECTORY ${VMSIM_FMU_BINARY_DIR}/fmi${ver}-${ifs})
    target_link_options(${t} PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu/exports.map
                        -Wl,-z,defs -static-libstdc++ -static-libgcc)
    set_property(TARGET ${t} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmu/exports.map)
    if(VMSIM_LIBMVEC)
      target_link_libraries(${t} PRIVATE ${VMSIM_LIBMVEC})
    endif()
    target_link_libraries(${t} PRIVATE m)
    install(TARGETS ${t} LIBRARY DESTINATION share/vmsim/fmu/binaries/fmi${ver}-${ifs})
    list(APPEND _bins ${t})
  endforeach()
  add_custom_target(vmsim_fmu_binaries_${m} DEPENDS ${_bins})
endforeach()
set_property(GLOBAL PROPERTY VMSIM_FMU_MODELS ${VMSIM_FMU_MODELS})  # for tests/fmi

# What an FMU's sources/ holds (runtime/fmi/export.cpp, fmu_source_files), installed for the export
# of an installed vmsim; the build tree's export reads them from the source tree.
set(_fmu_sources share/vmsim/fmu/sources)
install(DIRECTORY abi fmu DESTINATION ${_fmu_sources}/runtime/fmi)
install(FILES layout.h DESTINATION ${_fmu_sources}/runtime/fmi)
install(FILES ${PROJECT_SOURCE_DIR}/runtime/integrate/integrator.h ${PROJECT_SOURCE_DIR}/runtime/integrate/integrator.cpp
        DESTINATION ${_fmu_sources}/runtime/integrate)
install(FILES ${PROJECT_SOURCE_DIR}/generated/vmsim_model.h ${PROJECT_SOURCE_DIR}/generated/vmsim_lanes.h
        DESTINATION ${_fmu_sources}/generated)
foreach(m IN LISTS VMSIM_FMU_MODELS)
  file(GLOB _model_sources ${PROJECT_SOURCE_DIR}/generated/${m}/${m}.cpp ${PROJECT_SOURCE_DIR}/generated/${m}/${m}_*.cpp)
  install(FILES ${PROJECT_SOURCE_DIR}/generated/${m}/${m}.h ${_model_sources}
          DESTINATION ${_fmu_sources}/generated/${m})
endforeach()

# ---- the library: `vmsim fmu export` and the model description it writes -------------------------
add_library(vmsim_fmi STATIC model_description.cpp export.cpp extension.cpp)
target_compile_definitions(vmsim_fmi PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VMSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vmsim_fmi PUBLIC vmsim_runtime PRIVATE PkgConfig::VMSIM_LIBZIP CLI11::CLI11 vmsim_warnings)
vmsim_add_extension(NAME fmi TARGET vmsim_fmi)

# one target per model: its FMUs (FMI 2.0 and 3.0, both interfaces) in build/<preset>/fmu/
foreach(m IN LISTS VMSIM_FMU_MODELS)
  add_custom_target(fmu_${m}
    COMMAND vmsim fmu export ${m} --fmi 2 -o ${CMAKE_BINARY_DIR}/fmu/${m}_fmi2.fmu
    COMMAND vmsim fmu export ${m} --fmi 3 -o ${CMAKE_BINARY_DIR}/fmu/${m}_fmi3.fmu
    DEPENDS vmsim vmsim_fmu_binaries_${m}
    COMMENT "FMUs of model ${m}: fmu/${m}_fmi2.fmu and ${m}_fmi3.fmu in the build folder")
endforeach()
