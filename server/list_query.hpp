#pragma once

#include <optional>
#include <string>
#include <variant>

#include "api/error.hpp"
#include "server/store/plan_store.hpp"

namespace gridsweep::server {

/// GET /v1/plans's query (limit, cursor, status) as a filter of the store,
/// or a 400 whose errors point at /query/NAME.
std::variant<PlanFilter, api::ProblemDetails> parse_list_query(const std::optional<std::string>& limit,
                                                               const std::optional<std::string>& cursor,
                                                               const std::optional<std::string>& status);

/// The next_cursor of a page that ends at `key`: opaque to clients, read
/// back by parse_list_query.
std::string cursor_text(const PageKey& key);

}  // namespace gridsweep::server
