#include "server/cli_repair.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "api/json_text.hpp"
#include "api/repair.hpp"
#include "api/run_request.hpp"
#include "server/cli_plan.hpp"

namespace gridsweep::server {

namespace {

constexpr std::string_view kUsage =
    "usage: gridsweep repair REQUEST RESPONSE PROGRESS [--pretty] [--request-out FILE]\n"
    "\n"
    "Repairs a running plan: REQUEST is the plan request, RESPONSE the response\n"
    "`gridsweep plan` gave for it, PROGRESS a repair body as POST\n"
    "/v1/plans/{id}/repair takes it:\n"
    "  {\"robots\": [{\"id\": \"r1\", \"progress\": 57},\n"
    "              {\"id\": \"r2\", \"progress\": 12, \"status\": \"failed\"},\n"
    "              {\"id\": \"r5\", \"start\": [3, 4]}],\n"
    "   \"zones\": [{\"kind\": \"no_go\", \"cells\": [[0, 0], [2, 3]]}], \"options\": {}}\n"
    "Every robot of the plan appears once with progress, the cells of its path\n"
    "it has swept (1 = still at its start). Prints the response of the repaired\n"
    "plan: paths from the robots' current cells over every cell to cover not\n"
    "yet swept, with metrics.reassigned_cells.\n"
    "\n"
    "--pretty             indent the response\n"
    "--request-out FILE   also write the remainder as a plan request, the REQUEST\n"
    "                     of a later repair of the repaired plan\n"
    "\n"
    "exit status: as `gridsweep plan` (0 planned, 1 internal error, 2 bad input\n"
    "or an invalid repair, 3 past options.timeout_ms)\n";

struct RepairArgs {
  std::vector<std::string> files;  ///< REQUEST, RESPONSE, PROGRESS
  bool pretty = false;
  std::optional<std::string> request_out;
};

std::optional<RepairArgs> parse_args(const std::vector<std::string>& args, std::ostream& err) {
  RepairArgs out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--pretty") {
      out.pretty = true;
    } else if (args[i] == "--request-out" && i + 1 < args.size()) {
      out.request_out = args[++i];
    } else if (args[i].starts_with("--")) {
      err << "gridsweep repair: unknown option or missing value: " << args[i] << "\n" << kUsage;
      return std::nullopt;
    } else {
      out.files.push_back(args[i]);
    }
  }
  if (out.files.size() != 3) {
    err << "gridsweep repair: give REQUEST, RESPONSE and PROGRESS, three files\n" << kUsage;
    return std::nullopt;
  }
  return out;
}

std::optional<std::string> read_file(const std::string& file, std::ostream& err) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    err << "gridsweep repair: cannot open " << file << ": " << std::strerror(errno) << "\n";
    return std::nullopt;
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return std::move(text).str();
}

int exit_status(const api::ProblemDetails& problem) {
  if (problem.code == api::ErrorCode::kDeadlineExceeded) return kExitDeadline;
  if (problem.status() >= 500) return kExitInternalError;
  return kExitBadInput;
}

int report(const api::ProblemDetails& problem, bool pretty, std::ostream& err) {
  const nlohmann::json document = api::to_json(problem);
  err << (pretty ? api::to_pretty_text(document) : api::to_compact_text(document) + "\n");
  return exit_status(problem);
}

}  // namespace

std::string_view repair_usage() { return kUsage; }

int run_repair(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const auto repair_args = parse_args(args, err);
  if (!repair_args) return kExitBadInput;
  std::vector<nlohmann::json> documents;
  const api::RequestLimits limits;
  for (std::size_t f = 0; f < 2; ++f) {
    const auto text = read_file(repair_args->files[f], err);
    if (!text) return kExitBadInput;
    auto parsed = api::parse_json_body(*text, limits);
    if (const auto* problem = std::get_if<api::ProblemDetails>(&parsed)) {
      err << "gridsweep repair: " << repair_args->files[f] << " is not JSON\n";
      return report(*problem, repair_args->pretty, err);
    }
    documents.push_back(std::move(std::get<nlohmann::json>(parsed)));
  }
  const auto progress = read_file(repair_args->files[2], err);
  if (!progress) return kExitBadInput;
  auto built = api::build_repair(documents[0], documents[1], std::string_view(*progress), limits);
  if (const auto* problem = std::get_if<api::ProblemDetails>(&built))
    return report(*problem, repair_args->pretty, err);
  const auto& repair = std::get<api::RepairRequest>(built);
  if (repair_args->request_out) {
    std::ofstream file(*repair_args->request_out, std::ios::binary);
    file << repair.body << "\n";
    if (!file) {
      err << "gridsweep repair: cannot write " << *repair_args->request_out << "\n";
      return kExitBadInput;
    }
  }
  const Deadline deadline = Deadline::after(std::chrono::milliseconds(repair.request.timeout_ms));
  api::RunOutcome ran = api::run_plan_request(repair.request, deadline);
  if (const auto* failure = std::get_if<api::PlanFailure>(&ran))
    return report(failure->problem, repair_args->pretty, err);
  nlohmann::json response = std::move(std::get<api::PlannedResponse>(ran).response);
  api::add_repair_figures(repair.request.problem, documents[1], std::nullopt, response);
  out << (repair_args->pretty ? api::to_pretty_text(response) : api::to_compact_text(response) + "\n");
  out.flush();
  return out ? kExitPlanned : kExitInternalError;
}

int run_repair(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return run_repair(args, std::cout, std::cerr);
}

}  // namespace gridsweep::server
