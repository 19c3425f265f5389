// Unit tests of web/colors.js under node alone: the robots' palette stays
// distinguishable for 16 and 24 robots with normal vision and as
// deuteranopes and protanopes see it, and a robot's colour does not depend
// on how many robots there are. The colour science here is the test's own:
// sRGB -> CIELAB (D65) and the Machado, Oliveira and Fernandes (2009)
// simulation at severity 1.
//
//   node colors.test.mjs [--web-dir DIR]

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const kHere = path.dirname(fileURLToPath(import.meta.url));
const index = process.argv.indexOf('--web-dir');
const kWebDir = path.resolve(index > 0 ? process.argv[index + 1] : path.join(kHere, '..', '..', 'web'));
const colors = await import(pathToFileURL(path.join(kWebDir, 'colors.js')).href);

const to_linear = (v) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4);
const from_linear = (v) => {
  const c = Math.min(1, Math.max(0, v));
  return 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
};

function cielab(rgb) {
  const [r, g, b] = rgb.map(to_linear);
  const xyz = [
    (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047,
    0.2126729 * r + 0.7151522 * g + 0.072175 * b,
    (0.0193339 * r + 0.119192 * g + 0.9503041 * b) / 1.08883,
  ];
  const f = (t) => (t > (6 / 29) ** 3 ? Math.cbrt(t) : t / (3 * (6 / 29) ** 2) + 4 / 29);
  const [fx, fy, fz] = xyz.map(f);
  return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)];
}

const kSimulations = {
  normal: null,
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.01182, 0.04294, 0.968881]],
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
};

function seen(rgb, matrix) {
  if (!matrix) return rgb;
  const linear = rgb.map(to_linear);
  return matrix.map((row) => from_linear(row[0] * linear[0] + row[1] * linear[1] + row[2] * linear[2]));
}

function closest_pair(count, matrix) {
  const labs = Array.from({ length: count }, (_, i) => cielab(seen(colors.area_rgb(i), matrix)));
  let best = { delta_e: Infinity };
  for (let a = 0; a < count; ++a) {
    for (let b = a + 1; b < count; ++b) {
      const delta_e = Math.hypot(...labs[a].map((value, k) => value - labs[b][k]));
      if (delta_e < best.delta_e) best = { delta_e, a, b };
    }
  }
  return best;
}

// ΔE 10 is a difference seen at a glance; 16 robots keep well above it.
for (const [count, floor] of [[16, 12], [24, 9]]) {
  for (const [name, matrix] of Object.entries(kSimulations)) {
    test(`${count} robots' sub-areas stay apart (${name})`, () => {
      const pair = closest_pair(count, matrix);
      console.log(`${count} robots, ${name}: closest ΔE ${pair.delta_e.toFixed(1)} (robots ${pair.a} and ${pair.b})`);
      assert.ok(pair.delta_e >= floor, `robots ${pair.a} and ${pair.b} are ΔE ${pair.delta_e.toFixed(1)} apart`);
    });
  }
}

test('a robot\'s colour does not depend on the colours asked for after it', async () => {
  const fresh = await import(`${pathToFileURL(path.join(kWebDir, 'colors.js')).href}?fresh`);
  const first = fresh.area_rgb(5);
  for (let i = 0; i < 40; ++i) fresh.area_rgb(i);
  assert.deepEqual(fresh.area_rgb(5), first);
  assert.deepEqual(fresh.area_rgb(5), colors.area_rgb(5));
});

test('a path is darker than its sub-area, so it reads over it', () => {
  for (let i = 0; i < 70; ++i) {
    const area = cielab(colors.area_rgb(i))[0];
    const line = cielab(colors.path_rgb(i))[0];
    assert.ok(area - line >= 20, `robot ${i}: area L* ${area.toFixed(1)}, path L* ${line.toFixed(1)}`);
  }
});
