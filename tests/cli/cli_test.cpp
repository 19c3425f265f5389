// `gridsweep` run through a shell, as a user or a script runs it: exit
// statuses, what goes to stdout and what to stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/golden_files.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExamples = GRIDSWEEP_EXAMPLES_DIR;

using gridsweep::testing_support::read_text;

// A scratch directory per test, so that ctest may run them in parallel.
class Cli : public ::testing::Test {
 protected:
  struct Run {
    int status = -1;
    std::string out;
    std::string err;
  };

  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("gridsweep-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_file(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // `shell_args` is shell text: our own paths and flags, quoted by the caller.
  Run gridsweep(const std::string& shell_args) const {
    const fs::path out = dir_ / "stdout";
    const fs::path err = dir_ / "stderr";
    const std::string command = "'" + std::string(GRIDSWEEP_BINARY) + "' " + shell_args + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(out), read_text(err)};
  }

  // Appended piece by piece: "'" + ... trips GCC 12's false -Wrestrict.
  static std::string quoted(const fs::path& path) {
    std::string out = "'";
    out += path.string();
    out += '\'';
    return out;
  }

 private:
  fs::path dir_;
};

json blank_timings(json response) {
  for (const char* key : {"partition_ms", "path_ms", "refine_ms", "total_ms"}) response["metrics"][key] = 0.0;
  return response;
}

const std::string kInvalidRequest = R"({
  "map": {"rows": 2, "cols": 3, "cells": ["...", ".#."]},
  "robots": [{"id": "r1", "start": [1, 1]}]
})";

// ---- the binary ----------------------------------------------------------

TEST_F(Cli, PrintsItsVersion) {
  const Run run = gridsweep("--version");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out, "gridsweep " GRIDSWEEP_EXPECTED_VERSION "\n");
  EXPECT_EQ(run.err, "");
}

TEST_F(Cli, HelpListsTheSubcommands) {
  const Run run = gridsweep("help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("\n  plan FILE|- [--pretty]"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\n  help"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "");
}

TEST_F(Cli, HelpPlanGivesTheExitStatuses) {
  const Run run = gridsweep("help plan");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: gridsweep plan FILE|- [--pretty]"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  3  the plan missed options.timeout_ms"), std::string::npos) << run.out;
}

TEST_F(Cli, WithoutASubcommandPrintsUsageAndExits2) {
  const Run run = gridsweep("");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find("usage: gridsweep SUBCOMMAND"), std::string::npos) << run.err;
}

TEST_F(Cli, RefusesAnUnknownSubcommand) {
  const Run run = gridsweep("plna x.json");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown subcommand 'plna'"), std::string::npos) << run.err;
}

// ---- gridsweep plan: success ---------------------------------------------

TEST_F(Cli, PlansAFileAndPrintsOneLineOfJson) {
  const Run run = gridsweep("plan " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  ASSERT_FALSE(run.out.empty());
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1);
  const json golden = json::parse(read_text(kExamples / "small.response.json"));
  EXPECT_EQ(blank_timings(json::parse(run.out)), golden);
}

TEST_F(Cli, ReadsStandardInputForADash) {
  const Run from_file = gridsweep("plan " + quoted(kExamples / "small.request.json"));
  const Run from_stdin = gridsweep("plan - < " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(from_stdin.status, 0) << from_stdin.err;
  EXPECT_EQ(blank_timings(json::parse(from_stdin.out)), blank_timings(json::parse(from_file.out)));
}

TEST_F(Cli, PrettyPrintsTheSameDocument) {
  const Run compact = gridsweep("plan " + quoted(kExamples / "small.request.json"));
  const Run pretty = gridsweep("plan --pretty " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(pretty.status, 0) << pretty.err;
  EXPECT_GT(std::count(pretty.out.begin(), pretty.out.end(), '\n'), 20);
  EXPECT_NE(pretty.out.find("\n        [0, 0],\n"), std::string::npos) << pretty.out;
  EXPECT_EQ(blank_timings(json::parse(pretty.out)), blank_timings(json::parse(compact.out)));
}

// ---- gridsweep plan: refusals --------------------------------------------

TEST_F(Cli, PrintsTheProblemDocumentForAnInvalidRequestAndExits2) {
  const Run run = gridsweep("plan " + quoted(write_file("bad.json", kInvalidRequest)));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  const json problem = json::parse(run.err);
  EXPECT_EQ(problem["type"], "https://gridsweep.dev/problems/invalid-request");
  EXPECT_EQ(problem["status"], 422);
  ASSERT_EQ(problem["errors"].size(), 1u);
  EXPECT_EQ(problem["errors"][0]["path"], "/robots/0/start");
  EXPECT_EQ(problem["errors"][0]["message"], "robot 'r1' starts on an obstacle at [1, 1]");
}

TEST_F(Cli, ReportsMalformedJsonWithItsPositionAndExits2) {
  const Run run = gridsweep("plan " + quoted(write_file("broken.json", "{\"map\": {\"rows\": 3,,}")));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  const json problem = json::parse(run.err);
  EXPECT_EQ(problem["type"], "https://gridsweep.dev/problems/malformed-json");
  EXPECT_EQ(problem["status"], 400);
  EXPECT_NE(problem["detail"].get<std::string>().find("at byte 20 (line 1, column 20)"), std::string::npos)
      << problem["detail"];
}

TEST_F(Cli, PrettyPrintsProblemDocumentsToo) {
  const Run run = gridsweep("plan --pretty " + quoted(write_file("bad.json", kInvalidRequest)));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("\n  \"status\": 422,\n"), std::string::npos) << run.err;
}

TEST_F(Cli, RefusesAMissingFileAndExits2) {
  const Run run = gridsweep("plan " + quoted(fs::path("/nonexistent/request.json")));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "gridsweep plan: cannot open /nonexistent/request.json: No such file or directory\n");
}

TEST_F(Cli, RequiresAFile) {
  const Run run = gridsweep("plan");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err.rfind("gridsweep plan: FILE is required (- for standard input)\nusage:", 0), 0u)
      << run.err;
}

TEST_F(Cli, RefusesAnUnknownFlag) {
  const Run run = gridsweep("plan --prety " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("gridsweep plan: unknown option --prety\n", 0), 0u) << run.err;
}

TEST_F(Cli, RefusesTwoFiles) {
  const Run run = gridsweep("plan a.json b.json");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err.rfind("gridsweep plan: one FILE only\n", 0), 0u) << run.err;
}

// ---- gridsweep plan --format: the fleet exports ---------------------------

// The golden exports' clock, for the CLI (its own process reads it).
void fix_export_clock() {
  ::setenv("SOURCE_DATE_EPOCH", std::to_string(gridsweep::testing_support::kGoldenExportEpoch).c_str(), 1);
}

TEST_F(Cli, PrintsEachExportOfAWorldUnitPlanAsItsGoldenFile) {
  fix_export_clock();
  const fs::path request = kExamples / "warehouse-metres.request.json";
  for (const char* format : {"vda5050", "nav_path"}) {
    const Run run = gridsweep("plan --pretty --format " + std::string(format) + " " + quoted(request));
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err, "");
    EXPECT_EQ(run.out,
              read_text(kExamples / "exports" / ("warehouse-metres." + std::string(format) + ".json")))
        << format;
  }
  const Run geojson = gridsweep("plan --pretty --format geojson " + quoted(request));
  EXPECT_EQ(geojson.out, read_text(kExamples / "exports" / "warehouse-metres.geojson"));
  const Run csv = gridsweep("plan --format csv " + quoted(request));
  EXPECT_EQ(csv.out, read_text(kExamples / "exports" / "warehouse-metres.csv"));
  const Run split = gridsweep("plan --pretty --format vda5050 --max-nodes 3 " + quoted(request));
  EXPECT_EQ(split.out, read_text(kExamples / "exports" / "warehouse-metres.vda5050.max_nodes_3.json"));
}

TEST_F(Cli, PrintsACompactExportOnOneLine) {
  fix_export_clock();
  const Run run = gridsweep("plan --format vda5050 " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1);
  EXPECT_EQ(json::parse(run.out), json::parse(read_text(kExamples / "exports" / "small.vda5050.json")));
}

TEST_F(Cli, StampsVda5050OrdersWithTheClockAndTheManufacturer) {
  ::unsetenv("SOURCE_DATE_EPOCH");
  const auto before = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  const Run run =
      gridsweep("plan --format vda5050 --manufacturer acme " + quoted(kExamples / "small.request.json"));
  const auto after = std::chrono::system_clock::now();
  ASSERT_EQ(run.status, 0) << run.err;
  const json orders = json::parse(run.out)["orders"];
  for (const json& order : orders) {
    EXPECT_EQ(order["manufacturer"], "acme");
    std::tm utc{};
    const std::string stamp = order["timestamp"];
    ASSERT_EQ(stamp.size(), 24u) << stamp;  // 2026-12-22T08:30:00.000Z
    ASSERT_NE(::strptime(stamp.c_str(), "%Y-%m-%dT%H:%M:%S", &utc), nullptr) << stamp;
    EXPECT_EQ(stamp.substr(19, 1), ".");
    EXPECT_EQ(stamp.back(), 'Z');
    const auto at = std::chrono::system_clock::from_time_t(::timegm(&utc));
    EXPECT_LE(before, at) << stamp;
    EXPECT_LE(at, after) << stamp;
  }
}

TEST_F(Cli, RefusesAMalformedSourceDateEpochAndAManufacturerForOtherFormats) {
  ::setenv("SOURCE_DATE_EPOCH", "yesterday", 1);
  const Run bad_clock = gridsweep("plan --format vda5050 " + quoted(kExamples / "small.request.json"));
  ::unsetenv("SOURCE_DATE_EPOCH");  // the tests after this one, when run in one process
  EXPECT_EQ(bad_clock.status, 2);
  EXPECT_EQ(bad_clock.err.rfind("gridsweep plan: SOURCE_DATE_EPOCH must be whole seconds since 1970", 0), 0u)
      << bad_clock.err;
  const Run other =
      gridsweep("plan --format csv --manufacturer acme " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(other.status, 2);
  EXPECT_EQ(other.err.rfind("gridsweep plan: --manufacturer applies to --format vda5050 only\n", 0), 0u)
      << other.err;
  const Run slash =
      gridsweep("plan --format vda5050 --manufacturer a/b " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(slash.status, 2);
  EXPECT_EQ(slash.err.rfind("gridsweep plan: --manufacturer must not hold '/'", 0), 0u) << slash.err;
}

TEST_F(Cli, FormatJsonIsTheResponse) {
  const Run run = gridsweep("plan --format json " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(blank_timings(json::parse(run.out)), json::parse(read_text(kExamples / "small.response.json")));
}

TEST_F(Cli, RefusesAnUnknownFormat) {
  const Run run = gridsweep("plan --format kml " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("gridsweep plan: --format must be one of json, vda5050, nav_path, geojson, csv, "
                          "got 'kml'\nusage:",
                          0),
            0u)
      << run.err;
}

TEST_F(Cli, RefusesABadMaxNodes) {
  const Run zero =
      gridsweep("plan --format vda5050 --max-nodes 0 " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err.rfind("gridsweep plan: --max-nodes must be an integer in [1, 2147483647], got '0'\n", 0),
            0u)
      << zero.err;
  const Run other = gridsweep("plan --format csv --max-nodes 4 " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(other.status, 2);
  EXPECT_EQ(other.err.rfind("gridsweep plan: --max-nodes applies to --format vda5050 only\n", 0), 0u)
      << other.err;
  const Run json_format = gridsweep("plan --max-nodes 4 " + quoted(kExamples / "small.request.json"));
  EXPECT_EQ(json_format.status, 2);
  EXPECT_EQ(json_format.err.rfind("gridsweep plan: --max-nodes applies to --format vda5050 only\n", 0), 0u)
      << json_format.err;
}

TEST_F(Cli, PlansTheSameOnSeveralThreads) {
  const Run one = gridsweep("plan " + quoted(kExamples / "small.request.json"));
  const Run three = gridsweep("plan --threads 3 " + quoted(kExamples / "small.request.json"));
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(blank_timings(json::parse(three.out)), blank_timings(json::parse(one.out)));
}

TEST_F(Cli, RefusesABadThreadCount) {
  for (const std::string bad : {"0", "65", "two", "1.5", "-1"}) {
    const Run run = gridsweep("plan --threads " + bad + " " + quoted(kExamples / "small.request.json"));
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_EQ(run.out, "") << bad;
    EXPECT_EQ(
        run.err.rfind("gridsweep plan: --threads must be an integer in [1, 64], got '" + bad + "'\n", 0), 0u)
        << run.err;
  }
  const Run missing = gridsweep("plan " + quoted(kExamples / "small.request.json") + " --threads");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err.rfind("gridsweep plan: --threads needs a value\n", 0), 0u) << missing.err;
}

TEST_F(Cli, RefusesAFormatFlagWithoutAValue) {
  const Run run = gridsweep("plan " + quoted(kExamples / "small.request.json") + " --format");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err.rfind("gridsweep plan: --format needs a value\n", 0), 0u) << run.err;
}

TEST_F(Cli, HelpPlanListsTheFormats) {
  const Run run = gridsweep("help plan");
  for (const char* format : {"--format vda5050", "--format nav_path", "--format geojson", "--format csv",
                             "--max-nodes N", "--threads N"}) {
    EXPECT_NE(run.out.find(format), std::string::npos) << format;
  }
}

// A 1 ms budget on a 90000-cell map: no planner finishes that in time, so
// this checks the deadline path, not speed.
TEST_F(Cli, ReportsAMissedDeadlineAsA504AndExits3) {
  const int n = 300;
  json request = {
      {"map", {{"rows", n}, {"cols", n}, {"cells", std::vector<std::string>(n, std::string(n, '.'))}}},
      {"robots", {{{"id", "r1"}, {"start", {0, 0}}}}},
      {"options", {{"timeout_ms", 1}}}};
  const Run run = gridsweep("plan " + quoted(write_file("big.json", request.dump())));
  EXPECT_EQ(run.status, 3);
  EXPECT_EQ(run.out, "");
  const json problem = json::parse(run.err);
  EXPECT_EQ(problem["type"], "https://gridsweep.dev/problems/deadline-exceeded");
  EXPECT_EQ(problem["status"], 504);
}

// ---- gridsweep repair ------------------------------------------------------

TEST_F(Cli, RepairsTheExamplePlanAsTheGoldenFileSays) {
  const fs::path remainder = write_file("remainder.json", "");
  const Run run = gridsweep("repair " + quoted(kExamples / "zones.request.json") + " " +
                            quoted(kExamples / "zones.response.json") + " " +
                            quoted(kExamples / "zones.repair.json") + " --request-out " + quoted(remainder));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(blank_timings(json::parse(run.out)),
            blank_timings(json::parse(read_text(kExamples / "zones.repaired.json"))));
  EXPECT_EQ(json::parse(read_text(remainder)), json::parse(read_text(kExamples / "zones.remainder.json")));
  // The remainder is a plan request of its own.
  EXPECT_EQ(gridsweep("plan " + quoted(remainder)).status, 0);
}

TEST_F(Cli, ARefusedRepairIsA422OnStderrAndExits2) {
  const fs::path progress = write_file("progress.json", R"({"robots": [{"id": "r1", "progress": 0}]})");
  const Run run = gridsweep("repair " + quoted(kExamples / "zones.request.json") + " " +
                            quoted(kExamples / "zones.response.json") + " " + quoted(progress));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  const json problem = json::parse(run.err);
  EXPECT_EQ(problem["status"], 422);
  EXPECT_EQ(problem["errors"][0]["path"], "/robots/0/progress");
}

TEST_F(Cli, RepairNeedsThreeFilesAndHelpExplainsIt) {
  const Run few = gridsweep("repair " + quoted(kExamples / "zones.request.json"));
  EXPECT_EQ(few.status, 2);
  EXPECT_NE(few.err.find("usage: gridsweep repair REQUEST RESPONSE PROGRESS"), std::string::npos) << few.err;
  const Run help = gridsweep("help repair");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: gridsweep repair REQUEST RESPONSE PROGRESS"), std::string::npos)
      << help.out;
}

}  // namespace
