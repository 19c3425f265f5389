#include "server/list_query.hpp"

#include <charconv>
#include <vector>

#include "api/json_text.hpp"

namespace gridsweep::server {
namespace {

constexpr int kMaxLimit = 1000;

std::optional<std::int64_t> whole_number(std::string_view text) {
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

// A cursor is "MS-ROWID", both decimal: the page key of the last plan seen.
std::optional<PageKey> page_key(std::string_view text) {
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto ms = whole_number(text.substr(0, dash));
  const auto rowid = whole_number(text.substr(dash + 1));
  if (!ms || !rowid) return std::nullopt;
  return PageKey{*ms, *rowid};
}

std::optional<PlanStatus> status_named(std::string_view text) {
  for (auto status : {PlanStatus::kQueued, PlanStatus::kRunning, PlanStatus::kDone, PlanStatus::kFailed}) {
    if (to_string(status) == text) return status;
  }
  return std::nullopt;
}

}  // namespace

std::variant<PlanFilter, api::ProblemDetails> parse_list_query(const std::optional<std::string>& limit,
                                                               const std::optional<std::string>& cursor,
                                                               const std::optional<std::string>& status) {
  PlanFilter filter;
  std::vector<api::FieldError> errors;
  if (limit) {
    const auto n = whole_number(*limit);
    if (n && *n >= 1 && *n <= kMaxLimit) {
      filter.limit = static_cast<int>(*n);
    } else {
      errors.push_back(
          {"/query/limit", "must be an integer in [1, 1000], got '" + api::echo_ascii(*limit) + "'"});
    }
  }
  if (cursor) {
    filter.after = page_key(*cursor);
    if (!filter.after) {
      errors.push_back({"/query/cursor",
                        "must be a next_cursor of an earlier page, got '" + api::echo_ascii(*cursor) + "'"});
    }
  }
  if (status) {
    filter.status = status_named(*status);
    if (!filter.status) {
      errors.push_back({"/query/status",
                        "must be queued, running, done or failed, got '" + api::echo_ascii(*status) + "'"});
    }
  }
  if (!errors.empty())
    return api::make_problem(api::ErrorCode::kBadRequest, "the plan list query is invalid",
                             std::move(errors));
  return filter;
}

std::string cursor_text(const PageKey& key) {
  return std::to_string(key.submitted_ms) + "-" + std::to_string(key.rowid);
}

}  // namespace gridsweep::server
