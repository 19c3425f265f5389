// Playing a plan back: the time slider, play and pause. The clock runs in
// the plan's unit (timeline.js): steps, or seconds where robots have speeds
// on a map in metres, when the slider moves by tenths of a second.

import { update_robot_states } from './figures.js';
import { el, format_number, renderer, state } from './page.js';
import { make_timeline } from './timeline.js';

const kPlaybackSeconds = 12;
const kSliderTicksPerSecond = 10;

function timeline() {
  return state.timeline ?? { unit: 'step', end: 0, step_of: () => 0, finish_of: () => 0 };
}

function to_slider(t) {
  return timeline().unit === 's' ? Math.ceil(t * kSliderTicksPerSecond - 1e-9) : t;
}

// The slider's last tick is at or past the end, which it stands for.
export function slider_time(value) {
  const { unit, end } = timeline();
  return unit === 's' ? Math.min(end, value / kSliderTicksPerSecond) : value;
}

export function time_text(t) {
  const { unit, end } = timeline();
  if (unit === 's') return `${format_number(t, 1)} s / ${format_number(end, 1)} s`;
  return `step ${t} / ${end}`;
}

function draw_time(t) {
  const { robots } = state.plan?.response ?? { robots: [] };
  const line = timeline();
  renderer.set_steps(robots.map((_, index) => line.step_of(index, t)));
}

// A new plan (or none): its clock, with the time at its end.
export function sync_playback() {
  const response = state.plan?.response ?? null;
  state.timeline = response ? make_timeline(state.model.to_request(), response) : null;
  const { unit, end } = timeline();
  state.time = end;
  const slider = el('time-slider');
  slider.max = String(to_slider(end));
  slider.value = slider.max;
  slider.disabled = !state.plan;
  slider.setAttribute('aria-valuetext', time_text(end));
  el('time-slider-label').textContent = unit === 's' ? 'Time (seconds)' : 'Time step';
  el('play-button').disabled = !state.plan;
  el('time-label').textContent = time_text(end);
  if (response) draw_time(end);
}

export function set_time(t) {
  state.time = t;
  draw_time(t);
  const slider = el('time-slider');
  slider.value = String(to_slider(t));
  slider.setAttribute('aria-valuetext', time_text(t));
  el('time-label').textContent = time_text(t);
  update_robot_states();
}

export function stop_playback() {
  state.playing = false;
  const button = el('play-button');
  button.textContent = '▶ Play';
  button.setAttribute('aria-label', 'Play');
}

export function start_playback() {
  const { unit, end } = timeline();
  if (end === 0) return;
  if (state.time >= end) set_time(0);
  state.playing = true;
  const button = el('play-button');
  button.textContent = '⏸ Pause';
  button.setAttribute('aria-label', 'Pause');
  const floor = unit === 's' ? 0 : 4;
  const per_second = Math.max(floor, end / kPlaybackSeconds) * Number(el('speed-select').value);
  let position = state.time;
  let previous = performance.now();
  const frame = (now) => {
    if (!state.playing) return;
    // A frame's timestamp may precede the performance.now() read before it.
    position = Math.min(end, position + (Math.max(0, now - previous) / 1000) * per_second);
    previous = Math.max(previous, now);
    const t = position >= end ? end : unit === 's' ? Math.floor(position * kSliderTicksPerSecond) / kSliderTicksPerSecond : Math.floor(position);
    if (t !== state.time) set_time(t);
    if (t >= end) {
      stop_playback();
      return;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}
