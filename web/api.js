// The page's only link to the server: the public HTTP API of DESIGN.md,
// through relative URLs so that the page works behind any prefix or proxy.

export class ApiError extends Error {
  // problem: the RFC 9457 document when the server sent one, else null.
  constructor(message, status, problem) {
    super(message);
    this.status = status;
    this.problem = problem;
  }
}

async function read_body(response) {
  const text = await response.text();
  if (!text) return null;
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

async function fetch_or_throw(url, init) {
  try {
    return await fetch(url, init);
  } catch (error) {
    throw new ApiError(`Could not reach the server (${error.message}).`, 0, null);
  }
}

function problem_error(response, body) {
  const problem = body && typeof body === 'object' ? body : null;
  const sentence = problem?.detail || problem?.title || `The server answered ${response.status} ${response.statusText}.`;
  return new ApiError(sentence, response.status, problem);
}

async function call(url, init = {}) {
  const response = await fetch_or_throw(url, { ...init, headers: { Accept: 'application/json', ...(init.headers || {}) } });
  const body = await read_body(response);
  if (!response.ok) throw problem_error(response, body);
  return { body, status: response.status, location: response.headers.get('Location') };
}

// The file name of a Content-Disposition header: filename* (RFC 6266,
// percent-encoded UTF-8) wins over a plain filename.
export function disposition_filename(header) {
  if (!header) return null;
  const extended = /filename\*\s*=\s*(?:UTF-8|utf-8)''([^;]+)/.exec(header);
  if (extended) {
    try {
      return decodeURIComponent(extended[1].trim());
    } catch {
      // fall through to the plain name
    }
  }
  const plain = /filename\s*=\s*(?:"((?:[^"\\]|\\.)*)"|([^;\s]+))/.exec(header);
  if (!plain) return null;
  return plain[1] !== undefined ? plain[1].replace(/\\(.)/g, '$1') : plain[2];
}

// One of the fleet formats of a stored plan, as the bytes the server sent.
export async function get_export(id, format, max_nodes) {
  const query = new URLSearchParams({ format });
  if (max_nodes !== undefined && max_nodes !== '') query.set('max_nodes', String(max_nodes));
  const response = await fetch_or_throw(`v1/plans/${encodeURIComponent(id)}/export?${query}`);
  if (!response.ok) throw problem_error(response, await read_body(response));
  return {
    blob: await response.blob(),
    filename: disposition_filename(response.headers.get('Content-Disposition')),
    type: response.headers.get('Content-Type'),
  };
}

export async function post_plan(request) {
  const { body } = await call('v1/plans', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(request),
  });
  return body;
}

// Asks for the plan to run in the background (RFC 7240): the answer is 202
// with the queued plan's {id, status, submitted_at} (or 200 with the plan,
// should a server not honour the preference). A refused request is still
// refused at once, as a 4xx problem.
export async function post_plan_async(request) {
  const { body, status } = await call('v1/plans', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Prefer: 'respond-async' },
    body: JSON.stringify(request),
  });
  return { body, accepted: status === 202 };
}

// Deleting a queued or running plan cancels it; the server keeps no record
// of it afterwards (its GET is a 404).
export async function delete_plan(id) {
  await call(`v1/plans/${encodeURIComponent(id)}`, { method: 'DELETE' });
}

export async function get_plan(id) {
  const { body } = await call(`v1/plans/${encodeURIComponent(id)}`);
  return body;
}

// The list's envelope is not pinned down: take the first array found.
export async function list_plans(limit) {
  const { body } = await call(`v1/plans?limit=${limit}`);
  if (Array.isArray(body)) return body;
  if (body && typeof body === 'object') {
    for (const key of ['plans', 'items', 'data', 'results']) {
      if (Array.isArray(body[key])) return body[key];
    }
  }
  return [];
}

export async function get_openapi() {
  const { body } = await call('openapi.json');
  return body;
}
