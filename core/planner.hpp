#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/deadline.hpp"
#include "core/options.hpp"
#include "core/plan.hpp"
#include "core/problem.hpp"

namespace gridsweep {

/// Thrown when the planner's own validation rejects its result: a bug, never
/// a client's fault.
class InvalidPlan : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Thrown when free cells cannot be reached from any robot start and
/// options.unreachable is kReject: the request's fault. Its message names
/// the cells only, so a caller may show it to the client.
class UnreachableCells : public std::invalid_argument {
 public:
  UnreachableCells(std::size_t count, Cell first)
      : std::invalid_argument(std::to_string(count) + " free cells, the first at " + to_string(first) +
                              ", cannot be reached from any robot start") {}
};

/// The one entry point: partition, plan one path per robot, refine, compute
/// the figures and validate the result. Throws UnreachableCells when
/// free cells are unreachable and options.unreachable is kReject,
/// DeadlineExceeded when the deadline passes before a valid plan exists,
/// InvalidPlan on a bug. The work stops short of the deadline by what
/// validating the plan and writing it out take (a dozen searches over the
/// map, timed on the first), so the answer is ready by the deadline.
Plan plan(const Problem& requested, const PlanOptions& options, const Deadline& deadline = {});

}  // namespace gridsweep
