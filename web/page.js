// What every part of the page shares: the one state object, the renderer,
// the status line and the error banner. Nothing here calls into the other
// parts, so any of them can import it.

import { ApiError } from './api.js';
import { PlanRenderer } from './render.js';
import { clear_field_errors, show_field_errors } from './errors.js';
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
}

export function show_error(error, what = 'The request was not planned') {
  const banner = el('error-banner');
  const sentence = document.createElement('p');
  sentence.textContent = error.message;
  banner.replaceChildren(sentence);
  const problem = error instanceof ApiError ? error.problem : null;
  if (problem && Array.isArray(problem.errors)) {
    const { unplaced, robots } = show_field_errors(document, problem.errors);
    if (unplaced.length > 0) {
      const list = document.createElement('ul');
      for (const item of unplaced) {
        const entry = document.createElement('li');
        entry.textContent = item.path ? `${item.path}: ${item.message}` : String(item.message);
        list.appendChild(entry);
      }
      banner.appendChild(list);
    }
    renderer.set_error_robots(robots);
  }
  banner.hidden = false;
  const status = error instanceof ApiError && error.status ? ` (HTTP ${error.status})` : '';
  set_status(`${what}${status}.`);
}

export function make_swatch(index) {
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = css_rgb(area_rgb(state.model?.colour_of ? state.model.colour_of(index) : index));
  swatch.setAttribute('aria-hidden', 'true');
  return swatch;
}
