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

# The plan stores: one contract run on SQLite and on PostgreSQL, and
# replicas on one PostgreSQL database. Each ctest entry is one process, so
# the PostgreSQL server the tests start (initdb + pg_ctl) starts once.
add_executable(store_tests
  support.cpp
  postgres_instance.cpp
  store_contract_test.cpp
  store_config_test.cpp
  replicas_test.cpp)
target_link_libraries(store_tests PRIVATE gridsweep_server gridsweep_test_support GTest::gtest_main gridsweep_warnings)
if(TARGET gridsweep)
  add_dependencies(store_tests gridsweep)
  target_compile_definitions(store_tests PRIVATE GRIDSWEEP_BINARY="$<TARGET_FILE:gridsweep>")
endif()
add_test(NAME store_contract_sqlite COMMAND store_tests --gtest_filter=Stores/StoreContract.*/Sqlite:StoreUri.*:StoreConfig.*)
set_tests_properties(store_contract_sqlite PROPERTIES LABELS server TIMEOUT 120)
# Skipped (not failed) without PostgreSQL, and ctest says so.
add_test(NAME store_contract_postgres COMMAND store_tests --gtest_filter=Stores/StoreContract.*/Postgres:PostgresSchema.*)
add_test(NAME replicas_postgres COMMAND store_tests --gtest_filter=Replicas.*)
set_tests_properties(store_contract_postgres replicas_postgres PROPERTIES
  LABELS postgres TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIPPED, NOT TESTED")
