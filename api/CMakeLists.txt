# JSON <-> core types; knows nothing of sockets.
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB_RECURSE api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT api_sources)
  return()
endif()

# The OpenAPI document is kept as api/openapi.json, the file the contract
# tests lint and integrators read, and compiled in as one string literal so
# the served document is exactly that file. Editing it re-runs CMake.
set(openapi_json ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${openapi_json})
file(READ ${openapi_json} GRIDSWEEP_OPENAPI_JSON)
string(FIND "${GRIDSWEEP_OPENAPI_JSON}" ")openapi\"" openapi_delimiter)
if(NOT openapi_delimiter EQUAL -1)
  message(FATAL_ERROR "api/openapi.json holds the literal's closing delimiter )openapi\"")
endif()
set(openapi_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(CONFIGURE OUTPUT ${openapi_generated}/api/openapi_document.inc
     CONTENT "R\"openapi(@GRIDSWEEP_OPENAPI_JSON@)openapi\"\n" @ONLY)

add_library(gridsweep_api STATIC ${api_sources})
target_include_directories(gridsweep_api PRIVATE ${openapi_generated})
target_link_libraries(gridsweep_api PUBLIC gridsweep_core nlohmann_json::nlohmann_json PRIVATE gridsweep_warnings)
