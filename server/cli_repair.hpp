#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace gridsweep::server {

/// The usage text of `gridsweep repair`, exit statuses included.
std::string_view repair_usage();

/// `gridsweep repair REQUEST RESPONSE PROGRESS [--pretty] [--request-out FILE]`:
/// args are what follows "repair". Builds the remainder of the plan that
/// REQUEST gave as RESPONSE from the repair body in PROGRESS, plans it and
/// prints its response on `out`, or a problem document on `err`; returns
/// the exit status (those of `gridsweep plan`).
int run_repair(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The same, with argv[0] naming the subcommand, for main.cpp's table.
int run_repair(int argc, char** argv);

}  // namespace gridsweep::server
