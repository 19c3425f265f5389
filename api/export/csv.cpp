// One row a waypoint: robot,seq,x,y (RFC 4180 quoting, LF line ends).
#include <nlohmann/json.hpp>
#include <string_view>

#include "api/export/formats.hpp"
#include "api/rounding.hpp"

namespace gridsweep::api {

namespace {

// A field with a comma, quote or line break is quoted, quotes doubled. A
// field a spreadsheet would run as a formula (it starts with = + - @, a tab
// or a carriage return: robot ids are free text from the client) gets a
// leading apostrophe and quotes, as OWASP advises against CSV injection;
// spreadsheets show the apostrophe-led text as it was.
std::string csv_field(const std::string& text) {
  const bool formula =
      !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
  if (!formula && text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = formula ? "\"'" : "\"";
  for (char ch : text) {
    if (ch == '"') quoted += '"';
    quoted += ch;
  }
  return quoted + "\"";
}

// The number as the JSON exports write it, so the figures agree.
std::string number(double value) { return nlohmann::json(round_metres(value)).dump(); }

}  // namespace

Export render_csv(const ExportPlan& plan) {
  std::string body = "robot,seq,x,y\n";
  for (const ExportRobot& robot : plan.robots) {
    const std::string id = csv_field(robot.id);
    for (std::size_t i = 0; i < robot.waypoints.size(); ++i) {
      const Point2D at = robot.waypoints[i].at;
      body += id + "," + std::to_string(i) + "," + number(at.x) + "," + number(at.y) + "\n";
    }
  }
  return {std::move(body), "text/csv; charset=utf-8; header=present", "csv"};
}

}  // namespace gridsweep::api
