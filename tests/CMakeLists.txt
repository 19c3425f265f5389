find_package(GTest REQUIRED)
include(GoogleTest)

# The helpers the areas share (tests/support) come first, so that an area
# can link gridsweep_test_support or test for it with if(TARGET ...).
add_subdirectory(support)

# Each test area lives in its own folder with its own CMakeLists.txt, so that
# areas can be added without editing this file.
file(GLOB test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM test_areas ${CMAKE_CURRENT_SOURCE_DIR}/support)
foreach(area ${test_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
