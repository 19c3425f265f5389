// gridsweep_bench: the quality and speed suite. For every request file and
// every partitioner it plans N times and prints llp, LB, llp/LB, tpt, turns
// per cell, the median planning time and the same process's BFS "floor",
// then the paper's Table I next to ours and the ratios issue 6 asks for.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <time.h>

#include <nlohmann/json.hpp>

#include "api/request.hpp"
#include "core/deadline.hpp"
#include "core/planner.hpp"

namespace {

using gridsweep::PartitionerKind;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: gridsweep_bench [--runs N] [--partitioners rpep,darp,voronoi] [--refine off|on|both]\n"
    "                       [--timeout-ms N] [--turn-cost X] [--seeds N] [--json FILE] [--csv FILE] PATH...\n"
    "PATH is a request file or a directory of them (*.json, in name order).\n"
    "--seeds N plans every request with options.seed 1..N (rows named map@seedK) instead of its own.\n";

struct SuiteOptions {
  int runs = 5;
  std::vector<PartitionerKind> partitioners{PartitionerKind::kRpep, PartitionerKind::kDarp,
                                            PartitionerKind::kVoronoi};
  std::vector<bool> refine{false, true};
  int timeout_ms = 120'000;
  std::optional<double> turn_cost;  ///< overrides each request's options.turn_cost
  int seeds = 0;                    ///< when above 0, seeds 1..seeds instead of each request's own
  std::string json_path;
  std::string csv_path;
  std::vector<std::filesystem::path> inputs;
};

/// One line of the table: a map planned by one partitioner, refine off or on.
struct Row {
  std::string map;
  std::string partitioner;
  bool refine = false;
  int rows = 0;
  int cols = 0;
  int free_cells = 0;
  int robots = 0;
  int lower_bound = 0;
  int llp = 0;
  int tpt = 0;
  double llp_ratio = 0.0;
  double median_ms = 0.0;      ///< wall clock
  double median_cpu_ms = 0.0;  ///< this process's CPU time, steadier on a shared machine
  double floor_ms = 0.0;
  std::string status = "ok";  ///< "ok", "timeout" or the error's text

  bool ok() const { return status == "ok"; }
  double turns_per_cell() const { return free_cells > 0 ? static_cast<double>(tpt) / free_cells : 0.0; }
  double ms_over_floor() const { return floor_ms > 0.0 ? median_ms / floor_ms : 0.0; }
};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2.0;
}

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

std::optional<PartitionerKind> partitioner_named(const std::string& name) {
  for (PartitionerKind kind : {PartitionerKind::kRpep, PartitionerKind::kDarp, PartitionerKind::kVoronoi}) {
    if (gridsweep::to_string(kind) == name) return kind;
  }
  return std::nullopt;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

int parse_positive(const std::string& flag, const std::string& value) {
  std::size_t used = 0;
  const int number = std::stoi(value, &used);
  if (used != value.size() || number < 1) throw std::invalid_argument(flag + " needs a positive integer");
  return number;
}

SuiteOptions parse_arguments(int argc, char** argv) {
  SuiteOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--runs") {
      options.runs = parse_positive(arg, value());
    } else if (arg == "--timeout-ms") {
      options.timeout_ms = parse_positive(arg, value());
    } else if (arg == "--turn-cost") {
      const std::string text = value();
      std::size_t used = 0;
      const double cost = std::stod(text, &used);
      if (used != text.size() || cost < 0.0) throw std::invalid_argument("--turn-cost needs a number >= 0");
      options.turn_cost = cost;
    } else if (arg == "--seeds") {
      options.seeds = parse_positive(arg, value());
    } else if (arg == "--json") {
      options.json_path = value();
    } else if (arg == "--csv") {
      options.csv_path = value();
    } else if (arg == "--partitioners") {
      options.partitioners.clear();
      for (const std::string& name : split(value(), ',')) {
        const auto kind = partitioner_named(name);
        if (!kind) throw std::invalid_argument("unknown partitioner '" + name + "'");
        options.partitioners.push_back(*kind);
      }
    } else if (arg == "--refine") {
      const std::string mode = value();
      if (mode == "off")
        options.refine = {false};
      else if (mode == "on")
        options.refine = {true};
      else if (mode == "both")
        options.refine = {false, true};
      else
        throw std::invalid_argument("--refine takes off, on or both");
    } else if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (!arg.empty() && arg[0] == '-') {
      throw std::invalid_argument("unknown flag " + arg);
    } else {
      options.inputs.emplace_back(arg);
    }
  }
  if (options.inputs.empty()) throw std::invalid_argument("no request file or directory given");
  return options;
}

std::vector<std::filesystem::path> request_files(const std::vector<std::filesystem::path>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const auto& input : inputs) {
    if (!std::filesystem::is_directory(input)) {
      files.push_back(input);
      continue;
    }
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::directory_iterator(input)) {
      if (entry.is_regular_file() && entry.path().extension() == ".json") found.push_back(entry.path());
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

gridsweep::api::PlanRequest load_request(const std::filesystem::path& path) {
  gridsweep::api::RequestLimits limits;
  limits.max_cells = 1 << 24;
  limits.max_robots = 1 << 16;
  auto parsed = gridsweep::api::parse_plan_request(read_file(path), limits);
  if (auto* problem = std::get_if<gridsweep::api::ProblemDetails>(&parsed)) {
    std::string text = path.string() + ": " + problem->detail;
    for (const auto& error : problem->errors) text += "; " + error.path + ": " + error.message;
    throw std::runtime_error(text);
  }
  return std::move(std::get<gridsweep::api::PlanRequest>(parsed));
}

// One BFS from all starts over the free cells: every planner must at least
// touch each cell once, so this is the time no planner can beat.
int bfs_over_free_cells(const gridsweep::Problem& problem) {
  const gridsweep::Grid& grid = problem.grid();
  std::vector<int> distance(static_cast<std::size_t>(grid.size()), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(grid.free_count()));
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    distance[static_cast<std::size_t>(problem.start_index(robot))] = 0;
    queue.push_back(problem.start_index(robot));
  }
  std::array<int, 4> next{};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head];
    const int count = grid.free_neighbours(cell, next);
    for (int k = 0; k < count; ++k) {
      const auto neighbour = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
      if (distance[neighbour] >= 0) continue;
      distance[neighbour] = distance[static_cast<std::size_t>(cell)] + 1;
      queue.push_back(static_cast<int>(neighbour));
    }
  }
  return distance[static_cast<std::size_t>(queue.back())];
}

// The floor is measured many times since one BFS takes microseconds; the
// volatile sink keeps the compiler from dropping the work.
double floor_ms(const gridsweep::Problem& problem) {
  constexpr int kFloorRuns = 31;
  volatile int sink = 0;
  std::vector<double> times;
  for (int run = 0; run < kFloorRuns; ++run) {
    const auto t0 = Clock::now();
    sink = sink + bfs_over_free_cells(problem);
    times.push_back(ms_between(t0, Clock::now()));
  }
  return median(times);
}

Row measure(const std::string& map, const gridsweep::api::PlanRequest& request, PartitionerKind partitioner,
            bool refine, std::optional<std::uint64_t> seed, const SuiteOptions& suite, double floor) {
  Row row;
  row.map = map;
  row.partitioner = std::string(gridsweep::to_string(partitioner));
  row.refine = refine;
  row.rows = request.problem.grid().rows();
  row.cols = request.problem.grid().cols();
  row.robots = request.problem.robot_count();
  row.free_cells =
      request.problem.grid().free_count() - static_cast<int>(request.problem.unreachable_cells().size());
  row.floor_ms = floor;
  gridsweep::PlanOptions options = request.options;
  options.partitioner = partitioner;
  options.refine = refine;
  if (suite.turn_cost) options.turn_cost = *suite.turn_cost;
  if (seed) options.seed = *seed;
  std::vector<double> times;
  std::vector<double> cpu_times;
  try {
    for (int run = 0; run < suite.runs; ++run) {
      const auto deadline = gridsweep::Deadline::after(std::chrono::milliseconds(suite.timeout_ms));
      const auto t0 = Clock::now();
      const double cpu0 = process_cpu_ms();
      const gridsweep::Plan plan = gridsweep::plan(request.problem, options, deadline);
      cpu_times.push_back(process_cpu_ms() - cpu0);
      times.push_back(ms_between(t0, Clock::now()));
      row.free_cells = plan.metrics.free_cells;
      row.lower_bound = plan.metrics.lower_bound;
      row.llp = plan.metrics.llp;
      row.tpt = plan.metrics.tpt;
      row.llp_ratio = plan.metrics.llp_ratio;
    }
  } catch (const gridsweep::DeadlineExceeded&) {
    row.status = "timeout";
  } catch (const std::exception& error) {
    row.status = error.what();
  }
  row.median_ms = median(times);
  row.median_cpu_ms = median(cpu_times);
  return row;
}

void print_table(const std::vector<Row>& rows) {
  std::printf("%-26s %-8s %-6s %7s %6s %6s %6s %7s %6s %6s %10s %10s %9s %9s\n", "map", "part", "refine",
              "free", "robots", "LB", "llp", "llp/LB", "tpt", "t/cell", "ms(med)", "cpu ms", "floor ms",
              "ms/floor");
  for (const Row& row : rows) {
    std::printf("%-26s %-8s %-6s %7d %6d ", row.map.c_str(), row.partitioner.c_str(),
                row.refine ? "on" : "off", row.free_cells, row.robots);
    if (!row.ok()) {
      std::printf("%s\n", row.status.c_str());
      continue;
    }
    std::printf("%6d %6d %7.3f %6d %6.3f %10.2f %10.2f %9.4f %9.0f\n", row.lower_bound, row.llp,
                row.llp_ratio, row.tpt, row.turns_per_cell(), row.median_ms, row.median_cpu_ms, row.floor_ms,
                row.ms_over_floor());
  }
}

double geometric_mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double log_sum = 0.0;
  for (double value : values) log_sum += std::log(value);
  return std::exp(log_sum / static_cast<double>(values.size()));
}

const Row* find_row(const std::vector<Row>& rows, const std::string& map, const std::string& partitioner,
                    bool refine) {
  for (const Row& row : rows) {
    if (row.map == map && row.partitioner == partitioner && row.refine == refine && row.ok()) return &row;
  }
  return nullptr;
}

// Table I of the RPEP paper: (LLP, TPT) for Areas a and b.
struct PaperFigures {
  std::string prefix;
  int rpep_llp, rpep_tpt, darp_llp, darp_tpt;
};

void print_paper_comparison(const std::vector<Row>& rows) {
  const std::vector<PaperFigures> paper{{"paper-a", 469, 212, 515, 304}, {"paper-b", 359, 176, 364, 237}};
  bool header = false;
  for (const PaperFigures& area : paper) {
    for (bool refine : {false, true}) {
      for (const std::string partitioner : {"rpep", "darp"}) {
        std::vector<double> llp;
        std::vector<double> tpt;
        std::vector<double> ratio;
        for (const Row& row : rows) {
          if (row.map.rfind(area.prefix, 0) != 0 || row.partitioner != partitioner || row.refine != refine ||
              !row.ok()) {
            continue;
          }
          llp.push_back(row.llp);
          tpt.push_back(row.tpt);
          ratio.push_back(row.llp_ratio);
        }
        if (llp.empty()) continue;
        if (!header) {
          std::printf("\nThe paper's Table I next to ours (mean over the %s-* maps):\n", "paper-a/paper-b");
          std::printf("%-8s %-8s %-6s %10s %10s %10s %10s %8s\n", "area", "part", "refine", "paper LLP",
                      "our llp", "paper TPT", "our tpt", "llp/LB");
          header = true;
        }
        const auto mean = [](const std::vector<double>& v) {
          double sum = 0.0;
          for (double x : v) sum += x;
          return sum / static_cast<double>(v.size());
        };
        const bool rpep = partitioner == std::string("rpep");
        std::printf("%-8s %-8s %-6s %10d %10.1f %10d %10.1f %8.3f\n", area.prefix.c_str(),
                    partitioner.c_str(), refine ? "on" : "off", rpep ? area.rpep_llp : area.darp_llp,
                    mean(llp), rpep ? area.rpep_tpt : area.darp_tpt, mean(tpt), mean(ratio));
      }
    }
  }
}

std::vector<std::string> map_names(const std::vector<Row>& rows) {
  std::vector<std::string> names;
  for (const Row& row : rows) {
    if (std::find(names.begin(), names.end(), row.map) == names.end()) names.push_back(row.map);
  }
  return names;
}

void print_ratio(const char* what, const std::vector<double>& values) {
  if (values.empty()) {
    std::printf("  %-46s n/a\n", what);
    return;
  }
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  std::printf("  %-46s %8.3f  (geometric mean over %zu maps; min %.3f, max %.3f)\n", what,
              geometric_mean(values), values.size(), *low, *high);
}

// Plans are deterministic per seed, so a mean over seeds is what says how a
// change does on a map rather than on one lucky or unlucky seed.
void print_quality_summary(const std::vector<Row>& rows) {
  std::printf("\nllp/LB, geometric mean over every map (and seed) planned:\n");
  for (const std::string partitioner : {"rpep", "darp", "voronoi"}) {
    for (bool refine : {false, true}) {
      std::vector<double> ratios;
      for (const Row& row : rows) {
        if (row.partitioner == partitioner && row.refine == refine && row.ok() && row.llp_ratio > 0.0)
          ratios.push_back(row.llp_ratio);
      }
      if (ratios.empty()) continue;
      const std::string label = partitioner + std::string(", refine ") + (refine ? "on" : "off");
      print_ratio(label.c_str(), ratios);
    }
  }
}

void print_ratios(const std::vector<Row>& rows) {
  const std::vector<std::string> names = map_names(rows);
  for (bool refine : {false, true}) {
    std::vector<double> llp;
    std::vector<double> time;
    std::vector<double> cpu_time;
    std::vector<double> over_floor;
    for (const std::string& name : names) {
      const Row* rpep = find_row(rows, name, "rpep", refine);
      const Row* darp = find_row(rows, name, "darp", refine);
      if (rpep != nullptr && rpep->floor_ms > 0.0) over_floor.push_back(rpep->ms_over_floor());
      if (rpep == nullptr || darp == nullptr) continue;
      llp.push_back(static_cast<double>(rpep->llp) / darp->llp);
      if (darp->median_ms > 0.0) time.push_back(rpep->median_ms / darp->median_ms);
      if (darp->median_cpu_ms > 0.0) cpu_time.push_back(rpep->median_cpu_ms / darp->median_cpu_ms);
    }
    if (llp.empty() && over_floor.empty()) continue;
    std::printf("\nRatios, refine %s:\n", refine ? "on" : "off");
    print_ratio("RPEP llp / DARP llp", llp);
    print_ratio("RPEP time / DARP time", time);
    print_ratio("RPEP cpu time / DARP cpu time", cpu_time);
    print_ratio("RPEP time / BFS floor", over_floor);
    for (const std::string partitioner : {"rpep", "darp", "voronoi"}) {
      std::vector<double> growth;
      for (const Row& big : rows) {
        if (big.partitioner != partitioner || big.refine != refine || !big.ok() || big.rows != 512 ||
            big.cols != 512) {
          continue;
        }
        for (const Row& small : rows) {
          if (small.partitioner == partitioner && small.refine == refine && small.ok() && small.rows == 256 &&
              small.cols == 256 && small.median_ms > 0.0) {
            growth.push_back(big.median_ms / small.median_ms);
          }
        }
      }
      const std::string label = partitioner + std::string(" time(512x512) / time(256x256)");
      print_ratio(label.c_str(), growth);
    }
  }
}

nlohmann::json to_json(const Row& row) {
  return {{"map", row.map},
          {"partitioner", row.partitioner},
          {"refine", row.refine},
          {"rows", row.rows},
          {"cols", row.cols},
          {"free_cells", row.free_cells},
          {"robots", row.robots},
          {"lower_bound", row.lower_bound},
          {"llp", row.llp},
          {"llp_ratio", row.llp_ratio},
          {"tpt", row.tpt},
          {"turns_per_cell", row.turns_per_cell()},
          {"median_ms", row.median_ms},
          {"median_cpu_ms", row.median_cpu_ms},
          {"floor_ms", row.floor_ms},
          {"ms_over_floor", row.ms_over_floor()},
          {"status", row.status}};
}

void write_json(const std::string& path, const std::vector<Row>& rows, int runs) {
  nlohmann::json out = {{"runs", runs}, {"rows", nlohmann::json::array()}};
  for (const Row& row : rows) out["rows"].push_back(to_json(row));
  std::ofstream(path) << out.dump(2) << "\n";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream out(path);
  out << "map,partitioner,refine,rows,cols,free_cells,robots,lower_bound,llp,llp_ratio,tpt,turns_per_cell,"
         "median_ms,median_cpu_ms,floor_ms,ms_over_floor,status\n";
  for (const Row& row : rows) {
    out << csv_field(row.map) << ',' << row.partitioner << ',' << (row.refine ? "on" : "off") << ','
        << row.rows << ',' << row.cols << ',' << row.free_cells << ',' << row.robots << ',' << row.lower_bound
        << ',' << row.llp << ',' << row.llp_ratio << ',' << row.tpt << ',' << row.turns_per_cell() << ','
        << row.median_ms << ',' << row.median_cpu_ms << ',' << row.floor_ms << ',' << row.ms_over_floor()
        << ',' << csv_field(row.status) << '\n';
  }
}

int run_suite(const SuiteOptions& suite) {
  std::vector<Row> rows;
  for (const auto& file : request_files(suite.inputs)) {
    const gridsweep::api::PlanRequest request = load_request(file);
    const double floor = floor_ms(request.problem);
    std::vector<std::optional<std::uint64_t>> seeds{std::nullopt};
    if (suite.seeds > 0) seeds.clear();
    for (int k = 1; k <= suite.seeds; ++k) seeds.emplace_back(static_cast<std::uint64_t>(k));
    for (const auto& seed : seeds) {
      const std::string map = file.stem().string() + (seed ? "@seed" + std::to_string(*seed) : "");
      for (PartitionerKind partitioner : suite.partitioners) {
        for (bool refine : suite.refine) {
          rows.push_back(measure(map, request, partitioner, refine, seed, suite, floor));
          std::fprintf(stderr, "%s %s refine=%s: %s\n", rows.back().map.c_str(),
                       rows.back().partitioner.c_str(), refine ? "on" : "off", rows.back().status.c_str());
        }
      }
    }
  }
  std::printf("runs per figure: %d (ms is the median), timeout %d ms per plan\n", suite.runs,
              suite.timeout_ms);
  // Wall times on a shared machine are only as good as its load: say what it was.
  std::ifstream load("/proc/loadavg");
  std::string one_minute;
  if (load >> one_minute) std::printf("load average (1 min) at the end: %s\n", one_minute.c_str());
  std::printf("\n");
  print_table(rows);
  print_paper_comparison(rows);
  print_quality_summary(rows);
  print_ratios(rows);
  if (!suite.json_path.empty()) write_json(suite.json_path, rows, suite.runs);
  if (!suite.csv_path.empty()) write_csv(suite.csv_path, rows);
  // A timeout is a figure (the planner is too slow for the budget); any
  // other failure is a bug and fails the run.
  const bool failed = std::any_of(rows.begin(), rows.end(),
                                  [](const Row& row) { return !row.ok() && row.status != "timeout"; });
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_suite(parse_arguments(argc, argv));
  } catch (const std::exception& error) {
    std::cerr << "gridsweep_bench: " << error.what() << "\n" << kUsage;
    return 2;
  }
}
