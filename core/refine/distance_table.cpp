#include "core/refine/distance_table.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <utility>

namespace gridsweep::refine_detail {

namespace {

/// A table is derived from a kept one when the sub-area gained or lost at
/// most this many cells: each gained costs a search and a pass over the
/// table, each lost the searches of the rows it lengthens.
constexpr std::size_t kMostCellsChanged = 8;

/// Each city's four neighbours by city (n marks a missing one, after the
/// others), built once so that the searches touch no grid.
std::vector<int> city_adjacency(const LocalArea& area, const std::vector<int>& city_of) {
  const int n = static_cast<int>(area.cells.size());
  std::vector<int> adjacency(static_cast<std::size_t>(n) * 4, n);
  std::array<int, 4> next{};
  for (int c = 0; c < n; ++c) {
    const int count = area.grid.free_neighbours(area.cells[static_cast<std::size_t>(c)], next);
    for (int k = 0; k < count; ++k)
      adjacency[static_cast<std::size_t>(c) * 4 + static_cast<std::size_t>(k)] =
          city_of[static_cast<std::size_t>(next[static_cast<std::size_t>(k)])];
  }
  return adjacency;
}

/// The area's cells as the cache knows them: row * 2^32 + column, in the
/// order of the cities (ascending, as local indices are).
std::vector<std::int64_t> table_key(const LocalArea& area) {
  std::vector<std::int64_t> key;
  key.reserve(area.cells.size());
  for (int c : area.cells) {
    const Cell g = area.to_global(area.grid.cell(c));
    key.push_back(static_cast<std::int64_t>(g.row) * (std::int64_t{1} << 32) + g.col);
  }
  return key;
}

/// Distances from cities first..first+count-1, level by level: a bit set
/// in frontier[c] is a source whose search reached c in the last level.
void measure_from(const std::vector<int>& adjacency, int first, int count, std::vector<std::uint16_t>& dist) {
  const std::size_t n = adjacency.size() / 4;
  std::vector<std::uint64_t> seen(n, 0);
  // One word more, for the missing neighbour: it stays empty.
  std::vector<std::uint64_t> frontier(n + 1, 0);
  std::vector<std::uint64_t> reached(n + 1, 0);
  for (int b = 0; b < count; ++b) {
    const std::size_t c = static_cast<std::size_t>(first) + static_cast<std::size_t>(b);
    seen[c] = frontier[c] = std::uint64_t{1} << static_cast<unsigned>(b);
    dist[c * n + c] = 0;
  }
  const std::uint64_t every_source =
      count == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << static_cast<unsigned>(count)) - 1;
  for (int level = 1;; ++level) {
    bool grew = false;
    for (std::size_t c = 0; c < n; ++c) {
      // Past the first levels most cities have been reached by every
      // source: one load instead of four.
      if (seen[c] == every_source) {
        reached[c] = 0;
        continue;
      }
      const int* around = &adjacency[c * 4];
      const std::uint64_t fresh =
          (frontier[static_cast<std::size_t>(around[0])] | frontier[static_cast<std::size_t>(around[1])] |
           frontier[static_cast<std::size_t>(around[2])] | frontier[static_cast<std::size_t>(around[3])]) &
          ~seen[c];
      reached[c] = fresh;
      if (fresh == 0) continue;
      grew = true;
      seen[c] |= fresh;
      // The table is symmetric: row c, column of each source.
      std::uint16_t* row = &dist[c * n + static_cast<std::size_t>(first)];
      for (std::uint64_t bits = fresh; bits != 0; bits &= bits - 1)
        row[std::countr_zero(bits)] = static_cast<std::uint16_t>(level);
    }
    if (!grew) return;
    frontier.swap(reached);
  }
}

/// Each city's kNearCities first cities reached by a breadth-first search
/// from it, in the order the search reaches them.
std::vector<int> list_nearest(const std::vector<int>& adjacency) {
  const int n = static_cast<int>(adjacency.size() / 4);
  std::vector<int> near(static_cast<std::size_t>(n) * kNearCities, -1);
  std::vector<int> stamp(static_cast<std::size_t>(n), -1);
  std::array<int, kNearCities + 1> queue{};
  for (int source = 0; source < n; ++source) {
    int* listed = &near[static_cast<std::size_t>(source) * kNearCities];
    std::size_t tail = 0;
    queue[tail++] = source;
    stamp[static_cast<std::size_t>(source)] = source;
    for (std::size_t h = 0; h < tail && tail < queue.size(); ++h) {
      const int* around = &adjacency[static_cast<std::size_t>(queue[h]) * 4];
      for (int k = 0; k < 4 && around[k] < n && tail < queue.size(); ++k) {
        const auto j = static_cast<std::size_t>(around[k]);
        if (stamp[j] == source) continue;
        stamp[j] = source;
        listed[tail - 1] = around[k];
        queue[tail++] = around[k];
      }
    }
  }
  return near;
}

/// One breadth-first search: the row of `source`, preset to kUnreachable.
/// False when it does not reach every city.
bool search_from(const std::vector<int>& adjacency, int source, std::uint16_t* row, std::vector<int>& queue) {
  const int n = static_cast<int>(adjacency.size() / 4);
  queue.assign(1, source);
  row[source] = 0;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int c = queue[h];
    const int* around = &adjacency[static_cast<std::size_t>(c) * 4];
    for (int k = 0; k < 4 && around[k] < n; ++k) {
      if (row[around[k]] != kUnreachable) continue;
      row[around[k]] = static_cast<std::uint16_t>(row[c] + 1);
      queue.push_back(around[k]);
    }
  }
  return static_cast<int>(queue.size()) == n;
}

/// A stretch of a table row copied into another table's row: `length`
/// cities from `from` on there go to `to` on here.
struct Run {
  std::size_t from;
  std::size_t to;
  std::size_t length;
};

/// The runs of consecutive cities of `at` (city there -> city here,
/// ascending), so that rows are copied a stretch at a time.
std::vector<Run> runs_of(const std::vector<std::size_t>& at) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (runs.empty() || runs.back().to + runs.back().length != at[k]) runs.push_back({k, at[k], 0});
    ++runs.back().length;
  }
  return runs;
}

void copy_runs(const std::vector<Run>& runs, const std::uint16_t* from, std::uint16_t* to) {
  for (const Run& run : runs) std::copy_n(from + run.from, run.length, to + run.to);
}

/// The distances of `key`'s area from those of `base`, a connected area
/// of fewer of its cells: a shortest path that uses a new cell m is as
/// long as a path to m and one from m, so searches from the new cells and
/// one pass over the table per new cell give exactly the table a search
/// from every city does. False, dist untouched, when the area is not
/// connected.
bool extend_table(const DistanceTable& base, const std::vector<std::int64_t>& key,
                  const std::vector<int>& adjacency, std::vector<std::uint16_t>& dist) {
  const std::size_t n = key.size();
  const std::size_t n0 = base.cells.size();
  std::vector<std::size_t> old_at(n0);  // city of base -> city here
  std::vector<int> fresh;               // cities base lacks
  for (std::size_t i = 0, j = 0; j < n; ++j) {
    if (i < n0 && base.cells[i] == key[j]) {
      old_at[i++] = j;
    } else {
      fresh.push_back(static_cast<int>(j));
    }
  }
  std::vector<std::uint16_t> out(n * n, kUnreachable);
  std::vector<int> queue;
  for (int m : fresh) {
    if (!search_from(adjacency, m, &out[static_cast<std::size_t>(m) * n], queue)) return false;
  }
  // Columns only once every search is done: a search reads its own row as
  // its marks of the cities it has reached.
  for (int m : fresh) {
    for (std::size_t x = 0; x < n; ++x)
      out[x * n + static_cast<std::size_t>(m)] = out[static_cast<std::size_t>(m) * n + x];
  }
  const std::vector<Run> runs = runs_of(old_at);
  for (std::size_t i = 0; i < n0; ++i) copy_runs(runs, &base.dist[i * n0], &out[old_at[i] * n]);
  for (int m : fresh) {
    const std::uint16_t* via = &out[static_cast<std::size_t>(m) * n];
    for (std::size_t i = 0; i < n0; ++i) {
      std::uint16_t* row = &out[old_at[i] * n];
      const std::uint16_t to_m = row[static_cast<std::size_t>(m)];
      // Sums stay far below 2^16 (a table holds at most kMaxPolishCells
      // cities), and the plain form lets the compiler vectorise the loop.
      for (std::size_t v = 0; v < n; ++v) {
        const auto through = static_cast<std::uint16_t>(to_m + via[v]);
        row[v] = through < row[v] ? through : row[v];
      }
    }
  }
  dist = std::move(out);
  return true;
}

/// The distances of `key`'s area from those of `base`, a connected area
/// of more cells. Removing cells can only lengthen paths, and a distance
/// from u lengthens only if some city next to a removed one loses every
/// predecessor on u's shortest paths (those of the others keep theirs):
/// the rows of the sources where that happens are searched again, the
/// others copied. False, dist untouched, when the area is not connected.
bool shrink_table(const DistanceTable& base, const std::vector<std::int64_t>& key,
                  const std::vector<int>& adjacency, std::vector<std::uint16_t>& dist) {
  const std::size_t n = key.size();
  const std::size_t n0 = base.cells.size();
  std::vector<std::size_t> old_of(n);  // city here -> city of base
  std::vector<int> new_of(n0, -1);     // city of base -> city here, -1 when gone
  std::vector<std::size_t> gone;
  for (std::size_t i = 0, j = 0; i < n0; ++i) {
    if (j < n && base.cells[i] == key[j]) {
      old_of[j] = i;
      new_of[i] = static_cast<int>(j++);
    } else {
      gone.push_back(i);
    }
  }
  // The cities next to each gone one (distance 1 in base), by city here.
  std::vector<std::pair<std::size_t, int>> next_to_gone;  // (gone city of base, city here)
  for (std::size_t m : gone) {
    for (std::size_t x = 0; x < n0; ++x) {
      if (base.dist[m * n0 + x] == 1 && new_of[x] >= 0) next_to_gone.emplace_back(m, new_of[x]);
    }
  }
  std::vector<std::uint16_t> out(n * n, kUnreachable);
  std::vector<int> queue;
  // Rows are copied from base's: the runs of old_of, read the other way.
  std::vector<Run> runs = runs_of(old_of);
  for (Run& run : runs) std::swap(run.from, run.to);
  for (std::size_t u = 0; u < n; ++u) {
    const std::uint16_t* from = &base.dist[old_of[u] * n0];
    std::uint16_t* row = &out[u * n];
    bool lengthens = false;
    for (const auto& [m, w] : next_to_gone) {
      const int dw = from[old_of[static_cast<std::size_t>(w)]];
      if (dw != from[m] + 1) continue;
      bool kept = false;
      const int* around = &adjacency[static_cast<std::size_t>(w) * 4];
      for (int k = 0; k < 4 && around[k] < static_cast<int>(n) && !kept; ++k)
        kept = from[old_of[static_cast<std::size_t>(around[k])]] == dw - 1;
      if (!kept) {
        lengthens = true;
        break;
      }
    }
    if (!lengthens) {
      copy_runs(runs, from, row);
    } else if (!search_from(adjacency, static_cast<int>(u), row, queue)) {
      return false;
    }
  }
  dist = std::move(out);
  return true;
}

}  // namespace

std::shared_ptr<const DistanceTable> distance_table(const LocalArea& area, const std::vector<int>& city_of,
                                                    DistanceCache* tables) {
  std::vector<std::int64_t> key = table_key(area);
  if (tables != nullptr) {
    if (std::shared_ptr<const DistanceTable> kept = tables->find(key)) return kept;
  }
  const std::vector<int> adjacency = city_adjacency(area, city_of);
  auto table = std::make_shared<DistanceTable>();
  const std::shared_ptr<const DistanceTable> base =
      tables != nullptr ? tables->subset_of(key, kMostCellsChanged) : nullptr;
  bool derived = base != nullptr && extend_table(*base, key, adjacency, table->dist);
  if (!derived && tables != nullptr) {
    const std::shared_ptr<const DistanceTable> larger = tables->superset_of(key, kMostCellsChanged);
    derived = larger != nullptr && shrink_table(*larger, key, adjacency, table->dist);
  }
  if (!derived) {
    const int n = static_cast<int>(area.cells.size());
    table->dist.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), kUnreachable);
    for (int first = 0; first < n; first += 64)
      measure_from(adjacency, first, std::min(64, n - first), table->dist);
  }
  table->near = list_nearest(adjacency);
  table->cells = std::move(key);
  if (tables != nullptr && table->connected()) tables->keep(table, derived);
  return table;
}

std::shared_ptr<const DistanceTable> DistanceCache::find(const std::vector<std::int64_t>& cells) {
  for (auto it = tables_.begin(); it != tables_.end(); ++it) {
    if ((*it)->cells != cells) continue;
    std::shared_ptr<const DistanceTable> hit = *it;
    ++counts_.found;
    // The most recently asked for are kept longest.
    tables_.erase(it);
    tables_.push_back(hit);
    return hit;
  }
  return nullptr;
}

std::shared_ptr<const DistanceTable> DistanceCache::subset_of(const std::vector<std::int64_t>& cells,
                                                              std::size_t most_missing) const {
  std::shared_ptr<const DistanceTable> best;
  for (const auto& table : tables_) {
    const std::size_t size = table->cells.size();
    if (size >= cells.size() || size + most_missing < cells.size()) continue;
    if (best != nullptr && size <= best->cells.size()) continue;
    if (std::includes(cells.begin(), cells.end(), table->cells.begin(), table->cells.end())) best = table;
  }
  return best;
}

std::shared_ptr<const DistanceTable> DistanceCache::superset_of(const std::vector<std::int64_t>& cells,
                                                                std::size_t most_extra) const {
  std::shared_ptr<const DistanceTable> best;
  for (const auto& table : tables_) {
    const std::size_t size = table->cells.size();
    if (size <= cells.size() || size > cells.size() + most_extra) continue;
    if (best != nullptr && size >= best->cells.size()) continue;
    if (std::includes(table->cells.begin(), table->cells.end(), cells.begin(), cells.end())) best = table;
  }
  return best;
}

void DistanceCache::keep(std::shared_ptr<const DistanceTable> table, bool derived) {
  ++(derived ? counts_.derived : counts_.measured);
  bytes_ += table->dist.size() * sizeof(std::uint16_t);
  tables_.push_back(std::move(table));
  while (tables_.size() > 1 && (bytes_ > max_bytes_ || tables_.size() > kMostTables)) {
    bytes_ -= tables_.front()->dist.size() * sizeof(std::uint16_t);
    tables_.pop_front();
  }
}

}  // namespace gridsweep::refine_detail
