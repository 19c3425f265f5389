# The service over real loopback HTTP: an in-process server per test, and the
# real `gridsweep` binary as a child process for kill and signal tests.
if(NOT TARGET gridsweep_server)
  return()
endif()
add_executable(server_tests
  support.cpp
  config_test.cpp
  routes_test.cpp
  load_test.cpp
  lifecycle_test.cpp
  hardening_test.cpp
  exports_test.cpp
  edge_rules_test.cpp
  plan_list_test.cpp
  retries_test.cpp
  repair_test.cpp)
target_link_libraries(server_tests PRIVATE gridsweep_server gridsweep_test_support GTest::gtest_main gridsweep_warnings)
if(TARGET gridsweep)
  add_dependencies(server_tests gridsweep)
  target_compile_definitions(server_tests PRIVATE GRIDSWEEP_BINARY="$<TARGET_FILE:gridsweep>")
endif()
gtest_discover_tests(server_tests PROPERTIES LABELS server TIMEOUT 180 DISCOVERY_TIMEOUT 60)
