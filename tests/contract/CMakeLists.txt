# Contract tests of the HTTP API with the tools integrators use (npm, installed
# by scripts/setup.sh into this folder): the OpenAPI document against the OAS
# 3.1 schema and Redocly's lint, and ajv over every answer of a live
# `gridsweep serve` and every docs/examples file. Without node they are left
# out; without the npm packages each script exits 77 and ctest reports a skip.
find_program(GRIDSWEEP_NODE NAMES node nodejs)
if(NOT GRIDSWEEP_NODE)
  message(STATUS "tests/contract: node not found, the contract tests are left out")
  return()
endif()

add_test(NAME contract.document COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/document.test.mjs)
add_test(NAME contract.examples COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/examples.test.mjs)
set_tests_properties(contract.document contract.examples PROPERTIES LABELS contract SKIP_RETURN_CODE 77 TIMEOUT 120)

if(NOT TARGET gridsweep)
  message(STATUS "tests/contract: no gridsweep binary in this build, the live contract tests are left out")
  return()
endif()
add_test(NAME contract.answers
  COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/answers.test.mjs --gridsweep $<TARGET_FILE:gridsweep>)
# Node's fetch, Python's urllib and curl read an early 413 (node and the
# standard library only: it needs no npm package).
add_test(NAME contract.clients
  COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/clients.test.mjs --gridsweep $<TARGET_FILE:gridsweep>)
set_tests_properties(contract.answers contract.clients PROPERTIES LABELS contract SKIP_RETURN_CODE 77 TIMEOUT 300)
