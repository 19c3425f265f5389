#pragma once

#include <string>
#include <string_view>

namespace gridsweep::server {

/// A strong entity tag of a representation: its bytes hashed (FNV-1a, 64
/// bits), quoted. Equal bytes give equal tags across restarts.
std::string entity_tag(std::string_view body);

/// Whether an If-None-Match value ("*", or tags separated by commas, weak
/// or strong) names `tag`: then the client's copy is current (304).
bool none_match_names(std::string_view if_none_match, const std::string& tag);

}  // namespace gridsweep::server
