#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace gridsweep::api {

/// A member whose value is JSON text kept in a store: a response, a problem
/// or a summary we serialised, or a request body as the client sent it.
struct StoredMember {
  std::string_view key;
  std::string_view text;  ///< valid JSON text; the member is left out when empty
};

/// An object's text: the members of `fields` in their order, then each
/// stored member's text byte for byte. A server serves its stored documents
/// this way, without parsing them again or taking them apart.
std::string object_with_stored(const nlohmann::ordered_json& fields, const std::vector<StoredMember>& stored);

/// An array's text from the texts of its elements, each valid JSON.
std::string array_of_texts(const std::vector<std::string>& elements);

}  // namespace gridsweep::api
