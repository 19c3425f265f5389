// Planning the map on show: POST the request, then draw the answer unless
// the map changed meanwhile.

import { ApiError, post_plan } from './api.js';
import { render_robot_list, sync_form } from './form.js';
import { el, format_number, hide_errors, set_status, show_error, state } from './page.js';
import { stop_playback } from './playback.js';
import { refresh_recent } from './recent.js';
import { adopt_coverage_grid, show_plan } from './scene.js';

export async function plan() {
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
