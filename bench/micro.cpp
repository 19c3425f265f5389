// Micro-benchmarks of each pipeline stage on generated maps from 40x40 to
// 512x512, to show how cost grows with cells and robots. Figures are per
// call; "cells/s" is free cells over time.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "core/breadth_first.hpp"
#include "core/coverage/istc.hpp"
#include "core/metrics.hpp"
#include "core/partition/balanced_voronoi.hpp"
#include "core/partition/darp.hpp"
#include "core/partition/redistribute.hpp"
#include "core/partition/rpep.hpp"
#include "core/partition/voronoi.hpp"
#include "core/planner.hpp"
#include "core/refine/distance_table.hpp"

namespace {

using gridsweep::Grid;
using gridsweep::Partition;
using gridsweep::Problem;

/// The free cells 4-connected to `from`, in breadth-first order: every
/// prefix is a connected area.
std::vector<int> breadth_first_order(const Grid& grid, int from) {
  std::vector<bool> seen(static_cast<std::size_t>(grid.size()), false);
  std::vector<int> queue{from};
  seen[static_cast<std::size_t>(from)] = true;
  std::array<int, 4> next{};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int count = grid.free_neighbours(queue[head], next);
    for (int k = 0; k < count; ++k) {
      const auto cell = static_cast<std::size_t>(next[static_cast<std::size_t>(k)]);
      if (seen[cell]) continue;
      seen[cell] = true;
      queue.push_back(static_cast<int>(cell));
    }
  }
  return queue;
}

std::vector<bool> component_of(const Grid& grid, int from) {
  std::vector<bool> seen(static_cast<std::size_t>(grid.size()), false);
  for (int cell : breadth_first_order(grid, from)) seen[static_cast<std::size_t>(cell)] = true;
  return seen;
}

// A size x size map with about 12 % of its cells in random rectangles, the
// free cells cut off from the centre blocked, and robots spread over the
// free cells in a fixed order, so every benchmark sees the same problem.
Problem generated_problem(int size, int robot_count) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(size) * 1000 + static_cast<std::uint64_t>(robot_count));
  auto uniform = [&rng](int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng); };
  std::vector<bool> blocked(static_cast<std::size_t>(size * size), false);
  const long target = static_cast<long>(size) * size * 12 / 100;
  long count = 0;
  const int largest = std::max(2, size / 16);
  while (count < target) {
    const int top = uniform(0, size - 1);
    const int left = uniform(0, size - 1);
    const int bottom = std::min(size - 1, top + uniform(0, largest));
    const int right = std::min(size - 1, left + uniform(0, largest));
    for (int r = top; r <= bottom; ++r) {
      for (int c = left; c <= right; ++c) {
        const auto cell =
            static_cast<std::size_t>(r) * static_cast<std::size_t>(size) + static_cast<std::size_t>(c);
        count += blocked[cell] ? 0 : 1;
        blocked[cell] = true;
      }
    }
  }
  const int centre = (size / 2) * size + size / 2;
  blocked[static_cast<std::size_t>(centre)] = false;
  const std::vector<bool> reachable = component_of(Grid(size, size, blocked), centre);
  std::vector<int> free_cells;
  for (int cell = 0; cell < size * size; ++cell) {
    blocked[static_cast<std::size_t>(cell)] = !reachable[static_cast<std::size_t>(cell)];
    if (reachable[static_cast<std::size_t>(cell)]) free_cells.push_back(cell);
  }
  Grid grid(size, size, blocked);
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  std::vector<gridsweep::Robot> robots;
  for (int robot = 0; robot < robot_count; ++robot) {
    std::string id = "r";
    id += std::to_string(robot);
    robots.push_back({id, grid.cell(free_cells[static_cast<std::size_t>(robot)]), 1.0});
  }
  return Problem(std::move(grid), std::move(robots));
}

const Problem& cached_problem(int size, int robot_count) {
  static std::vector<std::pair<std::pair<int, int>, Problem>> cache;
  for (const auto& [key, problem] : cache) {
    if (key == std::make_pair(size, robot_count)) return problem;
  }
  cache.emplace_back(std::make_pair(size, robot_count), generated_problem(size, robot_count));
  return cache.back().second;
}

void label(benchmark::State& state, const Problem& problem) {
  state.counters["cells"] = problem.grid().free_count();
  state.counters["robots"] = problem.robot_count();
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(problem.grid().free_count()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

Partition balanced_rpep(const Problem& problem) {
  Partition partition = gridsweep::partition_rpep(problem, {}, {});
  gridsweep::redistribute(problem, partition, {});
  return partition;
}

// Distances from every start, hand-written as core's searches were: a
// deque and a distance per cell. The reference for bm_breadth_first.
std::vector<int> distances_by_hand(const Problem& problem) {
  const Grid& grid = problem.grid();
  std::vector<int> distance(static_cast<std::size_t>(grid.size()), -1);
  std::deque<int> queue;
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    distance[static_cast<std::size_t>(problem.start_index(robot))] = 0;
    queue.push_back(problem.start_index(robot));
  }
  std::array<int, 4> next{};
  while (!queue.empty()) {
    const int cell = queue.front();
    queue.pop_front();
    const int count = grid.free_neighbours(cell, next);
    for (int k = 0; k < count; ++k) {
      auto& to = distance[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])];
      if (to >= 0) continue;
      to = distance[static_cast<std::size_t>(cell)] + 1;
      queue.push_back(next[static_cast<std::size_t>(k)]);
    }
  }
  return distance;
}

void bm_breadth_first_by_hand(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(distances_by_hand(problem));
  label(state, problem);
}

// The same search through core/breadth_first.hpp, a new object per call as
// its callers in core make one.
void bm_breadth_first(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const std::vector<int> starts = problem.start_indices();
  for (auto _ : state) {
    gridsweep::BreadthFirst search(problem.grid());
    benchmark::DoNotOptimize(search.search(starts).size());
  }
  label(state, problem);
}

// The lower bound: two searches from the starts (reachable cells, farthest
// distance).
void bm_lower_bound(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::lower_bound(problem));
  label(state, problem);
}

void bm_voronoi_bfs(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::partition_voronoi(problem, {}));
  label(state, problem);
}

// The refinement's compact start: up to 200 rounds of the weighted split.
void bm_balanced_voronoi(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::partition_balanced_voronoi(problem, {}));
  label(state, problem);
}

void bm_rpep(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::partition_rpep(problem, {}, {}));
  label(state, problem);
}

void bm_redistribute(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Partition explored = gridsweep::partition_rpep(problem, {}, {});
  for (auto _ : state) {
    state.PauseTiming();
    Partition partition = explored;
    state.ResumeTiming();
    gridsweep::redistribute(problem, partition, {});
    benchmark::DoNotOptimize(partition);
  }
  label(state, problem);
}

void bm_istc(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Partition partition = balanced_rpep(problem);
  std::vector<gridsweep::SubArea> areas;
  areas.reserve(problem.robots().size());
  for (int robot = 0; robot < problem.robot_count(); ++robot) {
    areas.push_back({partition.cells_of(robot), problem.start_index(robot)});
  }
  for (auto _ : state) {
    for (const auto& area : areas)
      benchmark::DoNotOptimize(gridsweep::plan_istc(problem.grid(), area, {}, {}));
  }
  label(state, problem);
}

void bm_darp(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::partition_darp(problem, {}, 1, {}));
  label(state, problem);
}

void bm_pipeline(benchmark::State& state) {
  const Problem& problem = cached_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  gridsweep::PlanOptions options;
  options.refine = false;
  for (auto _ : state) benchmark::DoNotOptimize(gridsweep::plan(problem, options));
  label(state, problem);
}

const std::vector<int>& centre_order() {
  // Breadth-first from the centre of the 40x40 map, so that every prefix
  // is a connected sub-area.
  static const std::vector<int> kOrder = breadth_first_order(cached_problem(40, 4).grid(), 20 * 40 + 20);
  return kOrder;
}

gridsweep::refine_detail::LocalArea centre_area(int cells) {
  std::vector<int> area(centre_order().begin(), centre_order().begin() + cells);
  std::sort(area.begin(), area.end());
  return gridsweep::refine_detail::crop(cached_problem(40, 4).grid(), area, centre_order().front(), 0, 0);
}

std::vector<int> city_of(const gridsweep::refine_detail::LocalArea& area) {
  std::vector<int> city(static_cast<std::size_t>(area.grid.size()), -1);
  for (std::size_t k = 0; k < area.cells.size(); ++k)
    city[static_cast<std::size_t>(area.cells[k])] = static_cast<int>(k);
  return city;
}

// The distance table a polish starts with, for a sub-area of the 40x40 map
// (its first `cells` cells from the centre): measured from scratch (way 0),
// extended from the kept table of 4 cells fewer (1), or shrunk from that of
// 4 cells more (2), as the refinement's round on polished paths asks.
void bm_distance_table(benchmark::State& state) {
  using gridsweep::refine_detail::DistanceCache;
  const int cells = static_cast<int>(state.range(0));
  const int way = static_cast<int>(state.range(1));
  const gridsweep::refine_detail::LocalArea area = centre_area(cells);
  const std::vector<int> cities = city_of(area);
  DistanceCache kept;
  if (way > 0) {
    const gridsweep::refine_detail::LocalArea other = centre_area(way == 1 ? cells - 4 : cells + 4);
    gridsweep::refine_detail::distance_table(other, city_of(other), &kept);
  }
  for (auto _ : state) {
    // A copy each time, so that the table is derived anew, not found.
    DistanceCache tables = kept;
    benchmark::DoNotOptimize(
        gridsweep::refine_detail::distance_table(area, cities, way > 0 ? &tables : nullptr));
  }
  state.counters["cells"] = cells;
}

// Map size and robots grow together, as in the suite's maps; the 256x256
// rows with 4 and 64 robots show the effect of robots alone.
void scaling(benchmark::internal::Benchmark* bench) {
  bench->ArgNames({"size", "robots"})->Unit(benchmark::kMillisecond);
  for (const auto& [size, robots] :
       std::vector<std::pair<int, int>>{{40, 4}, {128, 16}, {256, 4}, {256, 32}, {256, 64}, {512, 64}}) {
    bench->Args({size, robots});
  }
}

BENCHMARK(bm_breadth_first_by_hand)->Apply(scaling);
BENCHMARK(bm_breadth_first)->Apply(scaling);
BENCHMARK(bm_lower_bound)->Apply(scaling);
BENCHMARK(bm_voronoi_bfs)->Apply(scaling);
BENCHMARK(bm_balanced_voronoi)->Apply(scaling);
BENCHMARK(bm_rpep)->Apply(scaling);
BENCHMARK(bm_redistribute)->Apply(scaling);
BENCHMARK(bm_istc)->Apply(scaling);
BENCHMARK(bm_pipeline)->Apply(scaling);
BENCHMARK(bm_distance_table)
    ->ArgNames({"cells", "way"})
    ->ArgsProduct({{250, 360}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);
// DARP's cost is iterations x cells x robots; beyond 128x128 one call runs
// for minutes, which the suite shows against its timeout instead.
BENCHMARK(bm_darp)
    ->ArgNames({"size", "robots"})
    ->Unit(benchmark::kMillisecond)
    ->Args({40, 4})
    ->Args({128, 16});

}  // namespace

BENCHMARK_MAIN();
