// The plan's figures: the metrics table and the table of robots, whose
// state column follows the playback.

import { el, format_number, make_swatch, state } from './page.js';
import { last_finishers } from './timeline.js';

// Every figure has a short help (the row's title, shown on hover and read
// by screen readers as the row's description) and a unit in its label. A
// plan has one unit system: cells and steps on a cells map; metres and
// seconds on a map in metres, where the figures counted in cells are left
// out (their help names the cells behind the metres).
const kHelp = {
  makespan_s: 'When the last robot finishes: the largest estimated duration (path length ÷ speed + turns × turn time).',
  llp: 'Length of the longest path, in cells: the plan\'s makespan when every robot has the same speed.',
  makespan_m: 'Length of the longest path in metres ((cells − 1) × coverage cell).',
  tpt: 'Turns on all paths together (a quarter turn counts 1, a reversal 2).',
  lower_bound: 'LB = ceil(free cells ÷ robots): no plan\'s longest path can be shorter.',
  lower_bound_m: 'The lower bound LB in metres: no plan\'s longest path can be shorter.',
  llp_ratio: 'llp ÷ LB: 1.000 is the best possible; 1.050 is 5 % above the bound.',
  free_cells: 'Cells swept: the free cells less any left out as unreachable.',
  robots: 'Robots in the plan.',
  total_length: 'Cells on all paths together (a cell on two paths counts twice).',
  total_length_m: 'All paths together in metres.',
  area_m2: 'Area swept, in square metres.',
  makespan_time: 'Longest path ÷ its robot\'s speed, in the request\'s own time unit (speed is cells per unit time).',
  makespan_cost: 'Largest path length + turn cost × turns, in cells: what the refinement minimised.',
  unreachable_cells: 'Free cells no robot can reach, left out of the plan (options.unreachable: ignore).',
  reassigned_cells: 'Cells still to sweep that moved to another robot in this repair.',
  total_ms: 'Wall-clock time the server spent planning.',
  partition_ms: 'Time spent splitting the map into sub-areas.',
  path_ms: 'Time spent planning each sub-area\'s path.',
  refine_ms: 'Time spent refining the plan after the first split.',
  refine_iterations_run: 'Refinement iterations spent (one re-plans about two sub-areas).',
  refine_stopped_by: 'What ended the refinement: converged, its iteration budget, its time limit, or the plan\'s deadline.',
  first_partition: 'The split the refinement started from.',
  algorithm: 'The partitioner and the path planner used.',
  pattern: 'How the paths are laid out: spanning trees or lanes. Under the auto pattern, the one that finishes soonest (turns counted at the turn cost) wins.',
  map_frame: 'The coverage grid the plan is made on: its size, cell, frame and origin.',
  id: 'The id the plan is stored under (GET /v1/plans/{id}).',
};

// [key, label, digits, unit system]: 'cells' rows show on cells maps only,
// 'metres' rows on maps in metres only, others on both.
const kMetricRows = [
  ['makespan_s', 'Makespan (s)', 1, 'metres'],
  ['llp', 'Longest path, llp (cells)', 0, 'cells'],
  ['makespan_m', 'Longest path, llp (m)', 2, 'metres'],
  ['tpt', 'Total turns, tpt', 0],
  ['lower_bound', 'Lower bound, LB (cells)', 0, 'cells'],
  ['lower_bound_m', 'Lower bound, LB (m)', 2, 'metres'],
  ['llp_ratio', 'llp / LB', 3],
  ['free_cells', 'Cells swept', 0],
  ['area_m2', 'Area (m²)', 2, 'metres'],
  ['robots', 'Robots', 0],
  ['total_length', 'Total length (cells)', 0, 'cells'],
  ['total_length_m', 'Total length (m)', 2, 'metres'],
  ['makespan_time', 'Makespan (cells ÷ speed)', 2, 'cells'],
  ['makespan_cost', 'Makespan with turn cost (cells)', 2],
  ['unreachable_cells', 'Unreachable cells left out', 0],
  ['total_ms', 'Planning time (ms)', 2],
  ['partition_ms', 'Partition (ms)', 2],
  ['path_ms', 'Paths (ms)', 2],
  ['refine_ms', 'Refinement (ms)', 2],
  ['refine_iterations_run', 'Refinement iterations', 0],
];

// A plan of a map in metres reads in metres (and seconds, when its robots
// have speeds).
export function in_metres(response) {
  return Boolean(response?.map_frame);
}

function sum(values) {
  return values.reduce((total, value) => total + value, 0);
}

// The figures the page adds to the server's, in the plan's units.
function derived_metrics(response) {
  const metrics = { ...response.metrics };
  if (metrics.llp_ratio === undefined && metrics.lower_bound > 0) metrics.llp_ratio = metrics.llp / metrics.lower_bound;
  const robots = response.robots ?? [];
  if (robots.length > 0 && robots.every((robot) => typeof robot.estimated_duration_s === 'number')) {
    metrics.makespan_s = Math.max(...robots.map((robot) => robot.estimated_duration_s));
  }
  if (robots.length > 0 && robots.every((robot) => typeof robot.path_length_m === 'number')) {
    metrics.total_length_m = sum(robots.map((robot) => robot.path_length_m));
  }
  return metrics;
}

// One line for the status bar, in the plan's units.
export function plan_summary_text(response) {
  const metrics = derived_metrics(response);
  const ratio = `llp/LB ${format_number(metrics.llp_ratio, 3)}`;
  if (!in_metres(response)) return `longest path ${metrics.llp} cells, ${ratio}`;
  const time = typeof metrics.makespan_s === 'number' ? `makespan ${format_number(metrics.makespan_s, 1)} s, ` : '';
  return `${time}longest path ${format_number(metrics.makespan_m, 2)} m, ${ratio}`;
}

function metric_row(key, label, text) {
  const row = document.createElement('tr');
  row.dataset.metric = key;
  const head = document.createElement('th');
  head.scope = 'row';
  head.textContent = label;
  const cell = document.createElement('td');
  cell.textContent = text;
  row.append(head, cell);
  const help = kHelp[key];
  if (help) row.title = help;
  return row;
}

export function render_metrics() {
  const body = el('metrics').tBodies[0];
  body.replaceChildren();
  const response = state.plan?.response;
  if (!response) {
    el('metrics-help').replaceChildren();
    const row = document.createElement('tr');
    const cell = document.createElement('td');
    cell.colSpan = 2;
    cell.className = 'empty';
    cell.textContent = 'Plan the map to see its figures.';
    row.appendChild(cell);
    body.appendChild(row);
    return;
  }
  const metrics = derived_metrics(response);
  const system = in_metres(response) ? 'metres' : 'cells';
  const known = new Set(kMetricRows.map(([key]) => key));
  for (const [key, label, digits, only] of kMetricRows) {
    if (metrics[key] === undefined || (only && only !== system)) continue;
    const row = metric_row(key, label, format_number(metrics[key], digits));
    if (system === 'metres' && (key === 'makespan_m' || key === 'lower_bound_m')) {
      const cells = metrics[key === 'makespan_m' ? 'llp' : 'lower_bound'];
      row.title = `${row.title} ${cells} cells.`;
    }
    body.appendChild(row);
  }
  for (const key of ['refine_stopped_by', 'first_partition']) {
    if (typeof metrics[key] === 'string') body.appendChild(metric_row(key, key === 'first_partition' ? 'First split' : 'Refinement stopped by', metrics[key]));
  }
  // Figures added to the contract later show up without a change here.
  for (const [key, value] of Object.entries(metrics)) {
    if (!known.has(key) && typeof value === 'number') {
      body.appendChild(metric_row(key, key.replace(/_/g, ' '), format_number(value, Number.isInteger(value) ? 0 : 2)));
    }
  }
  const algorithm = response.algorithm;
  if (algorithm) {
    // Lanes share the map out themselves: the partitioner plays no part.
    const text = algorithm.path_planner === 'lanes' ? 'lanes' : [algorithm.partitioner, algorithm.path_planner].filter(Boolean).join(' + ');
    body.appendChild(metric_row('algorithm', 'Algorithm', text));
    const pattern = algorithm.path_planner === 'lanes' ? 'lanes' : 'spanning trees';
    const asked = algorithm.pattern ?? 'auto'; // present only when the request chose one
    body.appendChild(metric_row('pattern', 'Pattern', asked === 'auto' ? `${pattern} (won under auto)` : pattern));
  }
  const frame = response.map_frame;
  if (frame) {
    const origin = (frame.origin ?? []).map((value) => format_number(value, 2)).join(', ');
    body.appendChild(metric_row('map_frame', 'Coverage grid', `${frame.rows}×${frame.cols} cells of ${frame.coverage_cell_m} m, frame "${frame.frame_id}", origin [${origin}]`));
  }
  if (state.plan.id) body.appendChild(metric_row('id', 'Plan id', state.plan.id));
  write_metrics_help(body);
}

// The help of the rows on show, as a list a phone can read too.
function write_metrics_help(body) {
  const list = el('metrics-help');
  list.replaceChildren();
  for (const row of body.rows) {
    if (!row.title) continue;
    const term = document.createElement('dt');
    term.textContent = row.cells[0].textContent;
    const meaning = document.createElement('dd');
    meaning.textContent = row.title;
    list.append(term, meaning);
  }
}

function robot_state_text(index, is_last) {
  if (state.time < state.timeline.finish_of(index)) return 'sweeping';
  return is_last ? 'finishes last' : 'done';
}

// The robots that finish last on the plan's clock: by duration where
// robots have speeds, by steps otherwise.
function last_robots(response) {
  return last_finishers(state.timeline, response.robots.length);
}

// Metres and seconds columns, for plans of maps in metres.
const kRobotFigures = [
  ['path_length_m', 'm', 'Path length in metres: (cells on the path − 1) × coverage cell.'],
  ['estimated_duration_s', 's', 'Estimated duration in seconds: path length ÷ speed + turns × turn time.'],
];

function robot_table_extras(response) {
  return kRobotFigures.filter(([key]) => response.robots.some((robot) => typeof robot[key] === 'number'));
}

function render_robot_table_head(response) {
  const head = el('robot-table').tHead.rows[0];
  head.querySelectorAll('[data-figure]').forEach((cell) => cell.remove());
  // A plan in metres gives its path lengths in metres, not cells.
  el('length-head').hidden = in_metres(response);
  const state_head = head.cells[head.cells.length - 1];
  for (const [key, label, title] of response ? robot_table_extras(response) : []) {
    const cell = document.createElement('th');
    cell.scope = 'col';
    cell.dataset.figure = key;
    cell.title = title;
    const abbreviation = document.createElement('abbr');
    abbreviation.title = title;
    abbreviation.textContent = label;
    cell.append(abbreviation);
    head.insertBefore(cell, state_head);
  }
}

export function render_robot_table() {
  const body = el('robot-table').tBodies[0];
  body.replaceChildren();
  const response = state.plan?.response;
  render_robot_table_head(response);
  if (!response) return;
  const last = last_robots(response);
  const extra = robot_table_extras(response);
  const counts = (robot) => (in_metres(response) ? [robot.area_cells, robot.turns] : [robot.area_cells, robot.length ?? robot.path.length, robot.turns]);
  response.robots.forEach((robot, index) => {
    const row = document.createElement('tr');
    row.dataset.robot = index;
    const name = document.createElement('th');
    name.scope = 'row';
    name.append(make_swatch(index), String(robot.id));
    const cells = counts(robot).map((value) => {
      const cell = document.createElement('td');
      cell.textContent = format_number(value, 0);
      return cell;
    });
    const status = document.createElement('td');
    status.className = 'robot-state';
    if (last.has(index)) row.classList.add('last');
    status.textContent = robot_state_text(index, last.has(index));
    const figures = extra.map(([key]) => {
      const cell = document.createElement('td');
      cell.dataset.figure = key;
      cell.textContent = format_number(robot[key], key === 'estimated_duration_s' ? 1 : 2);
      return cell;
    });
    row.append(name, ...cells, ...figures, status);
    body.appendChild(row);
  });
}

export function update_robot_states() {
  const response = state.plan?.response;
  if (!response) return;
  const last = last_robots(response);
  el('robot-table').querySelectorAll('tbody tr').forEach((row) => {
    const index = Number(row.dataset.robot);
    row.querySelector('.robot-state').textContent = robot_state_text(index, last.has(index));
  });
}
