#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace gridsweep::server {

/// Exit statuses of `gridsweep plan`, as `gridsweep help plan` documents them.
inline constexpr int kExitPlanned = 0;
inline constexpr int kExitInternalError = 1;  ///< a bug in the planner; the problem document says no more
inline constexpr int kExitBadInput = 2;       ///< bad usage, unreadable file, malformed or invalid request
inline constexpr int kExitDeadline = 3;       ///< options.timeout_ms passed before the plan was done

/// The usage text of `gridsweep plan`, exit statuses included.
std::string_view plan_usage();

/// `gridsweep plan FILE|- [--pretty] [--format F] [--max-nodes N]`: args are
/// what follows "plan". Reads the request from FILE (or `in` for "-"),
/// prints the response (or its export) on `out` or a problem document on
/// `err`, and returns the exit status.
int run_plan(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

/// The same, with argv[0] naming the subcommand, for the dispatch table of
/// main.cpp; uses the standard streams.
int run_plan(int argc, char** argv);

}  // namespace gridsweep::server
