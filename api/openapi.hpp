#pragma once

#include <string_view>

namespace gridsweep::api {

/// The OpenAPI 3.1 document of every route and schema of `gridsweep serve`
/// (api/openapi.json), served at /openapi.json; the server and contract tests
/// check real responses against it.
std::string_view openapi_document();

}  // namespace gridsweep::api
