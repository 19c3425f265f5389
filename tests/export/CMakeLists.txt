# Metres out (#9): turning points, sub-area outlines, the response's figures
# in metres and every fleet export, checked against its format's fields,
# plus golden exports in docs/examples/exports.
add_executable(export_tests
  waypoints_test.cpp
  outline_test.cpp
  response_metres_test.cpp
  exports_test.cpp
  golden_exports_test.cpp)
target_link_libraries(export_tests PRIVATE gridsweep_api gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_include_directories(export_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(export_tests PRIVATE GRIDSWEEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples")
# GRIDSWEEP_UPDATE_GOLDEN=1 in the environment rewrites the golden exports.
gtest_discover_tests(export_tests PROPERTIES LABELS api)
