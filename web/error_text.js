// A problem's errors in the page's own words. The server names each fault
// with a 0-based JSON Pointer into the request (/robots/1/start); the page
// shows robots by their marker number (1-based, kept for the robot's life)
// and id, and fields by their labels. Each error also gets what to do
// about it, where the page knows a remedy the server's sentence leaves out.
// The pointer itself stays on the message as data-path, for developers.

import { pointer_segments } from './errors.js';

const kRobotFields = {
  id: 'id',
  start: 'start cell',
  position: 'position',
  speed: 'speed',
  speed_m_per_s: 'speed',
  turn_time_s: 'turn time',
};

const kOptionLabels = {
  partitioner: 'Partitioner',
  pattern: 'Pattern',
  k1: 'k1 (distance)',
  k2: 'k2 (angle)',
  supplemental_paths: 'Supplemental paths',
  timeout_ms: 'Time budget',
  unreachable: 'Unreachable cells',
  turn_cost: 'Turn cost',
};

const kMapLabels = {
  coverage_cell_m: 'Coverage cell',
  unknown_is: 'Unknown space',
  cells: 'Map cells',
};

// "robot 2 (r2)": the marker number the canvas and the list show.
export function robot_name(model, index) {
  const robot = model?.robots?.[index];
  if (!robot) return `robot ${index + 1}`;
  return `robot ${model.marker_of(index)} (${robot.id})`;
}

function capitalised(text) {
  return text.charAt(0).toUpperCase() + text.slice(1);
}

// Where an error is, as the page labels it.
export function place_of(pointer, model) {
  const segments = pointer_segments(pointer);
  const [head, second, third] = segments;
  if (head === 'robots' && /^\d+$/.test(second ?? '')) {
    const name = capitalised(robot_name(model, Number(second)));
    return third ? `${name}, ${kRobotFields[third] ?? third}` : name;
  }
  if (head === 'robots') return 'Robots';
  if (head === 'options') return second ? `Option ${kOptionLabels[second] ?? second}` : 'Options';
  if (head === 'map') return second ? kMapLabels[second] ?? `Map (${second})` : 'Map';
  if (head === 'query') return second === 'max_nodes' ? 'VDA 5050 base nodes' : `Export setting ${second}`;
  return 'Request';
}

// Pointers quoted inside a sentence ("repeats robot r1 of /robots/0") read
// as the page names them too.
export function in_page_words(text, model) {
  return String(text).replace(/\/robots\/(\d+)(?:\/[A-Za-z_]+)*/g, (_, index) => robot_name(model, Number(index)));
}

// What to do, for the faults an operator meets at the page.
export function advice_for(error, model) {
  const [head, , third] = pointer_segments(error.path);
  const message = String(error.message ?? '');
  if (head === 'robots' && third === 'start' && /obstacle/.test(message)) {
    return 'Move the robot to a free cell (tool Add / move robots) or clear that obstacle.';
  }
  if (head === 'robots' && third === 'position' && /outside/.test(message)) {
    return 'Move the robot onto the map (tool Add / move robots).';
  }
  if (head === 'robots' && third === 'position') {
    return model?.world
      ? 'Move the robot onto a free coverage cell, or make the coverage cell smaller so that free space there is a cell of its own.'
      : 'Move the robot onto a free cell.';
  }
  if (head === 'robots' && third === 'id') return 'Give each robot a unique, non-empty id in the list of robots.';
  if (head === 'robots' && !third && /at least|required|empty/.test(message)) return 'Add a robot with the tool Add / move robots.';
  if (head === 'options' && error.path === '/options/timeout_ms') return 'Type a time budget between 0.001 and 300 seconds, or leave it empty.';
  return '';
}
