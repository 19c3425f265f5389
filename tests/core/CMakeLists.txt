# Tests of core/'s top-level files: the planner's invariants over seeded
# maps, edge cases, and the metrics. Each stage's folder of core has its
# tests in the tests/ folder of the same name.
add_executable(core_tests
  invariants_test.cpp
  edge_cases_test.cpp
  metrics_test.cpp
  cover_test.cpp)
target_link_libraries(core_tests PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
