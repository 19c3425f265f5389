# Benchmarks: the quality suite (gridsweep_bench, reads request files) and
# Google Benchmark micro-benchmarks (gridsweep_micro). Neither runs in CI
# except the bench-smoke test, which keeps the suite from rotting.
if(NOT TARGET gridsweep_api)
  message(STATUS "bench: gridsweep_api not built yet, skipping the benchmarks")
  return()
endif()

add_executable(gridsweep_bench suite.cpp)
target_link_libraries(gridsweep_bench PRIVATE gridsweep_api gridsweep_core gridsweep_warnings)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(gridsweep_micro micro.cpp)
  target_link_libraries(gridsweep_micro PRIVATE gridsweep_core benchmark::benchmark gridsweep_warnings)
else()
  message(STATUS "bench: Google Benchmark not found, skipping gridsweep_micro")
endif()

if(BUILD_TESTING)
  add_test(NAME bench_smoke
           COMMAND gridsweep_bench --runs 1 --timeout-ms 60000 ${CMAKE_CURRENT_SOURCE_DIR}/smoke)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench-smoke)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME bench_turn_bound COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/turn_bound_test.py)
    set_tests_properties(bench_turn_bound PROPERTIES LABELS bench-smoke WORKING_DIRECTORY
                                                     ${CMAKE_CURRENT_SOURCE_DIR})
    add_test(NAME bench_sweep_turns COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_turns_test.py)
    set_tests_properties(bench_sweep_turns PROPERTIES LABELS bench-smoke WORKING_DIRECTORY
                                                      ${CMAKE_CURRENT_SOURCE_DIR})
    add_test(NAME bench_tools COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_tools_test.py)
    set_tests_properties(bench_tools PROPERTIES LABELS bench-smoke WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endif()
