// Planning the map on show. The request goes out with `Prefer:
// respond-async`, so a long plan never holds a connection until a gateway
// gives up: the server answers 202 with the plan's id at once, and the page
// polls GET /v1/plans/{id}, showing the plan queued or running and for how
// long, until it is done or failed. Cancel deletes it (DELETE stops a
// queued or running plan, and the server keeps no record of it). The answer
// is drawn unless the map changed meanwhile.

import { ApiError, delete_plan, get_plan, post_plan_async } from './api.js';
import { plan_summary_text } from './figures.js';
import { render_robot_list, sync_form } from './form.js';
import { el, format_number, hide_errors, set_status, show_error, state } from './page.js';
import { stop_playback } from './playback.js';
import { refresh_recent, remember_plan_name } from './recent.js';
import { adopt_coverage_grid, show_plan } from './scene.js';

const kPollMs = 400;
const kTickMs = 100;

function elapsed_s(job) {
  return (performance.now() - job.started) / 1000;
}

// The budget the plan runs under: the request's timeout_ms, else the
// server's default (30 s unless its --timeout-ms says otherwise).
function budget_text() {
  const ms = state.model.options.timeout_ms;
  return typeof ms === 'number' ? `budget ${format_number(ms / 1000, 1)} s` : 'server\'s default budget';
}

function progress_text(job) {
  const what = job.id ? `Plan ${job.id}` : 'Plan';
  const phase = job.cancelled ? 'cancelling' : job.status;
  return `${what}: ${phase} · ${format_number(elapsed_s(job), 1)} s (${job.budget})`;
}

function show_progress(job) {
  const box = el('plan-progress');
  box.hidden = false;
  box.dataset.status = job.cancelled ? 'cancelling' : job.status;
  el('plan-progress-text').textContent = progress_text(job);
  el('cancel-button').disabled = job.cancelled;
}

function begin(job) {
  const button = el('plan-button');
  button.disabled = true;
  button.setAttribute('aria-busy', 'true');
  show_progress(job);
  job.ticker = setInterval(() => show_progress(job), kTickMs);
}

function end(job) {
  clearInterval(job.ticker);
  // A followed plan the page moved on from may end after the next began.
  if (state.job && state.job !== job) return;
  state.job = null;
  el('plan-progress').hidden = true;
  const button = el('plan-button');
  button.disabled = false;
  button.removeAttribute('aria-busy');
}

function set_phase(job, status) {
  if (job.status === status) return;
  job.status = status;
  show_progress(job);
  if (!job.cancelled) set_status(`Plan ${job.id} is ${status}…`);
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// The plan's result once done; null once cancelled; a failed plan throws
// its problem (a missed deadline is a 504 there too).
async function wait_for_result(job) {
  for (;;) {
    await sleep(kPollMs);
    if (job.cancelled || job.abandoned?.()) return null;
    let record;
    try {
      record = await get_plan(job.id);
    } catch (error) {
      // A poll sent just before Cancel may find the plan already deleted.
      if (job.cancelled && error instanceof ApiError && error.status === 404) return null;
      throw error;
    }
    if (job.cancelled || job.abandoned?.()) return null;
    set_phase(job, record.status);
    if (record.status === 'done') return record.result;
    if (record.status === 'failed') {
      const problem = record.error ?? {};
      throw new ApiError(problem.detail ?? problem.title ?? 'The plan failed.', problem.status ?? 0, problem);
    }
  }
}

async function send_cancel(job) {
  try {
    await delete_plan(job.id);
    set_status(`Plan ${job.id} cancelled after ${format_number(elapsed_s(job), 1)} s; the server stopped it and keeps no record of it.`);
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error, `Plan ${job.id} could not be cancelled`);
  }
  refresh_recent();
}

// Cancel: the plan in flight is deleted on the server, which stops it.
export function cancel_plan() {
  const job = state.job;
  if (!job || job.cancelled) return;
  job.cancelled = true;
  show_progress(job);
  // Before the 202 there is no id yet: plan() deletes it once it has one.
  if (job.id) send_cancel(job);
}

function draw_result(body) {
  adopt_coverage_grid(state.model, body);
  remember_plan_name(body.id, body, state.model);
  state.plan = { id: body.id ?? null, response: body };
  if (state.model.world) {
    sync_form();
    render_robot_list();
  }
  show_plan();
  if (body.id) history.replaceState(null, '', `?plan=${encodeURIComponent(body.id)}`);
  set_status(`Planned: ${plan_summary_text(body)}.`);
}

// A stored plan that is still queued or running (opened by its address or
// from the recent list) is followed as the page's own plans are: progress,
// Cancel, and its result drawn once done. `abandoned` says when the page
// has moved on to another plan, which ends the following (not the plan).
export async function follow_plan(record, abandoned) {
  if (state.job && !state.job.abandoned?.()) return;
  const submitted = Date.parse(record.submitted_at ?? '');
  const started = performance.now() - (Number.isFinite(submitted) ? Math.max(0, Date.now() - submitted) : 0);
  const job = { id: record.id, status: record.status, started, cancelled: false, budget: budget_text(), abandoned };
  state.job = job;
  begin(job);
  const edits = state.edits;
  try {
    const result = await wait_for_result(job);
    if (!result || abandoned()) return;
    if (edits !== state.edits) {
      set_status(`Plan ${job.id} is done, but the map changed meanwhile: plan again, or open it from the recent plans.`);
      return;
    }
    draw_result({ ...result, id: result.id ?? job.id });
    refresh_recent();
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error);
    refresh_recent();
  } finally {
    end(job);
  }
}

export async function plan() {
  if (state.job) return;
  hide_errors();
  stop_playback();
  const job = { id: null, status: 'sending', started: performance.now(), cancelled: false, budget: budget_text() };
  state.job = job;
  begin(job);
  set_status('Sending the plan…');
  const edits = state.edits;
  try {
    const { body, accepted } = await post_plan_async(state.model.to_request());
    let result = body;
    if (accepted) {
      job.id = body.id;
      if (job.cancelled) {
        await send_cancel(job);
        return;
      }
      set_phase(job, body.status ?? 'queued');
      refresh_recent();
      result = await wait_for_result(job);
      if (!result) return;
    }
    if (edits !== state.edits) {
      set_status('The map changed while planning: plan again.');
      return;
    }
    draw_result(result);
    refresh_recent();
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error);
    if (job.id) refresh_recent();
  } finally {
    end(job);
  }
}
