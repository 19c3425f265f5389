# Tests of core/coverage: ISTC's paths on drawn and generated areas.
add_executable(coverage_tests istc_test.cpp)
target_link_libraries(coverage_tests PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(coverage_tests PROPERTIES LABELS unit)
