# The core library: std + Eigen only. Sources are globbed so that a new
# algorithm is a new file in its stage's folder, nothing else.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gridsweep_core STATIC ${core_sources})
target_include_directories(gridsweep_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gridsweep_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE gridsweep_warnings)
