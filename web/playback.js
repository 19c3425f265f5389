// Playing a plan back: the time slider, play and pause.

import { update_robot_states } from './figures.js';
import { el, renderer, state } from './page.js';

const kPlaybackSeconds = 12;

export function sync_playback() {
  const slider = el('time-slider');
  const last = renderer.last_step();
  slider.max = String(last);
  slider.value = String(state.time);
  slider.disabled = !state.plan;
  el('play-button').disabled = !state.plan;
  el('time-label').textContent = `step ${state.time} / ${last}`;
}

export function set_time(step) {
  state.time = step;
  renderer.set_time(step);
  el('time-slider').value = String(step);
  el('time-label').textContent = `step ${step} / ${renderer.last_step()}`;
  update_robot_states();
}

export function stop_playback() {
  state.playing = false;
  const button = el('play-button');
  button.textContent = '▶ Play';
  button.setAttribute('aria-label', 'Play');
}

export function start_playback() {
  const last = renderer.last_step();
  if (last === 0) return;
  if (state.time >= last) set_time(0);
  state.playing = true;
  const button = el('play-button');
  button.textContent = '⏸ Pause';
  button.setAttribute('aria-label', 'Pause');
  const steps_per_second = Math.max(4, last / kPlaybackSeconds) * Number(el('speed-select').value);
  let position = state.time;
  let previous = performance.now();
  const frame = (now) => {
    if (!state.playing) return;
    // A frame's timestamp may precede the performance.now() read before it.
    position = Math.min(last, position + (Math.max(0, now - previous) / 1000) * steps_per_second);
    previous = Math.max(previous, now);
    const step = Math.floor(position);
    if (step !== state.time) set_time(step);
    if (step >= last) {
      stop_playback();
      return;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}
