// A plan refused because some free cells cannot be reached from any robot
// start: the banner offers the two fixes the server's message names, and
// on a cells map the canvas marks the cells at fault. The page finds them
// itself (a breadth-first search from the starts over the free cells, as
// the server does); on a map in metres the coverage grid is the server's,
// so only the fix that needs no cells is offered there.

import { el, on_refusal, renderer, set_status, state } from './page.js';
import { plan } from './planning.js';
import { after_edit } from './scene.js';

const kUnreachable = /cannot be reached from any robot start/;

// Free cells no start reaches, as indexes r * cols + c.
export function unreachable_cells(model) {
  const { rows, cols, obstacles } = model;
  const seen = new Uint8Array(rows * cols);
  const queue = [];
  for (const robot of model.robots) {
    const index = robot.start[0] * cols + robot.start[1];
    if (!obstacles[index] && !seen[index]) {
      seen[index] = 1;
      queue.push(index);
    }
  }
  for (let head = 0; head < queue.length; ++head) {
    const index = queue[head];
    const r = Math.floor(index / cols);
    const c = index % cols;
    for (const [nr, nc] of [[r - 1, c], [r + 1, c], [r, c - 1], [r, c + 1]]) {
      if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) continue;
      const next = nr * cols + nc;
      if (obstacles[next] || seen[next]) continue;
      seen[next] = 1;
      queue.push(next);
    }
  }
  const out = [];
  for (let index = 0; index < rows * cols; ++index) if (!obstacles[index] && !seen[index]) out.push(index);
  return out;
}

function fix_button(id, text, title, action) {
  const button = document.createElement('button');
  button.type = 'button';
  button.id = id;
  button.textContent = text;
  button.title = title;
  button.addEventListener('click', action);
  return button;
}

function block(cells) {
  const { model } = state;
  for (const index of cells) model.set_obstacle(Math.floor(index / model.cols), index % model.cols, true);
  renderer.set_highlight([]);
  el('error-banner').hidden = true;
  after_edit();
  set_status(`${cells.length} unreachable cell${cells.length === 1 ? '' : 's'} blocked (Undo brings them back): plan again.`);
}

function plan_without_them() {
  state.model.options.unreachable = 'ignore';
  renderer.set_highlight([]);
  plan();
}

function offer_fixes(problem, banner) {
  const refused = (problem?.errors ?? []).some((error) => error.path === '/map' && kUnreachable.test(error.message ?? ''));
  if (!refused || !state.model) return;
  const cells = state.model.world ? [] : unreachable_cells(state.model);
  renderer.set_highlight(cells);
  const line = document.createElement('p');
  line.className = 'fixes';
  if (cells.length > 0) {
    line.append(`${cells.length} cell${cells.length === 1 ? ' is' : 's are'} marked on the map. `);
    line.append(fix_button('block-unreachable', 'Block them', 'Turn the marked cells into obstacles (an edit Undo takes back)', () => block(cells)));
    line.append(' ');
  }
  line.append(
    fix_button('ignore-unreachable', 'Plan without them', 'Plan again with options.unreachable "ignore": the cells no robot can reach are left out of the plan', plan_without_them),
  );
  banner.appendChild(line);
}

on_refusal(offer_fixes);
