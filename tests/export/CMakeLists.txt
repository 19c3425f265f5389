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

# Every VDA 5050 export against the official 2.0 order schema, through
# vda-5050-lib's validators (npm, in tests/web/node_modules): node runs
# `gridsweep plan --format vda5050` on the examples and on generated maps.
# Without node or the binary it is left out; without the npm package the
# script exits 77 and ctest reports a skip.
find_program(GRIDSWEEP_NODE NAMES node nodejs)
if(GRIDSWEEP_NODE AND TARGET gridsweep)
  add_test(NAME export.vda5050_schema
    COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/vda5050_schema.test.mjs
            --gridsweep $<TARGET_FILE:gridsweep>
            --examples ${PROJECT_SOURCE_DIR}/docs/examples
            --node-modules ${PROJECT_SOURCE_DIR}/tests/web/node_modules)
  set_tests_properties(export.vda5050_schema PROPERTIES LABELS api SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# A georeferenced GeoJSON export against GeographicLib's geodesics (npm
# geographiclib-geodesic, in tests/web/node_modules), within the error bound
# docs/exports.md states.
if(GRIDSWEEP_NODE AND TARGET gridsweep)
  add_test(NAME export.geojson_wgs84
    COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/geojson_wgs84.test.mjs
            --gridsweep $<TARGET_FILE:gridsweep>
            --node-modules ${PROJECT_SOURCE_DIR}/tests/web/node_modules)
  set_tests_properties(export.geojson_wgs84 PROPERTIES LABELS api SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
