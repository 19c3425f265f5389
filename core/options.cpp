#include "core/options.hpp"

namespace gridsweep {

std::string_view to_string(PartitionerKind kind) {
  switch (kind) {
    case PartitionerKind::kRpep: return "rpep";
    case PartitionerKind::kDarp: return "darp";
    case PartitionerKind::kVoronoi: return "voronoi";
  }
  return "rpep";
}

std::string_view to_string(UnreachablePolicy policy) {
  switch (policy) {
    case UnreachablePolicy::kReject: return "reject";
    case UnreachablePolicy::kIgnore: return "ignore";
  }
  return "reject";
}

std::string_view to_string(Pattern pattern) {
  switch (pattern) {
    case Pattern::kAuto: return "auto";
    case Pattern::kSpanningTree: return "spanning_tree";
    case Pattern::kLanes: return "lanes";
  }
  return "auto";
}

}  // namespace gridsweep
