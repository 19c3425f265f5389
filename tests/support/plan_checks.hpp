#pragma once

#include <gtest/gtest.h>

#include "core/plan.hpp"
#include "core/problem.hpp"

namespace gridsweep::testing_support {

/// The invariants of DESIGN.md via gridsweep::validate, each failure naming
/// the rule and the cell.
::testing::AssertionResult is_valid_plan(const Problem& problem, const Plan& plan);

}  // namespace gridsweep::testing_support
