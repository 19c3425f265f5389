// The viewer page: wires the editor, the API calls, the figures and the
// playback together. State lives in one object; every change goes through a
// small function that updates the model and then the views that show it.

import { ApiError, post_plan, get_plan, list_plans, get_openapi, get_export } from './api.js';
import { PlanRequestModel, RequestError } from './model.js';
import { MapFileError, bytes_to_base64, cell_centre, coverage_grid, pixel_grid, read_map_yaml, decode_pgm } from './world.js';
import { PlanRenderer } from './render.js';
import { clear_field_errors, show_field_errors } from './errors.js';
import { area_rgb, css_rgb } from './colors.js';

const kRecentLimit = 10;
// The file a format is saved as when the server names none.
const kExportExtensions = { vda5050: 'json', nav_path: 'json', geojson: 'geojson', csv: 'csv' };
const kPollMs = 700;
const kPlaybackSeconds = 12;
const kDefaultCoverageCellM = 0.5;

const el = (id) => document.getElementById(id);

const state = {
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

const renderer = new PlanRenderer(el('plan-canvas'), el('canvas-wrap'));

function set_status(text) {
  el('status').textContent = text;
}

function format_number(value, digits) {
  if (typeof value !== 'number' || !Number.isFinite(value)) return String(value ?? '–');
  return Number.isInteger(value) && digits === 0 ? String(value) : value.toFixed(digits);
}

// ---------------------------------------------------------------- errors

function hide_errors() {
  const banner = el('error-banner');
  banner.hidden = true;
  banner.replaceChildren();
  clear_field_errors(document);
  renderer.set_error_robots([]);
}

function show_error(error, what = 'The request was not planned') {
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

// ---------------------------------------------------------------- model and views

function set_model(model, plan) {
  stop_playback();
  state.model = model;
  state.plan = plan;
  state.carried_robot = -1;
  state.cursor = null;
  show_hover(null);
  sync_form();
  render_robot_list();
  show_plan();
}

function show_plan() {
  const response = state.plan?.response ?? null;
  renderer.set_scene(state.model, response);
  state.time = renderer.last_step();
  renderer.set_time(state.time);
  render_metrics();
  render_robot_table();
  sync_playback();
  el('save-plan-button').disabled = !state.plan;
  sync_exports();
  describe_canvas();
}

// Exports render a stored plan, so they need the plan's id.
function sync_exports() {
  const id = state.plan?.id;
  document.querySelectorAll('.export-button').forEach((button) => (button.disabled = !id));
  el('export-hint').textContent = id ? `Downloads plan ${id} in the format named.` : 'Plan the map to export its paths.';
}

// Any edit makes the drawn plan a plan of another map: drop it.
function after_edit({ robots_changed = false } = {}) {
  state.edits += 1;
  if (state.plan) {
    state.plan = null;
    set_status('The map changed: plan again to see the new plan.');
    if (new URLSearchParams(location.search).has('plan')) history.replaceState(null, '', location.pathname);
  }
  if (robots_changed) render_robot_list();
  show_plan();
}

function sync_form() {
  const { model } = state;
  el('rows-input').value = model.rows;
  el('cols-input').value = model.cols;
  el('partitioner-select').value = model.options.partitioner ?? 'rpep';
  el('k1-input').value = model.options.k1 ?? '';
  el('k2-input').value = model.options.k2 ?? '';
  el('supplemental-input').value = model.options.supplemental_paths ?? '';
  sync_world_form();
}

// The fleet's value, or the robots' own when they all share one.
function fleet_value(world, key) {
  if (world.motion[key] !== undefined) return world.motion[key];
  const values = new Set(state.model.robots.map((robot) => robot[key] ?? ''));
  return values.size === 1 ? [...values][0] : '';
}

// A map in metres is edited in the robot's own map tools: here its
// obstacles and size stay as they came, and robots are placed on it.
function sync_world_form() {
  const { world } = state.model;
  el('world-fields').hidden = !world;
  for (const id of ['resize-button', 'clear-button', 'rows-input', 'cols-input']) el(id).disabled = Boolean(world);
  const obstacle_tool = document.querySelector('input[name="tool"][value="obstacle"]');
  obstacle_tool.disabled = Boolean(world);
  if (world && obstacle_tool.checked) document.querySelector('input[name="tool"][value="robot"]').checked = true;
  if (!world) return;
  const source = world.map.image ?? world.map.occupancy ?? {};
  el('cell-m-input').value = world.map.coverage_cell_m ?? source.resolution ?? '';
  el('unknown-select').value = world.map.unknown_is ?? 'obstacle';
  el('speed-input').value = fleet_value(world, 'speed_m_per_s');
  el('turn-time-input').value = fleet_value(world, 'turn_time_s');
  const grid = world.on_coverage_grid
    ? `coverage grid of ${state.model.rows}×${state.model.cols} cells of ${world.frame.cell_m} m`
    : `map pixels (${state.model.rows}×${state.model.cols} of ${world.frame.cell_m} m); planning brings the coverage grid`;
  el('world-source').textContent = `${world.name ?? 'Map in metres'}: showing the ${grid}.`;
}

function describe_canvas() {
  const { model } = state;
  const metrics = state.plan?.response?.metrics;
  const plan_text = metrics ? `, planned: longest path ${metrics.llp} cells` : ', not planned yet';
  el('plan-canvas').setAttribute('aria-label', `Map of ${model.rows} by ${model.cols} cells with ${model.robots.length} robots${plan_text}.`);
}

function make_swatch(index) {
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = css_rgb(area_rgb(index));
  swatch.setAttribute('aria-hidden', 'true');
  return swatch;
}

function labelled_input(labelText, value, pointer, on_change, type = 'number') {
  const label = document.createElement('label');
  const caption = document.createElement('span');
  caption.textContent = labelText;
  const input = document.createElement('input');
  input.type = type;
  input.value = value;
  input.dataset.errorFor = pointer;
  if (type === 'number') input.step = '1';
  input.addEventListener('change', () => on_change(input));
  label.append(caption, input);
  return label;
}

function parse_int_or_raw(input) {
  const value = Number(input.value);
  return input.value.trim() !== '' && Number.isInteger(value) ? value : input.value;
}

function render_robot_list() {
  const list = el('robot-list');
  const { model } = state;
  list.replaceChildren();
  model.robots.forEach((robot, index) => {
    const entry = document.createElement('li');
    entry.className = 'robot-entry';
    entry.dataset.errorFor = `/robots/${index}`;
    entry.append(make_swatch(index));
    entry.append(labelled_input('id', robot.id, `/robots/${index}/id`, (input) => {
      robot.id = input.value;
      after_edit();
    }, 'text'));
    const start = document.createElement('div');
    start.className = 'start-fields';
    start.dataset.errorFor = `/robots/${index}/start`;
    if (model.world) {
      start.dataset.errorFor = `/robots/${index}/position`;
      const metres = (axis) => (input) => {
        const value = Number(input.value);
        if (input.value.trim() === '' || !Number.isFinite(value)) return;
        const { x, y } = { ...robot.position, [axis]: value };
        model.set_position(index, x, y);
        after_edit();
      };
      start.append(
        labelled_input('x m', robot.position.x, `/robots/${index}/position/x`, metres('x'), 'number'),
        labelled_input('y m', robot.position.y, `/robots/${index}/position/y`, metres('y'), 'number'),
      );
      start.querySelectorAll('input').forEach((input) => (input.step = 'any'));
    } else {
      start.append(
        labelled_input('row', robot.start[0], `/robots/${index}/start/0`, (input) => {
          robot.start = [parse_int_or_raw(input), robot.start[1]];
          after_edit();
        }),
        labelled_input('col', robot.start[1], `/robots/${index}/start/1`, (input) => {
          robot.start = [robot.start[0], parse_int_or_raw(input)];
          after_edit();
        }),
      );
    }
    entry.append(start);
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'small remove-robot';
    remove.textContent = '✕';
    remove.setAttribute('aria-label', `Remove robot ${robot.id}`);
    remove.addEventListener('click', () => {
      model.remove_robot(index);
      after_edit({ robots_changed: true });
    });
    entry.append(remove);
    list.appendChild(entry);
  });
  el('robot-count').textContent = `(${model.robots.length})`;
}

// ---------------------------------------------------------------- figures

const kMetricRows = [
  ['llp', 'Longest path (llp)', 0],
  ['tpt', 'Total turns (tpt)', 0],
  ['lower_bound', 'Lower bound (LB)', 0],
  ['llp_ratio', 'llp / LB', 3],
  ['free_cells', 'Free cells', 0],
  ['robots', 'Robots', 0],
  ['total_length', 'Total length', 0],
  ['total_ms', 'Planning ms', 2],
  ['makespan_m', 'Makespan (m)', 2],
  ['lower_bound_m', 'Lower bound (m)', 2],
  ['area_m2', 'Area (m²)', 2],
];

function metric_row(key, label, text) {
  const row = document.createElement('tr');
  row.dataset.metric = key;
  const head = document.createElement('th');
  head.scope = 'row';
  head.textContent = label;
  const cell = document.createElement('td');
  cell.textContent = text;
  row.append(head, cell);
  return row;
}

function render_metrics() {
  const body = el('metrics').tBodies[0];
  body.replaceChildren();
  const response = state.plan?.response;
  if (!response) {
    const row = document.createElement('tr');
    const cell = document.createElement('td');
    cell.colSpan = 2;
    cell.className = 'empty';
    cell.textContent = 'Plan the map to see its figures.';
    row.appendChild(cell);
    body.appendChild(row);
    return;
  }
  const metrics = { ...response.metrics };
  if (metrics.llp_ratio === undefined && metrics.lower_bound > 0) metrics.llp_ratio = metrics.llp / metrics.lower_bound;
  const known = new Set(kMetricRows.map(([key]) => key));
  for (const [key, label, digits] of kMetricRows) {
    if (metrics[key] !== undefined) body.appendChild(metric_row(key, label, format_number(metrics[key], digits)));
  }
  // Figures added to the contract later (makespan_m, unreachable_cells, ...)
  // show up without a change here.
  for (const [key, value] of Object.entries(metrics)) {
    if (!known.has(key) && typeof value === 'number') {
      body.appendChild(metric_row(key, key.replace(/_/g, ' '), format_number(value, Number.isInteger(value) ? 0 : 2)));
    }
  }
  const algorithm = response.algorithm;
  if (algorithm) {
    const text = [algorithm.partitioner, algorithm.path_planner].filter(Boolean).join(' + ');
    body.appendChild(metric_row('algorithm', 'Algorithm', text));
  }
  const frame = response.map_frame;
  if (frame) {
    const origin = (frame.origin ?? []).map((value) => format_number(value, 2)).join(', ');
    body.appendChild(metric_row('map_frame', 'Coverage grid', `${frame.rows}×${frame.cols} cells of ${frame.coverage_cell_m} m, frame "${frame.frame_id}", origin [${origin}]`));
  }
  if (state.plan.id) body.appendChild(metric_row('id', 'Plan id', state.plan.id));
}

function robot_state_text(robot, is_last) {
  if (state.time < robot.path.length - 1) return 'sweeping';
  return is_last ? 'finishes last' : 'done';
}

// Metres and seconds columns, for plans of maps in metres.
const kRobotFigures = [
  ['path_length_m', 'm', 'Path length in metres'],
  ['estimated_duration_s', 's', 'Estimated duration in seconds'],
];

function robot_table_extras(response) {
  return kRobotFigures.filter(([key]) => response.robots.some((robot) => typeof robot[key] === 'number'));
}

function render_robot_table_head(response) {
  const head = el('robot-table').tHead.rows[0];
  head.querySelectorAll('[data-figure]').forEach((cell) => cell.remove());
  const state_head = head.cells[head.cells.length - 1];
  for (const [key, label, title] of response ? robot_table_extras(response) : []) {
    const cell = document.createElement('th');
    cell.scope = 'col';
    cell.dataset.figure = key;
    const abbreviation = document.createElement('abbr');
    abbreviation.title = title;
    abbreviation.textContent = label;
    cell.append(abbreviation);
    head.insertBefore(cell, state_head);
  }
}

function render_robot_table() {
  const body = el('robot-table').tBodies[0];
  body.replaceChildren();
  const response = state.plan?.response;
  render_robot_table_head(response);
  if (!response) return;
  const longest = Math.max(...response.robots.map((robot) => robot.path.length));
  const extra = robot_table_extras(response);
  response.robots.forEach((robot, index) => {
    const row = document.createElement('tr');
    row.dataset.robot = index;
    const name = document.createElement('th');
    name.scope = 'row';
    name.append(make_swatch(index), String(robot.id));
    const cells = [robot.area_cells, robot.length ?? robot.path.length, robot.turns].map((value) => {
      const cell = document.createElement('td');
      cell.textContent = format_number(value, 0);
      return cell;
    });
    const status = document.createElement('td');
    status.className = 'robot-state';
    const is_last = robot.path.length === longest;
    if (is_last) row.classList.add('last');
    status.textContent = robot_state_text(robot, is_last);
    const figures = extra.map(([key]) => {
      const cell = document.createElement('td');
      cell.dataset.figure = key;
      cell.textContent = format_number(robot[key], 2);
      return cell;
    });
    row.append(name, ...cells, ...figures, status);
    body.appendChild(row);
  });
}

function update_robot_states() {
  const response = state.plan?.response;
  if (!response) return;
  const longest = Math.max(...response.robots.map((robot) => robot.path.length));
  el('robot-table').querySelectorAll('tbody tr').forEach((row) => {
    const robot = response.robots[Number(row.dataset.robot)];
    row.querySelector('.robot-state').textContent = robot_state_text(robot, robot.path.length === longest);
  });
}

// ---------------------------------------------------------------- playback

function sync_playback() {
  const slider = el('time-slider');
  const last = renderer.last_step();
  slider.max = String(last);
  slider.value = String(state.time);
  slider.disabled = !state.plan;
  el('play-button').disabled = !state.plan;
  el('time-label').textContent = `step ${state.time} / ${last}`;
}

function set_time(step) {
  state.time = step;
  renderer.set_time(step);
  el('time-slider').value = String(step);
  el('time-label').textContent = `step ${step} / ${renderer.last_step()}`;
  update_robot_states();
}

function stop_playback() {
  state.playing = false;
  const button = el('play-button');
  button.textContent = '▶ Play';
  button.setAttribute('aria-label', 'Play');
}

function start_playback() {
  const last = renderer.last_step();
  if (last === 0) return;
  if (state.time >= last) set_time(0);
  state.playing = true;
  const button = el('play-button');
  button.textContent = '⏸ Pause';
  button.setAttribute('aria-label', 'Pause');
  const steps_per_second = Math.max(4, last / kPlaybackSeconds) * Number(el('speed-select').value);
  let position = state.time;
  let previous = performance.now();
  const frame = (now) => {
    if (!state.playing) return;
    // A frame's timestamp may precede the performance.now() read before it.
    position = Math.min(last, position + (Math.max(0, now - previous) / 1000) * steps_per_second);
    previous = Math.max(previous, now);
    const step = Math.floor(position);
    if (step !== state.time) set_time(step);
    if (step >= last) {
      stop_playback();
      return;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

// ---------------------------------------------------------------- planning

async function plan() {
  hide_errors();
  stop_playback();
  const button = el('plan-button');
  button.disabled = true;
  button.setAttribute('aria-busy', 'true');
  set_status('Planning…');
  const edits = state.edits;
  try {
    const body = await post_plan(state.model.to_request());
    if (edits !== state.edits) {
      set_status('The map changed while planning: plan again.');
      return;
    }
    adopt_coverage_grid(state.model, body);
    state.plan = { id: body.id ?? null, response: body };
    if (state.model.world) {
      sync_form();
      render_robot_list();
    }
    show_plan();
    if (body.id) history.replaceState(null, '', `?plan=${encodeURIComponent(body.id)}`);
    const metrics = body.metrics ?? {};
    const metres = typeof metrics.makespan_m === 'number' ? ` (${format_number(metrics.makespan_m, 2)} m)` : '';
    set_status(`Planned: longest path ${metrics.llp} cells${metres}, llp/LB ${format_number(metrics.llp_ratio, 3)}.`);
    refresh_recent();
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error);
  } finally {
    button.disabled = false;
    button.removeAttribute('aria-busy');
  }
}

// A plan of a map in metres is drawn on its coverage grid, which only the
// server's answer gives; robots are placed on that grid from then on.
function adopt_coverage_grid(model, response) {
  if (!model.world || !Array.isArray(response?.assignment)) return;
  model.use_grid(coverage_grid(response, model.world.map), true, response.robots.map((robot) => robot.start));
}

// A map that is not one of the examples (a stored plan, a loaded file) gets
// its own entry, so the select never names a map that is not shown.
function mark_other_in_select(text) {
  const select = el('example-select');
  let option = select.querySelector('option[data-stored]');
  if (!option) {
    option = document.createElement('option');
    option.dataset.stored = 'true';
    option.value = '';
    select.prepend(option);
  }
  option.textContent = text;
  select.value = '';
}

async function open_stored_plan(id) {
  const token = ++state.open_token;
  hide_errors();
  set_status(`Opening plan ${id}…`);
  try {
    for (;;) {
      const record = await get_plan(id);
      if (token !== state.open_token) return true;
      const model = PlanRequestModel.from_request(record.request);
      mark_other_in_select(`Stored plan ${id}`);
      if (record.status === 'done' && record.result) {
        adopt_coverage_grid(model, record.result);
        set_model(model, { id: record.id ?? id, response: record.result });
        set_status(`Stored plan ${id}, submitted ${record.submitted_at ?? ''}.`);
        return true;
      }
      if (record.status === 'failed') {
        set_model(model, null);
        const problem = record.error ?? {};
        show_error(new ApiError(problem.detail ?? problem.title ?? 'The plan failed.', problem.status ?? 0, problem));
        return true;
      }
      if (!state.model || state.model !== model) set_model(model, null);
      set_status(`Plan ${id} is ${record.status}; waiting for it…`);
      await new Promise((resolve) => setTimeout(resolve, kPollMs));
      if (token !== state.open_token) return true;
    }
  } catch (error) {
    if (error instanceof ApiError || error instanceof RequestError || error instanceof MapFileError) {
      show_error(error, `Plan ${id} could not be opened`);
      return false;
    }
    throw error;
  }
}

// The list's summary shape is the server's to choose: look for a figure in
// the places a summary of metrics plausibly keeps it.
function pick_summary(item, key) {
  const sources = [item.summary?.metrics, item.metrics, item.summary, item.result?.metrics, item];
  for (const source of sources) {
    if (source && typeof source === 'object' && typeof source[key] === 'number') return source[key];
  }
  return undefined;
}

async function refresh_recent() {
  const list = el('recent-plans');
  let plans;
  try {
    plans = await list_plans(kRecentLimit);
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    list.replaceChildren();
    const entry = document.createElement('li');
    entry.className = 'empty';
    entry.textContent = `Recent plans are not available: ${error.message}`;
    list.appendChild(entry);
    return;
  }
  list.replaceChildren();
  if (plans.length === 0) {
    const entry = document.createElement('li');
    entry.className = 'empty';
    entry.textContent = 'No plans yet.';
    list.appendChild(entry);
  }
  for (const item of plans) {
    const entry = document.createElement('li');
    const link = document.createElement('a');
    link.href = `?plan=${encodeURIComponent(item.id)}`;
    link.textContent = String(item.id);
    link.addEventListener('click', (event) => {
      event.preventDefault();
      history.pushState(null, '', link.href);
      open_stored_plan(item.id);
    });
    const details = [item.status];
    const llp = pick_summary(item, 'llp');
    if (llp !== undefined) details.push(`llp ${llp}`);
    const ratio = pick_summary(item, 'llp_ratio');
    if (typeof ratio === 'number') details.push(`llp/LB ${ratio.toFixed(3)}`);
    const robots = pick_summary(item, 'robots');
    if (typeof robots === 'number') details.push(`${robots} robots`);
    const partitioner = item.summary?.algorithm?.partitioner;
    if (typeof partitioner === 'string') details.push(partitioner);
    const meta = document.createElement('span');
    meta.className = 'meta';
    meta.textContent = details.filter(Boolean).join(' · ');
    const when = document.createElement('time');
    if (item.submitted_at) {
      when.dateTime = item.submitted_at;
      when.textContent = new Date(item.submitted_at).toLocaleString();
    }
    entry.append(link, meta, when);
    list.appendChild(entry);
  }
}

// ---------------------------------------------------------------- examples and files

async function load_example(file, { keep_errors = false } = {}) {
  if (!keep_errors) hide_errors();
  const response = await fetch(`examples/${file}`);
  if (!response.ok) {
    show_error(new Error(`The example ${file} could not be loaded (HTTP ${response.status}).`));
    return;
  }
  const model = PlanRequestModel.from_request(await response.json());
  el('example-select').querySelector('option[data-stored]')?.remove();
  el('example-select').value = file;
  state.edits += 1;
  set_model(model, null);
  history.replaceState(null, '', location.pathname);
  set_status(`Example loaded: ${model.rows}×${model.cols}, ${model.robots.length} robots. Press “Plan coverage”.`);
}

async function load_examples() {
  const response = await fetch('examples/index.json');
  const examples = response.ok ? await response.json() : [];
  const select = el('example-select');
  for (const example of examples) {
    const option = document.createElement('option');
    option.value = example.file;
    option.textContent = example.title;
    select.appendChild(option);
  }
  return examples;
}

function download(filename, value) {
  save_blob(filename, new Blob([JSON.stringify(value, null, 1) + '\n'], { type: 'application/json' }));
}

function save_blob(filename, blob) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = filename;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 0);
}

async function load_file(file) {
  hide_errors();
  try {
    const model = PlanRequestModel.from_request(JSON.parse(await file.text()));
    if (model.world) model.world.name = file.name;
    state.edits += 1;
    set_model(model, null);
    history.replaceState(null, '', location.pathname);
    mark_other_in_select(`File ${file.name}`);
    set_status(`Loaded ${file.name}: ${model.rows}×${model.cols}, ${model.robots.length} robots.`);
  } catch (error) {
    if (!(error instanceof RequestError || error instanceof SyntaxError)) throw error;
    show_error(new Error(`${file.name} is not a request the editor can read: ${error.message}`));
  }
}

// The footprint is the robot's, not the map's: a cell size chosen for the
// last map stays for the next one.
function coverage_cell_for(resolution) {
  const typed = Number(el('cell-m-input').value);
  if (state.model?.world && typed > 0) return typed;
  return Math.max(kDefaultCoverageCellM, resolution);
}

// map_server's pair: the YAML, and the PGM its `image` names. The PGM goes
// into the request byte for byte; the page decodes it only to draw it.
async function read_map_pair(files) {
  const yamls = files.filter((file) => /\.ya?ml$/i.test(file.name));
  const images = files.filter((file) => !/\.ya?ml$/i.test(file.name));
  if (yamls.length !== 1) throw new MapFileError(`Choose one YAML file with the PGM (got ${yamls.length} YAML files).`);
  const yaml = read_map_yaml(await yamls[0].text());
  const wanted = yaml.image_file.split(/[\\/]/).pop();
  if (!/\.pgm$/i.test(wanted)) throw new MapFileError(`${yamls[0].name} names the image "${yaml.image_file}"; the page reads PGM images only, so convert it to PGM (P5 or P2) and name it in the YAML.`);
  const image = images.find((file) => file.name === wanted) ?? (images.length === 1 ? images[0] : null);
  if (!image) throw new MapFileError(`${yamls[0].name} names the image "${wanted}": choose it together with the YAML.`);
  const bytes = new Uint8Array(await image.arrayBuffer());
  const pgm = decode_pgm(bytes);
  const renamed = image.name === wanted ? '' : ` (the YAML names ${wanted})`;
  const request_map = {
    image: { pgm_base64: bytes_to_base64(bytes), ...yaml.image },
    coverage_cell_m: coverage_cell_for(yaml.image.resolution),
  };
  return { request_map, pgm, name: `${yamls[0].name} + ${image.name}${renamed}`, ignored: yaml.ignored };
}

async function load_map_files(files) {
  hide_errors();
  try {
    const { request_map, pgm, name, ignored } = await read_map_pair(files);
    // Real maps have specks of free space no robot reaches; a plan leaves
    // them out instead of refusing the map.
    const options = { ...state.model.options, unreachable: 'ignore' };
    const model = PlanRequestModel.from_request({ map: request_map, robots: [], options });
    model.world.name = name;
    state.edits += 1;
    set_model(model, null);
    history.replaceState(null, '', location.pathname);
    mark_other_in_select(`Map ${name}`);
    const skipped = ignored.length ? ` (not read: ${ignored.join(', ')})` : '';
    set_status(`Loaded ${name}: ${pgm.width}×${pgm.height} pixels of ${request_map.image.resolution} m${skipped}. Place robots on it, then plan.`);
  } catch (error) {
    if (!(error instanceof MapFileError || error instanceof RequestError)) throw error;
    show_error(new Error(`The map could not be loaded: ${error.message}`), 'The map was not loaded');
  }
}

// A setting of the coverage grid changed: the grid on show is the map's
// pixels again until the next plan brings the new coverage grid.
function after_world_edit(change) {
  const { model } = state;
  change(model.world.map);
  try {
    model.use_grid(pixel_grid(model.world.map), false);
  } catch (error) {
    if (!(error instanceof MapFileError)) throw error;
    show_error(error);
    return;
  }
  sync_world_form();
  after_edit({ robots_changed: true });
}

// Speed and turn time apply to every robot (a request loaded with values
// per robot keeps them until these are set).
function set_robot_motion(key, input) {
  const value = Number(input.value);
  state.model.set_motion(key, input.value.trim() === '' ? undefined : Number.isFinite(value) ? value : input.value);
  after_edit();
}

async function export_plan(format) {
  const id = state.plan?.id;
  if (!id) return;
  hide_errors();
  set_status(`Exporting plan ${id} as ${format}…`);
  try {
    const { blob, filename } = await get_export(id, format, el('max-nodes-input').value.trim());
    save_blob(filename ?? `gridsweep-plan-${id}.${kExportExtensions[format] ?? 'txt'}`, blob);
    set_status(`Plan ${id} exported as ${format} (${blob.size} bytes).`);
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error, `The ${format} export failed`);
  }
}

// ---------------------------------------------------------------- map editing

function describe_cell(cell) {
  const [r, c] = cell;
  const { model } = state;
  const parts = [`Row ${r}, col ${c}`];
  if (model.world) {
    const [x, y] = cell_centre(model.world.frame, cell);
    parts.push(`x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`);
  }
  if (model.is_obstacle(r, c)) parts.push('obstacle');
  else {
    const owner = state.plan?.response?.assignment?.[r]?.[c];
    const robots = state.plan?.response?.robots ?? model.robots;
    if (owner !== undefined && owner >= 0) parts.push(`sub-area of robot ${robots[owner]?.id} (#${owner + 1})`);
    else parts.push(state.plan ? 'free, not assigned' : 'free');
  }
  const at = model.robot_at(r, c);
  if (at >= 0) parts.push(`start of robot ${model.robots[at].id}`);
  return parts.join(' · ');
}

function current_tool() {
  return document.querySelector('input[name="tool"]:checked').value;
}

// Every cell on the segment, so a fast drag leaves no gaps.
function cells_between(from, to) {
  const cells = [];
  let [r, c] = from;
  const [r1, c1] = to;
  const dr = Math.abs(r1 - r);
  const dc = Math.abs(c1 - c);
  const sr = r < r1 ? 1 : -1;
  const sc = c < c1 ? 1 : -1;
  let error = dc - dr;
  for (;;) {
    cells.push([r, c]);
    if (r === r1 && c === c1) return cells;
    const twice = 2 * error;
    if (twice > -dr) {
      error -= dr;
      c += sc;
    }
    if (twice < dc) {
      error += dc;
      r += sr;
    }
  }
}

function apply_tool_at(cell, first) {
  const { model } = state;
  const [r, c] = cell;
  const tool = current_tool();
  if (tool === 'obstacle') {
    if (model.world) return;
    if (first) state.drag = { kind: 'paint', value: !model.is_obstacle(r, c), last: cell };
    const path = cells_between(state.drag?.last ?? cell, cell);
    let changed = false;
    for (const [pr, pc] of path) changed = model.set_obstacle(pr, pc, state.drag?.value ?? true) || changed;
    if (state.drag) state.drag.last = cell;
    if (changed) after_edit();
    return;
  }
  if (tool === 'robot') {
    if (first) {
      let index = model.robot_at(r, c);
      if (index < 0) {
        index = model.add_robot(r, c);
        after_edit({ robots_changed: true });
      }
      state.drag = { kind: 'move', index };
      return;
    }
    if (state.drag?.kind === 'move' && model.move_robot(state.drag.index, r, c)) after_edit({ robots_changed: true });
    return;
  }
  if (tool === 'remove' && first) {
    const index = model.robot_at(r, c);
    if (index >= 0) {
      model.remove_robot(index);
      after_edit({ robots_changed: true });
    }
  }
}

function show_hover(cell) {
  el('hover-info').textContent = cell ? describe_cell(cell) : 'Hover over a cell to see its coordinates and owner.';
}

function wire_canvas() {
  const canvas = el('plan-canvas');
  canvas.addEventListener('pointerdown', (event) => {
    if (event.button !== 0) return;
    const cell = renderer.cell_at(event.clientX, event.clientY);
    if (!cell) return;
    canvas.setPointerCapture(event.pointerId);
    apply_tool_at(cell, true);
    show_hover(cell);
  });
  canvas.addEventListener('pointermove', (event) => {
    const cell = renderer.cell_at(event.clientX, event.clientY);
    show_hover(cell);
    if (cell && state.drag) apply_tool_at(cell, false);
  });
  const end_drag = () => {
    state.drag = null;
  };
  canvas.addEventListener('pointerup', end_drag);
  canvas.addEventListener('pointercancel', end_drag);
  canvas.addEventListener('pointerleave', () => show_hover(null));
  canvas.addEventListener('contextmenu', (event) => {
    const cell = renderer.cell_at(event.clientX, event.clientY);
    const index = cell ? state.model.robot_at(cell[0], cell[1]) : -1;
    if (index < 0) return;
    event.preventDefault();
    state.model.remove_robot(index);
    after_edit({ robots_changed: true });
  });
  canvas.addEventListener('keydown', on_canvas_key);
  canvas.addEventListener('blur', () => renderer.set_cursor(null));
}

const kArrowSteps = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] };

function on_canvas_key(event) {
  const { model } = state;
  const cursor = state.cursor ?? [0, 0];
  if (kArrowSteps[event.key]) {
    const [dr, dc] = kArrowSteps[event.key];
    const next = [Math.min(model.rows - 1, Math.max(0, cursor[0] + dr)), Math.min(model.cols - 1, Math.max(0, cursor[1] + dc))];
    state.cursor = next;
    renderer.set_cursor(next);
    show_hover(next);
    event.preventDefault();
    return;
  }
  if (event.key === ' ' || event.key === 'Enter') {
    event.preventDefault();
    state.cursor = cursor;
    const tool = current_tool();
    if (tool === 'robot' && state.carried_robot >= 0) {
      if (model.move_robot(state.carried_robot, cursor[0], cursor[1])) after_edit({ robots_changed: true });
      state.carried_robot = -1;
    } else if (tool === 'robot' && model.robot_at(cursor[0], cursor[1]) >= 0) {
      state.carried_robot = model.robot_at(cursor[0], cursor[1]);
      set_status(`Robot ${model.robots[state.carried_robot].id} picked up: move the cursor and press Space to drop it.`);
    } else {
      apply_tool_at(cursor, true);
      state.drag = null;
    }
    renderer.set_cursor(cursor);
    show_hover(cursor);
    return;
  }
  if (event.key === 'Delete' || event.key === 'Backspace') {
    const index = model.robot_at(cursor[0], cursor[1]);
    if (index >= 0) {
      model.remove_robot(index);
      after_edit({ robots_changed: true });
      event.preventDefault();
    }
  }
}

// ---------------------------------------------------------------- form controls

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
  option_input('k1-input', 'k1', Number);
  option_input('k2-input', 'k2', Number);
  option_input('supplemental-input', 'supplemental_paths', Number);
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
  el('save-button').addEventListener('click', () => download('gridsweep-request.json', state.model.to_request()));
  el('save-plan-button').addEventListener('click', () => {
    if (state.plan) download(`gridsweep-plan-${state.plan.id ?? 'unsaved'}.json`, state.plan.response);
  });
  el('time-slider').addEventListener('input', (event) => {
    stop_playback();
    set_time(Number(event.target.value));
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

async function main() {
  wire_canvas();
  wire_controls();
  await load_examples();
  read_openapi();
  refresh_recent();
  await route();
}

main();
