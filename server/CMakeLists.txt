# HTTP service, worker pool, job store and the `gridsweep` binary. Every
# server/*.cpp and server/store/*.cpp except main.cpp goes into gridsweep_server, so that tests can
# link the same code the binary runs.
# Debian ships cpp-httplib as a compiled library with a pkg-config file only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
# libpq, PostgreSQL's own C client (libpq-dev): the shared plan store.
pkg_check_modules(libpq REQUIRED IMPORTED_TARGET libpq)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp)
list(REMOVE_ITEM server_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(server_sources)
  add_library(gridsweep_server STATIC ${server_sources})
  target_link_libraries(gridsweep_server
    PUBLIC gridsweep_api PkgConfig::httplib spdlog::spdlog SQLite::SQLite3 Threads::Threads
    PRIVATE PkgConfig::libpq gridsweep_warnings)
  target_compile_definitions(gridsweep_server PUBLIC
    GRIDSWEEP_VERSION="${PROJECT_VERSION}"
    GRIDSWEEP_SOURCE_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(gridsweep main.cpp)
  target_link_libraries(gridsweep PRIVATE gridsweep_server gridsweep_warnings)
  # The binary sits at the top of the build tree, where the README points.
  set_target_properties(gridsweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  install(TARGETS gridsweep RUNTIME DESTINATION bin)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION share/gridsweep/web)
endif()
