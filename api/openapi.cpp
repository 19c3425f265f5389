#include "api/openapi.hpp"

namespace gridsweep::api {
namespace {

// Kept as one literal so the served document is exactly what is reviewed.
constexpr std::string_view kDocument = R"openapi({
  "openapi": "3.1.0",
  "info": {
    "title": "gridsweep",
    "version": "0.1.0",
    "description": "Multi-robot sweep coverage planning on grid maps: RPEP partition plus ISTC coverage paths. Errors are RFC 9457 problem documents."
  },
  "paths": {
    "/v1/plans": {
      "post": {
        "summary": "Plan coverage for a fleet; synchronous unless 'Prefer: respond-async'.",
        "parameters": [
          {"name": "Prefer", "in": "header", "required": false, "schema": {"type": "string"}, "description": "respond-async: answer 202 at once and plan in the background."},
          {"name": "X-Request-Id", "in": "header", "required": false, "schema": {"type": "string", "pattern": "^[A-Za-z0-9._:-]{1,128}$"}}
        ],
        "requestBody": {"required": true, "content": {"application/json": {"schema": {"$ref": "#/components/schemas/PlanRequest"}}}},
        "responses": {
          "200": {"description": "The plan, stored under its id.", "headers": {"Location": {"schema": {"type": "string"}}},
                  "content": {"application/json": {"schema": {"$ref": "#/components/schemas/PlanResponse"}}}},
          "202": {"description": "Accepted; poll the Location.", "headers": {"Location": {"schema": {"type": "string"}}},
                  "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Accepted"}}}},
          "400": {"$ref": "#/components/responses/Problem"},
          "411": {"$ref": "#/components/responses/Problem"},
          "413": {"$ref": "#/components/responses/Problem"},
          "415": {"$ref": "#/components/responses/Problem"},
          "422": {"$ref": "#/components/responses/Problem"},
          "503": {"$ref": "#/components/responses/Problem"},
          "504": {"$ref": "#/components/responses/Problem"}
        }
      },
      "get": {
        "summary": "The latest plans, newest first, without their paths.",
        "parameters": [{"name": "limit", "in": "query", "required": false, "schema": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 20}}],
        "responses": {
          "200": {"description": "Plans.", "content": {"application/json": {"schema": {"$ref": "#/components/schemas/PlanList"}}}},
          "400": {"$ref": "#/components/responses/Problem"}
        }
      }
    },
    "/v1/plans/{id}": {
      "parameters": [{"name": "id", "in": "path", "required": true, "schema": {"type": "string"}}],
      "get": {
        "summary": "One plan: its status, request, and result or error.",
        "responses": {
          "200": {"description": "The plan.", "content": {"application/json": {"schema": {"$ref": "#/components/schemas/PlanRecord"}}}},
          "404": {"$ref": "#/components/responses/Problem"}
        }
      },
      "delete": {
        "summary": "Delete a plan; a queued or running one is cancelled.",
        "responses": {
          "204": {"description": "Deleted."},
          "404": {"$ref": "#/components/responses/Problem"}
        }
      }
    },
    "/v1/plans/{id}/export": {
      "parameters": [{"name": "id", "in": "path", "required": true, "schema": {"type": "string"}}],
      "get": {
        "summary": "A done plan in a fleet format, rendered from its stored result (docs/exports.md); a cells map is rendered in 1 m cells from [0, 0].",
        "parameters": [
          {"name": "format", "in": "query", "required": true, "schema": {"type": "string", "enum": ["vda5050", "nav_path", "geojson", "csv"]}},
          {"name": "max_nodes", "in": "query", "required": false, "schema": {"type": "integer", "minimum": 1}, "description": "vda5050 only: the first N nodes of each order are its base (released), the rest its horizon."},
          {"name": "manufacturer", "in": "query", "required": false, "schema": {"type": "string", "minLength": 1, "maxLength": 100, "pattern": "^[^/+#\\u0000-\\u001f\\u007f]+$"}, "description": "vda5050 only: the orders' manufacturer (one MQTT topic level); empty when not given."}
        ],
        "responses": {
          "200": {"description": "The export, as a download (Content-Disposition: attachment; filename=\"ID-FORMAT.EXT\").",
                  "headers": {"Content-Disposition": {"schema": {"type": "string"}}},
                  "content": {"application/json": {"schema": {"type": "object"}, "description": "vda5050: {orders: [VDA 5050 2.0 order]}; nav_path: {paths: [{robot_id, path: nav_msgs/Path}]}"},
                              "application/geo+json": {"schema": {"type": "object"}, "description": "A FeatureCollection in WGS 84 [lon, lat] when the map has a georeference, else in map-frame metres; its coordinates_in member says which."},
                              "text/csv": {"schema": {"type": "string"}, "description": "robot,seq,x,y"}}},
          "400": {"$ref": "#/components/responses/Problem"},
          "404": {"$ref": "#/components/responses/Problem"},
          "409": {"$ref": "#/components/responses/Problem"}
        }
      }
    },
    "/healthz": {
      "get": {"summary": "Liveness.", "responses": {"200": {"description": "Alive.", "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Status"}}}}}}
    },
    "/readyz": {
      "get": {"summary": "Readiness: 503 while starting or draining.", "responses": {
        "200": {"description": "Ready.", "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Status"}}}},
        "503": {"$ref": "#/components/responses/Problem"}}}
    },
    "/metrics": {
      "get": {"summary": "Prometheus text exposition (names start with gridsweep_).", "responses": {"200": {"description": "Metrics.", "content": {"text/plain": {"schema": {"type": "string"}}}}}}
    },
    "/openapi.json": {
      "get": {"summary": "This document.", "responses": {"200": {"description": "OpenAPI 3.1.", "content": {"application/json": {"schema": {"type": "object"}}}}}}
    },
    "/": {
      "get": {"summary": "The web viewer (static files from the web directory).", "responses": {"200": {"description": "HTML.", "content": {"text/html": {"schema": {"type": "string"}}}}, "404": {"$ref": "#/components/responses/Problem"}}}
    }
  },
  "components": {
    "responses": {
      "Problem": {"description": "An RFC 9457 problem document.", "content": {"application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}}}
    },
    "schemas": {
      "Cell": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2, "description": "[row, col], zero-based."},
      "CellsMap": {
        "type": "object",
        "required": ["rows", "cols", "cells"],
        "additionalProperties": false,
        "properties": {"rows": {"type": "integer", "minimum": 1}, "cols": {"type": "integer", "minimum": 1},
                       "cells": {"type": "array", "items": {"type": "string", "pattern": "^[.#]*$"}, "description": "One string per row, row 0 at the top: '.' free, '#' obstacle."}}
      },
      "Origin": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3, "description": "[x, y, yaw] of the map's lower-left corner, metres and radians."},
      "OccupancyMap": {
        "type": "object",
        "description": "nav_msgs/OccupancyGrid: data row-major, row 0 at the bottom; p = value / 100, above occupied_thresh an obstacle, below free_thresh free, else (and -1) unknown.",
        "required": ["width", "height", "resolution", "origin", "data"],
        "additionalProperties": false,
        "properties": {
          "width": {"type": "integer", "minimum": 1}, "height": {"type": "integer", "minimum": 1},
          "resolution": {"type": "number", "minimum": 0.0001, "maximum": 1000, "description": "Metres per pixel."},
          "origin": {"$ref": "#/components/schemas/Origin"},
          "data": {"type": "array", "items": {"type": "integer", "minimum": -1, "maximum": 100}},
          "occupied_thresh": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.65},
          "free_thresh": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.25}
        }
      },
      "ImageMap": {
        "type": "object",
        "description": "A ROS map_server image (PGM P5 or P2, 8 or 16 bit, row 0 at the top) with its YAML fields, applied as nav2's map_server applies them (docs/maps.md).",
        "required": ["pgm_base64", "resolution", "origin"],
        "additionalProperties": false,
        "properties": {
          "pgm_base64": {"type": "string", "contentEncoding": "base64", "contentMediaType": "image/x-portable-graymap"},
          "resolution": {"type": "number", "minimum": 0.0001, "maximum": 1000, "description": "Metres per pixel."},
          "origin": {"$ref": "#/components/schemas/Origin"},
          "negate": {"oneOf": [{"type": "integer", "enum": [0, 1]}, {"type": "boolean"}], "default": 0},
          "occupied_thresh": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.65},
          "free_thresh": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.25},
          "mode": {"type": "string", "enum": ["trinary", "scale", "raw"], "default": "trinary"}
        }
      },
      "WorldMap": {
        "type": "object",
        "description": "A map in metres, resampled to square coverage cells: a cell is free only when every pixel under it is free; cells past the map's edge are blocked.",
        "additionalProperties": false,
        "oneOf": [{"required": ["occupancy"]}, {"required": ["image"]}],
        "properties": {
          "occupancy": {"$ref": "#/components/schemas/OccupancyMap"},
          "image": {"$ref": "#/components/schemas/ImageMap"},
          "coverage_cell_m": {"type": "number", "minimum": 0.0001, "maximum": 1000, "description": "Side of a coverage cell; the map's resolution by default."},
          "unknown_is": {"type": "string", "enum": ["obstacle", "free"], "default": "obstacle"},
          "frame_id": {"type": "string", "pattern": "^[A-Za-z0-9_./:-]{1,100}$", "default": "map"},
          "georeference": {"$ref": "#/components/schemas/Georeference"}
        }
      },
      "Georeference": {
        "type": "object",
        "description": "Where the map frame lies on the Earth: the WGS 84 position of its origin (x = y = 0) and the compass bearing of its +x axis. With it, the geojson export is in WGS 84 longitude and latitude (docs/exports.md).",
        "additionalProperties": false,
        "required": ["latitude", "longitude"],
        "properties": {
          "latitude": {"type": "number", "minimum": -85, "maximum": 85, "description": "Degrees north."},
          "longitude": {"type": "number", "minimum": -180, "maximum": 180, "description": "Degrees east."},
          "heading": {"type": "number", "minimum": -360, "maximum": 360, "default": 90, "description": "Degrees clockwise from true north of the map frame's +x axis; 90 = +x east (ENU)."}
        }
      },
      "RobotRequest": {
        "type": "object",
        "required": ["id"],
        "additionalProperties": false,
        "description": "Exactly one of start and position; position, speed_m_per_s and turn_time_s only with a map in world units.",
        "properties": {
          "id": {"type": "string", "minLength": 1, "maxLength": 100},
          "start": {"$ref": "#/components/schemas/Cell"},
          "position": {"type": "object", "required": ["x", "y"], "additionalProperties": false,
                       "properties": {"x": {"type": "number"}, "y": {"type": "number"}}, "description": "Metres in the map frame, snapped to its coverage cell."},
          "speed": {"type": "number", "minimum": 0.001, "maximum": 1000, "description": "Cells per unit time; only ratios matter."},
          "speed_m_per_s": {"type": "number", "minimum": 0.001, "maximum": 100},
          "turn_time_s": {"type": "number", "minimum": 0, "maximum": 86400, "default": 0}
        }
      },
      "PlanRequest": {
        "type": "object",
        "required": ["map", "robots"],
        "properties": {
          "map": {"oneOf": [{"$ref": "#/components/schemas/CellsMap"}, {"$ref": "#/components/schemas/WorldMap"}]},
          "robots": {"type": "array", "items": {"$ref": "#/components/schemas/RobotRequest"}},
          "options": {"type": "object", "properties": {
            "partitioner": {"type": "string", "enum": ["rpep", "darp", "voronoi"]},
            "k1": {"type": "number"}, "k2": {"type": "number"}, "supplemental_paths": {"type": "integer"},
            "seed": {"type": "integer"}, "timeout_ms": {"type": "integer"}, "unreachable": {"type": "string", "enum": ["reject", "ignore"]},
            "threads": {"type": "integer", "minimum": 1, "maximum": 64, "default": 1,
                        "description": "threads the refinement may use; the plan is the same whatever the count"}}}
        }
      },
      "RobotPlan": {
        "type": "object",
        "required": ["id", "start", "area_cells", "path", "length", "turns"],
        "properties": {
          "id": {"type": "string"}, "start": {"$ref": "#/components/schemas/Cell"}, "area_cells": {"type": "integer"},
          "path": {"type": "array", "items": {"$ref": "#/components/schemas/Cell"}}, "length": {"type": "integer"}, "turns": {"type": "integer"},
          "waypoints": {"type": "array", "items": {"type": "array", "items": {"type": "number"}}, "description": "World-unit maps: [x, y] metres, cell centres where the path turns."},
          "path_length_m": {"type": "number"}, "estimated_duration_s": {"type": "number"}
        }
      },
      "RobotSummary": {
        "type": "object",
        "required": ["id", "start", "area_cells", "length", "turns"],
        "properties": {"id": {"type": "string"}, "start": {"$ref": "#/components/schemas/Cell"}, "area_cells": {"type": "integer"}, "length": {"type": "integer"}, "turns": {"type": "integer"}}
      },
      "PlanMetrics": {
        "type": "object",
        "required": ["free_cells", "robots", "llp", "tpt", "lower_bound", "llp_ratio", "total_length"],
        "properties": {
          "free_cells": {"type": "integer"}, "robots": {"type": "integer"}, "llp": {"type": "integer"}, "tpt": {"type": "integer"},
          "lower_bound": {"type": "integer"}, "llp_ratio": {"type": "number"}, "total_length": {"type": "integer"},
          "partition_ms": {"type": "number"}, "path_ms": {"type": "number"}, "total_ms": {"type": "number"},
          "makespan_m": {"type": "number"}, "lower_bound_m": {"type": "number"}, "area_m2": {"type": "number"},
          "refine_stopped_by": {"type": "string", "enum": ["converged", "iteration_budget", "time_limit", "deadline"],
                                "description": "what ended the refinement; absent when refine is false"},
          "refine_iterations_run": {"type": "integer", "description": "iterations the refinement spent; absent when refine is false"},
          "first_partition": {"type": "string", "enum": ["rpep", "darp", "voronoi", "compact"],
                              "description": "the partition the refinement started from: options.partitioner's, or on maps too large to search more than one start the compact split; absent when refine is false"}
        }
      },
      "Algorithm": {
        "type": "object",
        "required": ["partitioner", "path_planner"],
        "properties": {"partitioner": {"type": "string"}, "path_planner": {"type": "string"}, "k1": {"type": "number"}, "k2": {"type": "number"},
                       "supplemental_paths": {"type": "integer"}, "seed": {"type": "integer"}}
      },
      "PlanResult": {
        "type": "object",
        "required": ["robots", "assignment", "metrics", "algorithm"],
        "properties": {
          "robots": {"type": "array", "items": {"$ref": "#/components/schemas/RobotPlan"}},
          "assignment": {"type": "array", "items": {"type": "array", "items": {"type": "integer"}}},
          "metrics": {"$ref": "#/components/schemas/PlanMetrics"},
          "algorithm": {"$ref": "#/components/schemas/Algorithm"},
          "map_frame": {"$ref": "#/components/schemas/MapFrame"}
        }
      },
      "MapFrame": {
        "type": "object",
        "description": "World-unit maps only: where the coverage grid lies in the map frame (origin = pose of the lower-left corner).",
        "required": ["frame_id", "coverage_cell_m", "origin", "rows", "cols"],
        "properties": {"frame_id": {"type": "string"}, "coverage_cell_m": {"type": "number"},
                       "origin": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
                       "rows": {"type": "integer"}, "cols": {"type": "integer"},
                       "georeference": {"$ref": "#/components/schemas/Georeference"}}
      },
      "PlanResponse": {
        "allOf": [{"$ref": "#/components/schemas/PlanResult"}, {"type": "object", "required": ["id"], "properties": {"id": {"type": "string"}}}]
      },
      "PlanStatus": {"type": "string", "enum": ["queued", "running", "done", "failed"]},
      "Accepted": {
        "type": "object",
        "required": ["id", "status", "submitted_at"],
        "properties": {"id": {"type": "string"}, "status": {"$ref": "#/components/schemas/PlanStatus"}, "submitted_at": {"type": "string", "format": "date-time"}}
      },
      "PlanRecord": {
        "type": "object",
        "required": ["id", "status", "submitted_at", "finished_at", "request"],
        "properties": {
          "id": {"type": "string"}, "status": {"$ref": "#/components/schemas/PlanStatus"},
          "submitted_at": {"type": "string", "format": "date-time"},
          "finished_at": {"type": ["string", "null"], "format": "date-time"},
          "request": {"$ref": "#/components/schemas/PlanRequest"},
          "result": {"$ref": "#/components/schemas/PlanResponse"},
          "error": {"$ref": "#/components/schemas/Problem"}
        }
      },
      "PlanSummary": {
        "type": "object",
        "required": ["id", "status", "submitted_at", "finished_at"],
        "properties": {
          "id": {"type": "string"}, "status": {"$ref": "#/components/schemas/PlanStatus"},
          "submitted_at": {"type": "string", "format": "date-time"},
          "finished_at": {"type": ["string", "null"], "format": "date-time"},
          "summary": {"type": "object", "required": ["metrics", "algorithm", "robots"], "properties": {
            "metrics": {"$ref": "#/components/schemas/PlanMetrics"}, "algorithm": {"$ref": "#/components/schemas/Algorithm"},
            "robots": {"type": "array", "items": {"$ref": "#/components/schemas/RobotSummary"}}}},
          "error": {"$ref": "#/components/schemas/Problem"}
        }
      },
      "PlanList": {
        "type": "object",
        "required": ["plans"],
        "properties": {"plans": {"type": "array", "items": {"$ref": "#/components/schemas/PlanSummary"}}}
      },
      "Status": {"type": "object", "required": ["status"], "properties": {"status": {"type": "string"}}},
      "Problem": {
        "type": "object",
        "required": ["type", "title", "status", "detail"],
        "properties": {
          "type": {"type": "string"}, "title": {"type": "string"}, "status": {"type": "integer"}, "detail": {"type": "string"},
          "errors": {"type": "array", "items": {"type": "object", "required": ["path", "message"], "properties": {"path": {"type": "string"}, "message": {"type": "string"}}}}
        }
      }
    }
  }
})openapi";

}  // namespace

std::string_view openapi_document() { return kDocument; }

}  // namespace gridsweep::api
