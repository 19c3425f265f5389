// Every answer of a live `gridsweep serve`, over a set of requests that
// reaches every route and most statuses, checked by ajv against what the
// document declares for that route: the status, the required headers, the
// media type and the body, with every object closed so that a field the
// document does not name fails too. The served /openapi.json must be
// api/openapi.json byte for byte.
//
//   node answers.test.mjs --gridsweep PATH
//
// Exit code 77 when the npm tools are missing (scripts/setup.sh installs them).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import {
  answer_violations, argument, kDocumentPath, kSourceDir, make_validator, read_document, sleep, start_server, stop_server,
} from './support.mjs';

const kBinary = argument('gridsweep', process.env.GRIDSWEEP_BIN);
const kExamples = path.join(kSourceDir, 'docs', 'examples');
const kMaxBody = 1 << 20;

const document = read_document();
const validator = await make_validator(document);
let server;
const checked = [];

before(async () => {
  server = await start_server(kBinary, ['--max-body-bytes', String(kMaxBody)]);
});

after(async () => {
  await stop_server(server);
});

// The document's path template for a concrete path.
function route_of(pathname) {
  if (pathname.startsWith('/v1/plans/')) {
    if (pathname.endsWith('/export')) return '/v1/plans/{id}/export';
    return pathname.endsWith('/repair') ? '/v1/plans/{id}/repair' : '/v1/plans/{id}';
  }
  if (document.paths[pathname]) return pathname;
  return '/';
}

// Sends one request and checks its answer; returns the answer and its body.
async function exchange(method, target, { body, headers = {} } = {}) {
  const url = new URL(target, server.base_url);
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    init.body = typeof body === 'string' ? body : JSON.stringify(body);
    if (!Object.keys(init.headers).some((h) => h.toLowerCase() === 'content-type')) init.headers['Content-Type'] = 'application/json';
  }
  const response = await fetch(url, init);
  const text = await response.text();
  const route = route_of(url.pathname);
  const violations = answer_violations(document, validator, { method, route, status: response.status, headers: response.headers, body: text });
  checked.push(`${method} ${route} ${response.status}`);
  assert.deepEqual(violations, [], `${method} ${target}: ${text.slice(0, 300)}`);
  return { response, text, json: text && response.headers.get('content-type')?.includes('json') ? JSON.parse(text) : null };
}

function example_requests() {
  return fs.readdirSync(kExamples).filter((f) => f.endsWith('.request.json')).sort();
}

async function wait_done(id) {
  for (let i = 0; i < 600; ++i) {
    const { json } = await exchange('GET', `/v1/plans/${id}`);
    if (json.status === 'done' || json.status === 'failed') return json;
    await sleep(50);
  }
  throw new Error(`plan ${id} did not finish`);
}

const small = () => JSON.parse(fs.readFileSync(path.join(kExamples, 'small.request.json'), 'utf8'));

test('the served document is api/openapi.json', async () => {
  const { text } = await exchange('GET', '/openapi.json');
  assert.equal(text, fs.readFileSync(kDocumentPath, 'utf8'));
});

test('operations routes answer as declared', async () => {
  for (const target of ['/healthz', '/readyz', '/metrics', '/openapi.json']) {
    await exchange('GET', target);
    await exchange('HEAD', target);
  }
  await exchange('GET', '/');
  await exchange('GET', '/no-such-file.js');
});

test('every example request is planned or refused as declared', async () => {
  for (const name of example_requests()) {
    const body = fs.readFileSync(path.join(kExamples, name), 'utf8');
    const { response, json } = await exchange('POST', '/v1/plans', { body });
    const expected = fs.existsSync(path.join(kExamples, name.replace('.request.json', '.problem.json'))) ? 422 : 200;
    assert.equal(response.status, expected, name);
    if (expected !== 200) continue;
    await exchange('GET', `/v1/plans/${json.id}`);
    for (const format of ['vda5050', 'nav_path', 'geojson', 'csv']) await exchange('GET', `/v1/plans/${json.id}/export?format=${format}`);
    await exchange('GET', `/v1/plans/${json.id}/export?format=vda5050&max_nodes=2`);
  }
  await exchange('GET', '/v1/plans');
  await exchange('GET', '/v1/plans?limit=2');
});

test('an asynchronous plan is accepted, runs, and is listed, exported and deleted', async () => {
  const { response, json } = await exchange('POST', '/v1/plans', { body: small(), headers: { Prefer: 'respond-async' } });
  assert.equal(response.status, 202);
  const record = await wait_done(json.id);
  assert.equal(record.status, 'done');
  await exchange('GET', '/v1/plans?limit=1');
  await exchange('DELETE', `/v1/plans/${json.id}`);
  const gone = await exchange('GET', `/v1/plans/${json.id}`);
  assert.equal(gone.response.status, 404);
  assert.equal((await exchange('DELETE', `/v1/plans/${json.id}`)).response.status, 404);
  assert.equal((await exchange('GET', `/v1/plans/${json.id}/export?format=csv`)).response.status, 404);
});

test('a plan that misses its deadline is a 504; stored as failed when asynchronous, and then its export is a 409', async () => {
  const side = 160;
  const body = {
    map: { rows: side, cols: side, cells: Array(side).fill('.'.repeat(side)) },
    robots: [{ id: 'a', start: [0, 0] }, { id: 'b', start: [side - 1, side - 1] }],
    options: { timeout_ms: 1 },
  };
  assert.equal((await exchange('POST', '/v1/plans', { body })).response.status, 504);
  const accepted = await exchange('POST', '/v1/plans', { body, headers: { Prefer: 'respond-async' } });
  assert.equal(accepted.response.status, 202);
  const record = await wait_done(accepted.json.id);
  assert.equal(record.status, 'failed');
  assert.equal(record.error.status, 504);
  assert.equal((await exchange('GET', `/v1/plans/${accepted.json.id}/export?format=csv`)).response.status, 409);
  await exchange('GET', '/v1/plans');
});

test('refused requests are problem documents as declared', async () => {
  const cases = [
    ['POST', '/v1/plans', { body: '{"map": ' }, 400],
    ['POST', '/v1/plans', { body: small(), headers: { 'Content-Type': 'text/plain' } }, 415],
    ['POST', '/v1/plans', { body: { ...small(), extra: 1 } }, 422],
    ['POST', '/v1/plans', { body: { ...small(), options: { k1: 2 } } }, 422],
    ['POST', '/v1/plans', { body: { ...small(), robots: [] } }, 422],
    ['POST', '/v1/plans', { body: 'x'.repeat(kMaxBody + 1) }, 413],
    ['GET', '/v1/plans?limit=0', {}, 400],
    ['GET', '/v1/plans/0123/export?format=pdf', {}, 400],
    ['GET', '/v1/plans/0123', {}, 404],
    ['PUT', '/v1/plans', { body: small() }, 405],
    ['PATCH', '/v1/plans/0123', { body: small() }, 405],
    ['POST', '/v1/plans/0123/export', { body: small() }, 405],
  ];
  for (const [method, target, init, status] of cases) {
    const { response } = await exchange(method, target, init);
    assert.equal(response.status, status, `${method} ${target}`);
  }
});

test('a repair of a done plan is a new plan; refused repairs are problems', async () => {
  const { json } = await exchange('POST', '/v1/plans', { body: small() });
  const robots = json.robots.map((robot) => ({ id: robot.id, progress: Math.ceil(robot.path.length / 2) }));
  const keyed = { body: { robots }, headers: { 'Idempotency-Key': 'contract-repair' } };
  const repaired = await exchange('POST', `/v1/plans/${json.id}/repair`, keyed);
  assert.equal(repaired.response.status, 200);
  assert.equal(repaired.json.repair_of, json.id);
  const replayed = await exchange('POST', `/v1/plans/${json.id}/repair`, keyed);
  assert.equal(replayed.response.headers.get('idempotent-replayed'), 'true');
  assert.equal(replayed.json.id, repaired.json.id);
  const later = await exchange('POST', `/v1/plans/${repaired.json.id}/repair`, {
    body: { robots: robots.map((r) => ({ id: r.id, progress: 1 })) },
    headers: { Prefer: 'respond-async' },
  });
  assert.equal(later.response.status, 202);
  assert.equal((await exchange('POST', '/v1/plans/0123/repair', { body: { robots } })).response.status, 404);
  assert.equal((await exchange('POST', `/v1/plans/${json.id}/repair`, { body: { robots: [] } })).response.status, 422);
  await exchange('GET', `/v1/plans/${json.id}`);
});

test('retries, pages and conditional requests are answered as declared', async () => {
  const headers = { 'Idempotency-Key': 'contract-1' };
  const first = await exchange('POST', '/v1/plans', { body: small(), headers });
  assert.equal(first.response.status, 200);
  const again = await exchange('POST', '/v1/plans', { body: small(), headers });
  assert.equal(again.response.headers.get('idempotent-replayed'), 'true');
  assert.equal((await exchange('POST', '/v1/plans', { body: small(), headers: { ...headers, Prefer: 'respond-async' } })).response.status, 202);
  assert.equal((await exchange('POST', '/v1/plans', { body: { ...small(), options: { seed: 2 } }, headers })).response.status, 422);
  assert.equal((await exchange('POST', '/v1/plans', { body: small(), headers: { 'Idempotency-Key': 'two words' } })).response.status, 400);
  for (const target of [`/v1/plans/${first.json.id}`, `/v1/plans/${first.json.id}/export?format=vda5050`]) {
    const full = await exchange('GET', target);
    const tag = full.response.headers.get('etag');
    assert.equal((await exchange('GET', target, { headers: { 'If-None-Match': tag } })).response.status, 304);
  }
  let page = await exchange('GET', '/v1/plans?limit=2&status=done');
  while (page.json.next_cursor) page = await exchange('GET', `/v1/plans?limit=2&status=done&cursor=${page.json.next_cursor}`);
  assert.equal((await exchange('GET', '/v1/plans?cursor=nope')).response.status, 400);
});

test('every route answers OPTIONS, a wrong method and a bad query as declared', async () => {
  for (const route of Object.keys(document.paths)) {
    const target = route.replace('{id}', '0123');
    const options = await exchange('OPTIONS', target);
    assert.equal(options.response.status, 204, `OPTIONS ${target}`);
    const served = Object.keys(document.paths[route]).map((m) => m.toUpperCase());
    const wrong = ['PUT', 'PATCH', 'POST', 'DELETE'].find((m) => !served.includes(m));
    const refused = await exchange(wrong, target, ['PUT', 'PATCH', 'POST'].includes(wrong) ? { body: {} } : {});
    assert.equal(refused.response.status, 405, `${wrong} ${target}`);
    if (route === '/') continue;
    // A bad query is refused with a method the route serves.
    const asked = served.includes('GET') ? ['GET', {}] : ['POST', { body: {} }];
    assert.equal((await exchange(asked[0], `${target}?unknown=1`, asked[1])).response.status, 400, target);
  }
});

test('the checks reached every route of the document', () => {
  const reached = new Set(checked.map((c) => c.split(' ')[1]));
  for (const route of Object.keys(document.paths)) assert.ok(reached.has(route), `no answer of ${route} was checked`);
  console.log(`checked ${checked.length} answers`);
});
