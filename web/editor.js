// Editing the map on the canvas with the pointer or the keyboard: paint
// obstacles, place, move and remove robots, and describe the cell under
// the cursor. Looking ("inspect") is the default tool: a tap or a click
// then only describes the cell, so that no stray touch edits the map.

import { cell_centre } from './world.js';
import { el, renderer, set_status, state } from './page.js';
import { after_edit } from './scene.js';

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
    if (owner !== undefined && owner >= 0) {
      parts.push(`sub-area of robot ${robots[owner]?.id} (#${model.marker_of(owner)})`);
      const path = state.plan?.response?.robots?.[owner]?.path ?? [];
      const step = path.findIndex((cell) => cell[0] === r && cell[1] === c);
      if (step >= 0) parts.push(`swept at step ${step} of ${path.length - 1}`);
    } else parts.push(state.plan ? 'free, not assigned' : 'free');
  }
  const at = model.robot_at(r, c);
  if (at >= 0) parts.push(`start of robot ${model.robots[at].id}`);
  return parts.join(' · ');
}

function current_tool() {
  return document.querySelector('input[name="tool"]:checked')?.value ?? 'inspect';
}

// Only an editing tool takes the pointer (and touch gestures) from the page.
export function show_tool() {
  el('plan-canvas').classList.toggle('editing', current_tool() !== 'inspect');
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
  if (tool === 'inspect') return;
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

export function show_hover(cell) {
  el('hover-info').textContent = cell ? describe_cell(cell) : 'Hover over or tap a cell to see its coordinates and owner.';
}

export function wire_canvas() {
  const canvas = el('plan-canvas');
  canvas.addEventListener('pointerdown', (event) => {
    if (event.button !== 0) return;
    const cell = renderer.cell_at(event.clientX, event.clientY);
    if (!cell) return;
    if (current_tool() === 'inspect') {
      show_hover(cell);
      return;
    }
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
  // A finger leaves the screen after every tap: what it tapped stays told.
  canvas.addEventListener('pointerleave', (event) => {
    if (event.pointerType === 'mouse') show_hover(null);
  });
  canvas.addEventListener('contextmenu', (event) => {
    if (current_tool() === 'inspect') return;
    const cell = renderer.cell_at(event.clientX, event.clientY);
    const index = cell ? state.model.robot_at(cell[0], cell[1]) : -1;
    if (index < 0) return;
    event.preventDefault();
    state.model.remove_robot(index);
    after_edit({ robots_changed: true });
  });
  canvas.addEventListener('keydown', on_canvas_key);
  document.querySelectorAll('input[name="tool"]').forEach((input) => input.addEventListener('change', show_tool));
  show_tool();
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
  if (current_tool() === 'inspect' && event.key !== ' ' && event.key !== 'Enter') return;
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
