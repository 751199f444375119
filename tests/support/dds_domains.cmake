# The DDS domain ids the tests open, in one table. Tests that run at the same time (ctest -j 2,
# or two builds on one machine) must never share a domain: one's readers would take the other's
# samples. An entry is NAME FIRST STEP COUNT: the ids FIRST, FIRST + STEP, ... (COUNT of them). A
# test with COUNT > 1 picks one of its ids from its process id, so that the same test run from
# another build on the same machine rarely meets it; its script gets FIRST, STEP and COUNT.
# The shipped scenarios' domains (`domain:` in scenarios/*.yaml, run by the golden tests) join the
# check as they are written there. Configuring fails when two entries share an id.
set(VMSIM_TEST_DDS_DOMAINS
  ros2            60  1  2   # dds.ros2.domain_and_config: FIRST, and FIRST + 1 through ROS_DOMAIN_ID
  late_joiner     62  1  1   # dds_tests: a reader that joins a running simulation
  wire            63  1  1   # dds_tests: the samples on the wire
  soak            65  1  1   # soak.validation_1h
  tsan_canary     68  1  1   # tsan.canary
  process_stream  70  6  13  # dds.process.stream
  process_commands 71 6  13  # dds.process.commands
  process_crash   72  6  13  # dds.process.crash
  process_bench   73  6  13  # dds.process.bench
  automation      74  1  1   # dds_tests: an external automation on plant_dds.yaml
  publisher       75  1  1   # dds_tests: the publisher's configuration
  playback        64  1  1   # dds.record.play: vmsim play to vmsim echo
  viewer          150 1  80  # viewer.screenshot
)

# VMSIM_TEST_DOMAIN_<NAME> (its FIRST id), VMSIM_TEST_DOMAIN_<NAME>_STEP and _COUNT for each entry;
# a fatal error on an id used twice.
function(vmsim_test_dds_domains)
  set(taken "")
  file(GLOB scenarios ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
  foreach(f IN LISTS scenarios)
    file(STRINGS ${f} lines REGEX "^[^#]*domain:[ \t]*[0-9]+")
    get_filename_component(n ${f} NAME)
    foreach(line IN LISTS lines)
      string(REGEX MATCH "domain:[ \t]*([0-9]+)" _ "${line}")
      set(id ${CMAKE_MATCH_1})
      foreach(t IN LISTS taken)
        if(t MATCHES "^${id}=(.*)$" AND NOT CMAKE_MATCH_1 STREQUAL "scenarios/${n}")
          message(FATAL_ERROR "tests/support/dds_domains.cmake: DDS domain ${id} of scenarios/${n} is also "
                              "used by ${CMAKE_MATCH_1}")
        endif()
      endforeach()
      list(APPEND taken "${id}=scenarios/${n}")
    endforeach()
  endforeach()
  set(entries ${VMSIM_TEST_DDS_DOMAINS})
  list(LENGTH entries len)
  math(EXPR last "${len} - 1")
  foreach(i RANGE 0 ${last} 4)
    math(EXPR i1 "${i} + 1")
    math(EXPR i2 "${i} + 2")
    math(EXPR i3 "${i} + 3")
    list(GET entries ${i} name)
    list(GET entries ${i1} first)
    list(GET entries ${i2} step)
    list(GET entries ${i3} count)
    string(TOUPPER ${name} upper)
    set(VMSIM_TEST_DOMAIN_${upper} ${first} PARENT_SCOPE)
    set(VMSIM_TEST_DOMAIN_${upper}_STEP ${step} PARENT_SCOPE)
    set(VMSIM_TEST_DOMAIN_${upper}_COUNT ${count} PARENT_SCOPE)
    math(EXPR k_last "${count} - 1")
    foreach(k RANGE 0 ${k_last})
      math(EXPR id "${first} + ${step} * ${k}")
      foreach(t IN LISTS taken)
        if(t MATCHES "^${id}=(.*)$")
          message(FATAL_ERROR "tests/support/dds_domains.cmake: DDS domain ${id} of '${name}' is also "
                              "used by ${CMAKE_MATCH_1}")
        endif()
      endforeach()
      list(APPEND taken "${id}=${name}")
    endforeach()
  endforeach()
endfunction()
vmsim_test_dds_domains()
