// What the edge answers the same way on every route (issue 23): OPTIONS,
// a method the route does not serve, unknown and repeated query
// parameters, CORS when it is switched on, Expect: 100-continue, and early
// rejections that a client still reads although its body was never read.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

// Every route of the document with the methods it serves.
struct RouteCase {
  std::string path;
  std::string allow;
  std::string wrong_method;
};

const std::vector<RouteCase>& route_cases() {
  static const std::vector<RouteCase> kCases{
      {"/v1/plans", "GET, HEAD, POST, OPTIONS", "PUT"},
      {"/v1/plans/abc", "GET, HEAD, DELETE, OPTIONS", "POST"},
      {"/v1/plans/abc/export", "GET, HEAD, OPTIONS", "DELETE"},
      {"/healthz", "GET, HEAD, OPTIONS", "POST"},
      {"/readyz", "GET, HEAD, OPTIONS", "DELETE"},
      {"/metrics", "GET, HEAD, OPTIONS", "POST"},
      {"/openapi.json", "GET, HEAD, OPTIONS", "PATCH"},
      {"/", "GET, HEAD, OPTIONS", "POST"},
      {"/app.js", "GET, HEAD, OPTIONS", "DELETE"},
  };
  return kCases;
}

httplib::Result send(httplib::Client& client, const std::string& method, const std::string& path,
                     const httplib::Headers& headers = {}) {
  httplib::Request req;
  req.method = method;
  req.path = path;
  req.headers = headers;
  if (method == "POST" || method == "PUT" || method == "PATCH") {
    req.body = "{}";
    req.set_header("Content-Type", "application/json");
  }
  return client.send(req);
}

json problem_of(const httplib::Result& answer) {
  EXPECT_EQ(answer->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_TRUE(schema_errors(json::parse(answer->body), "Problem").empty()) << answer->body;
  return json::parse(answer->body);
}

class EdgeRules : public ::testing::Test {
 protected:
  EdgeRules() : server_(test_config(dir_.path())) {}
  TempDir dir_;
  TestServer server_;
};

TEST_F(EdgeRules, AWrongMethodIs405WithAllowOnEveryRoute) {
  for (const auto& route : route_cases()) {
    auto client = server_.client();
    auto answer = send(client, route.wrong_method, route.path);
    ASSERT_TRUE(answer) << route.wrong_method << " " << route.path;
    EXPECT_EQ(answer->status, 405) << route.wrong_method << " " << route.path << ": " << answer->body;
    EXPECT_EQ(answer->get_header_value("Allow"), route.allow) << route.path;
    EXPECT_EQ(problem_of(answer)["status"], 405);
    EXPECT_FALSE(answer->get_header_value("X-Request-Id").empty());
  }
}

TEST_F(EdgeRules, OptionsIs204WithAllowOnEveryRoute) {
  for (const auto& route : route_cases()) {
    auto client = server_.client();
    auto answer = send(client, "OPTIONS", route.path);
    ASSERT_TRUE(answer) << route.path;
    EXPECT_EQ(answer->status, 204) << route.path << ": " << answer->body;
    EXPECT_EQ(answer->get_header_value("Allow"), route.allow) << route.path;
    EXPECT_TRUE(answer->body.empty()) << route.path;
    // CORS is off by default: not even a preflight learns anything.
    EXPECT_FALSE(answer->has_header("Access-Control-Allow-Origin")) << route.path;
  }
}

TEST_F(EdgeRules, HeadIsServedWhereGetIs) {
  for (const char* path : {"/healthz", "/readyz", "/metrics", "/openapi.json", "/v1/plans"}) {
    auto answer = server_.client().Head(path);
    ASSERT_TRUE(answer) << path;
    EXPECT_EQ(answer->status, 200) << path;
    EXPECT_TRUE(answer->body.empty()) << path;
  }
}

TEST_F(EdgeRules, UnknownAndRepeatedQueryParametersAre400OnEveryApiRoute) {
  auto client = server_.client();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"/healthz?verbose=1", "/query/verbose"},
      {"/readyz?x", "/query/x"},
      {"/metrics?name=gridsweep", "/query/name"},
      {"/openapi.json?format=yaml", "/query/format"},
      {"/v1/plans?offset=20", "/query/offset"},
      {"/v1/plans?limit=1&limit=2", "/query/limit"},
      {"/v1/plans/abc?pretty=1", "/query/pretty"},
      {"/v1/plans/abc/export?format=csv&format=csv", "/query/format"},
      {"/v1/plans/abc/export?format=csv&nodes=3", "/query/nodes"},
      {"/v1/plans?a%2Fb=1", "/query/a~1b"},
  };
  for (const auto& [target, pointer] : cases) {
    auto answer = client.Get(target);
    ASSERT_TRUE(answer) << target;
    EXPECT_EQ(answer->status, 400) << target << ": " << answer->body;
    const json problem = problem_of(answer);
    ASSERT_EQ(problem["errors"].size(), 1U) << target;
    EXPECT_EQ(problem["errors"][0]["path"], pointer) << target;
  }
  // A POST with a bad query is refused before its body is read.
  auto post = client.Post("/v1/plans?dry_run=1", small_plan_body(), "application/json");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 400);
  EXPECT_EQ(problem_of(post)["errors"][0]["path"], "/query/dry_run");
}

TEST_F(EdgeRules, TheViewerKeepsItsOwnQuery) {
  auto answer = server_.client().Get("/?plan=abc");
  ASSERT_TRUE(answer);
  EXPECT_NE(answer->status, 400) << answer->body;
}

TEST_F(EdgeRules, ExpectContinueGetsTheRejectionInstead) {
  const std::string reply =
      raw_exchange(server_.port(),
                   "POST /v1/plans HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n"
                   "Content-Length: 999999999\r\nExpect: 100-continue\r\n\r\n");
  EXPECT_EQ(reply.rfind("HTTP/1.1 413", 0), 0U) << reply;
  EXPECT_EQ(reply.find("100 Continue"), std::string::npos) << reply;
  EXPECT_NE(reply.find("X-Request-Id: "), std::string::npos) << reply;

  const std::string wrong =
      raw_exchange(server_.port(),
                   "PUT /v1/plans HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n"
                   "Content-Length: 2\r\nExpect: 100-continue\r\n\r\n");
  EXPECT_EQ(wrong.rfind("HTTP/1.1 405", 0), 0U) << wrong;
  EXPECT_NE(wrong.find("Allow: GET, HEAD, POST, OPTIONS"), std::string::npos) << wrong;
}

TEST_F(EdgeRules, ExpectContinueOnAGoodRequestContinues) {
  const std::string body = small_plan_body();
  const std::string reply =
      raw_exchange(server_.port(),
                   "POST /v1/plans HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n"
                   "Content-Length: " +
                       std::to_string(body.size()) + "\r\nExpect: 100-continue\r\n\r\n" + body);
  EXPECT_EQ(reply.rfind("HTTP/1.1 100 Continue\r\n\r\nHTTP/1.1 200", 0), 0U) << reply.substr(0, 300);
}

// The client keeps sending a body the edge refused unread; it still reads
// the whole answer, which a close with unread bytes (a reset) would destroy.
TEST_F(EdgeRules, ARefusedBodyDoesNotDestroyTheAnswer) {
  const std::size_t body_bytes = 16U << 20;
  int fd = open_socket(server_.port());
  ASSERT_GE(fd, 0);
  const std::string head =
      "POST /v1/plans HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\nContent-Length: " +
      std::to_string(body_bytes) + "\r\n\r\n";
  ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), static_cast<ssize_t>(head.size()));
  const std::string chunk(1U << 16, 'x');
  for (std::size_t sent = 0; sent < body_bytes; sent += chunk.size()) {
    if (::send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL) <= 0) break;
  }
  std::string reply;
  char buffer[4096];
  for (ssize_t got = 0; (got = ::recv(fd, buffer, sizeof buffer, 0)) > 0;)
    reply.append(buffer, static_cast<std::size_t>(got));
  ::close(fd);
  EXPECT_EQ(reply.rfind("HTTP/1.1 413", 0), 0U) << reply.substr(0, 200);
  EXPECT_NE(reply.find("\"status\":413"), std::string::npos) << reply.substr(0, 400);
}

ServerConfig cors_config(const std::string& dir, std::vector<std::string> origins) {
  ServerConfig config = test_config(dir);
  config.cors_origins = std::move(origins);
  return config;
}

TEST(EdgeCors, AnAllowedOriginIsNamedAndAnotherIsNot) {
  TempDir dir;
  TestServer server(cors_config(dir.path(), {"https://fleet.example.com"}));
  auto client = server.client();
  auto allowed = client.Get("/healthz", {{"Origin", "https://fleet.example.com"}});
  ASSERT_TRUE(allowed);
  EXPECT_EQ(allowed->get_header_value("Access-Control-Allow-Origin"), "https://fleet.example.com");
  EXPECT_EQ(allowed->get_header_value("Vary"), "Origin");
  EXPECT_NE(allowed->get_header_value("Access-Control-Expose-Headers").find("X-Request-Id"),
            std::string::npos);
  auto other = client.Get("/healthz", {{"Origin", "https://elsewhere.example.com"}});
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 200);
  EXPECT_FALSE(other->has_header("Access-Control-Allow-Origin"));
  // Problems carry the headers too, or a page could not read them.
  auto missing = client.Get("/v1/plans/none", {{"Origin", "https://fleet.example.com"}});
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(missing->get_header_value("Access-Control-Allow-Origin"), "https://fleet.example.com");
}

TEST(EdgeCors, APreflightLearnsTheMethodsAndHeaders) {
  TempDir dir;
  TestServer server(cors_config(dir.path(), {"https://fleet.example.com"}));
  auto client = server.client();
  auto preflight = send(client, "OPTIONS", "/v1/plans",
                        {{"Origin", "https://fleet.example.com"},
                         {"Access-Control-Request-Method", "POST"},
                         {"Access-Control-Request-Headers", "content-type, prefer"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "https://fleet.example.com");
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Methods"), "GET, HEAD, POST, OPTIONS");
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Headers").find("Prefer"), std::string::npos);
  EXPECT_FALSE(preflight->get_header_value("Access-Control-Max-Age").empty());
  auto refused =
      send(client, "OPTIONS", "/v1/plans",
           {{"Origin", "https://elsewhere.example.com"}, {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 204);
  EXPECT_FALSE(refused->has_header("Access-Control-Allow-Methods"));
}

TEST(EdgeCors, AStarAllowsEveryOrigin) {
  TempDir dir;
  TestServer server(cors_config(dir.path(), {"*"}));
  auto answer = server.client().Get("/healthz", {{"Origin", "http://localhost:3000"}});
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->get_header_value("Access-Control-Allow-Origin"), "*");
}

TEST(EdgeCorsConfig, OriginsComeFromTheFlagOrTheEnvironment) {
  auto from_flag = parse_serve_config({"--cors-origins", "https://a.example, http://b.example:8080"},
                                      [](const std::string&) { return std::nullopt; });
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(from_flag)) << std::get<std::string>(from_flag);
  EXPECT_EQ(std::get<ServerConfig>(from_flag).cors_origins,
            (std::vector<std::string>{"https://a.example", "http://b.example:8080"}));
  auto from_env = parse_serve_config({}, [](const std::string& name) -> std::optional<std::string> {
    if (name == "GRIDSWEEP_CORS_ORIGINS") return "*";
    return std::nullopt;
  });
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(from_env));
  EXPECT_EQ(std::get<ServerConfig>(from_env).cors_origins, std::vector<std::string>{"*"});
  for (const char* bad : {"ftp://a.example", "https://a.example/path", "a.example", "https://"}) {
    auto parsed =
        parse_serve_config({"--cors-origins", bad}, [](const std::string&) { return std::nullopt; });
    ASSERT_TRUE(std::holds_alternative<std::string>(parsed)) << bad;
    EXPECT_NE(std::get<std::string>(parsed).find("--cors-origins"), std::string::npos);
  }
}

}  // namespace
}  // namespace gridsweep::server::testing
