# api tests: one per parser message, the problem catalogue, JSON text, and
# (once the core planner exists) the golden request/response pairs in
# docs/examples.
add_executable(api_tests request_parser_test.cpp problem_details_test.cpp json_text_test.cpp)
target_link_libraries(api_tests PRIVATE gridsweep_api GTest::gtest_main gridsweep_warnings)
target_include_directories(api_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(api_tests PROPERTIES LABELS api)

add_executable(api_golden_tests golden_test.cpp stored_document_test.cpp)
target_link_libraries(api_golden_tests PRIVATE gridsweep_api gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_compile_definitions(api_golden_tests PRIVATE GRIDSWEEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples")
# GRIDSWEEP_UPDATE_GOLDEN=1 in the environment rewrites the golden files
# (see golden_test.cpp); ctest passes the environment through.
gtest_discover_tests(api_golden_tests PROPERTIES LABELS api)

# Missions that change: zones in requests and repairs of running plans.
add_executable(api_mission_tests zones_test.cpp repair_test.cpp)
target_link_libraries(api_mission_tests PRIVATE gridsweep_api gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_include_directories(api_mission_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(api_mission_tests PROPERTIES LABELS api)
