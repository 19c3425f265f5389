#include "api/json_text.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace gridsweep::api {

namespace {

using nlohmann::json;

std::string scalar_text(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

bool is_flat(const json& value) {
  return value.is_array() &&
         std::none_of(value.begin(), value.end(), [](const json& e) { return e.is_structured(); });
}

void write(const json& value, int indent, std::string& out);

void write_flat_array(const json& value, std::string& out) {
  out += '[';
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (i > 0) out += ", ";
    out += scalar_text(value[i]);
  }
  out += ']';
}

void write_container(const json& value, int indent, std::string& out) {
  const bool object = value.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    out += first ? "\n" : ",\n";
    first = false;
    out.append(static_cast<std::size_t>(indent) + 2, ' ');
    if (object) out += scalar_text(json(it.key())) + ": ";
    write(*it, indent + 2, out);
  }
  if (!first) {
    out += '\n';
    out.append(static_cast<std::size_t>(indent), ' ');
  }
  out += object ? '}' : ']';
}

void write(const json& value, int indent, std::string& out) {
  if (!value.is_structured()) {
    out += scalar_text(value);
  } else if (is_flat(value)) {
    write_flat_array(value, out);
  } else {
    write_container(value, indent, out);
  }
}

}  // namespace

std::string to_compact_text(const nlohmann::json& value) { return scalar_text(value); }

std::string to_pretty_text(const nlohmann::json& value) {
  std::string out;
  write(value, 0, out);
  out += '\n';
  return out;
}

std::string echo_ascii(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out;
  for (const unsigned char ch : text.substr(0, kShown))
    out += (ch >= 0x20 && ch < 0x7f) ? static_cast<char>(ch) : '?';
  if (text.size() > kShown) out += "...";
  return out;
}

}  // namespace gridsweep::api
