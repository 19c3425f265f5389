#include "server/entity_tag.hpp"

#include <fmt/format.h>
#include <cstdint>

namespace gridsweep::server {

std::string entity_tag(std::string_view body) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char byte : body) {
    hash ^= byte;
    hash *= 1099511628211ULL;
  }
  return fmt::format("\"{:016x}\"", hash);
}

bool none_match_names(std::string_view if_none_match, const std::string& tag) {
  std::size_t begin = 0;
  while (begin < if_none_match.size()) {
    std::size_t end = if_none_match.find(',', begin);
    if (end == std::string_view::npos) end = if_none_match.size();
    std::string_view item = if_none_match.substr(begin, end - begin);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    // If-None-Match compares weakly (RFC 9110 13.1.2): W/ does not matter.
    if (item.substr(0, 2) == "W/") item.remove_prefix(2);
    if (item == "*" || item == tag) return true;
    begin = end + 1;
  }
  return false;
}

}  // namespace gridsweep::server
