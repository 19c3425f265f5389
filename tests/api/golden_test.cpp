// Golden request/response pairs in docs/examples: NAME.request.json gives
// NAME.response.json (a plan) or NAME.problem.json (a refused request).
// Timings are blanked to 0 in both, the rest must match byte for byte.
//
// When the planner's output changes on purpose, regenerate them with
//   GRIDSWEEP_UPDATE_GOLDEN=1 ctest --test-dir build -L api -R Golden
// and review the diff before committing it.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/golden_files.hpp"

#include "api/json_text.hpp"
#include "api/repair.hpp"
#include "api/request.hpp"
#include "api/response.hpp"
#include "core/planner.hpp"
#include "core/validate.hpp"

namespace gridsweep::api {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExamples = GRIDSWEEP_EXAMPLES_DIR;
constexpr std::string_view kRequestSuffix = ".request.json";

std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with(kRequestSuffix)) names.push_back(file.substr(0, file.size() - kRequestSuffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

using testing_support::read_text;

json blank_timings(json response) {
  for (const char* key : {"partition_ms", "path_ms", "refine_ms", "total_ms"}) {
    if (response.contains("metrics")) response["metrics"][key] = 0.0;
  }
  return response;
}

struct Outcome {
  std::string file;  ///< the golden file this outcome is compared with
  std::string text;  ///< pretty text, timings blanked
};

Outcome run_example(const std::string& name) {
  const ParseResult parsed =
      parse_plan_request(read_text(kExamples / (name + std::string(kRequestSuffix))), RequestLimits{});
  if (const auto* problem = std::get_if<ProblemDetails>(&parsed)) {
    return {name + ".problem.json", to_pretty_text(to_json(*problem))};
  }
  const auto& request = std::get<PlanRequest>(parsed);
  const Plan plan = gridsweep::plan(request.problem, request.options);
  // The planner covers what it can reach; ignored cells are checked as the
  // obstacles it treats them as.
  std::vector<int> cut_off = request.problem.unreachable_cells();
  const std::vector<int> skipped = request.problem.unreachable_skipped_cells();
  cut_off.insert(cut_off.end(), skipped.begin(), skipped.end());
  const Problem planned(request.problem.grid().with_blocked(cut_off), request.problem.robots(),
                        request.problem.no_cover());
  for (const Violation& violation : validate(planned, plan)) {
    ADD_FAILURE() << name << ": " << violation.rule << ": " << violation.message;
  }
  return {name + ".response.json", to_pretty_text(blank_timings(plan_to_json(request, plan)))};
}

// Names the first line that differs, so a failure reads without a diff tool.
::testing::AssertionResult same_text(const std::string& expected, const std::string& actual) {
  if (expected == actual) return ::testing::AssertionSuccess();
  std::istringstream e(expected);
  std::istringstream a(actual);
  std::string expected_line;
  std::string actual_line;
  for (int line = 1;; ++line) {
    const bool more_expected = static_cast<bool>(std::getline(e, expected_line));
    const bool more_actual = static_cast<bool>(std::getline(a, actual_line));
    if (!more_expected && !more_actual) break;
    if (expected_line != actual_line || more_expected != more_actual) {
      return ::testing::AssertionFailure()
             << "first difference at line " << line << "\n  golden: " << expected_line
             << "\n  now:    " << actual_line << "\n(GRIDSWEEP_UPDATE_GOLDEN=1 regenerates the golden files)";
    }
  }
  return ::testing::AssertionFailure() << "the texts differ in line endings";
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesTheCheckedInResponse) {
  const Outcome outcome = run_example(GetParam());
  const fs::path golden = kExamples / outcome.file;
  if (testing_support::updating_golden()) {
    std::ofstream(golden, std::ios::binary) << outcome.text;
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; GRIDSWEEP_UPDATE_GOLDEN=1 writes it";
  EXPECT_TRUE(same_text(read_text(golden), outcome.text));
}

TEST_P(Golden, GivesTheSameBytesTwice) {
  EXPECT_EQ(run_example(GetParam()).text, run_example(GetParam()).text);
}

// Test names allow no '-'.
std::string test_name(const ::testing::TestParamInfo<std::string>& param_info) {
  std::string name = param_info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(DocsExamples, Golden, ::testing::ValuesIn(example_names()), test_name);

// NAME.repair.json repairs the plan NAME.response.json of NAME.request.json;
// NAME.repaired.json is the repaired plan's response (the CLI's, without
// repair_of) and NAME.remainder.json the remainder as a plan request.
std::vector<std::string> repair_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with(".repair.json")) names.push_back(file.substr(0, file.size() - 12));
  }
  std::sort(names.begin(), names.end());
  return names;
}

class GoldenRepair : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenRepair, MatchesTheCheckedInRepairedPlan) {
  const std::string name = GetParam();
  const json request = json::parse(read_text(kExamples / (name + std::string(kRequestSuffix))));
  const json response = json::parse(read_text(kExamples / (name + ".response.json")));
  const std::string body = read_text(kExamples / (name + ".repair.json"));
  auto built = build_repair(request, response, std::string_view(body), RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<RepairRequest>(built));
  const auto& repair = std::get<RepairRequest>(built);
  const Plan plan = gridsweep::plan(repair.request.problem, repair.request.options);
  for (const Violation& violation : validate(repair.request.problem, plan)) {
    ADD_FAILURE() << name << ": " << violation.rule << ": " << violation.message;
  }
  json repaired = plan_to_json(repair.request, plan);
  add_repair_figures(repair.request.problem, response, std::nullopt, repaired);
  const std::vector<Outcome> outcomes{{name + ".repaired.json", to_pretty_text(blank_timings(repaired))},
                                      {name + ".remainder.json", to_pretty_text(json::parse(repair.body))}};
  for (const auto& [file, text] : outcomes) {
    if (testing_support::updating_golden()) {
      std::ofstream(kExamples / file, std::ios::binary) << text;
      continue;
    }
    ASSERT_TRUE(fs::exists(kExamples / file)) << file << " is missing; GRIDSWEEP_UPDATE_GOLDEN=1 writes it";
    EXPECT_TRUE(same_text(read_text(kExamples / file), text)) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(DocsExamples, GoldenRepair, ::testing::ValuesIn(repair_names()), test_name);

TEST(GoldenFiles, EveryExampleHasARequest) {
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    const std::string file = entry.path().filename().string();
    for (const std::string_view suffix : {".response.json", ".problem.json"}) {
      if (!file.ends_with(suffix)) continue;
      const std::string name = file.substr(0, file.size() - suffix.size());
      EXPECT_TRUE(fs::exists(kExamples / (name + std::string(kRequestSuffix)))) << file << " has no request";
    }
  }
}

}  // namespace
}  // namespace gridsweep::api
