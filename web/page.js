// What every part of the page shares: the one state object, the renderer,
// the status line and the error banner. Nothing here calls into the other
// parts, so any of them can import it.

import { ApiError } from './api.js';
import { PlanRenderer } from './render.js';
import { clear_field_errors, error_message_element, show_field_errors } from './errors.js';
import { in_page_words } from './error_text.js';
import { area_rgb, css_rgb } from './colors.js';

export const el = (id) => document.getElementById(id);

export const state = {
  model: null,
  plan: null, // {id, response} of the plan drawn, always for the current model
  edits: 0, // bumped by every edit, so an answer for an older map is not drawn
  time: 0,
  playing: false,
  drag: null,
  cursor: null,
  carried_robot: -1,
  open_token: 0,
  job: null, // the plan in flight: {id, status, started, cancelled, ...}
};

export const renderer = new PlanRenderer(el('plan-canvas'), el('canvas-wrap'));

export function set_status(text) {
  el('status').textContent = text;
}

export function format_number(value, digits) {
  if (typeof value !== 'number' || !Number.isFinite(value)) return String(value ?? '–');
  return Number.isInteger(value) && digits === 0 ? String(value) : value.toFixed(digits);
}

export function hide_errors() {
  const banner = el('error-banner');
  banner.hidden = true;
  banner.replaceChildren();
  clear_field_errors(document);
  renderer.set_error_robots([]);
  renderer.set_highlight([]);
}

// Parts that offer a fix for a kind of refusal (unreachable.js) register
// here: each is called with the problem document and the banner.
const refusal_fixes = [];
export function on_refusal(offer) {
  refusal_fixes.push(offer);
}

// What the person at the page can do about an answer, by its status.
const kAdvice = {
  503: 'The server is busy or restarting: wait a moment and plan again.',
  504: 'Raise the time budget under Options (at most 300 s), or choose a faster partitioner (rpep is the fastest on large maps).',
};

// The banner: the problem in the page's words. A refusal with errors is
// summed up by their count and listed, each naming its place as the page
// shows it (robot 2 (r2), Option k1, ...) and what to do, and each is also
// shown next to its field; the server's detail, which quotes the request's
// 0-based pointers, is not repeated.
export function show_error(error, what = 'The request was not planned') {
  const banner = el('error-banner');
  const problem = error instanceof ApiError ? error.problem : null;
  const errors = Array.isArray(problem?.errors) ? problem.errors : [];
  const sentence = document.createElement('p');
  const count = errors.length;
  sentence.textContent = count > 0
    ? `${what}: ${count === 1 ? 'one problem' : `${count} problems`} in the request, also shown next to ${count === 1 ? 'its field' : 'their fields'}.`
    : in_page_words(error.message, state.model);
  banner.replaceChildren(sentence);
  if (count > 0) {
    const list = document.createElement('ul');
    for (const item of errors) list.appendChild(error_message_element('li', item, state.model));
    banner.appendChild(list);
    renderer.set_error_robots(show_field_errors(document, errors, state.model).robots);
  }
  for (const offer of refusal_fixes) offer(problem, banner);
  const advice = error instanceof ApiError ? kAdvice[error.status] : undefined;
  if (advice) {
    const line = document.createElement('p');
    line.className = 'advice';
    line.textContent = advice;
    banner.appendChild(line);
  }
  banner.hidden = false;
  const status = error instanceof ApiError && error.status ? ` (HTTP ${error.status})` : '';
  set_status(`${what}${status}.`);
}

export function make_swatch(index) {
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  const rgb = area_rgb(state.model?.colour_of ? state.model.colour_of(index) : index);
  swatch.style.background = css_rgb(rgb);
  // The number stays readable on the palette's darker colours.
  if (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2] < 140) swatch.style.color = '#ffffff';
  swatch.setAttribute('aria-hidden', 'true');
  // The marker's number, as the canvas draws it on the robot's start.
  if (state.model?.marker_of) swatch.textContent = String(state.model.marker_of(index));
  return swatch;
}
