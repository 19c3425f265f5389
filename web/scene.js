// The map and plan on show. Every edit goes through after_edit, which
// drops a plan drawn for the map as it was; the form and the editor call it,
// and set_model redraws them, so those modules and this one import each
// other (only inside functions, never while the modules load).

import { coverage_grid } from './world.js';
import { plan_summary_text, render_metrics, render_robot_table } from './figures.js';
import { render_robot_list, sync_form } from './form.js';
import { show_hover } from './editor.js';
import { el, renderer, set_status, state } from './page.js';
import { stop_playback, sync_playback } from './playback.js';
import { mark_open_plan } from './recent.js';

export function set_model(model, plan) {
  stop_playback();
  state.model = model;
  state.plan = plan;
  state.history = { entries: [model.snapshot()], at: 0 };
  state.carried_robot = -1;
  state.cursor = null;
  show_hover(null);
  sync_form();
  render_robot_list();
  show_plan();
}

export function show_plan() {
  const response = state.plan?.response ?? null;
  renderer.set_scene(state.model, response);
  sync_playback();
  render_metrics();
  render_robot_table();
  el('save-plan-button').disabled = !state.plan;
  sync_history_buttons();
  sync_exports();
  describe_canvas();
  mark_open_plan();
}

// Exports render a stored plan, so they need the plan's id.
function sync_exports() {
  const id = state.plan?.id;
  document.querySelectorAll('.export-button').forEach((button) => (button.disabled = !id));
  el('export-hint').textContent = id ? `Downloads plan ${id} in the format named.` : 'Plan the map to export its paths.';
}

// Every edit is recorded for undo; the edits of one drag are one entry.
function record_edit() {
  const history = state.history;
  if (!history) return;
  history.entries.length = history.at + 1;
  const same_drag = state.drag && state.drag === history.drag;
  if (same_drag) history.entries[history.at] = state.model.snapshot();
  else history.entries.push(state.model.snapshot());
  history.at = history.entries.length - 1;
  history.drag = state.drag;
}

function sync_history_buttons() {
  const history = state.history;
  el('undo-button').disabled = !history || history.at <= 0;
  el('redo-button').disabled = !history || history.at >= history.entries.length - 1;
}

// Undo (step -1) and redo (+1): the map as it was, without a plan.
export function step_history(step) {
  const history = state.history;
  const at = (history?.at ?? 0) + step;
  if (!history || at < 0 || at >= history.entries.length) return;
  history.at = at;
  history.drag = null;
  state.model.restore(history.entries[at]);
  state.edits += 1;
  state.plan = null;
  state.carried_robot = -1;
  stop_playback();
  sync_form();
  render_robot_list();
  show_plan();
  set_status(step < 0 ? 'Undone: plan again to see the map as it is now.' : 'Redone: plan again to see the map as it is now.');
}

// Any edit makes the drawn plan a plan of another map: drop it.
export function after_edit({ robots_changed = false } = {}) {
  record_edit();
  // Marks of a refusal are about the map before this edit.
  renderer.set_highlight([]);
  state.edits += 1;
  if (state.plan) {
    state.plan = null;
    set_status('The map changed: plan again to see the new plan.');
    if (new URLSearchParams(location.search).has('plan')) history.replaceState(null, '', location.pathname);
  }
  if (robots_changed) render_robot_list();
  show_plan();
}

function describe_canvas() {
  const { model } = state;
  const response = state.plan?.response;
  const plan_text = response ? `, planned: ${plan_summary_text(response)}` : ', not planned yet';
  el('plan-canvas').setAttribute('aria-label', `Map of ${model.rows} by ${model.cols} cells with ${model.robots.length} robots${plan_text}.`);
}

// A plan of a map in metres is drawn on its coverage grid, which only the
// server's answer gives; robots are placed on that grid from then on.
export function adopt_coverage_grid(model, response) {
  if (!model.world || !Array.isArray(response?.assignment)) return;
  model.use_grid(coverage_grid(response, model.world.map), true, response.robots.map((robot) => robot.start));
}
