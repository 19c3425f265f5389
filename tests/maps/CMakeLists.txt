# Maps in world units (#9): the PGM decoder, map_server's rules on a PGM +
# YAML pair made by the tests, resampling to coverage cells, and robot
# positions in metres, at the api seam (label api).
if(NOT TARGET gridsweep_api)
  return()
endif()
add_executable(maps_tests map_server_test.cpp pgm_test.cpp resample_test.cpp world_request_test.cpp
                          example_test.cpp)
target_link_libraries(maps_tests PRIVATE gridsweep_api gridsweep_test_support GTest::gtest_main gridsweep_warnings)
target_include_directories(maps_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The warehouse example's request and its map_server pair live in docs/examples.
target_compile_definitions(maps_tests PRIVATE GRIDSWEEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples")
gtest_discover_tests(maps_tests PROPERTIES LABELS api)
