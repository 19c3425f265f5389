#pragma once

#include <httplib.h>

#include <memory>
#include <optional>
#include <string>

#include "api/error.hpp"
#include "server/config.hpp"
#include "server/metrics.hpp"
#include "server/plan_service.hpp"

namespace spdlog {
class logger;
}

namespace gridsweep::server {

/// httplib's listener with what its compiled defaults get wrong for us: a
/// listen backlog of 5, and a close that can destroy an answer unread.
class Listener : public httplib::Server {
 public:
  void widen_backlog(int backlog);

 private:
  /// httplib's connection loop, ending a connection whose request body was
  /// left unread so that the client still reads the answer (connection.cpp).
  bool process_and_close_socket(socket_t sock) override;
  /// True when a request arrives before the keep-alive timeout or stop().
  bool wait_for_request(int sock) const;
};

/// The answer being written leaves the request's body on the socket: the
/// connection ends after it, lingering until the client has read it.
void mark_body_unread();

/// The HTTP edge: routes, request screening, access log and metrics.
/// Handlers parse, validate, hand the plan to PlanService and serialise.
class HttpService {
 public:
  HttpService(const ServerConfig& config, PlanService& plans, Metrics& metrics);

  /// Binds config.host:config.port (0 picks a free port); the port, or -1.
  int bind();
  /// Serves until stop(); false when the listener failed.
  bool listen();
  void stop();

 private:
  void install_routes();
  void install_edge_handlers();
  httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res);
  /// OPTIONS, a method the route does not serve, a bad query; true when answered.
  bool answer_by_route_rule(const httplib::Request& req, httplib::Response& res);
  /// The status for `Expect: 100-continue`: 100, or the screening's answer.
  int expect_continue(const httplib::Request& req, httplib::Response& res);
  void log_access(const httplib::Request& req, const httplib::Response& res);

  void post_plans(const httplib::Request& req, httplib::Response& res);
  void post_repair(const httplib::Request& req, httplib::Response& res);
  void get_plan(const httplib::Request& req, httplib::Response& res);
  void list_plans(const httplib::Request& req, httplib::Response& res);
  void delete_plan(const httplib::Request& req, httplib::Response& res);
  void export_plan(const httplib::Request& req, httplib::Response& res);
  void get_readyz(const httplib::Request& req, httplib::Response& res);
  void get_static(const httplib::Request& req, httplib::Response& res);

  const ServerConfig config_;
  PlanService& plans_;
  Metrics& metrics_;
  std::shared_ptr<spdlog::logger> access_log_;
  Listener server_;
};

/// The route pattern a path belongs to, for logs and metric labels.
std::string route_label(const std::string& path);

/// A client's X-Request-Id when it is 1-128 of [A-Za-z0-9._:-], else a new one.
std::string request_id_for(const std::string& client_value);

/// Sets a problem document; `close` makes the connection end after it,
/// for rejections that leave an unread body on the socket.
void reply_problem(httplib::Response& res, const api::ProblemDetails& problem, bool close = false);

}  // namespace gridsweep::server
