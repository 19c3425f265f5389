#include "server/http_server.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

#include "api/openapi.hpp"
#include "api/request.hpp"
#include "server/cors.hpp"
#include "server/entity_tag.hpp"
#include "server/list_query.hpp"
#include "server/route_rules.hpp"
#include "server/static_files.hpp"
#include "server/store/plan_store.hpp"

namespace gridsweep::server {
namespace {

using api::ErrorCode;
using api::make_problem;
using Clock = std::chrono::steady_clock;

/// httplib runs a request's screening, handler and logger on one thread,
/// so the start time can travel between them without touching the request.
thread_local std::optional<Clock::time_point> t_request_started;

std::string lower_trimmed(std::string value) {
  auto not_space = [](unsigned char ch) { return !std::isspace(ch); };
  value.erase(value.begin(), std::find_if(value.begin(), value.end(), not_space));
  value.erase(std::find_if(value.rbegin(), value.rend(), not_space).base(), value.end());
  std::transform(value.begin(), value.end(), value.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return value;
}

/// Anything a client sent that reaches a log line goes through here, so a
/// decoded CR/LF cannot forge a line.
std::string log_safe(const std::string& text) {
  std::string out;
  for (unsigned char ch : text) {
    if (ch < 0x20 || ch == 0x7f || ch == '"' || ch == '\\') {
      out += fmt::format("\\x{:02x}", ch);
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

bool is_method_with_body(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH";
}

/// A body the edge answers before reading is left on the socket.
bool carries_body(const httplib::Request& req) {
  const std::string length = req.get_header_value("Content-Length");
  return !length.empty() && length != "0";
}

std::optional<std::uint64_t> parse_length(const std::string& text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::uint64_t value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

/// The framing rules of the edge. httplib 0.11.4 reads chunked bodies past
/// its payload limit, inflates compressed bodies without bound and leaves
/// bodies of body-less methods on the socket; all are refused up front.
std::optional<api::ProblemDetails> framing_problem(const httplib::Request& req, std::size_t max_body_bytes) {
  const bool has_length = req.has_header("Content-Length");
  if (req.has_header("Transfer-Encoding")) {
    if (has_length) {
      return make_problem(ErrorCode::kBadRequest,
                          "a request must not carry both Content-Length and Transfer-Encoding");
    }
    return make_problem(ErrorCode::kLengthRequired,
                        "request bodies need a Content-Length; Transfer-Encoding is not accepted");
  }
  if (has_length) {
    auto length = parse_length(req.get_header_value("Content-Length"));
    if (req.get_header_value_count("Content-Length") != 1 || !length) {
      return make_problem(ErrorCode::kBadRequest, "Content-Length must be one decimal number");
    }
    if (*length > max_body_bytes) {
      return make_problem(
          ErrorCode::kBodyTooLarge,
          fmt::format("the body has {} bytes; at most {} are accepted", *length, max_body_bytes));
    }
    if (*length > 0 && !is_method_with_body(req.method) && req.method != "DELETE") {
      return make_problem(ErrorCode::kBadRequest, "a " + req.method + " request carries no body");
    }
  } else if (is_method_with_body(req.method)) {
    return make_problem(ErrorCode::kLengthRequired, "request bodies need a Content-Length");
  }
  if (req.has_header("Content-Encoding")) {
    const std::string encoding = lower_trimmed(req.get_header_value("Content-Encoding"));
    if (encoding != "identity" || req.get_header_value_count("Content-Encoding") != 1) {
      return make_problem(ErrorCode::kUnsupportedMediaType,
                          "compressed request bodies are not accepted (Content-Encoding: identity only)");
    }
  }
  return std::nullopt;
}

bool is_json_media_type(const std::string& content_type) {
  std::string media = lower_trimmed(content_type.substr(0, content_type.find(';')));
  return media == "application/json" || (media.size() > 5 && media.ends_with("+json"));
}

bool wants_async(const httplib::Request& req) {
  for (std::size_t i = 0; i < req.get_header_value_count("Prefer"); ++i) {
    const std::string prefer = lower_trimmed(req.get_header_value("Prefer", i));
    std::size_t begin = 0;
    while (begin <= prefer.size()) {
      std::size_t end = std::min(prefer.find(',', begin), prefer.size());
      if (lower_trimmed(prefer.substr(begin, end - begin)) == "respond-async") return true;
      begin = end + 1;
    }
  }
  return false;
}

void reply_json(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

/// An Idempotency-Key as clients send it: 1-255 visible ASCII characters,
/// bare or as a quoted string (the IETF draft's sf-string form).
std::optional<std::string> idempotency_key(const std::string& value) {
  std::string key = value;
  if (key.size() >= 2 && key.front() == '"' && key.back() == '"') key = key.substr(1, key.size() - 2);
  const bool valid =
      !key.empty() && key.size() <= 255 &&
      std::all_of(key.begin(), key.end(), [](unsigned char ch) { return ch > 0x20 && ch < 0x7f; });
  if (!valid) return std::nullopt;
  return key;
}

/// The request's Idempotency-Key into `key` when it has one; the 400 when
/// it is invalid or given twice.
std::optional<api::ProblemDetails> read_idempotency_key(const httplib::Request& req,
                                                        std::optional<std::string>& key) {
  if (!req.has_header("Idempotency-Key")) return std::nullopt;
  key = idempotency_key(req.get_header_value("Idempotency-Key"));
  if (key && req.get_header_value_count("Idempotency-Key") == 1) return std::nullopt;
  return make_problem(ErrorCode::kBadRequest, "the Idempotency-Key header is invalid",
                      {{"/header/Idempotency-Key", "must be given once, 1 to 255 visible ASCII characters"}});
}

void reply(httplib::Response& res, ServiceAnswer answer) {
  if (answer.replayed) res.set_header("Idempotent-Replayed", "true");
  if (answer.problem) {
    if (answer.retry_after_s > 0) res.set_header("Retry-After", std::to_string(answer.retry_after_s));
    return reply_problem(res, *answer.problem);
  }
  if (answer.status == 204) {
    res.status = 204;
    return;
  }
  reply_json(res, answer.status, answer.body);
}

std::optional<api::ErrorCode> code_for_status(int status) {
  switch (status) {
    case 400: return ErrorCode::kBadRequest;
    case 404: return ErrorCode::kNotFound;
    case 409: return ErrorCode::kConflict;
    case 405: return ErrorCode::kMethodNotAllowed;
    case 411: return ErrorCode::kLengthRequired;
    case 413: return ErrorCode::kBodyTooLarge;
    case 415: return ErrorCode::kUnsupportedMediaType;
    case 503: return ErrorCode::kNotReady;
    default: return std::nullopt;
  }
}

}  // namespace

void Listener::widen_backlog(int backlog) {
  // Listening again on a bound socket only changes its backlog (Linux).
  ::listen(svr_sock_, backlog);
}

std::string route_label(const std::string& path) {
  static const char* const kExact[] = {"/v1/plans", "/healthz", "/readyz", "/metrics", "/openapi.json", "/"};
  for (const char* route : kExact) {
    if (path == route) return route;
  }
  const std::string plans = "/v1/plans/";
  if (path.rfind(plans, 0) == 0) {
    const std::size_t slash = path.find('/', plans.size());
    if (slash == std::string::npos) return "/v1/plans/{id}";
    if (slash > plans.size() && path.compare(slash, std::string::npos, "/export") == 0)
      return "/v1/plans/{id}/export";
    if (slash > plans.size() && path.compare(slash, std::string::npos, "/repair") == 0)
      return "/v1/plans/{id}/repair";
  }
  if (path.rfind("/v1/", 0) == 0) return "/v1/{unknown}";
  return "/{file}";
}

std::string request_id_for(const std::string& client_value) {
  const bool valid = !client_value.empty() && client_value.size() <= 128 &&
                     std::all_of(client_value.begin(), client_value.end(), [](unsigned char ch) {
                       return std::isalnum(ch) || ch == '.' || ch == '_' || ch == ':' || ch == '-';
                     });
  if (valid) return client_value;
  thread_local std::mt19937_64 engine{std::random_device{}()};
  return fmt::format("{:016x}", engine());
}

void reply_problem(httplib::Response& res, const api::ProblemDetails& problem, bool close) {
  auto body = std::make_shared<std::string>(api::to_json(problem).dump());
  res.status = problem.status();
  if (!close) {
    res.set_content(*body, "application/problem+json");
    return;
  }
  // httplib 0.11.4 keeps a connection open whatever the response says. A
  // content provider that reports failure once the whole body is written
  // makes it close the socket, so an unread body is never parsed as the
  // next request; the Listener lingers before it closes, so the client
  // reads this answer first.
  mark_body_unread();
  res.set_content_provider(body->size(), "application/problem+json",
                           [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             sink.write(body->data() + offset, length);
                             return false;
                           });
}

HttpService::HttpService(const ServerConfig& config, PlanService& plans, Metrics& metrics)
    : config_(config), plans_(plans), metrics_(metrics) {
  access_log_ = spdlog::get("access");
  if (!access_log_) {
    access_log_ = spdlog::stdout_logger_mt("access");
    access_log_->set_pattern(
        config_.log_format == LogFormat::kJson ? "%v" : "%Y-%m-%dT%H:%M:%S.%eZ access %v",
        spdlog::pattern_time_type::utc);
  }
  const std::size_t http_threads = static_cast<std::size_t>(std::max(config_.http_threads, 4));
  server_.new_task_queue = [http_threads] { return new httplib::ThreadPool(http_threads); };
  server_.set_payload_max_length(config_.max_body_bytes);
  server_.set_read_timeout(config_.read_timeout_ms / 1000, (config_.read_timeout_ms % 1000) * 1000);
  server_.set_write_timeout(5, 0);
  server_.set_keep_alive_timeout(config_.keep_alive_s);
  // One request per connection unless a proxy in front has already framed
  // and normalised every request: then no leftover bytes can smuggle one.
  server_.set_keep_alive_max_count(config_.behind_proxy ? 100 : 1);
  server_.set_tcp_nodelay(true);
  server_.set_default_headers({{"X-Content-Type-Options", "nosniff"}});
  install_edge_handlers();
  install_routes();
}

void HttpService::install_edge_handlers() {
  server_.set_pre_routing_handler([this](const auto& req, auto& res) { return screen(req, res); });
  server_.set_expect_100_continue_handler(
      [this](const auto& req, auto& res) { return expect_continue(req, res); });
  server_.set_logger([this](const auto& req, const auto& res) { log_access(req, res); });
  server_.set_exception_handler(
      [](const httplib::Request& req, httplib::Response& res, const std::exception_ptr& error) {
        std::string what = "unknown exception";
        bool store_unreachable = false;
        try {
          if (error) std::rethrow_exception(error);
        } catch (const StoreUnreachable& e) {
          what = e.what();
          store_unreachable = true;
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        spdlog::error("request {} to {} failed: {}", res.get_header_value("X-Request-Id"),
                      route_label(req.path), log_safe(what));
        const std::string request_id = res.get_header_value("X-Request-Id");
        res.headers.clear();
        res.body.clear();
        if (!request_id.empty()) res.set_header("X-Request-Id", request_id);
        if (store_unreachable) {
          // A shared store that went away: /readyz already says 503, and
          // the same request succeeds once the store is back.
          res.set_header("Retry-After", "1");
          return reply_problem(res, make_problem(ErrorCode::kNotReady, "the plan store is unreachable"));
        }
        reply_problem(
            res, make_problem(ErrorCode::kInternal, "internal error; the request id is in the server log"));
      });
  server_.set_error_handler(
      httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
        // Only answers httplib made itself (no route, bad request line) come
        // here without a body; give them a problem document too.
        if (!res.body.empty() || res.content_provider_) return httplib::Server::HandlerResponse::Unhandled;
        auto code = code_for_status(res.status).value_or(ErrorCode::kBadRequest);
        reply_problem(res, make_problem(code, std::string(api::title(code))));
        return httplib::Server::HandlerResponse::Handled;
      }));
}

httplib::Server::HandlerResponse HttpService::screen(const httplib::Request& req, httplib::Response& res) {
  t_request_started = Clock::now();
  res.set_header("X-Request-Id", request_id_for(req.get_header_value("X-Request-Id")));
  // httplib slices any response by the client's Range header, and many
  // overlapping ranges multiply it; nothing here serves ranges.
  const_cast<httplib::Request&>(req).ranges.clear();
  add_cors_headers(config_.cors_origins, req, res);
  if (auto problem = framing_problem(req, config_.max_body_bytes)) {
    if (config_.behind_proxy) res.set_header("Connection", "close");
    reply_problem(res, *problem, true);
    return httplib::Server::HandlerResponse::Handled;
  }
  return answer_by_route_rule(req, res) ? httplib::Server::HandlerResponse::Handled
                                        : httplib::Server::HandlerResponse::Unhandled;
}

bool HttpService::answer_by_route_rule(const httplib::Request& req, httplib::Response& res) {
  const RouteRule* rule = find_rule(route_label(req.path));
  if (rule == nullptr) return false;
  const std::string allow = allow_header(*rule);
  if (req.method == "OPTIONS") {
    res.set_header("Allow", allow);
    add_preflight_headers(config_.cors_origins, req, allow, res);
    res.status = 204;
    return true;
  }
  const RouteRule::Method* method = find_method(*rule, req.method);
  if (method == nullptr) {
    res.set_header("Allow", allow);
    reply_problem(res, make_problem(ErrorCode::kMethodNotAllowed, "this route allows " + allow),
                  carries_body(req));
    return true;
  }
  if (auto fault = query_fault(*rule, *method, query_names(req.target))) {
    reply_problem(
        res, make_problem(ErrorCode::kBadRequest, "the query is invalid", {{fault->path, fault->message}}),
        carries_body(req));
    return true;
  }
  return false;
}

int HttpService::expect_continue(const httplib::Request& req, httplib::Response& res) {
  // httplib asks before routing, so without this a client that waits for
  // 100 Continue would send a body the edge then refuses unread. The same
  // screening runs here; its answer replaces 100 Continue.
  httplib::Response answer;
  if (screen(req, answer) == httplib::Server::HandlerResponse::Unhandled) return 100;
  res = std::move(answer);
  return res.status;
}

void HttpService::install_routes() {
  server_.Post("/v1/plans", [this](const auto& req, auto& res) { post_plans(req, res); });
  server_.Get("/v1/plans", [this](const auto& req, auto& res) { list_plans(req, res); });
  server_.Get("/v1/plans/([^/]+)", [this](const auto& req, auto& res) { get_plan(req, res); });
  server_.Delete("/v1/plans/([^/]+)", [this](const auto& req, auto& res) { delete_plan(req, res); });
  server_.Get("/v1/plans/([^/]+)/export", [this](const auto& req, auto& res) { export_plan(req, res); });
  server_.Post("/v1/plans/([^/]+)/repair", [this](const auto& req, auto& res) { post_repair(req, res); });
  // OPTIONS, wrong methods and bad queries are answered by the screening
  // (route_rules.cpp), before any route below.
  server_.Get("/healthz", [](const auto&, auto& res) { reply_json(res, 200, R"({"status":"ok"})"); });
  server_.Get("/readyz", [this](const auto& req, auto& res) { get_readyz(req, res); });
  server_.Get("/metrics", [this](const auto&, auto& res) {
    res.set_content(metrics_.render(), "text/plain; version=0.0.4; charset=utf-8");
  });
  server_.Get("/openapi.json", [](const auto&, auto& res) {
    res.set_content(std::string(api::openapi_document()), "application/json");
  });
  server_.Get("/(.*)", [this](const auto& req, auto& res) { get_static(req, res); });
}

void HttpService::post_plans(const httplib::Request& req, httplib::Response& res) {
  if (!is_json_media_type(req.get_header_value("Content-Type"))) {
    return reply_problem(
        res, make_problem(ErrorCode::kUnsupportedMediaType, "send the plan request as application/json"));
  }
  std::optional<std::string> key;
  if (auto problem = read_idempotency_key(req, key)) return reply_problem(res, *problem);
  auto parsed = api::parse_plan_request(std::string_view(req.body), config_.limits);
  if (auto* problem = std::get_if<api::ProblemDetails>(&parsed)) {
    metrics_.count_plan(PlanOutcome::kInvalid);
    return reply_problem(res, *problem);
  }
  auto& request = std::get<api::PlanRequest>(parsed);
  const bool async = wants_async(req);
  ServiceAnswer answer = key     ? plans_.plan_with_key(*key, std::move(request), req.body, async)
                         : async ? plans_.plan_later(std::move(request), req.body)
                                 : plans_.plan_now(std::move(request), req.body);
  if (async) res.set_header("Preference-Applied", "respond-async");
  if (!answer.plan_id.empty()) res.set_header("Location", "/v1/plans/" + answer.plan_id);
  reply(res, std::move(answer));
}

namespace {

/// Stored plans and exports carry an ETag; a client whose copy is current
/// (If-None-Match) gets 304 without the body.
bool not_modified(const httplib::Request& req, httplib::Response& res, const std::string& body) {
  const std::string tag = entity_tag(body);
  res.set_header("ETag", tag);
  if (!req.has_header("If-None-Match") || !none_match_names(req.get_header_value("If-None-Match"), tag))
    return false;
  res.status = 304;
  return true;
}

}  // namespace

void HttpService::post_repair(const httplib::Request& req, httplib::Response& res) {
  if (!is_json_media_type(req.get_header_value("Content-Type"))) {
    return reply_problem(
        res, make_problem(ErrorCode::kUnsupportedMediaType, "send the repair as application/json"));
  }
  std::optional<std::string> key;
  if (auto problem = read_idempotency_key(req, key)) return reply_problem(res, *problem);
  const bool async = wants_async(req);
  ServiceAnswer answer = plans_.repair(req.matches[1], req.body, async, key);
  if (answer.problem && answer.status == 422) metrics_.count_plan(PlanOutcome::kInvalid);
  if (async && !answer.problem) res.set_header("Preference-Applied", "respond-async");
  if (!answer.plan_id.empty()) res.set_header("Location", "/v1/plans/" + answer.plan_id);
  reply(res, std::move(answer));
}

void HttpService::get_plan(const httplib::Request& req, httplib::Response& res) {
  ServiceAnswer answer = plans_.find(req.matches[1]);
  if (!answer.problem && not_modified(req, res, answer.body)) return;
  reply(res, std::move(answer));
}

void HttpService::list_plans(const httplib::Request& req, httplib::Response& res) {
  auto param = [&req](const char* name) -> std::optional<std::string> {
    if (!req.has_param(name)) return std::nullopt;
    return req.get_param_value(name);
  };
  auto filter = parse_list_query(param("limit"), param("cursor"), param("status"));
  if (const auto* problem = std::get_if<api::ProblemDetails>(&filter)) return reply_problem(res, *problem);
  reply(res, plans_.list(std::get<PlanFilter>(filter)));
}

void HttpService::delete_plan(const httplib::Request& req, httplib::Response& res) {
  reply(res, plans_.remove(req.matches[1]));
}

void HttpService::export_plan(const httplib::Request& req, httplib::Response& res) {
  auto param = [&req](const char* name) -> std::optional<std::string> {
    if (!req.has_param(name)) return std::nullopt;
    return req.get_param_value(name);
  };
  auto query = api::parse_export_query(param("format"), param("max_nodes"), param("manufacturer"));
  if (const auto* problem = std::get_if<api::ProblemDetails>(&query)) return reply_problem(res, *problem);
  ServiceAnswer answer = plans_.export_plan(req.matches[1], std::get<api::ExportQuery>(query));
  if (answer.problem) return reply(res, std::move(answer));
  // The file name is built from the stored id and our own format names,
  // never from the client's text, so it needs no escaping.
  res.set_header("Content-Disposition", "attachment; filename=\"" + answer.filename + "\"");
  if (not_modified(req, res, answer.body)) return;
  res.status = 200;
  res.set_content(answer.body, answer.content_type);
}

void HttpService::get_readyz(const httplib::Request&, httplib::Response& res) {
  switch (plans_.readiness()) {
    case Readiness::kReady: return reply_json(res, 200, R"({"status":"ready"})");
    case Readiness::kStarting:
      res.set_header("Retry-After", "1");
      return reply_problem(res, make_problem(ErrorCode::kNotReady, "the service is starting"));
    case Readiness::kDraining:
      res.set_header("Retry-After", "5");
      return reply_problem(res, make_problem(ErrorCode::kNotReady, "the service is shutting down"));
    case Readiness::kStoreUnreachable:
      res.set_header("Retry-After", "1");
      return reply_problem(res, make_problem(ErrorCode::kNotReady, "the plan store is unreachable"));
  }
}

void HttpService::get_static(const httplib::Request& req, httplib::Response& res) {
  if (req.path.rfind("/v1/", 0) == 0) {
    return reply_problem(res, make_problem(ErrorCode::kNotFound, "no such route"));
  }
  auto file = load_static_file(config_.web_dir, req.path);
  if (!file) return reply_problem(res, make_problem(ErrorCode::kNotFound, "no such file"));
  res.set_header("Cache-Control", "no-cache");
  res.set_content(file->body, file->content_type);
}

void HttpService::log_access(const httplib::Request& req, const httplib::Response& res) {
  double ms = 0.0;
  if (t_request_started) {
    ms = std::chrono::duration<double, std::milli>(Clock::now() - *t_request_started).count();
    t_request_started.reset();
  }
  static const char* const kMethods[] = {"GET", "HEAD", "POST", "PUT", "DELETE", "PATCH", "OPTIONS"};
  const bool known =
      std::any_of(std::begin(kMethods), std::end(kMethods), [&](const char* m) { return req.method == m; });
  const std::string method = known ? req.method : "OTHER";
  const std::string route = route_label(req.path);
  const std::size_t bytes = res.content_provider_ ? res.content_length_ : res.body.size();
  // Built in one expression: assigning "-" afterwards trips a GCC 12
  // -Wrestrict false positive in the inlined string copy.
  const std::string id_header = res.get_header_value("X-Request-Id");
  const std::string request_id = id_header.empty() ? std::string("-") : id_header;
  metrics_.count_request(method, route, res.status);
  // The peer is the socket's: httplib also sets REMOTE_ADDR headers, which a
  // client can forge by sending them first.
  if (config_.log_format == LogFormat::kJson) {
    nlohmann::json line = {{"ts", format_timestamp(now_epoch_ms())},
                           {"peer", req.remote_addr},
                           {"method", method},
                           {"route", route},
                           {"status", res.status},
                           {"ms", ms},
                           {"bytes", bytes},
                           {"request_id", request_id}};
    access_log_->info(line.dump());
  } else {
    access_log_->info("{} \"{} {}\" {} {:.1f}ms {}B id={}", log_safe(req.remote_addr), method, route,
                      res.status, ms, bytes, request_id);
  }
}

int HttpService::bind() {
  int port = -1;
  if (config_.port == 0) {
    port = server_.bind_to_any_port(config_.host);
  } else if (server_.bind_to_port(config_.host, config_.port)) {
    port = config_.port;
  }
  if (port > 0) server_.widen_backlog(config_.backlog);
  return port;
}

bool HttpService::listen() { return server_.listen_after_bind(); }

void HttpService::stop() { server_.stop(); }

}  // namespace gridsweep::server
