# The contract of the gridsweep binary (exit statuses, stdout, stderr), run
# as a user runs it, through a shell.
if(NOT TARGET gridsweep)
  return()
endif()
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_compile_definitions(cli_tests PRIVATE
  GRIDSWEEP_BINARY="$<TARGET_FILE:gridsweep>"
  GRIDSWEEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples"
  GRIDSWEEP_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_tests gridsweep)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli)
