# imoabc - CMake build of the same tree the Makefile builds.
#
#   cmake -S . -B build-cmake && cmake --build build-cmake -j2
#   ctest --test-dir build-cmake --output-on-failure
#   cmake -S . -B build-cmake/san -DIMOABC_SANITIZE=ON    (as make SAN=1)
#   -DIMOABC_TEST_INTEGRATION=ON   ctest also runs make check's multi-map LCM test
#
# The Makefile (top Makefile + mk/*.mk) is the reference: the same sources,
# flags, libraries, programs and tests, in the same layout under the build
# directory (libraries at its top, programs in bin/, tests in tests/), since
# some tests find the programs they start next to themselves (../bin/...).
#
# Not here: the Makefile's run targets (demo, check, bench, report,
# calibrate-maps, experiments, lcm-demo, load-test, cortex-m4, deps, install,
# lint; test-integration's two parts are ctest tests, the multi-map one opt-in),
# and the libFuzzer binaries of fuzz/, which need clang (their corpus replays
# are built and run, as in make test).
cmake_minimum_required(VERSION 3.16)
project(imoabc VERSION 0.1.0 LANGUAGES C)

option(IMOABC_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer (as make SAN=1)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(imoabc-deps)

# ---- flags: the Makefile's WARN, CPPFLAGS and OPT ----
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)     # -std=c99, not gnu99
add_compile_options(-Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes
                    -Wmissing-prototypes -Wconversion -Wno-sign-conversion)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
include_directories(include src)   # tests/: cmake/imoabc-tests.cmake, for the tests only
# OPT ?= -O3 -g when no build type is asked for; a build type brings its own.
# -fno-tree-slp-vectorize as in the Makefile (4-8 % on bench-core).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  add_compile_options(-O3 -g -fno-tree-slp-vectorize)
endif()
if(IMOABC_SANITIZE)
  set(IMOABC_SAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                       -fno-sanitize-recover=all)
  add_compile_options(${IMOABC_SAN_FLAGS})
  add_link_options(${IMOABC_SAN_FLAGS})
endif()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Library targets are named with '_' (imoabc_render, imoabc_lcm) and keep the
# Makefile's file names (libimoabc-render.a, libimoabc-lcm.a); the names with
# '-' are the programs.

# ---- core library: src/core and its rooms (libm only), the driver src/run,
# ---- src/mapio and src/util (libc), mk/core.mk ----
file(GLOB_RECURSE IMOABC_CORE_SRC CONFIGURE_DEPENDS src/core/*.c)
file(GLOB IMOABC_RUN_SRC CONFIGURE_DEPENDS src/run/*.c)
file(GLOB IMOABC_MAPIO_SRC CONFIGURE_DEPENDS src/mapio/*.c)
file(GLOB IMOABC_UTIL_SRC CONFIGURE_DEPENDS src/util/*.c)
add_library(imoabc STATIC ${IMOABC_CORE_SRC} ${IMOABC_RUN_SRC} ${IMOABC_MAPIO_SRC}
            ${IMOABC_UTIL_SRC})
target_link_libraries(imoabc PUBLIC m)
# A project that adds this tree with add_subdirectory gets the headers too.
target_include_directories(imoabc PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")

# ---- rendering: OSMesa + libpng, mk/render.mk ----
file(GLOB IMOABC_RENDER_SRC CONFIGURE_DEPENDS src/render/*.c)
add_library(imoabc_render STATIC ${IMOABC_RENDER_SRC})
# -I, not -isystem, for the pkg-config include dirs, as the Makefile passes them.
set_target_properties(imoabc_render PROPERTIES OUTPUT_NAME imoabc-render
                      NO_SYSTEM_FROM_IMPORTED ON)
# PRIVATE: the pkg-config flags reach src/render only (CFLAGS_src_render_);
# the libraries still follow the archive onto every link line. OSMesa gives
# its headers only: src/render/gl.c loads the library at the first canvas.
target_include_directories(imoabc_render PRIVATE ${IMOABC_OSMESA_INCLUDE_DIRS})
target_link_libraries(imoabc_render PUBLIC imoabc
                      PRIVATE PkgConfig::IMOABC_PNG ${CMAKE_DL_LIBS})

# ---- collision: the one user of libccd, mk/sim.mk (objects, not an archive) ----
file(GLOB IMOABC_COLLISION_SRC CONFIGURE_DEPENDS src/collision/*.c)
add_library(imoabc_collision OBJECT ${IMOABC_COLLISION_SRC})
target_link_libraries(imoabc_collision PUBLIC PkgConfig::IMOABC_CCD)

# ---- LCM: generated C, the glue archive and the Java jar, mk/lcm.mk ----
file(GLOB IMOABC_LCM_TYPES CONFIGURE_DEPENDS lcmtypes/*.lcm)
list(SORT IMOABC_LCM_TYPES)
set(IMOABC_LCM_GEN_DIR "${CMAKE_BINARY_DIR}/gen/lcm")
set(IMOABC_LCM_GEN_C "")
set(IMOABC_LCM_GEN_H "")
foreach(type IN LISTS IMOABC_LCM_TYPES)
  get_filename_component(name "${type}" NAME_WE)
  # package imoabc; as in mk/lcm.mk, one file per type, named after it.
  list(APPEND IMOABC_LCM_GEN_C "${IMOABC_LCM_GEN_DIR}/imoabc_${name}.c")
  list(APPEND IMOABC_LCM_GEN_H "${IMOABC_LCM_GEN_DIR}/imoabc_${name}.h")
endforeach()
add_custom_command(
  OUTPUT ${IMOABC_LCM_GEN_C} ${IMOABC_LCM_GEN_H}
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${IMOABC_LCM_GEN_DIR}"
  COMMAND "${IMOABC_LCM_GEN}" -c --c-cpath "${IMOABC_LCM_GEN_DIR}"
          --c-hpath "${IMOABC_LCM_GEN_DIR}" ${IMOABC_LCM_TYPES}
  # lcm-gen leaves unchanged files alone; the outputs must look new to the build.
  COMMAND "${CMAKE_COMMAND}" -E touch ${IMOABC_LCM_GEN_C} ${IMOABC_LCM_GEN_H}
  DEPENDS ${IMOABC_LCM_TYPES}
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "lcm-gen -c: C types of lcmtypes/*.lcm"
  VERBATIM)
add_library(imoabc_lcm_gen OBJECT ${IMOABC_LCM_GEN_C} ${IMOABC_LCM_GEN_H})
target_include_directories(imoabc_lcm_gen PUBLIC "${IMOABC_LCM_GEN_DIR}"
                           "${IMOABC_LCM_INCLUDE_DIR}")
# The generated C is not warning-clean under -Wpedantic / -Wconversion
# (LCM_GEN_CFLAGS); -Werror stays on for it and for all of our own code.
target_compile_options(imoabc_lcm_gen PRIVATE -Wno-pedantic -Wno-unused-parameter
                       -Wno-format -Wno-conversion -Wno-missing-prototypes
                       -Wno-strict-prototypes)

file(GLOB IMOABC_LCM_GLUE_SRC CONFIGURE_DEPENDS src/lcm/*.c)
add_library(imoabc_lcm STATIC ${IMOABC_LCM_GLUE_SRC} $<TARGET_OBJECTS:imoabc_lcm_gen>)
set_target_properties(imoabc_lcm PROPERTIES OUTPUT_NAME imoabc-lcm)
target_include_directories(imoabc_lcm PUBLIC "${IMOABC_LCM_GEN_DIR}" "${IMOABC_LCM_INCLUDE_DIR}")
target_link_libraries(imoabc_lcm PUBLIC imoabc "${IMOABC_LCM_LIBRARY}")
add_dependencies(imoabc_lcm imoabc_lcm_gen)   # headers generated before the glue compiles

if(IMOABC_JAVA_FOUND)
  set(IMOABC_TYPES_JAR "${CMAKE_BINARY_DIR}/imoabc-types.jar")
  add_custom_command(
    OUTPUT "${IMOABC_TYPES_JAR}"
    COMMAND "${CMAKE_COMMAND}" "-DLCM_GEN=${IMOABC_LCM_GEN}" "-DJAVAC=${IMOABC_JAVAC}"
            "-DJAR=${IMOABC_JAR}" "-DCLASSPATH=${IMOABC_LCM_JAVA_CP}"
            "-DTYPES_DIR=${CMAKE_CURRENT_SOURCE_DIR}/lcmtypes"
            "-DWORK_DIR=${CMAKE_BINARY_DIR}/gen/java" "-DJAR_FILE=${IMOABC_TYPES_JAR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/imoabc-lcm-jar.cmake"
    DEPENDS ${IMOABC_LCM_TYPES} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/imoabc-lcm-jar.cmake"
    COMMENT "lcm-gen -j, javac, jar: imoabc-types.jar"
    VERBATIM)
  add_custom_target(imoabc_types_jar ALL DEPENDS "${IMOABC_TYPES_JAR}")
endif()

# ---- programs (bin/ unless the Makefile puts them elsewhere) ----
# apps/cli.c: the option table every program parses its command line with.
add_library(imoabc_cli OBJECT apps/cli.c)

# imoabc-plan: mk/plan.mk
add_executable(imoabc-plan apps/imoabc-plan.c apps/plan_report.c apps/plan_curves.c
               apps/outputs.c)
target_link_libraries(imoabc-plan PRIVATE imoabc_cli imoabc_render imoabc)

# imoabc-render: mk/render.mk (maps, CSV files and LCM logs)
add_executable(imoabc-render apps/imoabc-render.c apps/render_input.c apps/outputs.c)
target_link_libraries(imoabc-render PRIVATE imoabc_cli imoabc_render imoabc_lcm imoabc)

# imoabc-plannerd: mk/lcm.mk
add_executable(imoabc-plannerd apps/imoabc-plannerd.c)
target_link_libraries(imoabc-plannerd PRIVATE imoabc_cli imoabc_lcm imoabc)

# imoabc-sim and imoabc-goal: mk/sim.mk
foreach(prog imoabc-sim imoabc-goal)
  add_executable(${prog} apps/${prog}.c)
  target_link_libraries(${prog} PRIVATE imoabc_cli imoabc_collision imoabc_lcm imoabc)
endforeach()
target_sources(imoabc-goal PRIVATE apps/goal_options.c apps/goal_fit.c)
target_sources(imoabc-sim PRIVATE apps/map_file.c apps/moving_obstacle.c)

# imoabc-map-server: mk/sim.mk
add_executable(imoabc-map-server apps/imoabc-map-server.c apps/map_file.c)
target_link_libraries(imoabc-map-server PRIVATE imoabc_cli imoabc_lcm imoabc)
# imoabc-params: mk/sim.mk
add_executable(imoabc-params apps/imoabc-params.c)
target_link_libraries(imoabc-params PRIVATE imoabc_cli imoabc_lcm imoabc)

# track-report: mk/track.mk (make bench-track measures the LCM demo's logs with it)
add_executable(track-report tools/track-report.c)
target_link_libraries(track-report PRIVATE imoabc_render imoabc_lcm imoabc)

# bench-core: mk/plan.mk
add_executable(bench-core tools/bench-core.c)
target_link_libraries(bench-core PRIVATE imoabc_cli imoabc)

# bench-scale: mk/plan.mk
add_executable(bench-scale tools/bench-scale.c)
target_link_libraries(bench-scale PRIVATE imoabc)

# boa-calibrate: mk/boa.mk, in tools/
add_executable(boa-calibrate tools/boa-calibrate.c)
target_link_libraries(boa-calibrate PRIVATE imoabc_cli imoabc)
set_target_properties(boa-calibrate PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# bench-pairs: mk/plan.mk (make experiments-pairs), with the homotopy classes
# of src/bench.
add_executable(bench-pairs tools/bench-pairs.c src/bench/homotopy.c)
target_link_libraries(bench-pairs PRIVATE imoabc)

# imoabc-bench: mk/bench.mk, the paper's experiments, with the statistics and
# table writers of src/bench (also linked by tests/test_bench.c).
file(GLOB IMOABC_BENCH_SRC CONFIGURE_DEPENDS src/bench/*.c)
add_library(imoabc_bench OBJECT ${IMOABC_BENCH_SRC})
# The program: apps/bench/main.c and one file per study.
file(GLOB IMOABC_BENCH_APP_SRC CONFIGURE_DEPENDS apps/bench/*.c)
add_executable(imoabc-bench ${IMOABC_BENCH_APP_SRC})
target_link_libraries(imoabc-bench PRIVATE imoabc_cli imoabc_bench imoabc_render imoabc)

# ---- tests (tests/test_*.c, bench-lcm) and fuzz corpus replays ----
enable_testing()
include(imoabc-tests)
include(imoabc-fuzz)

# The CMake tree must not lag the Makefile: a test asks make for its
# archives, programs and tests and looks for each here.
find_program(IMOABC_GNU_MAKE NAMES make gmake)
if(IMOABC_GNU_MAKE)
  if(IMOABC_JAVA_FOUND)
    set(have_jar ON)
  else()
    set(have_jar OFF)
  endif()
  add_test(NAME cmake_matches_make
           COMMAND "${CMAKE_COMMAND}" "-DMAKE=${IMOABC_GNU_MAKE}" "-DCTEST=${CMAKE_CTEST_COMMAND}"
                   "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}" "-DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}"
                   "-DHAVE_JAR=${have_jar}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/imoabc-compare-make.cmake")
  set_tests_properties(cmake_matches_make PROPERTIES TIMEOUT 120 LABELS build)
endif()
