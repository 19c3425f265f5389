#pragma once

#include <httplib.h>

#include <string>
#include <vector>

namespace gridsweep::server {

/// CORS, opt in: with no allowed origins nothing is added. An answer to a
/// request whose Origin is allowed (or any, with "*") names it in
/// Access-Control-Allow-Origin and exposes the headers the API sends.
void add_cors_headers(const std::vector<std::string>& allowed, const httplib::Request& req,
                      httplib::Response& res);

/// A preflight (OPTIONS with Access-Control-Request-Method) from an allowed
/// origin also learns the methods (`allow`), the request headers the API
/// reads, and how long it may keep the answer.
void add_preflight_headers(const std::vector<std::string>& allowed, const httplib::Request& req,
                           const std::string& allow, httplib::Response& res);

}  // namespace gridsweep::server
