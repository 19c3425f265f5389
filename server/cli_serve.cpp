#include "server/cli_serve.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "server/config.hpp"
#include "server/http_server.hpp"
#include "server/metrics.hpp"
#include "server/plan_service.hpp"
#include "server/store/plan_store.hpp"

namespace gridsweep::server {
namespace {

std::string executable_path() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : path.string();
}

// A shared database may come up after the replicas (a compose file, a
// cluster restart): the replica waits for it, not ready, rather than exit;
// a stop signal meanwhile ends the wait. A SQLite file that cannot be
// opened will not open later, so that is an exit.
enum class Started { kYes, kFailed, kStopped };

Started start_plans(PlanService& plans, bool shared_store, const sigset_t& stop_signals) {
  while (true) {
    try {
      plans.start();
      return Started::kYes;
    } catch (const StoreUnreachable& e) {
      if (!shared_store) {
        spdlog::error("cannot start: {}", e.what());
        return Started::kFailed;
      }
      spdlog::warn("waiting for the plan store: {}", e.what());
    } catch (const std::exception& e) {
      spdlog::error("cannot start: {}", e.what());
      return Started::kFailed;
    }
    const timespec pause{2, 0};
    if (sigtimedwait(&stop_signals, nullptr, &pause) > 0) return Started::kStopped;
  }
}

int serve(const ServerConfig& config, const sigset_t& stop_signals) {
  Metrics metrics;
  PlanService plans(config, metrics);
  HttpService http(config, plans, metrics);
  const int port = http.bind();
  if (port < 0) {
    spdlog::error("cannot listen on {}:{}", config.host, config.port);
    return 1;
  }
  std::thread listener([&http] { http.listen(); });
  // /readyz answers 503 while the store opens and old jobs are requeued.
  const Started started = start_plans(plans, is_postgres_uri(config.store), stop_signals);
  if (started != Started::kYes) {
    http.stop();
    listener.join();
    return started == Started::kStopped ? 0 : 1;
  }
  spdlog::info(
      "gridsweep {} listening on {}:{} ({} workers, queue {}, {} HTTP threads, plans in {}, web from {})",
      GRIDSWEEP_VERSION, config.host, port, config.workers, config.queue, config.http_threads,
      plans.store_description(), config.web_dir);
  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  spdlog::info("signal {}: draining for at most {} ms", signal_number, config.grace_ms);
  plans.drain(std::chrono::milliseconds(config.grace_ms));
  http.stop();
  listener.join();
  spdlog::info("stopped");
  return 0;
}

}  // namespace

int run_serve(int argc, char** argv) {
  std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  for (const auto& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << serve_usage();
      return 0;
    }
  }
  auto parsed = parse_serve_config(args, process_environment());
  if (auto* error = std::get_if<std::string>(&parsed)) {
    std::cerr << "gridsweep serve: " << *error << "\n";
    return 2;
  }
  ServerConfig config = resolve_defaults(std::get<ServerConfig>(parsed), executable_path());
  // Blocked before any thread starts, so every thread inherits the mask and
  // only sigwait below ever sees the stop signals.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return serve(config, stop_signals);
}

}  // namespace gridsweep::server
