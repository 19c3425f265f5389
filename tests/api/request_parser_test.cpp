// One test per message of the request parser: each asserts the JSON Pointer
// and the sentence a client reads.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/request.hpp"
#include "request_test_support.hpp"

namespace gridsweep::api {
namespace {

using nlohmann::json;
using testing::field_errors;
using testing::only_field_error;
using testing::request_json;
using testing::robot_json;

constexpr std::string_view kSmall = R"(
....
.#..
....)";

json small_request() { return request_json(kSmall, {robot_json("r1", 0, 0), robot_json("r2", 2, 3)}); }

json with_options(json options) {
  json request = small_request();
  request["options"] = std::move(options);
  return request;
}

// ---- accepted requests ---------------------------------------------------

TEST(RequestParser, AcceptsTheDesignExampleWithDefaults) {
  const ParseResult result = parse_plan_request(small_request(), RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<PlanRequest>(result));
  const auto& request = std::get<PlanRequest>(result);
  EXPECT_EQ(request.problem.grid().rows(), 3);
  EXPECT_EQ(request.problem.grid().cols(), 4);
  EXPECT_EQ(request.problem.grid().free_count(), 11);
  EXPECT_FALSE(request.problem.grid().is_free(Cell{1, 1}));
  ASSERT_EQ(request.problem.robot_count(), 2);
  EXPECT_EQ(request.problem.robots()[1].id, "r2");
  EXPECT_EQ(request.problem.robots()[1].start, (Cell{2, 3}));
  EXPECT_EQ(request.problem.robots()[1].speed, 1.0);
  EXPECT_EQ(request.options.partitioner, PartitionerKind::kRpep);
  EXPECT_EQ(request.options.k1, 0.5);
  EXPECT_EQ(request.options.supplemental_paths, 8);
  EXPECT_TRUE(request.options.refine);
  EXPECT_EQ(request.timeout_ms, RequestLimits{}.default_timeout_ms);
}

TEST(RequestParser, AppliesEveryOption) {
  json request =
      with_options({{"partitioner", "darp"},
                    {"k1", 0.25},
                    {"k2", 1},
                    {"supplemental_paths", 64},
                    {"seed", 18446744073709551615ULL},
                    {"timeout_ms", 1500},
                    {"unreachable", "ignore"},
                    {"refine", false},
                    {"time_limit_ms", 20},
                    {"refine_iterations", 7},
                    {"turn_cost", 0.5},
                    {"threads", 4},
                    {"darp", {{"max_iter", 50}, {"cc_variation", 0.02}, {"random_level", 0.001}}}});
  request["robots"][0]["speed"] = 2.5;
  const ParseResult result = parse_plan_request(request, RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<PlanRequest>(result));
  const auto& parsed = std::get<PlanRequest>(result);
  EXPECT_EQ(parsed.options.partitioner, PartitionerKind::kDarp);
  EXPECT_EQ(parsed.options.k1, 0.25);
  EXPECT_EQ(parsed.options.k2, 1.0);
  EXPECT_EQ(parsed.options.supplemental_paths, 64);
  EXPECT_EQ(parsed.options.seed, 18446744073709551615ULL);
  EXPECT_EQ(parsed.timeout_ms, 1500);
  EXPECT_EQ(parsed.options.unreachable, UnreachablePolicy::kIgnore);
  EXPECT_FALSE(parsed.options.refine);
  EXPECT_EQ(parsed.options.time_limit_ms, 20);
  EXPECT_EQ(parsed.options.refine_iterations, 7);
  EXPECT_EQ(parsed.options.turn_cost, 0.5);
  EXPECT_EQ(parsed.options.threads, 4);
  EXPECT_EQ(parsed.options.darp.max_iter, 50);
  EXPECT_EQ(parsed.options.darp.cc_variation, 0.02);
  EXPECT_EQ(parsed.options.darp.random_level, 0.001);
  EXPECT_EQ(parsed.problem.robots()[0].speed, 2.5);
}

TEST(RequestParser, AcceptsAsManyRobotsAsFreeCells) {
  const json request = request_json(R"(
.#
..)",
                                    {robot_json("a", 0, 0), robot_json("b", 1, 0), robot_json("c", 1, 1)});
  EXPECT_TRUE(std::holds_alternative<PlanRequest>(parse_plan_request(request, RequestLimits{})));
}

TEST(RequestParser, IgnoresUnreachableCellsWhenAsked) {
  json request = request_json(R"(
..#.
..#.)",
                              {robot_json("r1", 0, 0)});
  request["options"] = {{"unreachable", "ignore"}};
  EXPECT_TRUE(std::holds_alternative<PlanRequest>(parse_plan_request(request, RequestLimits{})));
}

// ---- the document --------------------------------------------------------

TEST(RequestParser, RefusesABodyThatIsNotAnObject) {
  EXPECT_TRUE(
      only_field_error(json::array({1, 2, 3}), "",
                       "must be a JSON object with map, robots and options, got an array of 3 items"));
}

TEST(RequestParser, SuggestsTheNearestTopLevelField) {
  json request = small_request();
  request["robts"] = request["robots"];
  EXPECT_TRUE(
      only_field_error(request, "/robts", "is not a field of a plan request; did you mean \"robots\"?"));
}

TEST(RequestParser, ListsTheFieldsWhenNoneIsClose) {
  json request = small_request();
  request["colour"] = "red";
  EXPECT_TRUE(only_field_error(request, "/colour",
                               "is not a field of a plan request, which has map, robots and options"));
}

TEST(RequestParser, EscapesUnknownKeysInThePointer) {
  json request = small_request();
  request["a/b~c"] = 1;
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, "/a~1b~0c");
}

TEST(RequestParser, DoesNotEchoALongUnknownKey) {
  json request = small_request();
  request[std::string(1000, 'x')] = 1;
  EXPECT_TRUE(only_field_error(request, "",
                               "has a field with a 1000-byte name, which is not a field of a plan request"));
}

TEST(RequestParser, RequiresAMap) {
  json request = small_request();
  request.erase("map");
  const auto errors = field_errors(request);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].path, "/map");
  EXPECT_EQ(errors[0].message, "is required: the grid to cover, as rows, cols and cells");
}

TEST(RequestParser, RequiresRobots) {
  json request = small_request();
  request.erase("robots");
  EXPECT_TRUE(only_field_error(request, "/robots",
                               "is required: the robots, each with an id and a start [row, col]"));
}

// ---- the map ---------------------------------------------------------------

TEST(MapParser, RefusesAMapThatIsNotAnObject) {
  json request = small_request();
  request["map"] = "....";
  EXPECT_TRUE(only_field_error(request, "/map",
                               "must be an object with rows, cols and cells, got the string \"....\""));
}

TEST(MapParser, RequiresCells) {
  json request = small_request();
  request["map"].erase("cells");
  EXPECT_TRUE(only_field_error(
      request, "/map/cells", "is required: one string per row, '.' for a free cell and '#' for an obstacle"));
}

TEST(MapParser, RefusesAnUnknownMapField) {
  json request = small_request();
  request["map"]["colls"] = 4;
  EXPECT_TRUE(only_field_error(request, "/map/colls", "is not a field of map; did you mean \"cols\"?"));
}

TEST(MapParser, RequiresRows) {
  json request = small_request();
  request["map"].erase("rows");
  EXPECT_TRUE(only_field_error(request, "/map/rows", "is required: the number of rows of cells"));
}

TEST(MapParser, RequiresCols) {
  json request = small_request();
  request["map"].erase("cols");
  EXPECT_TRUE(only_field_error(request, "/map/cols", "is required: the number of cells in each row"));
}

TEST(MapParser, RefusesARowCountThatIsNotAPositiveInteger) {
  json request = small_request();
  request["map"]["rows"] = 0;
  EXPECT_TRUE(only_field_error(request, "/map/rows", "must be a positive integer, got 0"));
  request["map"]["rows"] = 3.0;
  EXPECT_TRUE(only_field_error(request, "/map/rows", "must be a positive integer, got 3.0"));
}

TEST(MapParser, RefusesAMapLargerThanTheLimit) {
  json request = request_json(R"(
......
......)",
                              {robot_json("r1", 0, 0)});
  RequestLimits limits;
  limits.max_cells = 10;
  EXPECT_TRUE(only_field_error(request, "/map", "has 2x6 cells, more than the limit of 10", limits));
}

TEST(MapParser, RefusesHugeDimensionsWithoutOverflow) {
  json request = small_request();
  request["map"]["rows"] = 4'000'000'000LL;
  request["map"]["cols"] = 4'000'000'000LL;
  EXPECT_TRUE(
      only_field_error(request, "/map", "has 4000000000x4000000000 cells, more than the limit of 4194304"));
}

TEST(MapParser, RefusesCellsThatAreNotAnArray) {
  json request = small_request();
  request["map"]["cells"] = "....";
  EXPECT_TRUE(only_field_error(request, "/map/cells",
                               "must be an array of strings, one per row, got the string \"....\""));
}

TEST(MapParser, RefusesTheWrongNumberOfRows) {
  json request = small_request();
  request["map"]["rows"] = 4;
  request["robots"] = {robot_json("r1", 0, 0)};
  EXPECT_TRUE(only_field_error(request, "/map/cells", "has 3 rows, but /map/rows is 4"));
}

TEST(MapParser, RefusesARowOfTheWrongLength) {
  json request = small_request();
  request["map"]["cells"][1] = ".#...";
  EXPECT_TRUE(only_field_error(request, "/map/cells/1", "has 5 cells, but /map/cols is 4"));
}

TEST(MapParser, RefusesARowThatIsNotAString) {
  json request = small_request();
  request["map"]["cells"][2] = json::array({".", "."});
  EXPECT_TRUE(only_field_error(request, "/map/cells/2",
                               "must be a string of '.' (free) and '#' (obstacle), got an array of 2 items"));
}

TEST(MapParser, RefusesACharacterOtherThanDotAndHash) {
  json request = small_request();
  request["map"]["cells"][1] = ".#x.";
  EXPECT_TRUE(only_field_error(request, "/map/cells/1",
                               "has \"x\" at column 2; a row holds only '.' (free) and '#' (obstacle)"));
}

TEST(MapParser, QuotesAMultiByteCharacterWhole) {
  json request = small_request();
  request["map"]["cells"][0] = "..\xC3\xA9.";
  EXPECT_TRUE(
      only_field_error(request, "/map/cells/0",
                       "has \"\xC3\xA9\" at column 2; a row holds only '.' (free) and '#' (obstacle)"));
}

TEST(MapParser, ReportsEveryBadRow) {
  json request = small_request();
  request["map"]["cells"] = {"..", "x...", "...."};
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].path, "/map/cells/0");
  EXPECT_EQ(errors[1].path, "/map/cells/1");
}

// ---- robots ----------------------------------------------------------------

TEST(RobotParser, RefusesRobotsThatAreNotAnArray) {
  json request = small_request();
  request["robots"] = robot_json("r1", 0, 0);
  EXPECT_TRUE(only_field_error(request, "/robots", "must be an array of robots, got an object"));
}

TEST(RobotParser, RefusesNoRobots) {
  json request = small_request();
  request["robots"] = json::array();
  EXPECT_TRUE(only_field_error(request, "/robots", "must list at least one robot"));
}

TEST(RobotParser, RefusesMoreRobotsThanTheLimit) {
  RequestLimits limits;
  limits.max_robots = 1;
  EXPECT_TRUE(
      only_field_error(small_request(), "/robots", "lists 2 robots, more than the limit of 1", limits));
}

TEST(RobotParser, RefusesMoreRobotsThanFreeCells) {
  const json request =
      request_json(R"(
.#
#.)",
                   {robot_json("a", 0, 0), robot_json("b", 1, 1), {{"id", "c"}, {"start", {0, 0}}}});
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].path, "/robots/2/start");
  EXPECT_EQ(errors[1].path, "/robots");
  EXPECT_EQ(errors[1].message, "lists 3 robots, but the map has only 2 free cells");
}

TEST(RobotParser, RefusesARobotThatIsNotAnObject) {
  json request = small_request();
  request["robots"][1] = "r2";
  EXPECT_TRUE(
      only_field_error(request, "/robots/1", "must be an object with id and start, got the string \"r2\""));
}

TEST(RobotParser, RefusesAnUnknownRobotField) {
  json request = small_request();
  request["robots"][0]["sped"] = 2;
  EXPECT_TRUE(
      only_field_error(request, "/robots/0/sped", "is not a field of a robot; did you mean \"speed\"?"));
}

TEST(RobotParser, RequiresAnId) {
  json request = small_request();
  request["robots"][1].erase("id");
  EXPECT_TRUE(
      only_field_error(request, "/robots/1/id", "is required: a unique, non-empty name for the robot"));
}

TEST(RobotParser, RefusesAnIdThatIsNotAString) {
  json request = small_request();
  request["robots"][1]["id"] = 2;
  EXPECT_TRUE(only_field_error(request, "/robots/1/id", "must be a non-empty string, got 2"));
}

TEST(RobotParser, RefusesAnEmptyId) {
  json request = small_request();
  request["robots"][0]["id"] = "";
  EXPECT_TRUE(only_field_error(request, "/robots/0/id", "must not be empty"));
}

TEST(RobotParser, RefusesAnOverlongId) {
  json request = small_request();
  request["robots"][0]["id"] = std::string(101, 'r');
  EXPECT_TRUE(only_field_error(request, "/robots/0/id", "is 101 bytes long; an id holds at most 100"));
}

TEST(RobotParser, RefusesADuplicateId) {
  json request = small_request();
  request["robots"][1]["id"] = "r1";
  EXPECT_TRUE(
      only_field_error(request, "/robots/1/id", "id 'r1' is already used by /robots/0; ids must be unique"));
}

TEST(RobotParser, RequiresAStart) {
  json request = small_request();
  request["robots"][1].erase("start");
  EXPECT_TRUE(only_field_error(request, "/robots/1/start",
                               "is required: [row, col] of the cell the robot starts on"));
}

TEST(RobotParser, RefusesAStartThatIsNotTwoIntegers) {
  json request = small_request();
  request["robots"][1]["start"] = {2, 3, 0};
  EXPECT_TRUE(only_field_error(request, "/robots/1/start",
                               "must be [row, col], two integers, got an array of 3 items"));
  request["robots"][1]["start"] = {2, 1.5};
  EXPECT_TRUE(only_field_error(request, "/robots/1/start",
                               "must be [row, col], two integers, got an array of 2 items"));
}

TEST(RobotParser, RefusesAStartOutsideTheMap) {
  const json request = request_json(R"(
....
....)",
                                    {robot_json("r1", 0, 0), robot_json("r2", 2, 1)});
  EXPECT_TRUE(
      only_field_error(request, "/robots/1/start", "must be [row, col] inside the 2x4 map, got [2, 1]"));
}

TEST(RobotParser, RefusesANegativeStart) {
  json request = small_request();
  request["robots"][0]["start"] = {-1, 0};
  EXPECT_TRUE(
      only_field_error(request, "/robots/0/start", "must be [row, col] inside the 3x4 map, got [-1, 0]"));
}

TEST(RobotParser, RefusesANegativeStartEvenWhenTheMapIsInvalid) {
  json request = small_request();
  request["map"]["cells"][0] = "..?.";
  request["robots"][0]["start"] = {-1, 0};
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[1].path, "/robots/0/start");
  EXPECT_EQ(errors[1].message, "must be [row, col] of a cell of the map, got [-1, 0]");
}

TEST(RobotParser, RefusesAStartOnAnObstacle) {
  const json request = request_json(R"(
........
........
........
.......#)",
                                    {robot_json("r1", 0, 0), robot_json("r2", 3, 7)});
  EXPECT_TRUE(only_field_error(request, "/robots/1/start", "robot 'r2' starts on an obstacle at [3, 7]"));
}

TEST(RobotParser, NamesARobotWithoutAValidIdByItsPointer) {
  json request = small_request();
  request["robots"][1] = {{"id", ""}, {"start", {1, 1}}};
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[1].path, "/robots/1/start");
  EXPECT_EQ(errors[1].message, "the robot at /robots/1 starts on an obstacle at [1, 1]");
}

TEST(RobotParser, RefusesTwoRobotsOnOneCell) {
  json request = small_request();
  request["robots"].push_back(robot_json("r3", 0, 0));
  EXPECT_TRUE(
      only_field_error(request, "/robots/2/start",
                       "robot 'r3' starts at [0, 0], where robot 'r1' (/robots/0) starts too; starts must be "
                       "distinct"));
}

TEST(RobotParser, RefusesASpeedOutsideItsRange) {
  json request = small_request();
  request["robots"][0]["speed"] = 0;
  EXPECT_TRUE(only_field_error(request, "/robots/0/speed",
                               "must be a number from 0.001 to 1000 (cells per unit time), got 0"));
  // Positive but so small that every time the plan reports would be infinite.
  request["robots"][0]["speed"] = 5e-324;
  EXPECT_EQ(field_errors(request).size(), 1u);
  request["robots"][0]["speed"] = 1e300;
  EXPECT_EQ(field_errors(request).size(), 1u);
  request["robots"][0]["speed"] = "fast";
  EXPECT_TRUE(
      only_field_error(request, "/robots/0/speed",
                       "must be a number from 0.001 to 1000 (cells per unit time), got the string \"fast\""));
}

TEST(RobotParser, ClipsLongStringsInMessages) {
  json request = small_request();
  request["robots"][0]["speed"] = std::string(1000, 'f');
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "must be a number from 0.001 to 1000 (cells per unit time), got the string \"" +
                std::string(40, 'f') + "\"...");
}

TEST(RobotParser, QuotesInvalidUtf8FromADocumentBuiltInCode) {
  json request = small_request();
  request["robots"][0]["speed"] = "f\xFF";
  EXPECT_TRUE(only_field_error(
      request, "/robots/0/speed",
      "must be a number from 0.001 to 1000 (cells per unit time), got the string \"f\xEF\xBF\xBD\""));
}

// ---- reachability ------------------------------------------------------------

TEST(Reachability, RefusesOneUnreachableCell) {
  const json request = request_json(R"(
...#.
...##)",
                                    {robot_json("r1", 0, 0)});
  EXPECT_TRUE(
      only_field_error(request, "/map",
                       "1 free cell cannot be reached from any robot start: [0, 4]; give it a robot, block "
                       "it with '#', or set options.unreachable to \"ignore\""));
}

TEST(Reachability, ReportsTheCountAndAFewExamples) {
  const json request = request_json(R"(
..#....
..#....)",
                                    {robot_json("r1", 0, 0)});
  EXPECT_TRUE(
      only_field_error(request, "/map",
                       "8 free cells cannot be reached from any robot start, e.g. [0, 3], [0, 4], [0, 5], "
                       "[0, 6] and [1, 3]; give them a robot, block them with '#', or set "
                       "options.unreachable to \"ignore\""));
}

TEST(Reachability, IsNotGuessedWhenThePolicyIsInvalid) {
  json request = request_json(R"(
..#.
..#.)",
                              {robot_json("r1", 0, 0)});
  request["options"] = {{"unreachable", "skip"}};
  EXPECT_TRUE(only_field_error(request, "/options/unreachable",
                               "must be \"reject\" or \"ignore\", got the string \"skip\""));
}

// ---- options -------------------------------------------------------------

TEST(OptionsParser, RefusesOptionsThatAreNotAnObject) {
  EXPECT_TRUE(
      only_field_error(with_options(json::array()), "/options", "must be an object, got an empty array"));
}

TEST(OptionsParser, SuggestsTheNearestOption) {
  EXPECT_TRUE(only_field_error(with_options({{"partitoner", "rpep"}}), "/options/partitoner",
                               "is not a field of options; did you mean \"partitioner\"?"));
}

TEST(OptionsParser, ListsTheOptionsWhenNoneIsClose) {
  EXPECT_TRUE(
      only_field_error(with_options({{"algorithm", "fast"}}), "/options/algorithm",
                       "is not a field of options, which has partitioner, k1, k2, supplemental_paths, seed, "
                       "timeout_ms, unreachable, refine, time_limit_ms, refine_iterations, turn_cost, "
                       "threads, pattern and darp"));
}

TEST(OptionsParser, RefusesAnUnknownPartitioner) {
  EXPECT_TRUE(only_field_error(with_options({{"partitioner", "RPEP"}}), "/options/partitioner",
                               "must be \"rpep\", \"darp\" or \"voronoi\", got the string \"RPEP\""));
}

TEST(OptionsParser, RefusesK1OutsideZeroToOne) {
  EXPECT_TRUE(only_field_error(with_options({{"k1", 1.5}}), "/options/k1",
                               "must be a number from 0.0 to 1.0, got 1.5"));
}

TEST(OptionsParser, RefusesK2OfTheWrongType) {
  EXPECT_TRUE(only_field_error(with_options({{"k2", "0.5"}}), "/options/k2",
                               "must be a number from 0.0 to 1.0, got the string \"0.5\""));
}

TEST(OptionsParser, RefusesSupplementalPathsOutOfRange) {
  EXPECT_TRUE(only_field_error(with_options({{"supplemental_paths", 0}}), "/options/supplemental_paths",
                               "must be an integer from 1 to 64, got 0"));
  EXPECT_TRUE(only_field_error(with_options({{"supplemental_paths", 8.5}}), "/options/supplemental_paths",
                               "must be an integer from 1 to 64, got 8.5"));
}

TEST(OptionsParser, RefusesANegativeSeed) {
  EXPECT_TRUE(only_field_error(with_options({{"seed", -1}}), "/options/seed",
                               "must be a non-negative integer, got -1"));
}

TEST(OptionsParser, RefusesATimeoutAboveTheLimit) {
  EXPECT_TRUE(only_field_error(with_options({{"timeout_ms", 300001}}), "/options/timeout_ms",
                               "must be an integer from 1 to 300000 (milliseconds), got 300001"));
}

TEST(OptionsParser, TakesTheTimeoutLimitFromTheCaller) {
  RequestLimits limits;
  limits.max_timeout_ms = 1000;
  EXPECT_TRUE(only_field_error(with_options({{"timeout_ms", 1001}}), "/options/timeout_ms",
                               "must be an integer from 1 to 1000 (milliseconds), got 1001", limits));
}

TEST(OptionsParser, RefusesARefineThatIsNotABoolean) {
  EXPECT_TRUE(
      only_field_error(with_options({{"refine", 1}}), "/options/refine", "must be true or false, got 1"));
}

TEST(OptionsParser, RefusesANegativeTimeLimit) {
  EXPECT_TRUE(only_field_error(
      with_options({{"time_limit_ms", -5}}), "/options/time_limit_ms",
      "must be an integer from 0 to 300000 (milliseconds; 0 for the planner's default), got -5"));
}

TEST(OptionsParser, RefusesRefineIterationsOutOfRange) {
  EXPECT_TRUE(
      only_field_error(with_options({{"refine_iterations", 10'000'001}}), "/options/refine_iterations",
                       "must be an integer from 0 to 10000000 (0 for as many as time allows), got 10000001"));
}

TEST(OptionsParser, RefusesANegativeTurnCost) {
  EXPECT_TRUE(only_field_error(with_options({{"turn_cost", -0.5}}), "/options/turn_cost",
                               "must be a number from 0.0 to 1000.0, got -0.5"));
}

TEST(OptionsParser, ReadsThePatternAndDefaultsToAuto) {
  for (const auto& [name, pattern] : {std::pair{"auto", Pattern::kAuto}, std::pair{"lanes", Pattern::kLanes},
                                      std::pair{"spanning_tree", Pattern::kSpanningTree}}) {
    const ParseResult result = parse_plan_request(with_options({{"pattern", name}}), RequestLimits{});
    ASSERT_TRUE(std::holds_alternative<PlanRequest>(result)) << name;
    EXPECT_EQ(std::get<PlanRequest>(result).options.pattern, pattern) << name;
  }
  const ParseResult result = parse_plan_request(with_options(json::object()), RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<PlanRequest>(result));
  EXPECT_EQ(std::get<PlanRequest>(result).options.pattern, Pattern::kAuto);
}

TEST(OptionsParser, RefusesAnUnknownPattern) {
  EXPECT_TRUE(
      only_field_error(with_options({{"pattern", "zigzag"}}), "/options/pattern",
                       "must be \"auto\", \"spanning_tree\" or \"lanes\", got the string \"zigzag\""));
}

TEST(OptionsParser, ThreadsDefaultToOne) {
  const ParseResult result = parse_plan_request(with_options(json::object()), RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<PlanRequest>(result));
  EXPECT_EQ(std::get<PlanRequest>(result).options.threads, 1);
}

TEST(OptionsParser, RefusesThreadsThatAreNotACountFromOneTo64) {
  const std::string message = "must be an integer from 1 to 64 (threads the refinement may use), got ";
  EXPECT_TRUE(only_field_error(with_options({{"threads", 0}}), "/options/threads", message + "0"));
  EXPECT_TRUE(only_field_error(with_options({{"threads", -1}}), "/options/threads", message + "-1"));
  EXPECT_TRUE(only_field_error(with_options({{"threads", 1.5}}), "/options/threads", message + "1.5"));
  EXPECT_TRUE(only_field_error(with_options({{"threads", "two"}}), "/options/threads",
                               message + "the string \"two\""));
  EXPECT_TRUE(only_field_error(with_options({{"threads", 65}}), "/options/threads", message + "65"));
}

TEST(OptionsParser, RefusesDarpThatIsNotAnObject) {
  EXPECT_TRUE(only_field_error(with_options({{"darp", true}}), "/options/darp",
                               "must be an object with max_iter, cc_variation and random_level, got true"));
}

TEST(OptionsParser, RefusesAnUnknownDarpField) {
  EXPECT_TRUE(only_field_error(with_options({{"darp", {{"max_iters", 5}}}}), "/options/darp/max_iters",
                               "is not a field of options.darp; did you mean \"max_iter\"?"));
}

TEST(OptionsParser, RefusesDarpMaxIterOutOfRange) {
  EXPECT_TRUE(only_field_error(with_options({{"darp", {{"max_iter", 0}}}}), "/options/darp/max_iter",
                               "must be an integer from 1 to 1000000, got 0"));
}

TEST(OptionsParser, RefusesDarpCcVariationOutOfRange) {
  EXPECT_TRUE(only_field_error(with_options({{"darp", {{"cc_variation", 2}}}}), "/options/darp/cc_variation",
                               "must be a number from 0.0 to 1.0, got 2"));
}

TEST(OptionsParser, RefusesDarpRandomLevelOfTheWrongType) {
  EXPECT_TRUE(only_field_error(with_options({{"darp", {{"random_level", nullptr}}}}),
                               "/options/darp/random_level", "must be a number from 0.0 to 1.0, got null"));
}

// ---- many errors at once ---------------------------------------------------

TEST(RequestParser, CollectsErrorsFromEverySection) {
  json request = small_request();
  request["robots"][1]["start"] = {3, 0};
  request["options"] = {{"k1", 2}, {"seed", "one"}};
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].path, "/robots/1/start");
  EXPECT_EQ(errors[1].path, "/options/k1");
  EXPECT_EQ(errors[2].path, "/options/seed");
}

TEST(RequestParser, DoesNotJudgeStartsAgainstAnInvalidMap) {
  json request = small_request();
  request["map"]["cols"] = "four";
  const auto errors = field_errors(request);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, "/map/cols");
}

TEST(RequestParser, StopsListingAfterAHundredErrors) {
  json request = small_request();
  json robots = json::array();
  for (int i = 0; i < 150; ++i) robots.push_back({{"id", ""}, {"start", {0, 0}}});
  request["robots"] = robots;
  RequestLimits limits;
  limits.max_robots = 200;
  const ParseResult result = parse_plan_request(request, limits);
  const auto& problem = std::get<ProblemDetails>(result);
  ASSERT_EQ(problem.errors.size(), 101u);
  EXPECT_EQ(problem.errors.back().path, "");
  // 150 empty ids, 149 shared starts and "150 robots, but only 11 free cells".
  EXPECT_EQ(problem.errors.back().message, "and 200 more errors not listed");
  EXPECT_EQ(problem.detail, "The request has 300 errors, listed in errors.");
}

TEST(RequestParser, PutsASingleErrorIntoTheDetail) {
  json request = small_request();
  request["robots"][0]["id"] = "";
  const ParseResult result = parse_plan_request(request, RequestLimits{});
  const auto& problem = std::get<ProblemDetails>(result);
  EXPECT_EQ(problem.detail, "The request has 1 error: /robots/0/id must not be empty.");
  EXPECT_EQ(problem.status(), 422);
}

// ---- malformed text ----------------------------------------------------------

ProblemDetails malformed(std::string_view body, const RequestLimits& limits = {}) {
  const ParseResult result = parse_plan_request(body, limits);
  const auto* problem = std::get_if<ProblemDetails>(&result);
  if (problem == nullptr) {
    ADD_FAILURE() << "the body was accepted";
    return {};
  }
  EXPECT_EQ(problem->code, ErrorCode::kMalformedJson);
  EXPECT_EQ(problem->status(), 400);
  EXPECT_EQ(problem->errors.size(), 1u);
  return *problem;
}

TEST(JsonText, GivesTheBytePositionOfASyntaxError) {
  const ProblemDetails problem = malformed("{\"map\": {},\n \"robots\": [,]}");
  EXPECT_EQ(problem.errors[0].path, "");
  EXPECT_EQ(problem.errors[0].message,
            "syntax error while parsing value - unexpected ','; expected '[', '{', or a literal at byte 25 "
            "(line 2, column 13)");
  EXPECT_EQ(problem.detail, "The request body is not valid JSON: " + problem.errors[0].message + ".");
}

TEST(JsonText, DoesNotEchoTheTokenItFailedOn) {
  const std::string body = "{\"map\": \"" + std::string(5000, 'a');
  const ProblemDetails problem = malformed(body);
  EXPECT_EQ(
      problem.errors[0].message,
      "syntax error while parsing value - invalid string: missing closing quote at byte 5010 (line 1, column "
      "5010)");
}

TEST(JsonText, SaysWhenTheBodyIsEmpty) { EXPECT_EQ(malformed(" \n").errors[0].message, "the body is empty"); }

TEST(JsonText, RefusesANumberTooLargeToRepresent) {
  EXPECT_EQ(malformed("{\"seed\": 1e999}").errors[0].message, "it holds a number too large to represent");
}

TEST(JsonText, RefusesNestingDeeperThanTheLimitWhileParsing) {
  RequestLimits limits;
  limits.max_depth = 8;
  const std::string deep = std::string(9, '[') + std::string(9, ']');
  EXPECT_EQ(malformed(deep, limits).errors[0].message, "it nests deeper than the limit of 8 levels");
}

TEST(JsonText, RefusesHostileNestingWithoutRecursingIntoIt) {
  const std::string deep(1'000'000, '[');
  EXPECT_EQ(malformed(deep).errors[0].message, "it nests deeper than the limit of 64 levels");
}

TEST(JsonText, AcceptsNestingAtTheLimit) {
  RequestLimits limits;
  limits.max_depth = 8;
  const std::string at_limit = std::string(8, '[') + std::string(8, ']');
  const ParseResult result = parse_plan_request(at_limit, limits);
  const auto& problem = std::get<ProblemDetails>(result);
  EXPECT_EQ(problem.code, ErrorCode::kInvalidRequest);
}

TEST(JsonText, ParsesAValidBody) {
  const ParseResult result = parse_plan_request(small_request().dump(), RequestLimits{});
  EXPECT_TRUE(std::holds_alternative<PlanRequest>(result));
}

}  // namespace
}  // namespace gridsweep::api
