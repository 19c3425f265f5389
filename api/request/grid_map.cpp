#include <algorithm>

#include "api/request/map.hpp"

namespace gridsweep::api::request {

namespace {

// The length of the UTF-8 sequence a byte begins, so that a bad character
// is quoted whole.
std::size_t utf8_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  return 4;
}

// Checks one row of `cells`; true when it holds only '.' and '#' and has
// the expected length (when that is known).
bool check_row(const json& row, const std::string& path, std::optional<long long> cols, Errors& errors) {
  if (!row.is_string()) {
    errors.add(path, "must be a string of '.' (free) and '#' (obstacle), got " + describe(row));
    return false;
  }
  const auto& text = row.get_ref<const std::string&>();
  const auto bad = text.find_first_not_of(".#");
  if (bad != std::string::npos) {
    const auto length = std::min(utf8_length(static_cast<unsigned char>(text[bad])), text.size() - bad);
    // Every byte before `bad` is '.' or '#', so its byte offset is its column.
    errors.add(path, "has " + safe_dump(json(text.substr(bad, length))) + " at column " +
                         std::to_string(bad) + "; a row holds only '.' (free) and '#' (obstacle)");
    return false;
  }
  if (cols && static_cast<long long>(text.size()) != *cols) {
    errors.add(path,
               "has " + std::to_string(text.size()) + " cells, but /map/cols is " + std::to_string(*cols));
    return false;
  }
  return true;
}

}  // namespace

std::optional<Grid> parse_cells_map(const json& map, const RequestLimits& limits, Errors& errors) {
  reject_unknown_fields(map, "/map", "map", {"rows", "cols", "cells", "zones"}, errors);
  const auto rows = read_dimension(map, "/map", "rows", "the number of rows of cells", errors);
  const auto cols = read_dimension(map, "/map", "cols", "the number of cells in each row", errors);
  if (rows && cols &&
      (*rows > limits.max_cells || *cols > limits.max_cells || *rows * *cols > limits.max_cells)) {
    errors.add("/map", "has " + std::to_string(*rows) + "x" + std::to_string(*cols) +
                           " cells, more than the limit of " + std::to_string(limits.max_cells));
    return std::nullopt;
  }
  const json& cells = map.at("cells");
  if (!cells.is_array()) {
    errors.add("/map/cells", "must be an array of strings, one per row, got " + describe(cells));
    return std::nullopt;
  }
  bool ok = rows && cols;
  if (rows && static_cast<long long>(cells.size()) != *rows) {
    errors.add("/map/cells",
               "has " + std::to_string(cells.size()) + " rows, but /map/rows is " + std::to_string(*rows));
    ok = false;
  }
  for (std::size_t r = 0; r < cells.size(); ++r) {
    ok = check_row(cells[r], child("/map/cells", r), cols, errors) && ok;
  }
  if (!ok) return std::nullopt;
  std::vector<bool> blocked;
  blocked.reserve(static_cast<std::size_t>(*rows * *cols));
  for (const json& row : cells) {
    for (char ch : row.get_ref<const std::string&>()) blocked.push_back(ch == '#');
  }
  return Grid(static_cast<int>(*rows), static_cast<int>(*cols), std::move(blocked));
}

}  // namespace gridsweep::api::request
