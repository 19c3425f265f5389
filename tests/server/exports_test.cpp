// GET /v1/plans/{id}/export over real loopback HTTP: every format with its
// media type and file name, rendered from the stored result alone, and the
// 400, 404, 405 and 409 answers.
#include <chrono>
#include <ctime>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "api/export/export.hpp"
#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

// A 4 m x 3 m occupancy grid at 0.5 m with a pillar; robots in metres.
std::string world_plan_body() {
  std::vector<int> data(8 * 6, 0);
  data[2 * 8 + 4] = 100;
  json body = {
      {"map",
       {{"occupancy",
         {{"width", 8}, {"height", 6}, {"resolution", 0.5}, {"origin", {1.0, -2.0, 0.0}}, {"data", data}}},
        {"frame_id", "dock"}}},
      {"robots",
       {{{"id", "a"}, {"position", {{"x", 1.25}, {"y", -1.75}}}, {"speed_m_per_s", 0.5}},
        {{"id", "b"}, {"position", {{"x", 4.75}, {"y", 0.75}}}, {"speed_m_per_s", 0.5}}}}};
  return body.dump();
}

// The first order's timestamp, "YYYY-MM-DDTHH:MM:SS.mmmZ", as a time.
std::chrono::system_clock::time_point order_time(const std::string& body) {
  const std::string stamp = json::parse(body)["orders"][0]["timestamp"];
  std::tm utc{};
  EXPECT_NE(::strptime(stamp.c_str(), "%Y-%m-%dT%H:%M:%S", &utc), nullptr) << stamp;
  const int millis = std::stoi(stamp.substr(20, 3));
  return std::chrono::system_clock::from_time_t(::timegm(&utc)) + std::chrono::milliseconds(millis);
}

void expect_problem(const httplib::Result& answer, int status, const std::string& path = "") {
  ASSERT_TRUE(answer) << "no answer";
  EXPECT_EQ(answer->status, status) << answer->body;
  EXPECT_EQ(answer->get_header_value("Content-Type"), "application/problem+json");
  const json problem = json::parse(answer->body);
  EXPECT_TRUE(schema_errors(problem, "Problem").empty()) << answer->body;
  EXPECT_EQ(problem["status"], status);
  if (!path.empty()) {
    ASSERT_EQ(problem["errors"].size(), 1u) << answer->body;
    EXPECT_EQ(problem["errors"][0]["path"], path);
  }
}

class Exports : public ::testing::Test {
 protected:
  Exports() : server_(test_config(dir_.path())) {}

  // Plans synchronously; the id of the stored plan.
  std::string stored_plan(const std::string& body) {
    auto answer = server_.client().Post("/v1/plans", body, "application/json");
    if (!answer || answer->status != 200) {
      ADD_FAILURE() << (answer ? answer->body : "no answer");
      return "";
    }
    return json::parse(answer->body)["id"];
  }

  json stored_result(const std::string& id) {
    return json::parse(server_.client().Get("/v1/plans/" + id)->body)["result"];
  }

  TempDir dir_;
  TestServer server_;
};

TEST_F(Exports, EveryFormatComesWithItsMediaTypeAndFileName) {
  const std::string id = stored_plan(world_plan_body());
  ASSERT_FALSE(id.empty());
  const json result = stored_result(id);
  ASSERT_TRUE(result.contains("map_frame"));
  EXPECT_TRUE(schema_errors(result, "PlanResponse").empty()) << result.dump().substr(0, 400);
  struct Expected {
    const char* format;
    const char* content_type;
    const char* extension;
  };
  for (const Expected& expected :
       {Expected{"vda5050", "application/json", "json"}, Expected{"nav_path", "application/json", "json"},
        Expected{"geojson", "application/geo+json", "geojson"},
        Expected{"csv", "text/csv; charset=utf-8; header=present", "csv"}}) {
    auto answer = server_.client().Get("/v1/plans/" + id + "/export?format=" + expected.format);
    ASSERT_TRUE(answer);
    ASSERT_EQ(answer->status, 200) << answer->body;
    EXPECT_EQ(answer->get_header_value("Content-Type"), expected.content_type);
    EXPECT_EQ(answer->get_header_value("Content-Disposition"),
              "attachment; filename=\"" + id + "-" + expected.format + "." + expected.extension + "\"");
    // What the route serves is the renderer's output for the stored result.
    // The orders' timestamp is when the plan was done, so the renderer is given it.
    api::ExportQuery query{*api::export_format_from(expected.format), std::nullopt};
    if (query.format == api::ExportFormat::kVda5050) query.rendered_at = order_time(answer->body);
    auto rendered = api::render_export(result, query);
    ASSERT_TRUE(std::holds_alternative<api::Export>(rendered));
    EXPECT_EQ(answer->body, std::get<api::Export>(rendered).body) << expected.format;
  }
}

TEST_F(Exports, AStoredPlansOrdersAreTheSameBytesOnEveryRequest) {
  const std::string id = stored_plan(world_plan_body());
  auto first = server_.client().Get("/v1/plans/" + id + "/export?format=vda5050");
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200) << first->body;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto second = server_.client().Get("/v1/plans/" + id + "/export?format=vda5050");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->body, first->body);
  EXPECT_EQ(second->get_header_value("ETag"), first->get_header_value("ETag"));
}

TEST_F(Exports, Vda5050OrdersCarryTheManufacturerAskedFor) {
  const std::string id = stored_plan(world_plan_body());
  auto answer =
      server_.client().Get("/v1/plans/" + id + "/export?format=vda5050&manufacturer=acme%20robotics");
  ASSERT_TRUE(answer && answer->status == 200) << (answer ? answer->body : "");
  const json orders = json::parse(answer->body)["orders"];
  for (const auto& order : orders) EXPECT_EQ(order["manufacturer"], "acme robotics");
  auto bad = server_.client().Get("/v1/plans/" + id + "/export?format=vda5050&manufacturer=a%2Fb");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(json::parse(bad->body)["errors"][0]["path"], "/query/manufacturer");
  auto twice =
      server_.client().Get("/v1/plans/" + id + "/export?format=vda5050&manufacturer=a&manufacturer=b");
  ASSERT_TRUE(twice);
  EXPECT_EQ(twice->status, 400);
}

TEST_F(Exports, Vda5050OrdersCarryThePlanIdAndTheMapFrame) {
  const std::string id = stored_plan(world_plan_body());
  auto answer = server_.client().Get("/v1/plans/" + id + "/export?format=vda5050&max_nodes=2");
  ASSERT_TRUE(answer && answer->status == 200) << (answer ? answer->body : "");
  const json orders = json::parse(answer->body)["orders"];
  ASSERT_EQ(orders.size(), 2u);
  EXPECT_EQ(orders[0]["orderId"], id + ":a");
  for (const auto& order : orders) {
    for (std::size_t i = 0; i < order["nodes"].size(); ++i) {
      EXPECT_EQ(order["nodes"][i]["released"], i < 2);
      EXPECT_EQ(order["nodes"][i]["nodePosition"]["mapId"], "dock");
    }
  }
}

TEST_F(Exports, ACellsPlanExportsInTheUnitFrame) {
  const std::string id = stored_plan(small_plan_body());
  auto answer = server_.client().Get("/v1/plans/" + id + "/export?format=csv");
  ASSERT_TRUE(answer && answer->status == 200);
  // small_plan_body: 6 rows, r1 starts at [0, 0]: x = 0.5, y = 6 - 0.5.
  EXPECT_EQ(answer->body.rfind("robot,seq,x,y\nr1,0,0.5,5.5\n", 0), 0u) << answer->body;
}

TEST_F(Exports, AnUnknownPlanIs404) {
  expect_problem(server_.client().Get("/v1/plans/nosuchplan/export?format=csv"), 404);
}

// The id is percent-decoded into bytes that are not UTF-8; quoting it back
// must not turn a 404 into a 500.
TEST_F(Exports, AnIdThatIsNotUtf8Is404) {
  auto client = server_.client();
  expect_problem(client.Get("/v1/plans/%FF%FE/export?format=csv"), 404);
  expect_problem(client.Get("/v1/plans/%FF%FE"), 404);
  expect_problem(client.Delete("/v1/plans/%FF%FE"), 404);
}

TEST_F(Exports, BadQueryParametersAre400WithTheirPath) {
  const std::string id = stored_plan(small_plan_body());
  auto client = server_.client();
  const std::string base = "/v1/plans/" + id + "/export";
  expect_problem(client.Get(base), 400, "/query/format");
  expect_problem(client.Get(base + "?format=kml"), 400, "/query/format");
  expect_problem(client.Get(base + "?format=csv&format=geojson"), 400, "/query/format");
  expect_problem(client.Get(base + "?format=vda5050&max_nodes=0"), 400, "/query/max_nodes");
  expect_problem(client.Get(base + "?format=geojson&max_nodes=none"), 400, "/query/max_nodes");
  // A valid max_nodes is ignored by the formats it does not apply to.
  auto ignored = client.Get(base + "?format=geojson&max_nodes=3");
  ASSERT_TRUE(ignored);
  EXPECT_EQ(ignored->status, 200) << ignored->body;
}

TEST_F(Exports, OnlyGetIsAllowed) {
  const std::string id = stored_plan(small_plan_body());
  auto answer = server_.client().Post("/v1/plans/" + id + "/export?format=csv", "", "application/json");
  expect_problem(answer, 405);
  EXPECT_EQ(answer->get_header_value("Allow"), "GET, HEAD, OPTIONS");
}

TEST(ExportsWhileBusy, APlanThatIsNotDoneIs409) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.workers = 1;
  const HeldPlanner held;
  TestServer server(config, held.planner());
  auto client = server.client();
  // The held plan keeps the only worker, so the next one stays queued.
  auto running =
      client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_TRUE(running && running->status == 202);
  ASSERT_TRUE(held.wait_started());
  auto queued =
      client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_TRUE(queued && queued->status == 202);
  for (const auto* plan : {&running, &queued}) {
    const std::string id = json::parse((*plan)->body)["id"];
    auto answer = client.Get("/v1/plans/" + id + "/export?format=geojson");
    expect_problem(answer, 409);
    const std::string state = plan == &running ? "is running" : "is queued";
    EXPECT_NE(json::parse(answer->body)["detail"].get<std::string>().find(state), std::string::npos)
        << answer->body;
  }
}

// A held plan runs until its deadline passes, so a 1 ms budget fails it.
TEST(ExportsOfFailures, AFailedPlanIs409) {
  TempDir dir;
  const HeldPlanner held;
  TestServer server(test_config(dir.path()), held.planner());
  auto client = server.client();
  auto accepted = client.Post("/v1/plans", {{"Prefer", "respond-async"}},
                              plan_body({"...."}, {{0, 0}}, {{"timeout_ms", 1}}), "application/json");
  ASSERT_TRUE(accepted && accepted->status == 202);
  const std::string id = json::parse(accepted->body)["id"];
  ASSERT_EQ(wait_finished(client, id)["status"], "failed");
  auto answer = client.Get("/v1/plans/" + id + "/export?format=csv");
  expect_problem(answer, 409);
  EXPECT_NE(json::parse(answer->body)["detail"].get<std::string>().find("is failed"), std::string::npos);
}

TEST_F(Exports, MetricsLabelTheExportRoute) {
  const std::string id = stored_plan(small_plan_body());
  auto client = server_.client();
  ASSERT_TRUE(client.Get("/v1/plans/" + id + "/export?format=csv"));
  const std::string needle =
      "gridsweep_http_requests_total{method=\"GET\",route=\"/v1/plans/{id}/export\",status=\"200\"} 1";
  std::string text;
  // httplib counts a request just after its answer is sent.
  EXPECT_TRUE(eventually([&] {
    text = client.Get("/metrics")->body;
    return text.find(needle) != std::string::npos;
  })) << text;
}

TEST(ExportRouteLabel, NamesTheExportRouteAndNothingElse) {
  EXPECT_EQ(route_label("/v1/plans/abc/export"), "/v1/plans/{id}/export");
  EXPECT_EQ(route_label("/v1/plans/abc"), "/v1/plans/{id}");
  EXPECT_EQ(route_label("/v1/plans//export"), "/v1/{unknown}");
  EXPECT_EQ(route_label("/v1/plans/abc/export/x"), "/v1/{unknown}");
  EXPECT_EQ(route_label("/v1/plans/abc/exports"), "/v1/{unknown}");
}

TEST_F(Exports, OpenApiDocumentsTheRoute) {
  const json document = json::parse(server_.client().Get("/openapi.json")->body);
  const json& route = document["paths"]["/v1/plans/{id}/export"];
  ASSERT_TRUE(route.contains("get")) << route.dump();
  for (const char* status : {"200", "400", "404", "409"})
    EXPECT_TRUE(route["get"]["responses"].contains(status));
}

}  // namespace
}  // namespace gridsweep::server::testing
