#include "api/stored_document.hpp"

namespace gridsweep::api {

std::string object_with_stored(const nlohmann::ordered_json& fields,
                               const std::vector<StoredMember>& stored) {
  std::string text = fields.dump();
  text.pop_back();  // the closing brace, put back after the stored members
  bool first = fields.empty();
  for (const StoredMember& member : stored) {
    if (member.text.empty()) continue;
    if (!first) text += ',';
    first = false;
    text += nlohmann::json(member.key).dump();
    text += ':';
    text += member.text;
  }
  text += '}';
  return text;
}

std::string array_of_texts(const std::vector<std::string>& elements) {
  std::string text = "[";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (i > 0) text += ',';
    text += elements[i];
  }
  text += ']';
  return text;
}

}  // namespace gridsweep::api
