// The gridsweep binary: one subcommand per row of kSubcommands.
#include <array>
#include <iostream>
#include <string_view>

#include "server/cli_plan.hpp"
#include "server/cli_repair.hpp"
#include "server/cli_serve.hpp"

namespace {

// argv[0] of `run` is the subcommand's own name; its arguments follow.
struct Subcommand {
  std::string_view name;
  std::string_view synopsis;
  int (*run)(int argc, char** argv);
};

int run_help(int argc, char** argv);

constexpr std::array kSubcommands{
    Subcommand{"plan",
               "plan FILE|- [--pretty] [--format F]  plan one request, print the response or an export",
               gridsweep::server::run_plan},
    Subcommand{"repair", "repair REQUEST RESPONSE PROGRESS  repair a running plan from files (help repair)",
               gridsweep::server::run_repair},
    Subcommand{"serve", "serve [--OPTION VALUE]... run the HTTP service (serve --help lists options)",
               gridsweep::server::run_serve},
    Subcommand{"help", "help [SUBCOMMAND]       list the subcommands, or explain one", run_help},
};

void print_usage(std::ostream& out) {
  out << "usage: gridsweep SUBCOMMAND [ARGS...]\n       gridsweep --version\n\nsubcommands:\n";
  for (const Subcommand& command : kSubcommands) out << "  " << command.synopsis << "\n";
  out << "\n`gridsweep help plan` gives the exit statuses of plan; `gridsweep help repair` explains "
         "repair.\n";
}

int run_help(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "plan") {
    std::cout << gridsweep::server::plan_usage();
    return 0;
  }
  if (argc > 1 && std::string_view(argv[1]) == "repair") {
    std::cout << gridsweep::server::repair_usage();
    return 0;
  }
  print_usage(std::cout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--version") {
    std::cout << "gridsweep " << GRIDSWEEP_VERSION << "\n";
    return 0;
  }
  if (name == "--help" || name == "-h") return run_help(argc - 1, argv + 1);
  for (const Subcommand& command : kSubcommands) {
    if (command.name == name) return command.run(argc - 1, argv + 1);
  }
  std::cerr << "gridsweep: unknown subcommand '" << name << "'\n\n";
  print_usage(std::cerr);
  return 2;
}
