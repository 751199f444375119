# Recordings: the MCAP writer (runtime/log/mcap_writer.h), its unit tests and an independent reader
# check with Foxglove's TypeScript MCAP reader (npm @mcap/core) under Node.
find_package(ZLIB REQUIRED)
vmsim_add_gtest(log_tests SOURCES mcap_writer_test.cpp LIBS vmsim_test_alloc ZLIB::ZLIB LABELS log)

# Writes the sample files the reader check reads.
add_executable(mcap_write_sample mcap_write_sample.cpp)
target_link_libraries(mcap_write_sample PRIVATE vmsim_runtime vmsim_warnings)

# The reader's npm packages, from tests/log/js/package-lock.json, into the build tree: a fixture
# that fails loudly without node, npm or the npm registry.
find_program(VMSIM_NODE node)
find_program(VMSIM_NPM npm)
set(_js ${CMAKE_CURRENT_BINARY_DIR}/js)
configure_file(js/package.json ${_js}/package.json COPYONLY)
configure_file(js/package-lock.json ${_js}/package-lock.json COPYONLY)
if(VMSIM_NODE AND VMSIM_NPM)
  add_test(NAME log.mcap_reader_npm_ci
           COMMAND ${VMSIM_NPM} ci --prefix ${_js} --no-audit --no-fund --loglevel=error)
  set_tests_properties(log.mcap_reader_npm_ci PROPERTIES LABELS log TIMEOUT 300 FIXTURES_SETUP mcap_reader_js)
  add_test(NAME log.mcap_reader
           COMMAND ${VMSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap_reader_test.mjs $<TARGET_FILE:mcap_write_sample>
                   ${CMAKE_CURRENT_SOURCE_DIR}/mcap_check.mjs ${CMAKE_CURRENT_BINARY_DIR}/mcap_reader)
  set_tests_properties(log.mcap_reader PROPERTIES LABELS log TIMEOUT 120 FIXTURES_REQUIRED mcap_reader_js
                       ENVIRONMENT VMSIM_MCAP_JS=${_js}/node_modules)
else()
  add_test(NAME log.mcap_reader_node_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: node and npm are needed for the MCAP reader tests (ci/packages/runtime.txt); run ci/setup")
  set_tests_properties(log.mcap_reader_node_missing PROPERTIES LABELS log WILL_FAIL ON)
endif()
