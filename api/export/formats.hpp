#pragma once

#include <optional>

#include "api/export/export.hpp"
#include "api/export/plan_document.hpp"

// One renderer a format, each in its own file; render_export picks one.
namespace gridsweep::api {

Export render_vda5050(const ExportPlan& plan, const ExportQuery& query, bool pretty);
Export render_nav_path(const ExportPlan& plan, bool pretty);
Export render_geojson(const ExportPlan& plan, bool pretty);
Export render_csv(const ExportPlan& plan);

}  // namespace gridsweep::api
