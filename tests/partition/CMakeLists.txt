add_executable(partition_baselines_test darp_test.cpp voronoi_test.cpp baseline_invariants_test.cpp balanced_voronoi_test.cpp even_out_test.cpp)
target_link_libraries(partition_baselines_test PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(partition_baselines_test PROPERTIES LABELS unit)

add_executable(rpep_golden_test rpep_golden_test.cpp)
target_link_libraries(rpep_golden_test PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_compile_definitions(rpep_golden_test PRIVATE GRIDSWEEP_PARTITION_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(rpep_golden_test PROPERTIES LABELS unit)

# RPEP and its redistribution on drawn and generated maps, and on the paper's
# benchmark maps in shared/ beside the repository when they are there.
add_executable(rpep_tests rpep_test.cpp exploration_test.cpp)
target_link_libraries(rpep_tests PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_compile_definitions(rpep_tests PRIVATE GRIDSWEEP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(rpep_tests PROPERTIES LABELS unit)
