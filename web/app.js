// The viewer page: wires the controls to the parts of the page (page.js,
// scene.js, form.js, editor.js, figures.js, playback.js, planning.js,
// recent.js, files.js) and opens the map or plan the address names. State
// lives in one object (page.js); every change goes through a small function
// that updates the model and then the views that show it.

import { ApiError, get_openapi } from './api.js';
import { wire_canvas } from './editor.js';
import { download, export_plan, load_example, load_examples, load_file, load_map_files } from './files.js';
import { after_world_edit, set_robot_motion } from './form.js';
import { el, hide_errors, renderer, set_status, show_error, state } from './page.js';
import { set_time, slider_time, start_playback, stop_playback } from './playback.js';
import { cancel_plan, plan } from './planning.js';
import { open_stored_plan, refresh_recent } from './recent.js';
import { after_edit, step_history } from './scene.js';
import './unreachable.js';

function option_input(id, key, parse) {
  el(id).addEventListener('change', (event) => {
    const input = event.target;
    if (input.value === '') delete state.model.options[key];
    else state.model.options[key] = parse(input.value);
    if (state.plan) set_status('Options changed: plan again to apply them.');
  });
}

function wire_controls() {
  el('plan-button').addEventListener('click', plan);
  el('cancel-button').addEventListener('click', cancel_plan);
  el('example-select').addEventListener('change', (event) => {
    if (event.target.value) load_example(event.target.value);
  });
  el('resize-button').addEventListener('click', () => {
    const rows = Number(el('rows-input').value);
    const cols = Number(el('cols-input').value);
    if (!Number.isInteger(rows) || !Number.isInteger(cols) || rows < 1 || cols < 1) {
      show_error(new Error('Rows and cols must be whole numbers of at least 1.'));
      return;
    }
    hide_errors();
    const dropped = state.model.resize(rows, cols);
    after_edit({ robots_changed: true });
    set_status(`Map resized to ${rows}×${cols}${dropped ? `; ${dropped} robot(s) outside it were removed` : ''}.`);
  });
  el('clear-button').addEventListener('click', () => {
    state.model.clear_obstacles();
    after_edit();
  });
  el('partitioner-select').addEventListener('change', (event) => {
    state.model.options.partitioner = event.target.value;
    if (state.plan) set_status('Options changed: plan again to apply them.');
  });
  // auto is the server's default, so the request leaves it out.
  el('pattern-select').addEventListener('change', (event) => {
    if (event.target.value === 'auto') delete state.model.options.pattern;
    else state.model.options.pattern = event.target.value;
    if (state.plan) set_status('Options changed: plan again to apply them.');
  });
  option_input('k1-input', 'k1', Number);
  option_input('k2-input', 'k2', Number);
  option_input('supplemental-input', 'supplemental_paths', Number);
  option_input('turn-cost-input', 'turn_cost', Number);
  // The budget is typed in seconds and sent as options.timeout_ms; a value
  // that is not a number goes as typed, for the server to name.
  option_input('budget-input', 'timeout_ms', (text) => {
    const seconds = Number(text);
    return Number.isFinite(seconds) ? Math.round(seconds * 1000) : text;
  });
  el('load-file').addEventListener('change', (event) => {
    const [file] = event.target.files;
    if (file) load_file(file);
    event.target.value = '';
  });
  el('load-map-files').addEventListener('change', (event) => {
    const files = [...event.target.files];
    if (files.length) load_map_files(files);
    event.target.value = '';
  });
  el('cell-m-input').addEventListener('change', (event) => {
    const value = Number(event.target.value);
    after_world_edit((map) => {
      if (event.target.value.trim() === '') delete map.coverage_cell_m;
      else map.coverage_cell_m = Number.isFinite(value) ? value : event.target.value;
    });
  });
  el('unknown-select').addEventListener('change', (event) => after_world_edit((map) => (map.unknown_is = event.target.value)));
  el('speed-input').addEventListener('change', (event) => set_robot_motion('speed_m_per_s', event.target));
  el('turn-time-input').addEventListener('change', (event) => set_robot_motion('turn_time_s', event.target));
  document.querySelectorAll('.export-button').forEach((button) => {
    button.addEventListener('click', () => export_plan(button.dataset.format));
  });
  el('undo-button').addEventListener('click', () => step_history(-1));
  el('redo-button').addEventListener('click', () => step_history(1));
  // Ctrl+Z and Ctrl+Shift+Z / Ctrl+Y, except while a field is being typed in
  // (the field's own undo is meant then).
  document.addEventListener('keydown', (event) => {
    if (!(event.ctrlKey || event.metaKey) || event.target.closest?.('input, select, textarea')) return;
    const key = event.key.toLowerCase();
    if (key === 'z' || key === 'y') {
      event.preventDefault();
      step_history(key === 'y' || event.shiftKey ? 1 : -1);
    }
  });
  el('save-button').addEventListener('click', () => download('gridsweep-request.json', state.model.to_request()));
  // A plan is saved as GET /v1/plans/{id} answers it, request and result
  // together, so that Load request opens it again with its plan drawn.
  el('save-plan-button').addEventListener('click', () => {
    if (!state.plan) return;
    const record = { id: state.plan.id, status: 'done', request: state.model.to_request(), result: state.plan.response };
    download(`gridsweep-plan-${state.plan.id ?? 'unsaved'}.json`, record);
  });
  el('time-slider').addEventListener('input', (event) => {
    stop_playback();
    set_time(slider_time(Number(event.target.value)));
  });
  el('play-button').addEventListener('click', () => (state.playing ? stop_playback() : start_playback()));
  el('speed-select').addEventListener('change', () => {
    if (state.playing) {
      stop_playback();
      start_playback();
    }
  });
  el('show-paths').addEventListener('change', (event) => renderer.set_show_paths(event.target.checked));
  el('refresh-recent').addEventListener('click', refresh_recent);
  let pending = false;
  new ResizeObserver(() => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      renderer.layout();
    });
  }).observe(el('canvas-wrap'));
  // Height matters too (the map fits the window), and the observer only
  // sees the width of its box.
  window.addEventListener('resize', () => renderer.layout());
  window.addEventListener('popstate', () => route());
}

// The partitioners offered follow the server's OpenAPI document when it
// names them, so a new partitioner needs no change to the page.
function find_enum(node, name, depth = 0) {
  if (!node || typeof node !== 'object' || depth > 12) return null;
  if (node.properties?.[name]?.enum) return node.properties[name].enum;
  for (const value of Object.values(node)) {
    const found = find_enum(value, name, depth + 1);
    if (found) return found;
  }
  return null;
}

async function read_openapi() {
  try {
    const document_ = await get_openapi();
    if (document_?.info?.version) el('api-version').textContent = `gridsweep API ${document_.info.version}`;
    const partitioners = find_enum(document_, 'partitioner');
    if (Array.isArray(partitioners) && partitioners.length > 0) {
      const select = el('partitioner-select');
      const current = select.value;
      select.replaceChildren(...partitioners.map((name) => new Option(name, name)));
      select.value = partitioners.includes(current) ? current : partitioners[0];
    }
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
  }
}

async function route() {
  const id = new URLSearchParams(location.search).get('plan');
  if (id && (await open_stored_plan(id))) return;
  // A plan that cannot be opened leaves its error on show over an example,
  // so the page is never without a map to edit.
  if (id && state.model) return;
  const first = el('example-select').querySelector('option:not([data-stored])');
  if (first) await load_example(first.value, { keep_errors: Boolean(id) });
}

// The options' help, as a list a phone can read too (a title shows only
// on hover).
function write_options_help() {
  const list = el('options-help');
  for (const label of document.querySelectorAll('fieldset.group label[title]')) {
    const term = document.createElement('dt');
    term.textContent = label.textContent.trim();
    const meaning = document.createElement('dd');
    meaning.textContent = label.title;
    list.append(term, meaning);
  }
}

async function main() {
  write_options_help();
  wire_canvas();
  wire_controls();
  await load_examples();
  read_openapi();
  refresh_recent();
  await route();
}

main();
