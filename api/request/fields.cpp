#include "api/request/fields.hpp"

#include <algorithm>
#include <climits>

namespace gridsweep::api::request {

namespace {

std::string quote_clipped(std::string_view text) {
  return safe_dump(json(std::string(clip_utf8(text, 40)))) + (text.size() > 40 ? "..." : "");
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Key names over this length are not echoed into paths or messages.
constexpr std::size_t kMaxEchoedKey = 64;

}  // namespace

// ---- how values appear in messages -----------------------------------

// Text that nlohmann parsed is valid UTF-8, but a document built in code
// need not be; a message must never throw while it is being written.
ProblemDetails invalid(Errors& errors, std::string_view what) {
  const std::size_t count = errors.count();
  std::vector<FieldError> list = errors.take();
  const std::string subject = "The " + std::string(what) + " has ";
  std::string detail = count == 1
                           ? subject + "1 error: " +
                                 (list.front().path.empty() ? std::string("the body") : list.front().path) +
                                 " " + list.front().message + "."
                           : subject + std::to_string(count) + " errors, listed in errors.";
  return make_problem(ErrorCode::kInvalidRequest, std::move(detail), std::move(list));
}

std::string safe_dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

// Names a value the way a person would, without echoing large parts of the
// client's document back.
std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return value.dump();
    case json::value_t::string: return "the string " + quote_clipped(value.get_ref<const std::string&>());
    case json::value_t::array:
      return value.empty() ? "an empty array" : "an array of " + std::to_string(value.size()) + " items";
    case json::value_t::object: return "an object";
    case json::value_t::binary:
    case json::value_t::discarded: return "a value of another kind";
  }
  return "a value of another kind";
}

std::string display_id(const std::string& id) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + str.
  std::string out = "'";
  out.append(clip_utf8(id, 40)).append(id.size() > 40 ? "...'" : "'");
  return out;
}

std::string robot_label(const std::optional<std::string>& id, const std::string& path) {
  return id ? "robot " + display_id(*id) : "the robot at " + path;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
    out += parts[i];
  }
  return out;
}

std::string format_number(double x) { return json(x).dump(); }

// ---- reading scalars ---------------------------------------------------

// An integer only when the JSON holds one: 8.0 and "8" are not integers.
std::optional<long long> as_integer(const json& value) {
  if (value.is_number_unsigned()) {
    const auto u = value.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(LLONG_MAX)) return std::nullopt;
    return static_cast<long long>(u);
  }
  if (value.is_number_integer()) return value.get<long long>();
  return std::nullopt;
}

std::optional<long long> integer_in(const json& value, long long lo, long long hi, const std::string& path,
                                    std::string_view unit, Errors& errors) {
  const auto n = as_integer(value);
  if (n && *n >= lo && *n <= hi) return n;
  errors.add(path, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                       std::string(unit) + ", got " + describe(value));
  return std::nullopt;
}

std::optional<double> number_in(const json& value, double lo, double hi, const std::string& path,
                                Errors& errors) {
  if (value.is_number()) {
    const auto x = value.get<double>();
    if (x >= lo && x <= hi) return x;
  }
  errors.add(path, "must be a number from " + format_number(lo) + " to " + format_number(hi) + ", got " +
                       describe(value));
  return std::nullopt;
}

std::optional<bool> boolean(const json& value, const std::string& path, Errors& errors) {
  if (value.is_boolean()) return value.get<bool>();
  errors.add(path, "must be true or false, got " + describe(value));
  return std::nullopt;
}

std::optional<long long> read_dimension(const json& object, const std::string& parent, const char* name,
                                        std::string_view meaning, Errors& errors) {
  const std::string path = child(parent, name);
  const auto it = object.find(name);
  if (it == object.end()) {
    errors.add(path, "is required: " + std::string(meaning));
    return std::nullopt;
  }
  const auto n = as_integer(*it);
  if (n && *n >= 1) return n;
  errors.add(path, "must be a positive integer, got " + describe(*it));
  return std::nullopt;
}

const json* find_field(const json& object, const char* name) {
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

// ---- unknown fields ----------------------------------------------------

void unknown_field(const std::string& parent, const std::string& key, std::string_view what,
                   const std::vector<std::string_view>& known, Errors& errors) {
  if (key.size() > kMaxEchoedKey) {
    errors.add(parent, "has a field with a " + std::to_string(key.size()) +
                           "-byte name, which is not a field of " + std::string(what));
    return;
  }
  std::string_view closest;
  std::size_t best = 3;  // suggest only names within two edits
  for (std::string_view name : known) {
    const std::size_t d = edit_distance(key, name);
    if (d < best) {
      best = d;
      closest = name;
    }
  }
  std::string message = "is not a field of " + std::string(what);
  if (!closest.empty()) {
    message += "; did you mean \"" + std::string(closest) + "\"?";
  } else {
    std::vector<std::string> names(known.begin(), known.end());
    message += ", which has " + join(names);
  }
  errors.add(child(parent, key), message);
}

void reject_unknown_fields(const json& object, const std::string& path, std::string_view what,
                           const std::vector<std::string_view>& known, Errors& errors) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end())
      unknown_field(path, key, what, known, errors);
  }
}

}  // namespace gridsweep::api::request
