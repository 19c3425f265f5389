#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gridsweep::server {

/// What one route of the edge serves: its methods and the query parameters
/// each takes. The edge answers OPTIONS, a method the route does not serve
/// (405) and an unknown or repeated query parameter (400) from here, the
/// same way on every route, before a handler runs.
struct RouteRule {
  std::string_view label;  ///< route_label's name for it, e.g. "/v1/plans/{id}"
  struct Method {
    std::string_view name;                ///< "GET", "POST", ...; GET also serves HEAD
    std::vector<std::string_view> query;  ///< the query parameters it takes
  };
  std::vector<Method> methods;
  bool any_query = false;  ///< static files: a page's URL may carry its own query
};

/// The rule for a route label; nullptr for a label no rule names (an unknown
/// /v1/ path), which the edge leaves to the router.
const RouteRule* find_rule(std::string_view label);

/// The Allow header of a route: its methods, HEAD after GET, then OPTIONS.
std::string allow_header(const RouteRule& rule);

/// The rule's entry for `method` (HEAD is GET's); nullptr when not served.
const RouteRule::Method* find_method(const RouteRule& rule, std::string_view method);

/// The parameter names of a request target's query, decoded, one entry per
/// occurrence in order (httplib's own parameters drop a repeated name=value).
std::vector<std::string> query_names(std::string_view target);

/// A query fault: the JSON Pointer (/query/NAME) and the sentence.
struct QueryFault {
  std::string path;
  std::string message;
};

/// The first parameter of `names` (one entry per occurrence, in order) that
/// `method` does not take or that occurs twice.
std::optional<QueryFault> query_fault(const RouteRule& rule, const RouteRule::Method& method,
                                      const std::vector<std::string>& names);

}  // namespace gridsweep::server
