#include "tests/support/plan_checks.hpp"

#include <vector>

#include "core/validate.hpp"

namespace gridsweep::testing_support {

::testing::AssertionResult is_valid_plan(const Problem& problem, const Plan& plan) {
  const std::vector<Violation> violations = validate(problem, plan);
  if (violations.empty()) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure();
  for (const Violation& v : violations) failure << "\n  [" << v.rule << "] " << v.message;
  return failure;
}

}  // namespace gridsweep::testing_support
