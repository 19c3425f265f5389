add_executable(core_tests
  generated_maps.cpp
  invariants_test.cpp
  edge_cases_test.cpp
  rpep_test.cpp
  istc_test.cpp
  metrics_test.cpp)
target_link_libraries(core_tests PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
# The benchmark maps sit in shared/ beside the repository (read-only in CI).
target_compile_definitions(core_tests PRIVATE GRIDSWEEP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
