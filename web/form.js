// The form beside the canvas: map size and options, the settings of a map
// in metres, and the list of robots.

import { MapFileError, pixel_grid } from './world.js';
import { el, make_swatch, show_error, state } from './page.js';
import { after_edit } from './scene.js';

export function sync_form() {
  const { model } = state;
  el('rows-input').value = model.rows;
  el('cols-input').value = model.cols;
  el('partitioner-select').value = model.options.partitioner ?? 'rpep';
  el('pattern-select').value = model.options.pattern ?? 'auto';
  el('k1-input').value = model.options.k1 ?? '';
  el('k2-input').value = model.options.k2 ?? '';
  el('supplemental-input').value = model.options.supplemental_paths ?? '';
  el('turn-cost-input').value = model.options.turn_cost ?? '';
  const budget_ms = model.options.timeout_ms;
  el('budget-input').value = typeof budget_ms === 'number' ? budget_ms / 1000 : budget_ms ?? '';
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
export function sync_world_form() {
  const { world } = state.model;
  el('world-fields').hidden = !world;
  for (const id of ['resize-button', 'clear-button', 'rows-input', 'cols-input']) el(id).disabled = Boolean(world);
  const obstacle_tool = document.querySelector('input[name="tool"][value="obstacle"]');
  obstacle_tool.disabled = Boolean(world);
  if (world && obstacle_tool.checked) {
    const inspect = document.querySelector('input[name="tool"][value="inspect"]');
    inspect.checked = true;
    inspect.dispatchEvent(new Event('change'));
  }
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

export function render_robot_list() {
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

// A setting of the coverage grid changed: the grid on show is the map's
// pixels again until the next plan brings the new coverage grid.
export function after_world_edit(change) {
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
export function set_robot_motion(key, input) {
  const value = Number(input.value);
  state.model.set_motion(key, input.value.trim() === '' ? undefined : Number.isFinite(value) ? value : input.value);
  after_edit();
}
