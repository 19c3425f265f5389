// Colours per robot (palette) index. Sub-areas must stay apart for many
// robots and for colour-blind eyes, so hue alone will not do: the palette
// is picked from light colours of varied hue, saturation and lightness,
// each next colour the candidate farthest (CIE76 ΔE in CIELAB) from every
// colour picked before it, as seen with normal vision and with deuteranopia
// and protanopia (Machado, Oliveira and Fernandes 2009, severity 1). With 16
// robots no two colours are then closer than about 14 ΔE in any of the
// three views; the markers' numbers tell robots apart in any case.

export const kObstacleRgb = [43, 47, 54];
export const kFreeRgb = [238, 241, 244];
export const kUnassignedRgb = [178, 184, 192];
// Cells marked for a refusal (unreachable.js), drawn on a map with no plan:
// a warm red, far in lightness from both the free cells and the obstacles.
export const kMarkedRgb = [214, 64, 40];

// Beyond this many robots, hues step by the golden angle.
const kPickedColours = 64;
const kGoldenAngle = 137.508;
// Light enough that the path drawn over it stays readable.
const kLightness = [0.62, 0.67, 0.72, 0.77, 0.82, 0.87];
const kSaturation = [0.5, 0.8];
const kPathSaturation = 0.85;
// Paths are dark, a little lighter over lighter sub-areas, so that the
// paths of robots of one hue differ too.
const kPathLightness = [0.18, 0.32];
const kPathLightnessBeyond = 0.3;

function hsl_to_rgb(h, s, l) {
  const a = s * Math.min(l, 1 - l);
  const channel = (n) => {
    const k = (n + h / 30) % 12;
    return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [channel(0), channel(8), channel(4)];
}

function linear(channel) {
  const c = channel / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

function lab_of_linear([r, g, b]) {
  const clamp = (v) => Math.max(0, Math.min(1, v));
  const [R, G, B] = [r, g, b].map(clamp);
  const x = (0.4124 * R + 0.3576 * G + 0.1805 * B) / 0.95047;
  const y = 0.2126 * R + 0.7152 * G + 0.0722 * B;
  const z = (0.0193 * R + 0.1192 * G + 0.9505 * B) / 1.08883;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : ((24389 / 27) * t + 16) / 116);
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}

// Machado et al.'s matrices on linear RGB.
const kDeuteranopia = [
  [0.367322, 0.860646, -0.227968],
  [0.280085, 0.672501, 0.047413],
  [-0.01182, 0.04294, 0.968881],
];
const kProtanopia = [
  [0.152286, 1.052583, -0.204868],
  [0.114503, 0.786281, 0.099216],
  [-0.003882, -0.048116, 1.051998],
];

function times(matrix, v) {
  return matrix.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
}

// A colour in CIELAB as the three kinds of eyes see it.
export function colour_views(rgb) {
  const v = rgb.map(linear);
  return [lab_of_linear(v), lab_of_linear(times(kDeuteranopia, v)), lab_of_linear(times(kProtanopia, v))];
}

// The smallest ΔE between two colours over the three views.
export function view_distance(a, b) {
  return Math.min(...a.map((lab, k) => Math.hypot(lab[0] - b[k][0], lab[1] - b[k][1], lab[2] - b[k][2])));
}

function candidates() {
  const list = [];
  for (let hue = 0; hue < 360; hue += 10) {
    for (const l of kLightness) {
      for (const s of kSaturation) {
        const rgb = hsl_to_rgb(hue, s, l);
        list.push({ hue, lightness: l, rgb, views: colour_views(rgb) });
      }
    }
  }
  return list;
}

// Picked once, as far as the robots on show need: index i is the same
// colour whatever the number of robots.
const picked = [];
let pool = null;
// For each candidate, its distance to the nearest colour picked so far.
let nearest = null;

function pick_up_to(count) {
  if (!pool) {
    pool = candidates();
    nearest = pool.map(() => Infinity);
  }
  while (picked.length < Math.min(count, kPickedColours)) {
    let best = 0;
    if (picked.length === 0) best = pool.findIndex((c) => c.hue === 20 && c.rgb.join() === hsl_to_rgb(20, 0.8, 0.77).join());
    else for (let i = 1; i < pool.length; ++i) if (nearest[i] > nearest[best]) best = i;
    const chosen = pool[best];
    picked.push(chosen);
    pool.forEach((candidate, i) => (nearest[i] = Math.min(nearest[i], view_distance(candidate.views, chosen.views))));
  }
}

function hue(index) {
  if (index >= kPickedColours) return (20 + index * kGoldenAngle) % 360;
  pick_up_to(index + 1);
  return picked[index].hue;
}

export function area_rgb(index) {
  if (index >= kPickedColours) return hsl_to_rgb(hue(index), 0.72, 0.74);
  pick_up_to(index + 1);
  return picked[index].rgb;
}

export function path_rgb(index) {
  if (index >= kPickedColours) return hsl_to_rgb(hue(index), kPathSaturation, kPathLightnessBeyond);
  pick_up_to(index + 1);
  const [low, high] = kPathLightness;
  const share = (picked[index].lightness - kLightness[0]) / (kLightness[kLightness.length - 1] - kLightness[0]);
  return hsl_to_rgb(picked[index].hue, kPathSaturation, low + share * (high - low));
}

export function css_rgb(rgb) {
  return `rgb(${rgb[0]}, ${rgb[1]}, ${rgb[2]})`;
}
