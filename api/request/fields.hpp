#pragma once

// The pieces every part of the request parser reads with: the error list,
// how values appear in messages, scalars checked for type and range, and
// unknown fields. Private to api/request*.cpp.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/json_pointer.hpp"
#include "api/request.hpp"

namespace gridsweep::api::request {

using nlohmann::json;

// A hostile body can hold millions of faults; past this many the list says
// how many more there were instead of growing with the input.
constexpr std::size_t kMaxErrors = 100;

class Errors {
 public:
  void add(std::string path, std::string message) {
    if (list_.size() < kMaxErrors) {
      list_.push_back({std::move(path), std::move(message)});
    } else {
      ++dropped_;
    }
  }
  std::size_t count() const { return list_.size() + dropped_; }
  bool empty() const { return count() == 0; }

  std::vector<FieldError> take() {
    if (dropped_ > 0) list_.push_back({"", "and " + std::to_string(dropped_) + " more errors not listed"});
    return std::move(list_);
  }

 private:
  std::vector<FieldError> list_;
  std::size_t dropped_ = 0;
};

/// The 422 of a document with these faults: its detail quotes the one
/// fault, or counts them; `what` names the document ("request", "repair").
ProblemDetails invalid(Errors& errors, std::string_view what);

// ---- how values appear in messages -----------------------------------

/// Never throws, even on a document built in code with invalid UTF-8.
std::string safe_dump(const json& value);
/// Names a value the way a person would, without echoing large parts of
/// the client's document back.
std::string describe(const json& value);
std::string display_id(const std::string& id);
std::string robot_label(const std::optional<std::string>& id, const std::string& path);
/// "a", "a and b", "a, b and c".
std::string join(const std::vector<std::string>& parts);
std::string format_number(double x);

// ---- reading scalars ---------------------------------------------------

/// An integer only when the JSON holds one: 8.0 and "8" are not integers.
std::optional<long long> as_integer(const json& value);
std::optional<long long> integer_in(const json& value, long long lo, long long hi, const std::string& path,
                                    std::string_view unit, Errors& errors);
std::optional<double> number_in(const json& value, double lo, double hi, const std::string& path,
                                Errors& errors);
std::optional<bool> boolean(const json& value, const std::string& path, Errors& errors);
/// A required positive integer field such as a map's rows or width.
std::optional<long long> read_dimension(const json& object, const std::string& parent, const char* name,
                                        std::string_view meaning, Errors& errors);
/// The field's value, or nullptr when the object lacks it.
const json* find_field(const json& object, const char* name);

// ---- unknown fields ----------------------------------------------------

/// Reports `key` as not a field of `what`, suggesting the closest known name.
void unknown_field(const std::string& parent, const std::string& key, std::string_view what,
                   const std::vector<std::string_view>& known, Errors& errors);
void reject_unknown_fields(const json& object, const std::string& path, std::string_view what,
                           const std::vector<std::string_view>& known, Errors& errors);

// A table of fields read one small function each, for objects whose fields
// do not depend on one another (options, options.darp).
template <typename Target>
struct FieldReader {
  std::string_view name;
  void (*read)(const json& value, const std::string& path, const RequestLimits& limits, Target& out,
               Errors& errors);
};

template <typename Target, std::size_t N>
void read_fields(const json& object, const std::string& path, std::string_view what,
                 const std::array<FieldReader<Target>, N>& readers, const RequestLimits& limits, Target& out,
                 Errors& errors) {
  std::vector<std::string_view> known;
  known.reserve(N);
  for (const auto& reader : readers) known.push_back(reader.name);
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    const auto* reader =
        std::find_if(readers.begin(), readers.end(), [&](const auto& r) { return r.name == key; });
    if (reader == readers.end()) {
      unknown_field(path, key, what, known, errors);
    } else {
      reader->read(*it, child(path, key), limits, out, errors);
    }
  }
}

}  // namespace gridsweep::api::request
