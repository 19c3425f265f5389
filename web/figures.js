// The plan's figures: the metrics table and the table of robots, whose
// state column follows the playback.

import { el, format_number, make_swatch, state } from './page.js';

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

export function render_metrics() {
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

export function render_robot_table() {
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

export function update_robot_states() {
  const response = state.plan?.response;
  if (!response) return;
  const longest = Math.max(...response.robots.map((robot) => robot.path.length));
  el('robot-table').querySelectorAll('tbody tr').forEach((row) => {
    const robot = response.robots[Number(row.dataset.robot)];
    row.querySelector('.robot-state').textContent = robot_state_text(robot, robot.path.length === longest);
  });
}
