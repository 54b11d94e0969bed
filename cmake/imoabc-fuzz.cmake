# Corpus replays of the fuzz targets, as mk/fuzz.mk builds them: for every
# fuzz/fuzz_<name>.c, fuzz/replay_<name> = fuzz/replay.c (a main that runs
# LLVMFuzzerTestOneInput on every file of fuzz/corpus/<name>) + the target +
# fuzz/common.c + its extra objects and libraries + the core. They are plain
# gcc binaries and ctest runs them like make test does.
#
# The libFuzzer binaries themselves (make fuzz: clang -fsanitize=fuzzer, in
# build-fuzz/) are not part of the CMake build; neither are the fuzz-seeds
# generator, make lint and make core-rules.

file(GLOB IMOABC_FUZZ_SRC CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fuzz/fuzz_*.c")
list(SORT IMOABC_FUZZ_SRC)
if(NOT IMOABC_FUZZ_SRC)
  return()
endif()

add_library(imoabc_fuzz_common OBJECT fuzz/common.c)
if(EXISTS "${CMAKE_SOURCE_DIR}/fuzz/mapcheck.c")
  add_library(imoabc_fuzz_mapcheck OBJECT fuzz/mapcheck.c)
endif()

# FUZZ_DEPS_<name> / FUZZ_LIBS_<name> of mk/fuzz.mk.
set(IMOABC_FUZZ_KNOWN native movingai ros core csv lcm_msgs lcm_log plannerd)
function(imoabc_fuzz_extras target name)
  if(name STREQUAL "native" OR name STREQUAL "movingai" OR name STREQUAL "ros")
    target_link_libraries(${target} PRIVATE imoabc_fuzz_mapcheck)
  elseif(name STREQUAL "core")
    target_link_libraries(${target} PRIVATE imoabc_checker)
  elseif(name STREQUAL "csv")
    target_link_libraries(${target} PRIVATE imoabc_render)
  elseif(name STREQUAL "lcm_msgs" OR name STREQUAL "lcm_log")
    target_link_libraries(${target} PRIVATE imoabc_lcm)
  elseif(name STREQUAL "plannerd")
    target_link_libraries(${target} PRIVATE imoabc_checker imoabc_lcm)
  endif()
endfunction()

set(IMOABC_FUZZ_NAMES "")
foreach(src IN LISTS IMOABC_FUZZ_SRC)
  get_filename_component(base "${src}" NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name "${base}")
  list(APPEND IMOABC_FUZZ_NAMES ${name})
  set(target replay_${name})
  add_executable(${target} fuzz/replay.c "${src}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  # The corpus path is relative: the replay runs from the repository root.
  # FUZZ_WORK is where the readers' scratch files go (inside the build tree).
  target_compile_definitions(${target} PRIVATE "FUZZ_CORPUS=\"fuzz/corpus/${name}\""
                             "FUZZ_WORK=\"${CMAKE_BINARY_DIR}/fuzz\"")
  target_link_libraries(${target} PRIVATE imoabc_fuzz_common)
  imoabc_fuzz_extras(${target} ${name})
  target_link_libraries(${target} PRIVATE imoabc m)
  imoabc_add_test(${target})
  set_tests_properties(${target} PROPERTIES LABELS fuzz)
endforeach()

# Drift check: a target mk/fuzz.mk gives extras that this file does not know.
if(EXISTS "${CMAKE_SOURCE_DIR}/mk/fuzz.mk")
  file(STRINGS "${CMAKE_SOURCE_DIR}/mk/fuzz.mk" lines REGEX "^FUZZ_(DEPS|LIBS)_[A-Za-z0-9_]+")
  foreach(line IN LISTS lines)
    if(line MATCHES "^FUZZ_(DEPS|LIBS)_([A-Za-z0-9_]+)" AND NOT CMAKE_MATCH_2 IN_LIST IMOABC_FUZZ_KNOWN)
      message(WARNING "imoabc: mk/fuzz.mk gives fuzz target ${CMAKE_MATCH_2} extra objects or "
                      "libraries that cmake/imoabc-fuzz.cmake does not know")
    endif()
  endforeach()
endif()
foreach(name IN LISTS IMOABC_FUZZ_NAMES)
  if(NOT name IN_LIST IMOABC_FUZZ_KNOWN)
    message(WARNING "imoabc: fuzz/fuzz_${name}.c is new to cmake/imoabc-fuzz.cmake: "
                    "replay_${name} is linked with fuzz/common.c and the core only")
  endif()
endforeach()
