#include "server/cors.hpp"

#include <algorithm>

namespace gridsweep::server {
namespace {

/// The value of Access-Control-Allow-Origin for this request; empty when the
/// origin is not allowed or the request names none.
std::string allowed_origin(const std::vector<std::string>& allowed, const httplib::Request& req) {
  if (allowed.empty() || req.get_header_value_count("Origin") != 1) return "";
  const std::string origin = req.get_header_value("Origin");
  if (std::find(allowed.begin(), allowed.end(), "*") != allowed.end()) return "*";
  return std::find(allowed.begin(), allowed.end(), origin) != allowed.end() ? origin : "";
}

}  // namespace

void add_cors_headers(const std::vector<std::string>& allowed, const httplib::Request& req,
                      httplib::Response& res) {
  if (allowed.empty()) return;
  // The answer differs by Origin whenever a list is configured, allowed or not.
  res.set_header("Vary", "Origin");
  const std::string origin = allowed_origin(allowed, req);
  if (origin.empty()) return;
  res.set_header("Access-Control-Allow-Origin", origin);
  res.set_header("Access-Control-Expose-Headers",
                 "Location, Retry-After, X-Request-Id, Preference-Applied, Content-Disposition, Allow, ETag, "
                 "Idempotent-Replayed");
}

void add_preflight_headers(const std::vector<std::string>& allowed, const httplib::Request& req,
                           const std::string& allow, httplib::Response& res) {
  if (allowed_origin(allowed, req).empty() || !req.has_header("Access-Control-Request-Method")) return;
  res.set_header("Access-Control-Allow-Methods", allow);
  res.set_header("Access-Control-Allow-Headers",
                 "Content-Type, Prefer, X-Request-Id, Idempotency-Key, If-None-Match");
  res.set_header("Access-Control-Max-Age", "600");
}

}  // namespace gridsweep::server
