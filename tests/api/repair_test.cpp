// Repairs of a running plan: the remainder is planned from the robots'
// current cells and covers every cell still to cover; every fault of a
// repair body is a 422 at its JSON Pointer.
#include <gtest/gtest.h>

#include <random>

#include "api/repair.hpp"
#include "api/response.hpp"
#include "core/breadth_first.hpp"
#include "core/planner.hpp"
#include "request_test_support.hpp"
#include "tests/property_count.hpp"
#include "tests/support/generated_maps.hpp"
#include "tests/support/plan_checks.hpp"

namespace gridsweep::api::testing {
namespace {

using nlohmann::json;

/// A stored plan: the request and the response gridsweep gave for it.
struct Stored {
  json request;
  json response;
};

Stored planned(const json& request) {
  const ParseResult parsed = parse_plan_request(request, {});
  const auto& plan_request = std::get<PlanRequest>(parsed);
  const Plan plan = gridsweep::plan(plan_request.problem, plan_request.options);
  return {request, plan_to_json(plan_request, plan)};
}

struct Repaired {
  RepairRequest repair;
  Plan plan;
  json response;
};

Repaired repaired(const Stored& stored, const json& body) {
  RepairResult built = build_repair(stored.request, stored.response, body, {});
  if (const auto* problem = std::get_if<ProblemDetails>(&built)) {
    ADD_FAILURE() << problem->detail << " "
                  << (problem->errors.empty() ? ""
                                              : problem->errors[0].path + " " + problem->errors[0].message);
    throw std::runtime_error("the repair was refused");
  }
  Repaired out{std::move(std::get<RepairRequest>(built)), {}, {}};
  out.plan = gridsweep::plan(out.repair.request.problem, out.repair.request.options);
  out.response = plan_to_json(out.repair.request, out.plan);
  add_repair_figures(out.repair.request.problem, stored.response, std::string("p1"), out.response);
  return out;
}

/// The only error of a refused repair, as "path: message".
std::string refusal(const Stored& stored, const json& body) {
  RepairResult built = build_repair(stored.request, stored.response, body, {});
  const auto* problem = std::get_if<ProblemDetails>(&built);
  if (problem == nullptr) return "accepted";
  if (problem->status() != 422) return "status " + std::to_string(problem->status());
  if (problem->errors.size() != 1) return std::to_string(problem->errors.size()) + " errors";
  return problem->errors[0].path + ": " + problem->errors[0].message;
}

json cells_request(const Problem& problem, bool refine) {
  const Grid& grid = problem.grid();
  std::vector<std::string> rows;
  for (int r = 0; r < grid.rows(); ++r) {
    std::string row;
    for (int c = 0; c < grid.cols(); ++c) row += grid.is_free(Cell{r, c}) ? '.' : '#';
    rows.push_back(row);
  }
  json robots = json::array();
  for (const Robot& robot : problem.robots())
    robots.push_back(robot_json(robot.id, robot.start.row, robot.start.col));
  return {{"map", {{"rows", grid.rows()}, {"cols", grid.cols()}, {"cells", rows}}},
          {"robots", robots},
          {"options", {{"unreachable", "ignore"}, {"refine", refine}}}};
}

std::vector<Cell> path_of(const json& robot) {
  std::vector<Cell> cells;
  for (const json& cell : robot.at("path")) cells.push_back({cell[0].get<int>(), cell[1].get<int>()});
  return cells;
}

/// Random progress for every robot, some failures, maybe a robot that
/// joins and a no-go zone; the cells each robot has swept are returned
/// in `swept`.
json random_repair(const Stored& stored, std::mt19937& rng, std::vector<Cell>& swept,
                   std::vector<Cell>& current) {
  json robots = json::array();
  const json& planned_robots = stored.response["robots"];
  std::vector<bool> failed(planned_robots.size(), false);
  for (std::size_t r = 0; r < planned_robots.size(); ++r) {
    const std::vector<Cell> path = path_of(planned_robots[r]);
    const int progress = 1 + static_cast<int>(rng() % path.size());
    json entry = {{"id", planned_robots[r]["id"]}, {"progress", progress}};
    failed[r] = planned_robots.size() > 1 && rng() % 4 == 0 && r != 0;
    if (failed[r]) entry["status"] = "failed";
    robots.push_back(entry);
    swept.insert(swept.end(), path.begin(), path.begin() + progress);
    if (!failed[r]) current.push_back(path[static_cast<std::size_t>(progress - 1)]);
  }
  std::shuffle(robots.begin(), robots.end(), rng);
  const int rows = stored.request["map"]["rows"];
  const int cols = stored.request["map"]["cols"];
  const auto& cells = stored.request["map"]["cells"];
  const auto free = [&](Cell c) {
    return cells[static_cast<std::size_t>(c.row)].get<std::string>()[static_cast<std::size_t>(c.col)] == '.';
  };
  const auto taken = [&](Cell c) { return std::find(current.begin(), current.end(), c) != current.end(); };
  json body = {{"robots", robots}};
  if (rng() % 2 == 0) {
    const Cell at{static_cast<int>(rng() % rows), static_cast<int>(rng() % cols)};
    if (free(at) && !taken(at)) {
      body["robots"].push_back(robot_json("joining", at.row, at.col));
      current.push_back(at);
    }
  }
  if (rng() % 2 == 0) {
    const Cell a{static_cast<int>(rng() % rows), static_cast<int>(rng() % cols)};
    const Cell b{std::min(rows - 1, a.row + static_cast<int>(rng() % 4)),
                 std::min(cols - 1, a.col + static_cast<int>(rng() % 4))};
    bool clear = true;
    for (const Cell c : current)
      clear = clear && !(c.row >= a.row && c.row <= b.row && c.col >= a.col && c.col <= b.col);
    if (clear) body["zones"] = {{{"kind", "no_go"}, {"cells", {{a.row, a.col}, {b.row, b.col}}}}};
  }
  return body;
}

TEST(Repair, RandomProgressFailuresJoinsAndZonesGiveValidPlans) {
  std::mt19937 rng(1919);
  for (int k = 0; k < testing_support::property_map_count(60); ++k) {
    const Problem problem =
        testing_support::generated_problem({.rows = 6 + k % 19,
                                            .cols = 6 + (k * 5) % 23,
                                            .obstacle_share = 0.05 * (k % 5),
                                            .robots = 1 + k % 5,
                                            .seed = 19000 + static_cast<std::uint64_t>(k)});
    const Stored stored = planned(cells_request(problem, k % 3 == 0));
    std::vector<Cell> swept;
    std::vector<Cell> current;
    const json body = random_repair(stored, rng, swept, current);
    RepairResult built = build_repair(stored.request, stored.response, body, {});
    if (const auto* problem_details = std::get_if<ProblemDetails>(&built)) {
      // Only a repair where every robot failed may be refused.
      EXPECT_EQ(problem_details->errors.at(0).path, "/robots")
          << k << " " << problem_details->errors[0].message;
      continue;
    }
    const Repaired out = repaired(stored, body);
    const Problem& remainder = out.repair.request.problem;
    const std::string where = "map " + std::to_string(k) + " " + body.dump();
    // Cells a zone cut off are left out (options.unreachable is ignore): the
    // plan is valid for the problem without them.
    std::vector<int> cut_off = remainder.unreachable_cells();
    const std::vector<int> skipped = remainder.unreachable_skipped_cells();
    cut_off.insert(cut_off.end(), skipped.begin(), skipped.end());
    const Problem reachable(remainder.grid().with_blocked(cut_off), remainder.robots(), remainder.no_cover());
    ASSERT_TRUE(testing_support::is_valid_plan(reachable, out.plan)) << where;
    // Each path starts at its robot's current cell (or the joining start).
    ASSERT_EQ(out.plan.paths.size(), current.size()) << where;
    for (std::size_t r = 0; r < current.size(); ++r)
      EXPECT_EQ(out.plan.paths[r].cells.front(), current[r]) << where;
    // No path enters an obstacle or a new no-go cell.
    std::vector<bool> no_go(static_cast<std::size_t>(remainder.grid().size()), false);
    if (body.contains("zones")) {
      const auto& corners = body["zones"][0]["cells"];
      for (int r = corners[0][0]; r <= corners[1][0]; ++r) {
        for (int c = corners[0][1]; c <= corners[1][1]; ++c)
          no_go[static_cast<std::size_t>(remainder.grid().index({r, c}))] = true;
      }
    }
    std::vector<bool> covered(no_go.size(), false);
    for (const auto& path : out.plan.paths) {
      for (const Cell cell : path.cells) {
        EXPECT_TRUE(problem.grid().is_free(cell)) << where;
        EXPECT_FALSE(no_go[static_cast<std::size_t>(remainder.grid().index(cell))]) << where;
        covered[static_cast<std::size_t>(remainder.grid().index(cell))] = true;
      }
    }
    // Every free cell not swept and not no-go is covered, unless no robot can reach it.
    std::vector<bool> was_swept(no_go.size(), false);
    for (const Cell cell : swept) was_swept[static_cast<std::size_t>(remainder.grid().index(cell))] = true;
    BreadthFirst reach(remainder.grid());
    reach.search(remainder.start_indices());
    for (int i = 0; i < remainder.grid().size(); ++i) {
      if (!problem.grid().is_free(i) || no_go[static_cast<std::size_t>(i)] ||
          was_swept[static_cast<std::size_t>(i)])
        continue;
      if (!reach.reached(i)) continue;
      EXPECT_TRUE(covered[static_cast<std::size_t>(i)])
          << where << " misses " << to_string(remainder.grid().cell(i));
    }
    EXPECT_GE(out.response["metrics"]["reassigned_cells"].get<int>(), 0);
    EXPECT_EQ(out.response["repair_of"], "p1");
  }
}

const char* const kCorridor = R"(
.....#.....
.....#.....
...........
.....#.....
)";

TEST(Repair, AFailedRobotsCorridorGoesToTheOthers) {
  // r2 alone had the right room; it fails at its start.
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0), robot_json("r2", 0, 10)}));
  const Repaired out = repaired(
      stored,
      {{"robots", {{{"id", "r1"}, {"progress", 3}}, {{"id", "r2"}, {"progress", 1}, {"status", "failed"}}}}});
  ASSERT_EQ(out.plan.paths.size(), 1U);
  EXPECT_EQ(out.response["robots"][0]["id"], "r1");
  // r1 covers all 41 free cells less the 3 it swept and r2's start.
  EXPECT_EQ(out.plan.metrics.free_cells, 41 - 3 - 1);
}

TEST(Repair, AZoneThatSplitsTheMapFollowsOptionsUnreachable) {
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0)}));
  const json body = {{"robots", {{{"id", "r1"}, {"progress", 1}}}},
                     {"zones", {{{"kind", "no_go"}, {"cells", {{2, 5}, {2, 5}}}}}}};
  EXPECT_EQ(refusal(stored, body).rfind(": 20 free cells cannot be reached", 0), 0U) << refusal(stored, body);
  json ignoring = body;
  ignoring["options"] = {{"unreachable", "ignore"}};
  const Repaired out = repaired(stored, ignoring);
  EXPECT_EQ(out.plan.metrics.unreachable_cells, 20);
  EXPECT_EQ(out.plan.metrics.free_cells, 41 - 1 - 20 - 1);
}

TEST(Repair, EveryRobotAtItsLastCellHasNothingLeft) {
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0), robot_json("r2", 0, 10)}));
  json robots = json::array();
  for (const json& robot : stored.response["robots"])
    robots.push_back({{"id", robot["id"]}, {"progress", robot["length"]}});
  const Repaired out = repaired(stored, {{"robots", robots}});
  EXPECT_EQ(out.plan.metrics.free_cells, 0);
  EXPECT_EQ(out.plan.metrics.llp, 1);
  EXPECT_EQ(out.response["metrics"]["reassigned_cells"], 0);
}

TEST(Repair, ProgressOneEverywhereIsAFreshPlan) {
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0), robot_json("r2", 0, 10)}));
  const Repaired out =
      repaired(stored, {{"robots", {{{"id", "r2"}, {"progress", 1}}, {{"id", "r1"}, {"progress", 1}}}}});
  // Only the two starts are swept; the rest is planned as before.
  EXPECT_LE(out.plan.metrics.llp, stored.response["metrics"]["llp"].get<int>());
  EXPECT_EQ(out.plan.metrics.free_cells, 41 - 2);
}

TEST(Repair, ARepairOfARepairChains) {
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0), robot_json("r2", 0, 10)}));
  const Repaired first =
      repaired(stored, {{"robots", {{{"id", "r1"}, {"progress", 5}}, {{"id", "r2"}, {"progress", 4}}}}});
  const Stored again{json::parse(first.repair.body), first.response};
  const Repaired second = repaired(
      again,
      {{"robots", {{{"id", "r1"}, {"progress", 3}}, {{"id", "r2"}, {"progress", 2}, {"status", "failed"}}}}});
  ASSERT_EQ(second.plan.paths.size(), 1U);
  EXPECT_EQ(second.plan.paths[0].cells.front(), path_of(first.response["robots"][0])[2]);
}

TEST(Repair, EachFaultIsA422AtItsPointer) {
  const Stored stored = planned(request_json(kCorridor, {robot_json("r1", 0, 0), robot_json("r2", 0, 10)}));
  const int length = stored.response["robots"][0]["length"];
  const json r2 = {{"id", "r2"}, {"progress", 2}};
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 0}}, r2}}}),
            "/robots/0/progress: must be an integer from 1 (still at its start) to " +
                std::to_string(length) + " (the length of the path of robot 'r1'), got 0");
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", length + 1}}, r2}}}).substr(0, 19),
            "/robots/0/progress:");
  EXPECT_EQ(
      refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 2}}, r2, {{"id", "r7"}, {"progress", 2}}}}}),
      "/robots/2/id: names robot 'r7', which is not in the plan ('r1' and 'r2'); a robot that joins gives "
      "its start");
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 2}}, r2, r2}}}),
            "/robots/2/id: repeats robot 'r2' of /robots/1; each robot appears once");
  EXPECT_EQ(
      refusal(stored, {{"robots", {r2}}}),
      "/robots: leaves out robot 'r1' of the plan; every robot of the plan appears once with its progress");
  EXPECT_EQ(
      refusal(stored,
              {{"robots",
                {{{"id", "r1"}, {"progress", 2}}, {{"id", "r2"}, {"progress", 2}, {"status", "gone"}}}}}),
      "/robots/1/status: must be \"active\" or \"failed\", got the string \"gone\"");
  const Cell at = path_of(stored.response["robots"][1])[1];
  EXPECT_EQ(
      refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 1}}, r2}},
                       {"zones", {{{"kind", "no_go"}, {"cells", {{at.row, at.col}, {at.row, at.col}}}}}}}),
      "/zones/0: is a no-go zone over the current cell " + to_string(at) +
          " of robot 'r2'; a robot cannot stand in a no-go zone");
  EXPECT_EQ(refusal(stored, {{"robots",
                              {{{"id", "r1"}, {"progress", 3}, {"status", "failed"}},
                               {{"id", "r2"}, {"progress", 2}, {"status", "failed"}}}}}),
            "/robots: leaves no robot to sweep the 36 cells left: every robot failed and none joins");
  // A joining robot's fault points into the repair, not into the remainder.
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 1}}, r2, robot_json("r5", 0, 5)}}}),
            "/robots/2/start: robot 'r5' starts on an obstacle at [0, 5]");
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 1}}, r2}}, {"options", {{"k1", "x"}}}})
                .substr(0, 12),
            "/options/k1:");
  EXPECT_EQ(refusal(stored, {{"robots", {{{"id", "r1"}, {"progress", 1}}, r2}}, {"zone", json::array()}})
                .substr(0, 6),
            "/zone:");
}

TEST(Repair, OnAMapInMetresRobotsJoinByPositionAndZonesArePolygons) {
  // 6x6 cells of 1 m from the origin; row 0 is the top (y from 5 to 6).
  const json request = {{"map",
                         {{"occupancy",
                           {{"width", 6},
                            {"height", 6},
                            {"resolution", 1.0},
                            {"origin", {0.0, 0.0, 0.0}},
                            {"data", std::vector<int>(36, 0)}}}}},
                        {"robots", {{{"id", "r1"}, {"position", {{"x", 0.5}, {"y", 5.5}}}}}}};
  const Stored stored = planned(request);
  const json body = {
      {"robots", {{{"id", "r1"}, {"progress", 4}}, {{"id", "r2"}, {"position", {{"x", 5.5}, {"y", 0.5}}}}}},
      {"zones", {{{"kind", "no_go"}, {"polygon", {{2.0, 2.0}, {4.0, 2.0}, {4.0, 4.0}, {2.0, 4.0}}}}}}};
  const Repaired out = repaired(stored, body);
  ASSERT_EQ(out.plan.paths.size(), 2U);
  EXPECT_EQ(out.plan.paths[1].cells.front(), (Cell{5, 5}));
  // The 2x2 no-go square (centres (2.5, 2.5) to (3.5, 3.5)) is off every path.
  for (const auto& path : out.plan.paths) {
    for (const Cell cell : path.cells)
      EXPECT_FALSE(cell.row >= 2 && cell.row <= 3 && cell.col >= 2 && cell.col <= 3);
  }
  EXPECT_EQ(out.plan.metrics.free_cells, 36 - 4 - 4);
  EXPECT_TRUE(out.response.contains("map_frame"));
}

TEST(PatternInAnswers, PathPlannerSaysLanesAndThePatternAskedForIsEchoed) {
  json request = {
      {"map",
       {{"rows", 3}, {"cols", 10}, {"cells", json::array({"..........", "..........", ".........."})}}},
      {"robots", json::array({{{"id", "a"}, {"start", {0, 0}}}})},
      {"options", {{"pattern", "lanes"}, {"turn_cost", 2}}}};
  const Stored lanes = planned(request);
  EXPECT_EQ(lanes.response["algorithm"]["path_planner"], "lanes");
  EXPECT_EQ(lanes.response["algorithm"]["pattern"], "lanes");
  EXPECT_EQ(lanes.response["robots"][0]["turns"], 4);
  request["options"]["pattern"] = "spanning_tree";
  const Stored tree = planned(request);
  EXPECT_EQ(tree.response["algorithm"]["path_planner"], "istc");
  EXPECT_EQ(tree.response["algorithm"]["pattern"], "spanning_tree");
  // The default says nothing of the pattern, as answers did before lanes.
  request["options"].erase("pattern");
  const Stored chosen = planned(request);
  EXPECT_FALSE(chosen.response["algorithm"].contains("pattern"));
  EXPECT_TRUE(chosen.response["algorithm"]["path_planner"] == "istc" ||
              chosen.response["algorithm"]["path_planner"] == "lanes");
}

TEST(PatternInAnswers, ARepairKeepsThePatternOfItsPlan) {
  json request = {
      {"map",
       {{"rows", 4},
        {"cols", 12},
        {"cells", json::array({"............", "............", "............", "............"})}}},
      {"robots", json::array({{{"id", "a"}, {"start", {0, 0}}}, {{"id", "b"}, {"start", {3, 11}}}})},
      {"options", {{"pattern", "lanes"}, {"turn_cost", 3}}}};
  const Stored stored = planned(request);
  const json body = {
      {"robots", json::array({{{"id", "a"}, {"progress", 5}}, {{"id", "b"}, {"progress", 5}}})}};
  const Repaired out = repaired(stored, body);
  EXPECT_EQ(out.response["algorithm"]["path_planner"], "lanes");
  EXPECT_TRUE(testing_support::is_valid_plan(out.repair.request.problem, out.plan));
}

}  // namespace
}  // namespace gridsweep::api::testing
