#include "core/lanes/decomposition.hpp"

#include <algorithm>
#include <numeric>

namespace gridsweep::lanes {

namespace {

/// A run as the decomposition builds it, in coordinates along `runs`:
/// line is the row (or column), [begin, end) the span along it.
struct Span {
  int line = 0;
  int begin = 0;
  int end = 0;
};

bool overlap(const Span& a, const Span& b) { return a.begin < b.end && b.begin < a.end; }

Cell cell_at(Axis axis, int line, int along) {
  return axis == Axis::kRows ? Cell{line, along} : Cell{along, line};
}

/// The spans of each line, in order along it.
std::vector<std::vector<Span>> spans_by_line(const Grid& grid, const std::vector<bool>& cells, Axis axis) {
  const int lines = axis == Axis::kRows ? grid.rows() : grid.cols();
  const int width = axis == Axis::kRows ? grid.cols() : grid.rows();
  std::vector<std::vector<Span>> out(static_cast<std::size_t>(lines));
  for (int line = 0; line < lines; ++line) {
    int begin = -1;
    for (int k = 0; k <= width; ++k) {
      const bool in = k < width && cells[static_cast<std::size_t>(grid.index(cell_at(axis, line, k)))];
      if (in && begin < 0) begin = k;
      if (!in && begin >= 0) {
        out[static_cast<std::size_t>(line)].push_back({line, begin, k});
        begin = -1;
      }
    }
  }
  return out;
}

/// The one span of `line` overlapping `span`; -1 when none or several do.
int only_overlapping(const std::vector<Span>& line, const Span& span) {
  int found = -1;
  for (std::size_t j = 0; j < line.size(); ++j) {
    if (!overlap(line[j], span)) continue;
    if (found >= 0) return -1;
    found = static_cast<int>(j);
  }
  return found;
}

int count_runs(const Grid& grid, const std::vector<int>& cells, Axis axis) {
  return static_cast<int>(runs_of(grid, cells, axis).size());
}

}  // namespace

std::vector<Lane> runs_of(const Grid& grid, const std::vector<int>& cells, Axis axis) {
  std::vector<Cell> sorted;
  sorted.reserve(cells.size());
  for (const int i : cells) {
    const Cell c = grid.cell(i);
    sorted.push_back(axis == Axis::kRows ? c : Cell{c.col, c.row});
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<Lane> out;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const Cell c = sorted[k];
    const bool extends = k > 0 && sorted[k - 1].row == c.row && sorted[k - 1].col + 1 == c.col;
    if (extends) {
      ++out.back().length;
    } else {
      out.push_back({axis == Axis::kRows ? c : Cell{c.col, c.row}, 1, axis});
    }
  }
  return out;
}

Decomposition decompose(const Grid& grid, const std::vector<bool>& cells, Axis runs) {
  const std::vector<std::vector<Span>> lines = spans_by_line(grid, cells, runs);
  Decomposition out;
  out.region_of.assign(static_cast<std::size_t>(grid.size()), -1);
  // region_of_span[line][j]: the region span j of that line went to.
  std::vector<std::vector<int>> region_of_span(lines.size());
  for (std::size_t line = 0; line < lines.size(); ++line) {
    region_of_span[line].assign(lines[line].size(), -1);
    for (std::size_t j = 0; j < lines[line].size(); ++j) {
      const Span& span = lines[line][j];
      int region = -1;
      if (line > 0) {
        const int above = only_overlapping(lines[line - 1], span);
        // Joined only when the span above overlaps this one alone as well.
        if (above >= 0 && only_overlapping(lines[line], lines[line - 1][static_cast<std::size_t>(above)]) ==
                              static_cast<int>(j)) {
          region = region_of_span[line - 1][static_cast<std::size_t>(above)];
        }
      }
      if (region < 0) {
        region = static_cast<int>(out.regions.size());
        out.regions.push_back({runs, {}});
      }
      region_of_span[line][j] = region;
      for (int k = span.begin; k < span.end; ++k) {
        const int i = grid.index(cell_at(runs, span.line, k));
        out.region_of[static_cast<std::size_t>(i)] = region;
        out.regions[static_cast<std::size_t>(region)].cells.push_back(i);
      }
    }
  }
  const Axis other = runs == Axis::kRows ? Axis::kColumns : Axis::kRows;
  for (Region& region : out.regions) {
    std::sort(region.cells.begin(), region.cells.end());
    if (count_runs(grid, region.cells, other) < count_runs(grid, region.cells, runs)) region.axis = other;
  }
  return out;
}

}  // namespace gridsweep::lanes
