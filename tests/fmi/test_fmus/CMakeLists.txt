# Hand-written test FMUs for the `fmu` task kind (tests/fmi/import_test.py): C, each NAME/NAME.c
# over the frame in common/ (the standard's functions, from the FMI 2.0 and 3.0 specifications),
# zipped with NAME/modelDescription.xml and NAME/resources/ into NAME.fmu in this build folder.
# Known solutions (a bouncing ball, time events), the van der Pol oscillator, every variable type,
# resources; the folder of the .fmu files is the global property VMSIM_TEST_FMU_DIR.

# NAME:FMI version:interface
set(_test_fmus bouncing_ball:2:me bouncing_ball3:3:me van_der_pol:2:me van_der_pol3:3:me stair:2:me stair3:3:me
               feedthrough:2:cs feedthrough3:3:cs resource:2:cs resource3:3:cs)
# the files in NAME/resources/ (fmi.test_fmus.xsd finds any left out here)
set(_resources_resource resources/value.txt)
set(_resources_resource3 resources/value.txt)

# The frames, compiled once: FMI 2.0 exports the functions of one interface, FMI 3.0 all of them.
# Hidden by default: only what the frames mark TEST_FMU_EXPORT (the fmi2*/fmi3* functions) is
# exported, and the frames' helpers cannot clash with an importer's symbols.
add_library(vmsim_test_fmu_frame2_me OBJECT common/fmi2_frame.c common/test_fmu.c)
target_compile_definitions(vmsim_test_fmu_frame2_me PRIVATE TEST_FMU_ME)
add_library(vmsim_test_fmu_frame2_cs OBJECT common/fmi2_frame.c common/test_fmu.c)
target_compile_definitions(vmsim_test_fmu_frame2_cs PRIVATE TEST_FMU_CS)
add_library(vmsim_test_fmu_frame3 OBJECT common/fmi3_frame.c common/test_fmu.c)
set(_c_targets vmsim_test_fmu_frame2_me vmsim_test_fmu_frame2_cs vmsim_test_fmu_frame3)
foreach(t IN LISTS _c_targets)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

set(_fmu_files "")
foreach(entry IN LISTS _test_fmus)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 ver)
  list(GET parts 2 iface)
  if(ver EQUAL 2)
    set(frame vmsim_test_fmu_frame2_${iface})
    set(platform linux64)
  else()
    set(frame vmsim_test_fmu_frame3)
    set(platform x86_64-linux)
  endif()
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  add_library(vmsim_test_fmu_${name} SHARED ${src}/${name}.c $<TARGET_OBJECTS:${frame}>)
  list(APPEND _c_targets vmsim_test_fmu_${name})
  set_target_properties(vmsim_test_fmu_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lib/${name})
  if(NOT VMSIM_SANITIZE)  # a sanitizer's run-time library comes from the importer (vmsim)
    target_link_options(vmsim_test_fmu_${name} PRIVATE -Wl,-z,defs)  # nothing left for the importer to provide
  endif()
  target_link_libraries(vmsim_test_fmu_${name} PRIVATE m)

  # The FMU's folder, then its zip: entries listed one by one, as the standard lays them out
  # (modelDescription.xml at the top, no "./" before the names).
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage/${name})
  set(entries modelDescription.xml binaries/${platform}/${name}.so)
  set(resources ${_resources_${name}})
  list(APPEND entries ${resources})
  list(TRANSFORM resources PREPEND ${src}/ OUTPUT_VARIABLE resource_files)
  set(fmu ${CMAKE_CURRENT_BINARY_DIR}/${name}.fmu)
  set(copy_resources "")
  if(resources)
    set(copy_resources COMMAND ${CMAKE_COMMAND} -E copy_directory ${src}/resources ${stage}/resources)
  endif()
  add_custom_command(
    OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage} ${fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/${platform}
    COMMAND ${CMAKE_COMMAND} -E copy ${src}/modelDescription.xml ${stage}/
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:vmsim_test_fmu_${name}> ${stage}/binaries/${platform}/
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip ${entries}
    DEPENDS vmsim_test_fmu_${name} ${src}/modelDescription.xml ${resource_files}
    COMMENT "Test FMU ${name}.fmu (FMI ${ver}.0, ${iface})"
    VERBATIM)
  list(APPEND _fmu_files ${fmu})
endforeach()

foreach(t IN LISTS _c_targets)
  set_target_properties(${t} PROPERTIES C_STANDARD 17 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                        POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
  # the project's warnings (vmsim_warnings) that apply to C
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wcast-align -Wdouble-promotion
                         -Wformat=2 -Wimplicit-fallthrough -Wmisleading-indentation
                         "$<$<C_COMPILER_ID:GNU>:-Wduplicated-cond;-Wlogical-op>" $<$<BOOL:${VMSIM_WERROR}>:-Werror>)
endforeach()

add_custom_target(vmsim_test_fmus ALL DEPENDS ${_fmu_files})
set_property(GLOBAL PROPERTY VMSIM_TEST_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR})
set_property(GLOBAL PROPERTY VMSIM_TEST_FMU_FILES ${_fmu_files})

# Every model description against the standard's XSD, every FMU's layout, and each binary's
# exported symbols against the functions the standard requires of its interfaces.
add_test(NAME fmi.test_fmus.xsd
         COMMAND ${VMSIM_FMI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_fmus_test.py --fmus ${CMAKE_CURRENT_BINARY_DIR}
                 --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/check ${_test_fmus})
# label script: Python loads the FMUs itself (ctypes), which a sanitizer build's FMUs do not allow
set_tests_properties(fmi.test_fmus.xsd PROPERTIES LABELS "fmi;script" TIMEOUT 120 REQUIRED_FILES "${_fmu_files}")
