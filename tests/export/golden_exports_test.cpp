// Golden exports in docs/examples/exports: each is rendered from a golden
// response of docs/examples (the stored document alone, as the server
// renders it) and compared byte for byte. The responses themselves are
// checked by tests/api/golden_test.cpp.
//
// When an export changes on purpose, regenerate them with
//   GRIDSWEEP_UPDATE_GOLDEN=1 ctest --test-dir build -L api -R GoldenExport
// and review the diff before committing it.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/golden_files.hpp"

#include "api/export/export.hpp"

namespace gridsweep::api {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = GRIDSWEEP_EXAMPLES_DIR;

using testing_support::read_text;

struct GoldenExport {
  std::string example;  ///< docs/examples/NAME.response.json
  ExportFormat format;
  std::optional<int> max_nodes;
  std::string file;  ///< under docs/examples/exports
};

std::vector<GoldenExport> golden_exports() {
  std::vector<GoldenExport> all;
  // A world-unit map, and a cells map rendered in the unit frame.
  for (const std::string example : {"warehouse-metres", "small"}) {
    all.push_back({example, ExportFormat::kVda5050, std::nullopt, example + ".vda5050.json"});
    all.push_back({example, ExportFormat::kNavPath, std::nullopt, example + ".nav_path.json"});
    all.push_back({example, ExportFormat::kGeoJson, std::nullopt, example + ".geojson"});
    all.push_back({example, ExportFormat::kCsv, std::nullopt, example + ".csv"});
  }
  all.push_back({"warehouse-metres", ExportFormat::kVda5050, 3, "warehouse-metres.vda5050.max_nodes_3.json"});
  return all;
}

void PrintTo(const GoldenExport& golden, std::ostream* out) { *out << golden.file; }

class GoldenExports : public ::testing::TestWithParam<GoldenExport> {};

TEST_P(GoldenExports, MatchTheCheckedInFile) {
  const GoldenExport& golden = GetParam();
  const auto response = nlohmann::json::parse(read_text(kExamples / (golden.example + ".response.json")));
  ExportQuery query{golden.format, golden.max_nodes};
  query.rendered_at =
      std::chrono::system_clock::time_point(std::chrono::seconds(testing_support::kGoldenExportEpoch));
  auto rendered = render_export(response, query, true);
  ASSERT_TRUE(std::holds_alternative<Export>(rendered)) << to_json(std::get<ProblemDetails>(rendered)).dump();
  const std::string& text = std::get<Export>(rendered).body;
  const fs::path file = kExamples / "exports" / golden.file;
  if (testing_support::updating_golden()) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    GTEST_SKIP() << "wrote " << file;
  }
  ASSERT_TRUE(fs::exists(file)) << file << " is missing; GRIDSWEEP_UPDATE_GOLDEN=1 writes it";
  EXPECT_EQ(read_text(file), text) << "(GRIDSWEEP_UPDATE_GOLDEN=1 regenerates the golden exports)";
}

std::string test_name(const ::testing::TestParamInfo<GoldenExport>& info) {
  std::string name = info.param.file;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(DocsExamples, GoldenExports, ::testing::ValuesIn(golden_exports()), test_name);

}  // namespace
}  // namespace gridsweep::api
