// Maps in metres (DESIGN.md "Maps in world units"): the map_server YAML, the
// PGM it names, OccupancyGrid data, and the frame that ties a grid's cells
// to metres. The page decodes a map only to draw it and to place robots on
// it; the coverage grid is the server's to make, and its answer is what the
// page draws once a plan comes back.

export class MapFileError extends Error {}

// The server's defaults (DESIGN.md), so that a YAML without thresholds is
// drawn the way the server will read it.
export const kDefaultOccupiedThresh = 0.65;
export const kDefaultFreeThresh = 0.25;
export const kMapModes = ['trinary', 'scale', 'raw'];
// Decoding a larger image would stall the page; the server has its own
// limit on the decoded map, checked before planning.
const kMaxImagePixels = 25_000_000;

// ---------------------------------------------------------------- map_server YAML

// A bare scalar: a number, true/false, or a string (quoted or not).
function yaml_scalar(text) {
  const quoted = /^(['"])(.*)\1$/.exec(text);
  if (quoted) return quoted[2];
  if (/^(true|yes|on)$/i.test(text)) return true;
  if (/^(false|no|off)$/i.test(text)) return false;
  if (text !== '' && Number.isFinite(Number(text))) return Number(text);
  return text;
}

function yaml_value(text, key, line_number) {
  if (text.startsWith('[')) {
    if (!text.endsWith(']')) throw new MapFileError(`Line ${line_number}: the list of "${key}" does not end with "]" on the same line.`);
    const inner = text.slice(1, -1).trim();
    return inner === '' ? [] : inner.split(',').map((item) => yaml_scalar(item.trim()));
  }
  if (text.startsWith('{')) throw new MapFileError(`Line ${line_number}: "${key}" holds a mapping, which a map_server YAML never does.`);
  return yaml_scalar(text);
}

// A comment starts at a # that begins the line or follows a space, outside
// quotes: enough for the few scalars of a map_server file.
function strip_comment(line) {
  let quote = null;
  for (let i = 0; i < line.length; ++i) {
    const ch = line[i];
    if (quote) {
      if (ch === quote) quote = null;
    } else if (ch === '"' || ch === "'") {
      quote = ch;
    } else if (ch === '#' && (i === 0 || /\s/.test(line[i - 1]))) {
      return line.slice(0, i);
    }
  }
  return line;
}

// The flat `key: value` lines of a map_server YAML; anything else (block
// lists, nesting, several documents) is named with its line number.
export function parse_yaml_lines(text) {
  const fields = {};
  text.split(/\r?\n/).forEach((raw, index) => {
    const line_number = index + 1;
    const line = strip_comment(raw).trimEnd();
    if (line.trim() === '' || line.trim() === '---' || line.trim() === '...') return;
    if (/^\s/.test(line)) {
      throw new MapFileError(`Line ${line_number}: indented lines (block lists, nested keys) are not read; write lists as [a, b, c] on the key's line.`);
    }
    const match = /^([A-Za-z_][\w-]*)\s*:(?:\s+(.*)|\s*)$/.exec(line);
    if (!match) throw new MapFileError(`Line ${line_number}: "${line.trim()}" is not a "key: value" line.`);
    const [, key, value = ''] = match;
    if (value.trim() === '') {
      throw new MapFileError(`Line ${line_number}: "${key}" has no value on its line (block lists and nested keys are not read).`);
    }
    if (key in fields) throw new MapFileError(`Line ${line_number}: "${key}" is given twice.`);
    fields[key] = yaml_value(value.trim(), key, line_number);
  });
  return fields;
}

function require_number(fields, key, { positive = false, unit = false } = {}) {
  const value = fields[key];
  if (typeof value !== 'number') throw new MapFileError(`"${key}" must be a number, got ${JSON.stringify(value ?? null)}.`);
  if (positive && !(value > 0)) throw new MapFileError(`"${key}" must be above 0, got ${value}.`);
  if (unit && (value < 0 || value > 1)) throw new MapFileError(`"${key}" must lie between 0 and 1, got ${value}.`);
  return value;
}

// The fields of `map.image` a map_server YAML gives (all but the pixels),
// and the image file it names. Thresholds it leaves out are left out of the
// request too, so the server's defaults apply.
export function read_map_yaml(text) {
  const fields = parse_yaml_lines(text);
  if (typeof fields.image !== 'string' || fields.image === '') {
    throw new MapFileError('"image" must name the map\'s image file (image: map.pgm).');
  }
  const image = { resolution: require_number(fields, 'resolution', { positive: true }) };
  const origin = fields.origin;
  if (!Array.isArray(origin) || origin.length !== 3 || !origin.every((v) => typeof v === 'number')) {
    throw new MapFileError(`"origin" must be [x, y, yaw] (three numbers), got ${JSON.stringify(origin ?? null)}.`);
  }
  image.origin = origin;
  if ('negate' in fields) {
    const negate = fields.negate;
    if (negate !== 0 && negate !== 1 && typeof negate !== 'boolean') throw new MapFileError(`"negate" must be 0 or 1, got ${JSON.stringify(negate)}.`);
    image.negate = Number(negate);
  }
  if ('occupied_thresh' in fields) image.occupied_thresh = require_number(fields, 'occupied_thresh', { unit: true });
  if ('free_thresh' in fields) image.free_thresh = require_number(fields, 'free_thresh', { unit: true });
  if ('mode' in fields) {
    if (!kMapModes.includes(fields.mode)) throw new MapFileError(`"mode" must be one of ${kMapModes.join(', ')}, got ${JSON.stringify(fields.mode)}.`);
    image.mode = fields.mode;
  }
  const known = new Set(['image', 'resolution', 'origin', 'negate', 'occupied_thresh', 'free_thresh', 'mode']);
  const ignored = Object.keys(fields).filter((key) => !known.has(key));
  return { image_file: fields.image, image, ignored };
}

// ---------------------------------------------------------------- PGM

// Reads the header of a binary (P5) or ASCII (P2) PGM and its pixels,
// row 0 at the top as in the file.
export function decode_pgm(bytes) {
  let at = 0;
  const skip_space_and_comments = () => {
    for (;;) {
      while (at < bytes.length && /\s/.test(String.fromCharCode(bytes[at]))) ++at;
      if (bytes[at] !== 0x23) return;
      while (at < bytes.length && bytes[at] !== 0x0a && bytes[at] !== 0x0d) ++at;
    }
  };
  const read_token = (what) => {
    skip_space_and_comments();
    const begin = at;
    while (at < bytes.length && !/\s/.test(String.fromCharCode(bytes[at])) && bytes[at] !== 0x23) ++at;
    if (at === begin) throw new MapFileError(`The PGM ends before its ${what}.`);
    return String.fromCharCode(...bytes.subarray(begin, at));
  };
  const read_int = (what, low, high) => {
    const token = read_token(what);
    const value = Number(token);
    if (!/^\d+$/.test(token) || value < low || value > high) throw new MapFileError(`The PGM's ${what} must be a whole number from ${low} to ${high}, got "${token}".`);
    return value;
  };
  const magic = String.fromCharCode(...bytes.subarray(0, 2));
  if (magic !== 'P5' && magic !== 'P2') throw new MapFileError(`The image is not a PGM: it starts with "${magic}", not P5 or P2.`);
  at = 2;
  const width = read_int('width', 1, 1e9);
  const height = read_int('height', 1, 1e9);
  const maxval = read_int('maxval', 1, 65535);
  if (width * height > kMaxImagePixels) throw new MapFileError(`The PGM has ${width}×${height} pixels; the page draws at most ${kMaxImagePixels}.`);
  const values = new Uint16Array(width * height);
  if (magic === 'P5') {
    at += 1; // the one whitespace byte that ends the header
    const depth = maxval < 256 ? 1 : 2;
    const needed = width * height * depth;
    if (bytes.length - at < needed) throw new MapFileError(`The PGM is truncated: ${width}×${height} pixels need ${needed} bytes, it holds ${Math.max(0, bytes.length - at)}.`);
    for (let i = 0; i < values.length; ++i) {
      values[i] = depth === 1 ? bytes[at + i] : (bytes[at + 2 * i] << 8) | bytes[at + 2 * i + 1];
      if (values[i] > maxval) throw new MapFileError(`Pixel ${i} of the PGM is ${values[i]}, above its maxval ${maxval}.`);
    }
  } else {
    for (let i = 0; i < values.length; ++i) values[i] = read_int(`pixel ${i}`, 0, maxval);
  }
  return { width, height, maxval, values };
}

// ---------------------------------------------------------------- occupancy

const kFree = 0;
const kOccupied = 1;
const kUnknown = 2;

function classify_occupancy(value, thresholds) {
  if (value < 0 || value > 100) return kUnknown;
  const p = value / 100;
  if (p > (thresholds.occupied_thresh ?? kDefaultOccupiedThresh)) return kOccupied;
  if (p < (thresholds.free_thresh ?? kDefaultFreeThresh)) return kFree;
  return kUnknown;
}

// map_server's reading of one pixel, in the server's arithmetic (so that a
// grey level on a threshold falls the same side): occupancy from the grey
// level (dark is occupied unless negated), then the two thresholds; `raw`
// takes the level, on a 0-255 scale, as an OccupancyGrid value.
function classify(value, maxval, image) {
  const shade = value / maxval;
  if ((image.mode ?? 'trinary') === 'raw') return classify_occupancy(Math.round(shade * 255), image);
  const p = image.negate ? shade : 1 - shade;
  if (p > (image.occupied_thresh ?? kDefaultOccupiedThresh)) return kOccupied;
  if (p < (image.free_thresh ?? kDefaultFreeThresh)) return kFree;
  return kUnknown;
}

function blocked(kind, unknown_is) {
  return kind === kOccupied || (kind === kUnknown && unknown_is !== 'free') ? 1 : 0;
}

// The map at its own resolution as the editor's grid: row 0 at the top,
// 1 where a robot cannot be, and the frame of its pixels.
export function pixel_grid(map) {
  const unknown_is = map.unknown_is ?? 'obstacle';
  if (map.image) {
    const pgm = decode_pgm(base64_to_bytes(map.image.pgm_base64 ?? ''));
    const obstacles = new Uint8Array(pgm.values.length);
    for (let i = 0; i < obstacles.length; ++i) obstacles[i] = blocked(classify(pgm.values[i], pgm.maxval, map.image), unknown_is);
    return { rows: pgm.height, cols: pgm.width, obstacles, frame: pixel_frame(map.image, pgm.height, pgm.width) };
  }
  const occupancy = map.occupancy;
  if (occupancy && Array.isArray(occupancy.data)) {
    const { width, height } = occupancy;
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1 || occupancy.data.length !== width * height) {
      throw new MapFileError(`The occupancy grid's data holds ${occupancy.data.length} values, not width × height.`);
    }
    if (width * height > kMaxImagePixels) throw new MapFileError(`The occupancy grid has ${width}×${height} cells; the page draws at most ${kMaxImagePixels}.`);
    const obstacles = new Uint8Array(width * height);
    // OccupancyGrid rows run from the bottom up, the editor's from the top.
    for (let r = 0; r < height; ++r) {
      const source = (height - 1 - r) * width;
      for (let c = 0; c < width; ++c) obstacles[r * width + c] = blocked(classify_occupancy(occupancy.data[source + c], occupancy), unknown_is);
    }
    return { rows: height, cols: width, obstacles, frame: pixel_frame(occupancy, height, width) };
  }
  throw new MapFileError('The map holds neither "cells", "image" nor "occupancy".');
}

// The coverage grid of a plan's answer as the editor's grid: cells of no
// robot (obstacles, and cells left out as unreachable) are blocked.
export function coverage_grid(response, map) {
  const { assignment } = response;
  const rows = assignment.length;
  const cols = rows ? assignment[0].length : 0;
  const obstacles = new Uint8Array(rows * cols);
  assignment.forEach((line, r) => line.forEach((owner, c) => (obstacles[r * cols + c] = owner < 0 ? 1 : 0)));
  return { rows, cols, obstacles, frame: frame_from_response(response, map) };
}

// ---------------------------------------------------------------- frames

// The JS twin of core/world/map_frame: `origin` is the pose of the grid's
// lower-left corner, row 0 is the top row.
export function pixel_frame(source, rows, cols) {
  const origin = Array.isArray(source.origin) ? source.origin : [0, 0, 0];
  return { cell_m: source.resolution, origin: [origin[0] ?? 0, origin[1] ?? 0, origin[2] ?? 0], rows, cols };
}

export function frame_from_response(response, map) {
  const frame = response.map_frame;
  if (frame) return { cell_m: frame.coverage_cell_m, origin: frame.origin, rows: frame.rows, cols: frame.cols, frame_id: frame.frame_id };
  // A server without the metres figures: the frame follows from the request.
  const source = map.image ?? map.occupancy ?? {};
  const rows = response.assignment.length;
  return { ...pixel_frame(source, rows, rows ? response.assignment[0].length : 0), cell_m: map.coverage_cell_m ?? source.resolution };
}

export function cell_centre(frame, [r, c]) {
  const x = (c + 0.5) * frame.cell_m;
  const y = (frame.rows - r - 0.5) * frame.cell_m;
  const [ox, oy, yaw] = frame.origin;
  const cos = Math.cos(yaw);
  const sin = Math.sin(yaw);
  return [ox + cos * x - sin * y, oy + sin * x + cos * y];
}

export function cell_at(frame, [x, y]) {
  const [ox, oy, yaw] = frame.origin;
  const cos = Math.cos(yaw);
  const sin = Math.sin(yaw);
  const dx = x - ox;
  const dy = y - oy;
  const col = Math.floor((cos * dx + sin * dy) / frame.cell_m);
  const from_bottom = Math.floor((-sin * dx + cos * dy) / frame.cell_m);
  if (!Number.isFinite(col) || !Number.isFinite(from_bottom)) return null;
  if (col < 0 || col >= frame.cols || from_bottom < 0 || from_bottom >= frame.rows) return null;
  return [frame.rows - 1 - from_bottom, col];
}

// Metres written with a micrometre's precision, so that requests do not
// carry 0.30000000000000004.
export function round_m(value) {
  return Number(value.toFixed(6));
}

// ---------------------------------------------------------------- base64

export function bytes_to_base64(bytes) {
  let text = '';
  const chunk = 0x8000;
  for (let i = 0; i < bytes.length; i += chunk) text += String.fromCharCode(...bytes.subarray(i, i + chunk));
  return btoa(text);
}

export function base64_to_bytes(text) {
  let binary;
  try {
    binary = atob(text);
  } catch {
    throw new MapFileError('"pgm_base64" is not valid base64.');
  }
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
