// A georeferenced GeoJSON export is RFC 7946 WGS 84 [lon, lat] within the
// error bound docs/exports.md states, checked against an independent
// geodesic solver (GeographicLib's, npm `geographiclib-geodesic`, installed
// in tests/web by scripts/setup.sh): each position of `gridsweep plan
// --format geojson` on a map with map.georeference must lie where the
// geodesic from the origin, along the map point's bearing and over its
// distance, ends. The same map without a georeference must say that it is in
// map-frame metres.
//
//   node geojson_wgs84.test.mjs --gridsweep BIN --node-modules DIR
//
// Exits 77 (a ctest skip) when geographiclib-geodesic is not installed.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { arg, Checks, require_or_skip } from './node_checks.mjs';

const gridsweep = arg('--gridsweep');
const modules = arg('--node-modules');

const wgs84 = require_or_skip(modules, 'geographiclib-geodesic').Geodesic.WGS84;
const checks = new Checks();
const check = (ok, what) => checks.check(ok, what);

// docs/exports.md: at most 0.25 m within 1 km up to 70 degrees of latitude,
// growing with the square of the distance; plus the 1e-9 degree rounding.
function allowed_error_m(distance_m) {
  return 0.25 * (distance_m / 1000) ** 2 + 0.001;
}

function positions(collection) {
  const all = [];
  for (const feature of collection.features) {
    const { type, coordinates } = feature.geometry;
    if (type === 'LineString') all.push(...coordinates);
    if (type === 'MultiPolygon') for (const polygon of coordinates) for (const ring of polygon) all.push(...ring);
  }
  return all;
}

// A 1 km x 0.8 km hall in 20 m cells with a few racks, its map frame's
// origin at the lower-left corner turned by 0.4 rad.
function request(georeference) {
  const width = 50;
  const height = 40;
  const data = Array.from({ length: width * height }, (_, i) => {
    const col = i % width;
    const row = Math.floor(i / width);
    return row % 8 === 4 && col % 10 > 2 && col % 10 < 8 ? 100 : 0;
  });
  const map = { occupancy: { width, height, resolution: 20, origin: [-300, -200, 0.4], data } };
  if (georeference) map.georeference = georeference;
  const at = (col, row) => {
    const x = (col + 0.5) * 20;
    const y = (row + 0.5) * 20;
    return { x: -300 + x * Math.cos(0.4) - y * Math.sin(0.4), y: -200 + x * Math.sin(0.4) + y * Math.cos(0.4) };
  };
  return { map, robots: [{ id: 'north', position: at(1, 38) }, { id: 'south', position: at(48, 1) }] };
}

const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'gridsweep-geo-'));
function export_geojson(body, name) {
  const file = path.join(scratch, `${name}.json`);
  fs.writeFileSync(file, JSON.stringify(body));
  return JSON.parse(execFileSync(gridsweep, ['plan', '--format', 'geojson', file], { encoding: 'utf8' }));
}

const metres = export_geojson(request(null), 'metres');
check(metres.coordinates_in === 'map_frame_m', `without a georeference: coordinates_in ${metres.coordinates_in}`);
check(metres.map_frame?.units === 'm' && !('georeference' in metres.map_frame), 'without: map_frame in metres');
const frame_points = positions(metres);
check(frame_points.length > 100, `positions to compare: ${frame_points.length}`);

for (const place of [
  { latitude: 0, longitude: 0, heading: 90 },
  { latitude: 48.1374, longitude: 11.5755, heading: 90 },
  { latitude: -33.9, longitude: 151.2, heading: 0 },
  { latitude: 59.33, longitude: 18.07, heading: 213.5 },
  { latitude: 70, longitude: -179.5, heading: -45 },
]) {
  const name = `${place.latitude},${place.longitude} heading ${place.heading}`;
  const geo = export_geojson(request(place), `geo-${checks.passed + checks.failed}`);
  check(geo.coordinates_in === 'wgs84_lon_lat_deg', `${name}: coordinates_in ${geo.coordinates_in}`);
  const echoed = geo.map_frame.georeference ?? {};
  check(['latitude', 'longitude', 'heading'].every((key) => echoed[key] === place[key]), `${name}: map_frame.georeference`);
  const lon_lat = positions(geo);
  check(lon_lat.length === frame_points.length, `${name}: as many positions as in metres`);
  let worst = 0;
  let worst_distance = 0;
  let within = true;
  for (let i = 0; i < lon_lat.length; ++i) {
    const [x, y] = frame_points[i];
    const distance = Math.hypot(x, y);
    // The map point's compass bearing: the heading of +x, less its angle
    // counter-clockwise from +x.
    const bearing = place.heading - (Math.atan2(y, x) * 180) / Math.PI;
    const expected = wgs84.Direct(place.latitude, place.longitude, bearing, distance);
    const [lon, lat] = lon_lat[i];
    const error = wgs84.Inverse(lat, lon, expected.lat2, expected.lon2).s12;
    if (error > worst) {
      worst = error;
      worst_distance = distance;
    }
    if (within && error > allowed_error_m(distance)) {
      within = false;
      console.log(`${name}: [${x}, ${y}] m is ${error.toFixed(4)} m off at ${distance.toFixed(0)} m`);
    }
  }
  check(within, `${name}: every position within the bound`);
  console.log(`${name}: worst ${worst.toFixed(4)} m at ${worst_distance.toFixed(0)} m from the origin`);
}
fs.rmSync(scratch, { recursive: true, force: true });

checks.finish();
