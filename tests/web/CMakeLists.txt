# Browser tests of web/: Debian's headless Chromium driven by playwright-core
# (npm, installed by `npm ci` in this folder) against a real `gridsweep serve`
# that the script starts on a free loopback port. Without node the tests are
# left out rather than failing the configure; without Chromium or the npm
# package the script exits 77 and ctest reports a skip.
find_program(GRIDSWEEP_NODE NAMES node nodejs)
if(NOT GRIDSWEEP_NODE)
  message(STATUS "tests/web: node not found, the browser tests are left out")
  return()
endif()
# The page's map_server reader (web/world.js) on its own: node alone.
add_test(NAME web.world
  COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/world.test.mjs
          --web-dir ${PROJECT_SOURCE_DIR}/web)
set_tests_properties(web.world PROPERTIES LABELS web TIMEOUT 60)
# The robots' palette (web/colors.js), for many robots and colour-blind eyes.
add_test(NAME web.colors
  COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/colors.test.mjs
          --web-dir ${PROJECT_SOURCE_DIR}/web)
set_tests_properties(web.colors PROPERTIES LABELS web TIMEOUT 60)

if(NOT TARGET gridsweep)
  message(STATUS "tests/web: no gridsweep binary in this build, the browser tests are left out")
  return()
endif()

add_test(NAME web.viewer
  COMMAND ${GRIDSWEEP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer.test.mjs
          --gridsweep $<TARGET_FILE:gridsweep>
          --web-dir ${PROJECT_SOURCE_DIR}/web
          --artifacts ${PROJECT_BINARY_DIR}/artifacts/web)
set_tests_properties(web.viewer PROPERTIES
  LABELS web
  SKIP_RETURN_CODE 77
  TIMEOUT 600)
