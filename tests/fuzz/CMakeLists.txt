# The request parser under fuzzing. Two programs share one target function:
#  - fuzz_plan_request_replay (any compiler) runs it over the seeds and the
#    inputs that once found bugs, as the ctest `fuzz` label;
#  - fuzz_plan_request (clang, GRIDSWEEP_FUZZ=ON) is the libFuzzer binary
#    that scripts/test.sh runs for a bounded time.
if(NOT TARGET gridsweep_api)
  return()
endif()

add_executable(fuzz_plan_request_replay plan_request_fuzz.cpp replay_main.cpp)
target_link_libraries(fuzz_plan_request_replay PRIVATE gridsweep_api gridsweep_warnings)

set(fuzz_inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
# The benchmark maps are a read-only folder beside the repository when present.
get_filename_component(shared_maps ${PROJECT_SOURCE_DIR}/../shared/bench/maps ABSOLUTE)
if(IS_DIRECTORY ${shared_maps})
  list(APPEND fuzz_inputs ${shared_maps})
endif()
add_test(NAME fuzz.plan_request.replay COMMAND fuzz_plan_request_replay ${fuzz_inputs})
set_tests_properties(fuzz.plan_request.replay PROPERTIES LABELS fuzz TIMEOUT 300)

# The map decoders (PGM and base64) the same way, over their own seeds and
# regressions: fuzz_pgm_replay in ctest, fuzz_pgm under GRIDSWEEP_FUZZ.
add_executable(fuzz_pgm_replay pgm_fuzz.cpp replay_main.cpp)
target_link_libraries(fuzz_pgm_replay PRIVATE gridsweep_api gridsweep_warnings)
add_test(NAME fuzz.pgm.replay COMMAND fuzz_pgm_replay ${CMAKE_CURRENT_SOURCE_DIR}/pgm_regressions
                                      ${CMAKE_CURRENT_SOURCE_DIR}/pgm_seeds)
set_tests_properties(fuzz.pgm.replay PROPERTIES LABELS fuzz TIMEOUT 300)

option(GRIDSWEEP_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(GRIDSWEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRIDSWEEP_FUZZ needs clang++ (libFuzzer)")
  endif()
  add_executable(fuzz_plan_request plan_request_fuzz.cpp)
  target_compile_options(fuzz_plan_request PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_plan_request PRIVATE gridsweep_api gridsweep_warnings -fsanitize=fuzzer)
  add_executable(fuzz_pgm pgm_fuzz.cpp)
  target_compile_options(fuzz_pgm PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_pgm PRIVATE gridsweep_api gridsweep_warnings -fsanitize=fuzzer)
endif()
