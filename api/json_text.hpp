#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace gridsweep::api {

/// Compact JSON text; invalid UTF-8 in strings is replaced, never thrown on.
std::string to_compact_text(const nlohmann::json& value);

/// Indented JSON for people and for diffs: objects one member per line, an
/// array of scalars on one line, an array of arrays one element per line.
/// A path reads one cell a line and an assignment one map row a line.
std::string to_pretty_text(const nlohmann::json& value);

/// Client text to quote back in a message: printable ASCII only ('?' for
/// any other byte), at most 40 bytes then "...", so the message serialises
/// whatever the client sent.
std::string echo_ascii(std::string_view text);

}  // namespace gridsweep::api
