#include "api/openapi.hpp"

namespace gridsweep::api {
namespace {

// api/openapi.json, compiled in by api/CMakeLists.txt as one raw literal.
constexpr std::string_view kDocument =
#include "api/openapi_document.inc"
    ;

}  // namespace

std::string_view openapi_document() { return kDocument; }

}  // namespace gridsweep::api
