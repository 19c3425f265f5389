#include "server/route_rules.hpp"

#include <algorithm>
#include <set>

#include "api/json_pointer.hpp"
#include "api/json_text.hpp"

namespace gridsweep::server {
namespace {

const std::vector<RouteRule>& rules() {
  static const std::vector<RouteRule> kRules{
      {"/v1/plans", {{"GET", {"limit", "cursor", "status"}}, {"POST", {}}}},
      {"/v1/plans/{id}", {{"GET", {}}, {"DELETE", {}}}},
      {"/v1/plans/{id}/export", {{"GET", {"format", "max_nodes", "manufacturer"}}}},
      {"/v1/plans/{id}/repair", {{"POST", {}}}},
      {"/healthz", {{"GET", {}}}},
      {"/readyz", {{"GET", {}}}},
      {"/metrics", {{"GET", {}}}},
      {"/openapi.json", {{"GET", {}}}},
      {"/", {{"GET", {}}}, true},
      {"/{file}", {{"GET", {}}}, true},
  };
  return kRules;
}

std::string join_names(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::string_view name : names) text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

int hex_digit(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
  if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
  return -1;
}

// Percent-decoding as in a form: %XX is a byte, '+' a space.
std::string decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%' && i + 2 < text.size() && hex_digit(text[i + 1]) >= 0 &&
               hex_digit(text[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(text[i + 1]) * 16 + hex_digit(text[i + 2]));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> query_names(std::string_view target) {
  std::vector<std::string> names;
  const std::size_t question = target.find('?');
  if (question == std::string_view::npos) return names;
  std::string_view query = target.substr(question + 1);
  while (!query.empty()) {
    const std::size_t amp = std::min(query.find('&'), query.size());
    const std::string_view pair = query.substr(0, amp);
    if (!pair.empty()) names.push_back(decoded(pair.substr(0, std::min(pair.find('='), pair.size()))));
    query.remove_prefix(std::min(amp + 1, query.size()));
  }
  return names;
}

const RouteRule* find_rule(std::string_view label) {
  const auto& all = rules();
  const auto it = std::find_if(all.begin(), all.end(), [&](const RouteRule& r) { return r.label == label; });
  return it == all.end() ? nullptr : &*it;
}

std::string allow_header(const RouteRule& rule) {
  std::string allow;
  for (const auto& method : rule.methods) {
    allow += std::string(method.name) + ", ";
    if (method.name == "GET") allow += "HEAD, ";
  }
  return allow + "OPTIONS";
}

const RouteRule::Method* find_method(const RouteRule& rule, std::string_view method) {
  const std::string_view served = method == "HEAD" ? "GET" : method;
  const auto it = std::find_if(rule.methods.begin(), rule.methods.end(),
                               [&](const RouteRule::Method& m) { return m.name == served; });
  return it == rule.methods.end() ? nullptr : &*it;
}

std::optional<QueryFault> query_fault(const RouteRule& rule, const RouteRule::Method& method,
                                      const std::vector<std::string>& names) {
  if (rule.any_query) return std::nullopt;
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const std::string path = api::child("/query", api::echo_ascii(name));
    if (std::find(method.query.begin(), method.query.end(), name) == method.query.end()) {
      return QueryFault{path, method.query.empty() ? "is not a parameter: this route takes none"
                                                   : "is not a parameter of this route (it takes " +
                                                         join_names(method.query) + ")"};
    }
    if (!seen.insert(name).second) return QueryFault{path, "must be given once"};
  }
  return std::nullopt;
}

}  // namespace gridsweep::server
