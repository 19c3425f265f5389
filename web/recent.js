// Stored plans: the list of recent plans, and opening one (waiting for it
// while it is still being planned).

import { ApiError, get_plan, list_plans } from './api.js';
import { PlanRequestModel, RequestError } from './model.js';
import { MapFileError } from './world.js';
import { mark_other_in_select } from './files.js';
import { el, hide_errors, set_status, show_error, state } from './page.js';
import { adopt_coverage_grid, set_model } from './scene.js';

const kRecentLimit = 10;
const kPollMs = 700;

export async function open_stored_plan(id) {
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
// A done plan's list entry carries `summary: {metrics, algorithm, robots}`
// (api::plan_summary); other states carry none.
function summary_figure(item, key) {
  const value = item.summary?.metrics?.[key];
  return typeof value === 'number' ? value : undefined;
}

export async function refresh_recent() {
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
    const llp = summary_figure(item, 'llp');
    if (llp !== undefined) details.push(`llp ${llp}`);
    const ratio = summary_figure(item, 'llp_ratio');
    if (typeof ratio === 'number') details.push(`llp/LB ${ratio.toFixed(3)}`);
    const robots = summary_figure(item, 'robots');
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
