add_executable(refine_test area_path_test.cpp budget_test.cpp distance_table_test.cpp local_area_test.cpp local_walks.cpp plan_memo_test.cpp threads_test.cpp
                           refine_test.cpp straighten_test.cpp turns_test.cpp walk_polish_test.cpp)
target_link_libraries(refine_test PRIVATE gridsweep_core gridsweep_test_support GTest::gtest_main gridsweep_warnings)
gtest_discover_tests(refine_test PROPERTIES LABELS unit)
