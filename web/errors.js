// Shows a problem document (RFC 9457) next to the fields at fault. Each
// error's JSON Pointer is matched against the `data-error-for` pointers of
// the page, longest prefix first, so /robots/1/start lands on the second
// robot's entry and /map/cells/3 on the map section. The message names the
// place as the page shows it (error_text.js), never by the bare pointer.

import { advice_for, in_page_words, place_of } from './error_text.js';

function decode_segment(segment) {
  return segment.replace(/~1/g, '/').replace(/~0/g, '~');
}

export function pointer_segments(pointer) {
  if (!pointer || pointer === '/') return [];
  return pointer.replace(/^\//, '').split('/').map(decode_segment);
}

function element_for(root, segments) {
  for (let n = segments.length; n > 0; --n) {
    const prefix = '/' + segments.slice(0, n).join('/');
    const element = root.querySelector(`[data-error-for="${CSS.escape(prefix)}"]`);
    if (element) return element;
  }
  return null;
}

// The message goes after an input (inside its group) or at the end of a
// section, so it reads next to what it is about.
export function error_message_element(tag, error, model) {
  const message = document.createElement(tag);
  message.dataset.path = error.path ?? '';
  const where = document.createElement('strong');
  where.textContent = place_of(error.path, model);
  const text = in_page_words(error.message ?? String(error), model);
  message.append(where, ': ', /[.!?]$/.test(text) ? text : `${text}.`);
  const advice = advice_for(error, model);
  if (advice) {
    const what = document.createElement('span');
    what.className = 'advice';
    what.textContent = ` ${advice}`;
    message.append(what);
  }
  return message;
}

function attach_message(element, error, model) {
  const message = error_message_element('p', error, model);
  message.className = 'field-error';
  if (element.matches('input, select, textarea')) {
    element.setAttribute('aria-invalid', 'true');
    element.insertAdjacentElement('afterend', message);
  } else {
    element.classList.add('has-error');
    element.appendChild(message);
  }
}

export function clear_field_errors(root) {
  root.querySelectorAll('.field-error').forEach((element) => element.remove());
  root.querySelectorAll('[aria-invalid]').forEach((element) => element.removeAttribute('aria-invalid'));
  root.querySelectorAll('.has-error').forEach((element) => element.classList.remove('has-error'));
}

// Returns the robot indexes named, so the canvas can mark them too.
export function show_field_errors(root, errors, model) {
  const robots = new Set();
  for (const error of errors || []) {
    const segments = pointer_segments(error.path);
    if (segments[0] === 'robots' && /^\d+$/.test(segments[1] ?? '')) robots.add(Number(segments[1]));
    const element = element_for(root, segments);
    if (element) attach_message(element, error, model);
  }
  return { robots: [...robots] };
}
