// Unit tests of web/world.js, the page's reading of map_server files, run
// by node alone (no browser): the YAML reader and its messages, the PGM
// decoder (P5 and P2, 8 and 16 bit), map_server's pixel rules, and the cell
// <-> metres frame.
//
//   node world.test.mjs [--web-dir DIR]

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const kHere = path.dirname(fileURLToPath(import.meta.url));
const index = process.argv.indexOf('--web-dir');
const kWebDir = path.resolve(index > 0 ? process.argv[index + 1] : path.join(kHere, '..', '..', 'web'));
const world = await import(pathToFileURL(path.join(kWebDir, 'world.js')).href);

// One byte a character, so that '\xff' is the byte 255.
const ascii = (text) => new Uint8Array(Buffer.from(text, 'latin1'));

function pgm_base64(header, pixels) {
  return Buffer.concat([Buffer.from(header, 'ascii'), Buffer.from(pixels)]).toString('base64');
}

test('a map_server YAML gives the fields of map.image', () => {
  const yaml = [
    '# a map',
    'image: maps/room.pgm',
    'resolution: 0.05',
    'origin: [-10.0, -5.5, 0.0]  # lower-left pixel',
    'negate: 1',
    'occupied_thresh: 0.65',
    'free_thresh: 0.196',
    'mode: scale',
    'cost_translation_table: x',
  ].join('\n');
  const read = world.read_map_yaml(yaml);
  assert.equal(read.image_file, 'maps/room.pgm');
  assert.deepEqual(read.image, { resolution: 0.05, origin: [-10, -5.5, 0], negate: 1, occupied_thresh: 0.65, free_thresh: 0.196, mode: 'scale' });
  assert.deepEqual(read.ignored, ['cost_translation_table']);
});

test('fields a YAML leaves out are left out, so the server\'s defaults apply', () => {
  const read = world.read_map_yaml('image: "a b.pgm"\nresolution: 1\norigin: [0, 0, 0]\n');
  assert.equal(read.image_file, 'a b.pgm');
  assert.deepEqual(read.image, { resolution: 1, origin: [0, 0, 0] });
});

test('what the YAML reader cannot read is named, with the line', () => {
  const cases = [
    ['image: a.pgm\nresolution: 0.05\norigin:\n  - 0\n  - 0\n  - 0\n', /^Line 3: "origin" has no value on its line/],
    ['image a.pgm\n', /^Line 1: "image a.pgm" is not a "key: value" line/],
    ['image: a.pgm\nimage: b.pgm\n', /^Line 2: "image" is given twice/],
    ['image: a.pgm\nresolution: 0.05\norigin: [0, 0\n', /^Line 3: the list of "origin" does not end/],
    ['image: a.pgm\nresolution: fine\norigin: [0, 0, 0]\n', /"resolution" must be a number, got "fine"/],
    ['image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n', /"resolution" must be above 0/],
    ['image: a.pgm\nresolution: 1\norigin: [0, 0]\n', /"origin" must be \[x, y, yaw\]/],
    ['image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\n', /"negate" must be 0 or 1/],
    ['image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nfree_thresh: 1.5\n', /"free_thresh" must lie between 0 and 1/],
    ['image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: fancy\n', /"mode" must be one of trinary, scale, raw/],
    ['resolution: 1\norigin: [0, 0, 0]\n', /"image" must name the map's image file/],
  ];
  for (const [yaml, message] of cases) {
    assert.throws(() => world.read_map_yaml(yaml), (error) => error instanceof world.MapFileError && message.test(error.message), yaml);
  }
});

test('binary and ASCII PGMs of 8 and 16 bits decode, row 0 first', () => {
  const p5 = world.decode_pgm(ascii('P5\n# comment\n3 2\n255\n\x00\x7f\xff\x01\x02\x03'));
  assert.deepEqual({ ...p5, values: [...p5.values] }, { width: 3, height: 2, maxval: 255, values: [0, 127, 255, 1, 2, 3] });
  const wide = world.decode_pgm(new Uint8Array([...ascii('P5 2 1 65535 '), 0x12, 0x34, 0xff, 0xff]));
  assert.deepEqual([...wide.values], [0x1234, 0xffff]);
  const p2 = world.decode_pgm(ascii('P2\n2 2\n# grey\n1000\n0 1000\n500 7\n'));
  assert.deepEqual([...p2.values], [0, 1000, 500, 7]);
});

test('malformed PGMs are refused with what is wrong', () => {
  const cases = [
    [ascii('P6\n1 1\n255\n\x00\x00\x00'), /not a PGM: it starts with "P6"/],
    [ascii('P5\n4 2\n255\n\x00\x00'), /truncated: 4×2 pixels need 8 bytes, it holds 2/],
    [ascii('P5\n0 2\n255\n'), /width must be a whole number from 1/],
    [ascii('P5\n2 2\n70000\n'), /maxval must be a whole number from 1 to 65535/],
    [ascii('P5\n2 1\n10\n\x05\x0b'), /Pixel 1 of the PGM is 11, above its maxval 10/],
    [ascii('P2\n2 1\n255\n3'), /ends before its pixel 1/],
    [ascii('P5\n2'), /ends before its height/],
  ];
  for (const [bytes, message] of cases) {
    assert.throws(() => world.decode_pgm(bytes), (error) => error instanceof world.MapFileError && message.test(error.message), message.source);
  }
});

test('pixels are read by map_server\'s rules: thresholds, negate, raw, unknown_is', () => {
  // Grey levels 254 (free), 0 (occupied), 128 (unknown), 205 (p 0.196).
  const base64 = pgm_base64('P5 4 1 255 ', [254, 0, 128, 205]);
  const obstacles = (image, unknown_is) => [...world.pixel_grid({ image: { pgm_base64: base64, resolution: 1, origin: [0, 0, 0], ...image }, unknown_is }).obstacles];
  assert.deepEqual(obstacles({}), [0, 1, 1, 0], 'defaults 0.65 / 0.25: 205 is free');
  assert.deepEqual(obstacles({ free_thresh: 0.196 }), [0, 1, 1, 1], '205 is p 0.196, not below 0.196');
  assert.deepEqual(obstacles({}, 'free'), [0, 1, 0, 0], 'unknown counts as free when asked');
  assert.deepEqual(obstacles({ negate: 1 }), [1, 0, 1, 1], 'negate: white is occupied');
  const raw = pgm_base64('P5 4 1 255 ', [0, 100, 50, 255]);
  const raw_obstacles = [...world.pixel_grid({ image: { pgm_base64: raw, resolution: 1, origin: [0, 0, 0], mode: 'raw' } }).obstacles];
  assert.deepEqual(raw_obstacles, [0, 1, 1, 1], 'raw: the value is the occupancy, above 100 unknown');
});

test('OccupancyGrid rows run from the bottom up', () => {
  const grid = world.pixel_grid({ occupancy: { width: 2, height: 2, resolution: 0.5, origin: [1, 2, 0], data: [0, 100, -1, 0] } });
  assert.deepEqual([...grid.obstacles], [1, 0, 0, 1], 'data row 0 is the editor\'s last row');
  assert.deepEqual(grid.frame, { cell_m: 0.5, origin: [1, 2, 0], rows: 2, cols: 2 });
  assert.throws(() => world.pixel_grid({ occupancy: { width: 2, height: 2, resolution: 1, data: [0] } }), /holds 1 values, not width × height/);
});

test('every cell centre maps back to its cell, rotated origin included', () => {
  for (const yaw of [0, 0.7, -2.5]) {
    const frame = { cell_m: 0.25, origin: [-1.5, 3, yaw], rows: 7, cols: 9 };
    for (let r = 0; r < frame.rows; ++r) {
      for (let c = 0; c < frame.cols; ++c) assert.deepEqual(world.cell_at(frame, world.cell_centre(frame, [r, c])), [r, c]);
    }
    const outside = world.cell_centre(frame, [-1, 0]);
    assert.equal(world.cell_at(frame, outside), null);
  }
  const unrotated = { cell_m: 0.5, origin: [1, 2, 0], rows: 4, cols: 3 };
  assert.deepEqual(world.cell_centre(unrotated, [0, 0]), [1.25, 3.75], 'row 0 is the top, the largest y');
  assert.deepEqual(world.cell_centre(unrotated, [3, 2]), [2.25, 2.25]);
});

test('base64 round-trips bytes of every value', () => {
  const bytes = new Uint8Array(70000).map((_, i) => (i * 37) % 256);
  assert.deepEqual(world.base64_to_bytes(world.bytes_to_base64(bytes)), bytes);
  assert.throws(() => world.base64_to_bytes('not base64!'), /not valid base64/);
});
