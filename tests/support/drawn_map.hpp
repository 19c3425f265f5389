#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/problem.hpp"

namespace gridsweep::testing_support {

/// The one way tests draw a map, as a raw string literal so that a reader
/// sees the case:
///   '.'   a free cell;
///   '#'   an obstacle;
///   '0'-'9', then 'A'-'Z'   a free cell where a robot starts. The marker's
///         place in "0-9A-Z" is the robot's index (its place in the request)
///         and its id is "r" and that index ("r0", ..., "r10" for 'A'), as
///         for the generated maps. A drawing of n robots uses the first n
///         markers, each once, so that the drawing alone gives the order.
/// Blank lines are skipped, so the drawing may open and close on a newline.
/// Throws std::invalid_argument on any other character, rows of unequal
/// length, a marker drawn twice or one left out before a later one.
Problem drawn_problem(const std::string& drawing);

/// The rows of a drawing with its blank lines skipped, as drawn_problem
/// reads them; for tests that draw something else than a problem (a raster,
/// an occupancy grid) in a raw string literal.
std::vector<std::string> drawing_rows(std::string_view drawing);

}  // namespace gridsweep::testing_support
