#include "api/request/map.hpp"

namespace gridsweep::api::request {

// The one place that decides which form of map a request uses.
ParsedMap parse_map(const json& map, const RequestLimits& limits, Errors& errors) {
  ParsedMap out;
  if (!map.is_object()) {
    errors.add("/map", "must be an object with rows, cols and cells, got " + describe(map));
    return out;
  }
  std::vector<std::string> forms;
  for (const char* form : {"cells", "occupancy", "image"}) {
    if (map.contains(form)) forms.emplace_back(form);
  }
  if (forms.size() > 1) {
    errors.add("/map", "gives " + join(forms) + "; a map is one of cells, occupancy or image");
    out.world = true;
    return out;
  }
  if (map.contains("cells")) {
    out.grid = parse_cells_map(map, limits, errors);
    return out;
  }
  if (!forms.empty()) return parse_world_map(map, limits, errors);
  errors.add("/map/cells", "is required: one string per row, '.' for a free cell and '#' for an obstacle");
  return out;
}

}  // namespace gridsweep::api::request
