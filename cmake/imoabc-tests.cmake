# The unit tests, as mk/core.mk builds them: every tests/test_<name>.c is a
# CMocka binary tests/test_<name>, linked with the independent collision
# checker (tests/support/checker.c), the module's extra objects and libraries
# (TEST_OBJS_/TEST_LIBS_ in mk/*.mk, mirrored below), the core library,
# -lcmocka and -lm. Each is registered with ctest and runs from the
# repository root: the tests read maps/, tests/data/ and ../shared/maps.
#
# Linker flags (TEST_LDFLAGS_test_<name>, the -Wl,--wrap=malloc of the tests
# that count heap calls) are literal flags, so they are read from mk/*.mk
# themselves: a test that gains one there gets it here too.

# Register a built program as a test: it runs from the repository root, a
# hung one fails instead of stalling CI (the slowest takes seconds), and under
# IMOABC_SANITIZE it gets the LeakSanitizer suppressions of make SAN=1
# (mk/render.mk: OSMesa keeps 640 bytes until exit; only it is suppressed).
function(imoabc_add_test name)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  if(IMOABC_SANITIZE)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
endfunction()

# The test helpers (tests/support, tests/lcm) are found from tests/; only
# the tests and the fuzz targets, which are defined from here on, see them.
include_directories("${CMAKE_SOURCE_DIR}/tests")

add_library(imoabc_checker OBJECT tests/support/checker.c)

# tests/lcm/lcmtest.c: helpers of the LCM tests and of bench-lcm.
add_library(imoabc_lcmtest OBJECT tests/lcm/lcmtest.c)
target_link_libraries(imoabc_lcmtest PUBLIC imoabc_lcm)

# ---- TEST_LDFLAGS_test_<name> from the Makefile fragments ----
file(GLOB IMOABC_MK_FRAGMENTS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/mk/*.mk")
# Editing a fragment re-runs the configuration, as adding one does.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IMOABC_MK_FRAGMENTS})
set(IMOABC_MK_TEST_NAMES "")       # tests some fragment configures by name
set(IMOABC_MK_EXTRA_TEST_NAMES "") # ... with TEST_OBJS_ or TEST_LIBS_
foreach(mk IN LISTS IMOABC_MK_FRAGMENTS)
  file(STRINGS "${mk}" lines
       REGEX "TEST_(LDFLAGS|OBJS|LIBS)_test_[A-Za-z0-9_]+|/tests/test_[A-Za-z0-9_]+\\.o: *C")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*TEST_LDFLAGS_(test_[A-Za-z0-9_]+)[ \t]*[:+]?=[ \t]*(.*)$")
      set(name "${CMAKE_MATCH_1}")
      set(value "${CMAKE_MATCH_2}")
      if(value MATCHES "\\$[({]" OR value MATCHES "\\\\[ \t]*$")
        message(FATAL_ERROR "imoabc: ${mk}: TEST_LDFLAGS_${name} is not a plain list of "
                            "flags on one line; cmake/imoabc-tests.cmake reads it literally.")
      endif()
      separate_arguments(value UNIX_COMMAND "${value}")
      list(APPEND IMOABC_LDFLAGS_${name} ${value})
      list(APPEND IMOABC_MK_TEST_NAMES ${name})
    elseif(line MATCHES "TEST_(OBJS|LIBS)_(test_[A-Za-z0-9_]+)")
      list(APPEND IMOABC_MK_TEST_NAMES ${CMAKE_MATCH_2})
      list(APPEND IMOABC_MK_EXTRA_TEST_NAMES ${CMAKE_MATCH_2})
    elseif(line MATCHES "/tests/(test_[A-Za-z0-9_]+)\\.o: *C")
      # Per-object CPPFLAGS / CFLAGS (include dirs, defines).
      list(APPEND IMOABC_MK_TEST_NAMES ${CMAKE_MATCH_1})
      list(APPEND IMOABC_MK_EXTRA_TEST_NAMES ${CMAKE_MATCH_1})
    endif()
  endforeach()
endforeach()

# ---- TEST_OBJS_ / TEST_LIBS_, object flags and prerequisites, by hand ----
# Tests whose extras are set here; a fragment configuring any other test by
# name is reported below, since its objects and libraries would be missing.
set(IMOABC_CMAKE_TEST_NAMES test_render test_collision test_bench test_badinput test_plan_cli
    test_plan_curves test_plan_inflation test_app_cli test_cli test_moving_obstacle
    test_homotopy test_bench_pairs)

function(imoabc_test_extras name)
  if(name MATCHES "^test_lcm_")
    # mk/lcm.mk: tests/test_lcm_*.c link lcmtest.o, the glue archive, -llcm.
    target_link_libraries(${name} PRIVATE imoabc_lcmtest imoabc_lcm)
    set_property(TEST ${name} APPEND PROPERTY LABELS lcm)
  elseif(name STREQUAL "test_render")
    # mk/render.mk: also writes an LCM log and runs imoabc-render on it.
    target_link_libraries(${name} PRIVATE imoabc_render imoabc_lcm)
    add_dependencies(${name} imoabc-render)
    set_property(TEST ${name} APPEND PROPERTY LABELS render)
  elseif(name STREQUAL "test_collision")
    # mk/sim.mk
    target_link_libraries(${name} PRIVATE imoabc_collision)
  elseif(name STREQUAL "test_bench")
    # mk/bench.mk: also runs imoabc-bench (exit codes, one worker against two).
    target_link_libraries(${name} PRIVATE imoabc_bench)
    add_dependencies(${name} imoabc-bench)
    target_compile_definitions(${name} PRIVATE
      "IMOABC_BENCH_BIN=\"$<TARGET_FILE:imoabc-bench>\""
      "IMOABC_TEST_WORK=\"${CMAKE_BINARY_DIR}/tests\"")
  elseif(name STREQUAL "test_bench_pairs")
    # mk/plan.mk: runs bench-pairs (an open map, then bad inputs).
    add_dependencies(${name} bench-pairs)
    target_compile_definitions(${name} PRIVATE
      "IMOABC_PAIRS_BIN=\"$<TARGET_FILE:bench-pairs>\""
      "IMOABC_TEST_WORK=\"${CMAKE_BINARY_DIR}/tests\"")
  elseif(name STREQUAL "test_homotopy")
    # mk/bench.mk: the homotopy classes of the pairs study (src/bench).
    target_link_libraries(${name} PRIVATE imoabc_bench)
  elseif(name STREQUAL "test_plan_cli" OR name STREQUAL "test_plan_curves" OR
         name STREQUAL "test_plan_inflation")
    # mk/plan.mk: runs imoabc-plan as a user would (test_plan_curves with
    # --min-turn-radius, test_plan_inflation with --inflation-radius).
    add_dependencies(${name} imoabc-plan)
    target_compile_definitions(${name} PRIVATE
      "IMOABC_PLAN_BIN=\"$<TARGET_FILE:imoabc-plan>\""
      "IMOABC_TEST_WORK=\"${CMAKE_BINARY_DIR}/tests\"")
  elseif(name STREQUAL "test_app_cli")
    # mk/sim.mk: runs the LCM programs and the renderer with bad command lines.
    add_dependencies(${name} imoabc-plannerd imoabc-sim imoabc-goal imoabc-render
                     imoabc-map-server imoabc-params)
    target_compile_definitions(${name} PRIVATE
      "IMOABC_BIN_DIR=\"${CMAKE_BINARY_DIR}/bin\"")
  elseif(name STREQUAL "test_moving_obstacle")
    # mk/sim.mk: the simulator's scripted boxes.
    target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/apps/moving_obstacle.c)
  elseif(name STREQUAL "test_cli")
    # mk/apps.mk: the option table of apps/cli.h.
    target_link_libraries(${name} PRIVATE imoabc_cli)
  elseif(name STREQUAL "test_badinput")
    # mk/fuzz.mk: the bad-input catalogue links the LCM glue and the CSV readers.
    target_link_libraries(${name} PRIVATE imoabc_lcmtest imoabc_lcm imoabc_render)
  endif()
  if(name STREQUAL "test_lcm_hub" OR name STREQUAL "test_lcm_map_server")
    # Starts imoabc-plannerd (and imoabc-map-server, imoabc-params; ../bin next to it) and the
    # Java tcpq hub; it skips itself when java or lcm.jar is missing, which
    # ctest then shows.
    if(name STREQUAL "test_lcm_hub")
      add_dependencies(${name} imoabc-plannerd)
    else()
      add_dependencies(${name} imoabc-map-server imoabc-plannerd imoabc-params)
    endif()
    set_property(TEST ${name} PROPERTY SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "LCM_JAR=${IMOABC_LCM_JAVA_CP}")
  endif()
endfunction()

file(GLOB IMOABC_TEST_SRC CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/test_*.c")
list(SORT IMOABC_TEST_SRC)
set(IMOABC_TEST_TARGETS "")
foreach(src IN LISTS IMOABC_TEST_SRC)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  target_link_libraries(${name} PRIVATE imoabc_checker)
  if(IMOABC_LDFLAGS_${name})
    target_link_options(${name} PRIVATE ${IMOABC_LDFLAGS_${name}})
  endif()
  imoabc_add_test(${name})
  imoabc_test_extras(${name})
  # After the extras, so the module's archives come first on the link line.
  target_link_libraries(${name} PRIVATE imoabc PkgConfig::IMOABC_CMOCKA m)
  list(APPEND IMOABC_TEST_TARGETS ${name})
endforeach()

# Drift check against mk/*.mk.
list(REMOVE_DUPLICATES IMOABC_MK_TEST_NAMES)
foreach(name IN LISTS IMOABC_MK_TEST_NAMES)
  if(NOT name IN_LIST IMOABC_TEST_TARGETS)
    message(WARNING "imoabc: mk/*.mk configures ${name}, but tests/${name}.c does not exist")
  elseif(name IN_LIST IMOABC_MK_EXTRA_TEST_NAMES AND NOT name MATCHES "^test_lcm_"
         AND NOT name IN_LIST IMOABC_CMAKE_TEST_NAMES)
    message(WARNING "imoabc: mk/*.mk gives ${name} extra objects, libraries or compile "
                    "flags that cmake/imoabc-tests.cmake does not know; add them to "
                    "imoabc_test_extras")
  endif()
endforeach()

# ---- integration_sim (tests/lcm/integration_sim.c, mk/sim.mk) ----
# imoabc-sim and imoabc-goal as processes over tcpq (it starts the Java hub and them,
# ../bin next to itself, and stops both by PID). make runs it in
# test-integration; here it is a test, labelled integration (ctest -LE
# integration leaves it out). It skips itself without java or lcm.jar.
if(EXISTS "${CMAKE_SOURCE_DIR}/tests/lcm/integration_sim.c")
  add_executable(integration_sim tests/lcm/integration_sim.c)
  set_target_properties(integration_sim PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  target_link_libraries(integration_sim PRIVATE imoabc_lcm PkgConfig::IMOABC_CMOCKA m)
  add_dependencies(integration_sim imoabc-sim imoabc-goal imoabc-plannerd)
  imoabc_add_test(integration_sim)
  set_tests_properties(integration_sim PROPERTIES LABELS "integration;lcm"
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

# ---- integration_commands (tests/lcm/integration_commands.c, mk/sim.mk) ----
# Robot commands with the hub, the daemon, the simulator and imoabc-goal as
# processes over tcpq: cancel, stop and resume, emergency stop and release
# mid-path. make runs it in test-integration; labelled integration here, as
# integration_sim. It skips itself without java or lcm.jar.
if(EXISTS "${CMAKE_SOURCE_DIR}/tests/lcm/integration_commands.c")
  add_executable(integration_commands tests/lcm/integration_commands.c)
  set_target_properties(integration_commands PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  target_link_libraries(integration_commands PRIVATE imoabc_lcmtest imoabc_lcm imoabc
                        PkgConfig::IMOABC_CMOCKA m)
  add_dependencies(integration_commands imoabc-sim imoabc-goal imoabc-plannerd)
  imoabc_add_test(integration_commands)
  set_tests_properties(integration_commands PROPERTIES LABELS "integration;lcm"
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

# make check also runs test-integration's script: the whole LCM system on
# every bundled map (a minute or two). Opt in with -DIMOABC_TEST_INTEGRATION=ON.
option(IMOABC_TEST_INTEGRATION
       "ctest also runs tests/lcm/integration.sh (every bundled map over tcpq)" OFF)
find_program(IMOABC_BASH bash)
if(IMOABC_TEST_INTEGRATION AND IMOABC_BASH
   AND EXISTS "${CMAKE_SOURCE_DIR}/tests/lcm/integration.sh")
  add_test(NAME integration_maps
           COMMAND "${IMOABC_BASH}" "${CMAKE_SOURCE_DIR}/tests/lcm/integration.sh"
           WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(integration_maps PROPERTIES TIMEOUT 600 LABELS "integration;lcm"
    ENVIRONMENT "IMOABC_BIN=${CMAKE_BINARY_DIR}/bin;IMOABC_IT_OUT=${CMAKE_BINARY_DIR}/integration")
  if(IMOABC_SANITIZE)
    set_property(TEST integration_maps APPEND PROPERTY ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
endif()

# ---- built, not run: they take minutes or write reports ----
# bench-lcm (mk/lcm.mk, make bench-lcm): latency and memory of the daemon.
add_executable(bench-lcm tests/lcm/bench_lcm.c)
target_link_libraries(bench-lcm PRIVATE imoabc_lcmtest imoabc_lcm imoabc)
set_target_properties(bench-lcm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/lcm")
# Every other tests/lcm/<name>.c is such a program, tests/lcm/<name>
# (mk/fuzz.mk: load_plannerd for make load-test, load_deadline for make
# bench-deadline), linked with the LCM test helpers, the checker, the glue
# and the core.
file(GLOB IMOABC_LCM_PROGRAM_SRC CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/lcm/*.c")
list(SORT IMOABC_LCM_PROGRAM_SRC)
foreach(src IN LISTS IMOABC_LCM_PROGRAM_SRC)
  get_filename_component(name "${src}" NAME_WE)
  if(name STREQUAL "lcmtest" OR name STREQUAL "bench_lcm" OR name STREQUAL "integration_sim"
     OR name STREQUAL "integration_commands")
    continue()
  endif()
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE imoabc_lcmtest imoabc_checker imoabc_lcm imoabc)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/lcm")
endforeach()
