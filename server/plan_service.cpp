#include "server/plan_service.hpp"

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>
#include <random>

#include "api/json_text.hpp"
#include "api/repair.hpp"
#include "api/stored_document.hpp"
#include "core/deadline.hpp"
#include "server/list_query.hpp"
#include "server/plan_job.hpp"
#include "server/store/open_store.hpp"

namespace gridsweep::server {

using nlohmann::json;

namespace {

std::string new_plan_id() {
  thread_local std::mt19937_64 engine{(static_cast<std::uint64_t>(std::random_device{}()) << 32) ^
                                      std::random_device{}()};
  return fmt::format("{:016x}{:016x}", engine(), engine());
}

/// A UTF-8 byte-order mark is legal before JSON text but not inside a
/// document, and stored requests are embedded verbatim.
std::string without_bom(std::string body) {
  if (body.rfind("\xEF\xBB\xBF", 0) == 0) body.erase(0, 3);
  return body;
}

ServiceAnswer problem_answer(api::ErrorCode code, std::string detail, int retry_after_s = 0) {
  ServiceAnswer answer;
  answer.problem = api::make_problem(code, std::move(detail));
  answer.status = answer.problem->status();
  answer.retry_after_s = retry_after_s;
  return answer;
}

json timestamp_or_null(std::int64_t ms) { return ms == 0 ? json(nullptr) : json(format_timestamp(ms)); }

/// The members every stored plan's document starts with, in this order.
nlohmann::ordered_json plan_fields(const StoredPlan& row) {
  return {{"id", row.id},
          {"status", to_string(row.status)},
          {"submitted_at", timestamp_or_null(row.submitted_ms)},
          {"finished_at", timestamp_or_null(row.finished_ms)}};
}

/// host:pid:random, so that a restarted process never looks like the
/// replica it replaces.
std::string new_replica_id() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return fmt::format("{}:{}:{}", host, static_cast<long>(getpid()), new_plan_id().substr(0, 8));
}

}  // namespace

std::int64_t now_epoch_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

std::string format_timestamp(std::int64_t epoch_ms) {
  std::time_t seconds = static_cast<std::time_t>(epoch_ms / 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return fmt::format("{}.{:03d}Z", text, static_cast<int>(epoch_ms % 1000));
}

PlanService::PlanService(const ServerConfig& config, Metrics& metrics, api::Planner planner)
    : config_(config),
      metrics_(metrics),
      planner_(std::move(planner)),
      pool_(config.workers, config.queue),
      replica_id_(new_replica_id()) {
  metrics_.set_gauge_sources([this] { return pool_.queue_depth(); }, [this] { return pool_.busy(); },
                             pool_.workers());
}

PlanService::~PlanService() {
  cancel_all(CancelReason::kShutdown);
  pool_.shutdown();
  stop_store_loop();
}

Readiness PlanService::readiness() const {
  const Readiness state = readiness_.load();
  return state == Readiness::kReady && !store_reachable_.load() ? Readiness::kStoreUnreachable : state;
}

std::string PlanService::store_description() const { return store_ ? store_->description() : ""; }

void PlanService::start() {
  store_ = open_store(config_);
  store_->prune(config_.retention_count, now_epoch_ms() - std::int64_t{config_.retention_days} * 86'400'000);
  if (store_->shared()) {
    // Other replicas' running plans are theirs: a dead replica's plans come
    // back through their expired leases, claimed like any queued plan.
    metrics_.set_shared_queue_source([this] { return shared_queue_depth_.load(); },
                                     [this] { return store_reachable_.load(); });
    readiness_ = Readiness::kReady;
    store_thread_ = std::thread([this] { store_loop(); });
    return;
  }
  store_->requeue_running();
  int recovered = 0;
  for (auto& row : store_->unfinished()) {
    auto parsed = api::parse_plan_request(row.request, config_.limits);
    if (auto* problem = std::get_if<api::ProblemDetails>(&parsed)) {
      // The limits changed since the plan was accepted; say so in the plan.
      row.status = PlanStatus::kFailed;
      row.finished_ms = now_epoch_ms();
      row.error = api::to_json(*problem).dump();
      store_->finish(row);
      continue;
    }
    auto job = std::make_shared<Job>(row.id, std::move(std::get<api::PlanRequest>(parsed)), row.request,
                                     row.submitted_ms, true);
    job->repair_of = row.repair_of;
    {
      std::lock_guard lock(jobs_mutex_);
      jobs_[job->id] = job;
    }
    pool_.submit({[this, job] { run(job); }, nullptr}, true);
    ++recovered;
  }
  if (recovered > 0) spdlog::info("requeued {} plans left unfinished by a previous process", recovered);
  readiness_ = Readiness::kReady;
}

ServiceAnswer PlanService::plan_now(api::PlanRequest request, std::string body) {
  return answer_now(std::make_shared<Job>(new_plan_id(), std::move(request), without_bom(std::move(body)),
                                          now_epoch_ms(), false));
}

ServiceAnswer PlanService::plan_later(api::PlanRequest request, std::string body) {
  return answer_later(std::make_shared<Job>(new_plan_id(), std::move(request), without_bom(std::move(body)),
                                            now_epoch_ms(), true));
}

std::optional<StoredPlan> PlanService::done_plan(const std::string& id, std::string_view use,
                                                 ServiceAnswer& refusal) {
  auto row = store_->find(id);
  if (!row) {
    refusal = problem_answer(api::ErrorCode::kNotFound, "no plan has the id '" + api::echo_ascii(id) + "'");
    return std::nullopt;
  }
  if (row->status != PlanStatus::kDone) {
    refusal = problem_answer(
        api::ErrorCode::kConflict,
        fmt::format("plan '{}' is {}; only a done plan can be {}", row->id, to_string(row->status), use));
    return std::nullopt;
  }
  return row;
}

ServiceAnswer PlanService::repair(const std::string& id, std::string_view body, bool async,
                                  const std::optional<std::string>& key) {
  ServiceAnswer refusal;
  const auto row = done_plan(id, "repaired", refusal);
  if (!row) return refusal;
  api::RepairResult built = [&]() -> api::RepairResult {
    try {
      return api::build_repair(json::parse(row->request), json::parse(row->result), body, config_.limits);
    } catch (const json::exception&) {
      return api::make_problem(api::ErrorCode::kInternal, "the stored plan cannot be read back");
    }
  }();
  if (auto* problem = std::get_if<api::ProblemDetails>(&built)) {
    if (problem->code == api::ErrorCode::kInternal) spdlog::error("plan {}: {}", row->id, problem->detail);
    ServiceAnswer answer;
    answer.status = problem->status();
    answer.problem = std::move(*problem);
    return answer;
  }
  auto& repair = std::get<api::RepairRequest>(built);
  auto answer_repair = [&] {
    auto job =
        std::make_shared<Job>(new_plan_id(), std::move(repair.request), repair.body, now_epoch_ms(), async);
    job->repair_of = row->id;
    return async ? answer_later(job) : answer_now(job);
  };
  // The remainder's text follows from the plan and the repair body alone,
  // so a retry of the same repair builds the very body its first try stored.
  return key ? under_key(*key, repair.body, async, answer_repair) : answer_repair();
}

ServiceAnswer PlanService::answer_now(const std::shared_ptr<Job>& job) {
  // A synchronous client waits from the moment it asked, so the deadline
  // counts time spent in the queue.
  job->deadline_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(job->request.timeout_ms);
  auto finished = job->done.get_future();
  ServiceAnswer refused = submit(job);
  if (refused.problem) return refused;
  // The planner checks its deadline cooperatively; the margin only covers a
  // check that comes late, and then the job is cancelled here.
  auto margin = std::chrono::milliseconds(job->request.timeout_ms) + std::chrono::seconds(2);
  if (finished.wait_for(margin) != std::future_status::ready) {
    job->cancel(CancelReason::kDeadline);
    ServiceAnswer answer;
    answer.problem = api::deadline_exceeded(job->request.timeout_ms);
    answer.status = answer.problem->status();
    return answer;
  }
  JobOutcome outcome = finished.get();
  if (outcome.problem) {
    ServiceAnswer answer;
    answer.status = outcome.problem->status();
    answer.problem = std::move(outcome.problem);
    if (answer.status == 503) answer.retry_after_s = 1;
    return answer;
  }
  ServiceAnswer answer;
  answer.plan_id = job->id;
  answer.body = std::move(outcome.result);
  return answer;
}

namespace {

/// The 202 of a plan accepted for later: where to poll for it.
ServiceAnswer queued_answer(const std::string& id, std::int64_t submitted_ms) {
  ServiceAnswer answer;
  answer.status = 202;
  answer.plan_id = id;
  answer.body =
      nlohmann::ordered_json{
          {"id", id}, {"status", "queued"}, {"submitted_at", format_timestamp(submitted_ms)}}
          .dump();
  return answer;
}

}  // namespace

ServiceAnswer PlanService::answer_later(const std::shared_ptr<Job>& job) {
  if (readiness() != Readiness::kReady) {
    return problem_answer(api::ErrorCode::kNotReady, "the service is not taking plans right now", 1);
  }
  // Stored before it is queued, so a plan we accept survives any crash.
  store_->insert({job->id, PlanStatus::kQueued, job->submitted_ms, 0, job->body, "", "", "", job->repair_of});
  if (store_->shared()) {
    // The queue is the store: whichever replica has a free worker first
    // claims the plan; this one is told to look now.
    loop_wake_.notify_one();
    return queued_answer(job->id, job->submitted_ms);
  }
  ServiceAnswer refused = submit(job);
  if (refused.problem) {
    store_->remove(job->id);
    return refused;
  }
  return queued_answer(job->id, job->submitted_ms);
}

ServiceAnswer PlanService::submit(std::shared_ptr<Job> job) {
  if (readiness() != Readiness::kReady) {
    return problem_answer(api::ErrorCode::kNotReady, "the service is not taking plans right now", 1);
  }
  {
    std::lock_guard lock(jobs_mutex_);
    jobs_[job->id] = job;
  }
  std::weak_ptr<Job> weak = job;
  PoolTask task{[this, job] { run(job); },
                [weak] {
                  if (auto abandoned = weak.lock(); abandoned && !abandoned->async) {
                    JobOutcome outcome;
                    outcome.outcome = PlanOutcome::kCancelled;
                    outcome.problem =
                        api::make_problem(api::ErrorCode::kNotReady, "the service is shutting down");
                    abandoned->done.set_value(std::move(outcome));
                  }
                }};
  Admission admission = pool_.submit(std::move(task));
  if (admission == Admission::kAccepted) return {};
  forget(job->id);
  if (admission == Admission::kFull) {
    metrics_.count_plan(PlanOutcome::kQueueFull);
    return problem_answer(api::ErrorCode::kQueueFull, "every planning worker is busy and the queue is full",
                          1);
  }
  return problem_answer(api::ErrorCode::kNotReady, "the service is shutting down", 1);
}

void PlanService::run(const std::shared_ptr<Job>& job) {
  JobOutcome outcome = execute(*job);
  if (!outcome.keep_for_restart) {
    try {
      // An async plan deleted while it ran counts as cancelled, even when
      // the planner finished before it heard of the deletion.
      if (!persist(*job, outcome) && job->async) outcome.outcome = PlanOutcome::kCancelled;
    } catch (const std::exception& e) {
      spdlog::error("plan {}: cannot store the outcome: {}", job->id, e.what());
      outcome.outcome = PlanOutcome::kInternalError;
      outcome.problem = api::make_problem(api::ErrorCode::kInternal, "the plan could not be stored");
    }
    metrics_.count_plan(outcome.outcome);
  } else if (job->claim_token > 0) {
    // Back to the shared queue, so another replica need not wait for the
    // lease to run out.
    try {
      store_->release(job->id, job->claim_token);
    } catch (const std::exception& e) {
      spdlog::warn("plan {}: cannot give it back to the queue: {}; its lease will expire", job->id, e.what());
    }
  }
  forget(job->id);
  if (!job->async) job->done.set_value(std::move(outcome));
  maybe_prune();
}

PlanService::JobOutcome PlanService::execute(Job& job) {
  JobOutcome outcome;
  if (job.async) {
    if (job.claim_token == 0) store_->mark_running(job.id);
    job.deadline_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(job.request.timeout_ms);
  }
  const auto started = std::chrono::steady_clock::now();
  // A worker runs one plan, and the plan at most max_threads threads, so
  // the pool never runs more planning threads than workers x max_threads.
  job.request.options.threads = std::min(job.request.options.threads, config_.max_threads);
  api::RunOutcome ran =
      api::run_plan_request(job.request, Deadline(job.deadline_at, &job.cancelled), planner_);
  if (auto* planned = std::get_if<api::PlannedResponse>(&ran)) {
    json& result = planned->response;
    if (!job.repair_of.empty()) add_repair_figures(job, result, planned->summary);
    // to_compact_text replaces bad UTF-8 rather than throw, so a done plan
    // always has its text.
    outcome.summary = api::to_compact_text(planned->summary);
    result["id"] = job.id;
    outcome.result = api::to_compact_text(result);
    outcome.outcome = PlanOutcome::kDone;
  } else {
    outcome = failed(job, std::get<api::PlanFailure>(std::move(ran)));
  }
  metrics_.observe_planning_seconds(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return outcome;
}

// A repair's figures compare it with the plan it repairs; when that plan
// was deleted meanwhile, the result only names it.
void PlanService::add_repair_figures(const Job& job, json& result, json& summary) {
  const auto original = store_->find(job.repair_of);
  if (original && original->status == PlanStatus::kDone) {
    try {
      api::add_repair_figures(job.request.problem, json::parse(original->result), job.repair_of, result);
      summary["metrics"]["reassigned_cells"] = result["metrics"]["reassigned_cells"];
    } catch (const json::exception& e) {
      spdlog::error("plan {}: the plan it repairs cannot be read back: {}", job.id, e.what());
    }
  }
  result["repair_of"] = job.repair_of;
  summary["repair_of"] = job.repair_of;
}

PlanService::JobOutcome PlanService::failed(const Job& job, api::PlanFailure failure) {
  JobOutcome outcome;
  const CancelReason why = job.reason.load();
  switch (failure.problem.code) {
    case api::ErrorCode::kDeadlineExceeded:
      // A cancelled job stops as one whose deadline passed; the service
      // knows why it was cancelled.
      outcome.keep_for_restart = why == CancelReason::kShutdown && job.async;
      outcome.outcome = why == CancelReason::kDeleted || why == CancelReason::kShutdown
                            ? PlanOutcome::kCancelled
                            : PlanOutcome::kDeadlineExceeded;
      if (why == CancelReason::kShutdown)
        failure.problem = api::make_problem(api::ErrorCode::kNotReady, "the service is shutting down");
      break;
    case api::ErrorCode::kInvalidRequest: outcome.outcome = PlanOutcome::kInvalid; break;
    case api::ErrorCode::kMalformedJson:
    case api::ErrorCode::kBadRequest:
    case api::ErrorCode::kNotFound:
    case api::ErrorCode::kConflict:
    case api::ErrorCode::kMethodNotAllowed:
    case api::ErrorCode::kLengthRequired:
    case api::ErrorCode::kBodyTooLarge:
    case api::ErrorCode::kUnsupportedMediaType:
    case api::ErrorCode::kQueueFull:
    case api::ErrorCode::kNotReady:
    case api::ErrorCode::kInternal:
      spdlog::error("plan {} failed: {}", job.id, failure.log_text);
      outcome.outcome = PlanOutcome::kInternalError;
      break;
  }
  outcome.problem = std::move(failure.problem);
  return outcome;
}

bool PlanService::persist(const Job& job, const JobOutcome& outcome) {
  if (job.reason.load() == CancelReason::kDeleted) return false;
  StoredPlan row{job.id,
                 outcome.problem ? PlanStatus::kFailed : PlanStatus::kDone,
                 job.submitted_ms,
                 now_epoch_ms(),
                 job.body,
                 outcome.result,
                 "",
                 outcome.summary,
                 job.repair_of};
  if (outcome.problem) row.error = api::to_json(*outcome.problem).dump();
  if (job.claim_token > 0) {
    if (store_->finish_claimed(row, job.claim_token)) return true;
    spdlog::info("plan {}: deleted or claimed by another replica meanwhile; this outcome is dropped", job.id);
    return false;
  }
  if (job.async) return store_->finish(row);
  // A synchronous plan is stored once, when done, right before its answer.
  if (!outcome.problem) store_->insert(row);
  return true;
}

ServiceAnswer PlanService::find(const std::string& id) {
  auto row = store_->find(id);
  if (!row)
    return problem_answer(api::ErrorCode::kNotFound, "no plan has the id '" + api::echo_ascii(id) + "'");
  ServiceAnswer answer;
  answer.plan_id = row->id;
  const bool done = row->status == PlanStatus::kDone;
  const bool failed = row->status == PlanStatus::kFailed;
  nlohmann::ordered_json fields = plan_fields(*row);
  if (!row->repair_of.empty()) fields["repair_of"] = row->repair_of;
  if (const auto repairs = store_->repairs_of(row->id); !repairs.empty()) fields["repairs"] = repairs;
  answer.body = api::object_with_stored(
      fields,
      {{"request", row->request}, {"result", done ? row->result : ""}, {"error", failed ? row->error : ""}});
  return answer;
}

ServiceAnswer PlanService::export_plan(const std::string& id, const api::ExportQuery& query) {
  ServiceAnswer refusal;
  const auto row = done_plan(id, "exported", refusal);
  if (!row) return refusal;
  // A stored plan's export is stamped with the time the plan was done, so it
  // is the same bytes on every request and its ETag holds.
  api::ExportQuery stamped = query;
  if (!stamped.rendered_at) {
    stamped.rendered_at = std::chrono::system_clock::time_point(std::chrono::milliseconds(row->finished_ms));
  }
  auto rendered = api::render_export(json::parse(row->result), stamped);
  if (const auto* problem = std::get_if<api::ProblemDetails>(&rendered)) {
    // The stored result is our own document, so this is our bug.
    const api::FieldError fault = problem->errors.empty() ? api::FieldError{} : problem->errors.front();
    spdlog::error("plan {}: the stored result cannot be exported: {}: {}", row->id, fault.path,
                  fault.message);
    return problem_answer(api::ErrorCode::kInternal,
                          "the stored plan cannot be exported; the error is logged");
  }
  auto& rendition = std::get<api::Export>(rendered);
  ServiceAnswer answer;
  answer.plan_id = row->id;
  answer.body = std::move(rendition.body);
  answer.content_type = std::move(rendition.content_type);
  answer.filename = fmt::format("{}-{}.{}", row->id, api::to_string(query.format), rendition.extension);
  return answer;
}

ServiceAnswer PlanService::list(const PlanFilter& filter) {
  const PlanPage page = store_->page(filter);
  std::vector<std::string> plans;
  for (const auto& row : page.plans) {
    plans.push_back(
        api::object_with_stored(plan_fields(row), {{"summary", row.summary}, {"error", row.error}}));
  }
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  if (page.next) fields["next_cursor"] = cursor_text(*page.next);
  ServiceAnswer answer;
  answer.body = api::object_with_stored(fields, {{"plans", api::array_of_texts(plans)}});
  return answer;
}

ServiceAnswer PlanService::remove(const std::string& id) {
  std::shared_ptr<Job> running;
  {
    std::lock_guard lock(jobs_mutex_);
    if (auto it = jobs_.find(id); it != jobs_.end()) running = it->second;
  }
  if (running) running->cancel(CancelReason::kDeleted);
  if (!store_->remove(id))
    return problem_answer(api::ErrorCode::kNotFound, "no plan has the id '" + api::echo_ascii(id) + "'");
  ServiceAnswer answer;
  answer.status = 204;
  return answer;
}

void PlanService::drain(std::chrono::milliseconds grace) {
  readiness_ = Readiness::kDraining;
  if (!pool_.wait_idle(std::chrono::steady_clock::now() + grace)) {
    spdlog::warn("grace period over: cancelling running plans; queued ones stay stored for the next start");
  }
  cancel_all(CancelReason::kShutdown);
  pool_.shutdown();
  stop_store_loop();
}

void PlanService::forget(const std::string& id) {
  std::lock_guard lock(jobs_mutex_);
  jobs_.erase(id);
}

void PlanService::cancel_all(CancelReason reason) {
  std::lock_guard lock(jobs_mutex_);
  for (auto& [id, job] : jobs_) job->cancel(reason);
}

namespace {

constexpr std::int64_t kKeyLifetimeMs = 24LL * 3'600'000;

}  // namespace

ServiceAnswer PlanService::plan_with_key(const std::string& key, api::PlanRequest request, std::string body,
                                         bool async) {
  body = without_bom(std::move(body));
  return under_key(key, body, async, [&] {
    return async ? plan_later(std::move(request), body) : plan_now(std::move(request), body);
  });
}

ServiceAnswer PlanService::under_key(const std::string& key, const std::string& body, bool async,
                                     const std::function<ServiceAnswer()>& answer_first) {
  {
    std::lock_guard lock(keys_mutex_);
    if (keys_in_flight_.contains(key)) {
      return problem_answer(api::ErrorCode::kConflict,
                            "a request with this Idempotency-Key is still being planned; retry it later", 1);
    }
    if (auto earlier = replay(key, body, async)) return std::move(*earlier);
    keys_in_flight_.insert(key);
  }
  ServiceAnswer answer = answer_first();
  std::lock_guard lock(keys_mutex_);
  keys_in_flight_.erase(key);
  // Only a plan that was stored or accepted binds the key: a refused or
  // failed synchronous request may be retried with it.
  if (!answer.problem && !answer.plan_id.empty()) store_->remember_key(key, answer.plan_id, now_epoch_ms());
  return answer;
}

std::optional<ServiceAnswer> PlanService::replay(const std::string& key, const std::string& body,
                                                 bool async) {
  const auto plan_id = store_->plan_of_key(key, now_epoch_ms() - kKeyLifetimeMs);
  if (!plan_id) return std::nullopt;
  const auto row = store_->find(*plan_id);
  if (!row) {
    // The plan was deleted or pruned: the key is free again.
    store_->forget_key(key);
    return std::nullopt;
  }
  if (row->request != body) {
    return problem_answer(api::ErrorCode::kInvalidRequest,
                          "this Idempotency-Key was used for another request body in the last 24 hours; "
                          "a new request needs a new key");
  }
  ServiceAnswer answer;
  answer.plan_id = row->id;
  answer.replayed = true;
  if (async) {
    answer.status = 202;
    answer.body = nlohmann::ordered_json{{"id", row->id},
                                         {"status", to_string(row->status)},
                                         {"submitted_at", format_timestamp(row->submitted_ms)}}
                      .dump();
    return answer;
  }
  if (row->status == PlanStatus::kDone) {
    answer.body = row->result;
    return answer;
  }
  ServiceAnswer pending = problem_answer(
      api::ErrorCode::kConflict,
      row->status == PlanStatus::kFailed
          ? "the plan of this Idempotency-Key failed; its record at Location holds the error"
          : "the plan of this Idempotency-Key is " + std::string(to_string(row->status)) + "; poll Location",
      row->status == PlanStatus::kFailed ? 0 : 1);
  pending.plan_id = row->id;
  return pending;
}

void PlanService::maybe_prune() {
  // Pruning costs a scan, so it runs once every few dozen plans.
  if (++finished_since_prune_ % 64 != 0) return;
  try {
    store_->prune(config_.retention_count,
                  now_epoch_ms() - std::int64_t{config_.retention_days} * 86'400'000);
    store_->forget_keys_before(now_epoch_ms() - kKeyLifetimeMs);
  } catch (const std::exception& e) {
    spdlog::warn("pruning the plan store failed: {}", e.what());
  }
}

}  // namespace gridsweep::server
