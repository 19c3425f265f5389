// Stored plans: the list of recent plans, and opening one (one still being
// planned is followed by planning.js, with its progress and Cancel).

import { ApiError, get_plan, list_plans } from './api.js';
import { PlanRequestModel, RequestError } from './model.js';
import { MapFileError } from './world.js';
import { mark_other_in_select } from './files.js';
import { el, format_number, hide_errors, set_status, show_error, state } from './page.js';
import { follow_plan } from './planning.js';
import { adopt_coverage_grid, set_model } from './scene.js';

const kRecentLimit = 10;
const kNamesKey = 'gridsweep.plan-names';
const kMaxNames = 200;

// The list of plans carries no map, so the page keeps the name and size of
// the maps it planned in localStorage, by plan id. A plan made elsewhere is
// named by its figures.
function read_names() {
  try {
    return JSON.parse(localStorage.getItem(kNamesKey) ?? '{}') ?? {};
  } catch {
    return {};
  }
}

function map_size(response, model) {
  const frame = response.map_frame;
  if (frame) {
    const metres = (cells) => format_number(cells * frame.coverage_cell_m, 1);
    return `${metres(frame.cols)}×${metres(frame.rows)} m`;
  }
  return `${model.rows}×${model.cols} cells`;
}

// The select names the map on show: an example's title, a file's name, a
// stored plan.
function map_name() {
  const select = el('example-select');
  return select.selectedOptions[0]?.textContent?.trim() || 'Map';
}

export function remember_plan_name(id, response, model) {
  if (!id) return;
  const names = read_names();
  names[id] = { map: map_name(), size: map_size(response, model) };
  const ids = Object.keys(names);
  for (const old of ids.slice(0, Math.max(0, ids.length - kMaxNames))) delete names[old];
  try {
    localStorage.setItem(kNamesKey, JSON.stringify(names));
  } catch {
    // Storage may be full or disabled: the list then names plans by figures.
  }
}

function plan_title(item, names) {
  const known = names[item.id];
  if (known) return `${known.map}, ${known.size}`;
  const cells = summary_figure(item, 'free_cells');
  return cells !== undefined ? `Plan of ${cells} cells` : `Plan ${String(item.id).slice(0, 8)}`;
}

// The entry of the plan on show is marked (and named so to screen readers).
export function mark_open_plan() {
  const open = state.plan?.id ?? null;
  for (const entry of el('recent-plans').children) {
    const is_open = open !== null && entry.dataset.id === open;
    entry.classList.toggle('open', is_open);
    const link = entry.querySelector('a');
    if (!link) continue;
    if (is_open) link.setAttribute('aria-current', 'true');
    else link.removeAttribute('aria-current');
  }
}

export async function open_stored_plan(id) {
  const token = ++state.open_token;
  hide_errors();
  set_status(`Opening plan ${id}…`);
  try {
    const record = await get_plan(id);
    if (token !== state.open_token) return true;
    const model = PlanRequestModel.from_request(record.request);
    mark_other_in_select(`Stored plan ${id}`);
    if (record.status === 'done' && record.result) {
      adopt_coverage_grid(model, record.result);
      set_model(model, { id: record.id ?? id, response: record.result });
      mark_open_plan();
      set_status(`Stored plan ${id}, submitted ${record.submitted_at ?? ''}.`);
      return true;
    }
    set_model(model, null);
    if (record.status === 'failed') {
      const problem = record.error ?? {};
      show_error(new ApiError(problem.detail ?? problem.title ?? 'The plan failed.', problem.status ?? 0, problem));
      return true;
    }
    // Queued or running: followed with its progress and Cancel.
    set_status(`Plan ${id} is ${record.status}…`);
    follow_plan({ ...record, id: record.id ?? id }, () => token !== state.open_token);
    return true;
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
  const names = read_names();
  for (const item of plans) {
    const entry = document.createElement('li');
    entry.dataset.id = item.id;
    const link = document.createElement('a');
    link.href = `?plan=${encodeURIComponent(item.id)}`;
    link.textContent = plan_title(item, names);
    link.title = `Plan ${item.id}`;
    link.addEventListener('click', (event) => {
      event.preventDefault();
      history.pushState(null, '', link.href);
      open_stored_plan(item.id);
    });
    const details = [item.status, String(item.id).slice(0, 8)];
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
    const badge = document.createElement('span');
    badge.className = 'open-badge';
    badge.textContent = 'on show';
    entry.append(link, badge, meta, when);
    list.appendChild(entry);
  }
  mark_open_plan();
}
