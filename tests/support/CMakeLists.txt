# Helpers every test area shares: the one ASCII map convention
# (drawn_map.hpp), the free-region walks the generated maps are built on, the
# seeded generated maps themselves, and the plan invariants as a gtest
# assertion.
add_library(gridsweep_test_support STATIC drawn_map.cpp generated_maps.cpp golden_files.cpp map_regions.cpp
                                          plan_checks.cpp)
target_link_libraries(gridsweep_test_support PUBLIC gridsweep_core GTest::gtest PRIVATE gridsweep_warnings)
# The benchmark maps sit in shared/ beside the repository (read-only in CI).
target_compile_definitions(gridsweep_test_support PRIVATE GRIDSWEEP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(test_support_test drawn_map_test.cpp map_regions_test.cpp)
target_link_libraries(test_support_test PRIVATE gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(test_support_test PROPERTIES LABELS unit)
