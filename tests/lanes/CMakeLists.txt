# Plans in lanes (core/lanes/): the decomposition, the tours, and the
# planner's invariants under options.pattern lanes and auto.
add_executable(lanes_tests
  decomposition_test.cpp
  lanes_test.cpp)
target_link_libraries(lanes_tests PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(lanes_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
