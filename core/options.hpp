#pragma once

#include <cstdint>
#include <string_view>

namespace gridsweep {

enum class PartitionerKind { kRpep, kDarp, kVoronoi };
enum class UnreachablePolicy { kReject, kIgnore };
/// How paths are laid out: spanning-tree coverage of each sub-area (ISTC,
/// then the refinement), lanes (core/lanes/: long straight runs, a turn at
/// each end), or whichever of both finishes sooner.
enum class Pattern { kAuto, kSpanningTree, kLanes };

std::string_view to_string(PartitionerKind kind);
std::string_view to_string(UnreachablePolicy policy);
std::string_view to_string(Pattern pattern);

/// The most threads a plan may ask for: more than any machine the service
/// runs on has cores, so a larger count is a mistake, not a wish.
inline constexpr int kMaxThreads = 64;

/// Parameters of DARP (Kapoutsis et al., 2017), with its published defaults.
struct DarpParams {
  int max_iter = 10000;
  double cc_variation = 0.01;
  double random_level = 0.0001;
};

/// Everything a client may choose about a plan; the defaults are the
/// paper's (k1 = k2 = 0.5, N_s = 8).
struct PlanOptions {
  PartitionerKind partitioner = PartitionerKind::kRpep;
  double k1 = 0.5;             ///< weight of RFD, the distance reward
  double k2 = 0.5;             ///< weight of RFA, the straightness reward
  int supplemental_paths = 8;  ///< N_s: candidate supplemental paths per uncovered area
  std::uint64_t seed = 1;
  UnreachablePolicy unreachable = UnreachablePolicy::kReject;
  DarpParams darp;
  /// Run the refinement stage (core/refine/) after partition + ISTC; false
  /// gives the paper's plan unchanged.
  bool refine = true;
  /// Refinement iterations (each re-plans a candidate). 0: an automatic
  /// budget that depends on the problem only (robots and mean sub-area
  /// size), so the default is deterministic too; N > 0: at most N.
  int refine_iterations = 0;
  /// Wall-clock cap on refinement in ms; 0: none of its own, only the plan's
  /// deadline. When the cap or the deadline is what stops it, the best plan
  /// so far is returned and the result depends on timing. A deadline that
  /// has already passed is the zero budget: the RPEP + ISTC plan as it is.
  int time_limit_ms = 0;
  double turn_cost = 0.0;  ///< cells a turn costs in the refined objective
  /// Threads the refinement may use, the calling one among them, for work
  /// whose pieces are independent (every robot's path planned afresh). The
  /// plan is the same whatever the count.
  int threads = 1;
  /// kAuto plans both ways and keeps the plan that finishes sooner, max over
  /// robots of (length + turn_cost * turns) / speed; on a tie, spanning
  /// trees; with refine false, spanning trees alone (the paper's plan).
  Pattern pattern = Pattern::kAuto;
};

}  // namespace gridsweep
