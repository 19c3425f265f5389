// A client as an integrator generates it: the types come from
// api/openapi.json (openapi-typescript, written next to this file as
// schema.d.ts by typed_client.test.mjs), the calls go through openapi-fetch.
// tsc compiles it strictly, so a field or parameter the document does not
// name fails the build; then it runs every route against a live service.
//
//   node client.js BASE_URL
import assert from 'node:assert/strict';

import createClient from 'openapi-fetch';

import type { components, paths } from './schema.js';

type PlanRequest = components['schemas']['PlanRequest'];

const base_url = process.argv[2] ?? '';
assert.match(base_url, /^http/, 'usage: node client.js BASE_URL');
const client = createClient<paths>({ baseUrl: base_url });

const small: PlanRequest = {
  map: { rows: 3, cols: 4, cells: ['....', '.#..', '....'] },
  robots: [{ id: 'r1', start: [0, 0] }, { id: 'r2', start: [2, 3], speed: 2 }],
  options: {
    partitioner: 'rpep', k1: 0.5, k2: 0.5, supplemental_paths: 8, seed: 1, timeout_ms: 30000, unreachable: 'reject',
    refine: true, time_limit_ms: 0, refine_iterations: 0, turn_cost: 0.5, threads: 1,
  },
};

const metres: PlanRequest = {
  map: {
    occupancy: { width: 8, height: 4, resolution: 0.5, origin: [0, 0, 0], data: new Array<number>(32).fill(0) },
    coverage_cell_m: 0.5, unknown_is: 'obstacle', frame_id: 'map',
  },
  robots: [{ id: 'amr', position: { x: 0.25, y: 0.25 }, speed_m_per_s: 1, turn_time_s: 2 }],
};

async function plan_and_read(): Promise<string> {
  const { data, error, response } = await client.POST('/v1/plans', {
    body: small,
    params: { header: { 'Idempotency-Key': 'typed-client-1' } },
  });
  // The route answers 200 (a plan) or 202 (accepted): the types say both.
  assert.ok(data && 'metrics' in data, JSON.stringify(error));
  assert.equal(response.status, 200);
  assert.equal(response.headers.get('Location'), `/v1/plans/${data.id}`);
  const figures: number[] = [data.metrics.llp, data.metrics.refine_ms, data.metrics.unreachable_cells];
  assert.ok(figures.every((x) => x >= 0));
  assert.equal(data.metrics.makespan_cost !== undefined, true, 'turn_cost > 0 gives makespan_cost');
  assert.equal(data.metrics.makespan_time !== undefined, true, 'a speed other than 1 gives makespan_time');
  assert.equal(data.algorithm.turn_cost, 0.5);
  assert.equal(data.algorithm.refine, true);
  assert.equal(data.algorithm.path_planner, 'istc');
  assert.deepEqual(data.robots[0]?.start, [0, 0]);

  const record = await client.GET('/v1/plans/{id}', { params: { path: { id: data.id } } });
  assert.ok(record.data, JSON.stringify(record.error));
  assert.equal(record.data.status, 'done');
  assert.equal(record.data.result?.id, data.id);
  const tag = record.response.headers.get('ETag') ?? '';
  const again = await client.GET('/v1/plans/{id}', { params: { path: { id: data.id }, header: { 'If-None-Match': tag } } });
  assert.equal(again.response.status, 304);
  return data.id;
}

async function plan_in_metres(): Promise<void> {
  const { data, error } = await client.POST('/v1/plans', { body: metres });
  assert.ok(data && 'metrics' in data, JSON.stringify(error));
  const robot = data.robots[0];
  assert.ok(robot);
  assert.equal(typeof robot.path_length_m, 'number');
  assert.equal(typeof robot.estimated_duration_s, 'number');
  assert.equal(data.map_frame?.coverage_cell_m, 0.5);
  assert.equal(typeof data.metrics.area_m2, 'number');
}

async function plan_later(): Promise<void> {
  const { data, error, response } = await client.POST('/v1/plans', {
    body: small,
    params: { header: { Prefer: 'respond-async' } },
  });
  assert.ok(data, JSON.stringify(error));
  assert.equal(response.status, 202);
  assert.equal(response.headers.get('Preference-Applied'), 'respond-async');
  for (let i = 0; i < 600; ++i) {
    const record = await client.GET('/v1/plans/{id}', { params: { path: { id: data.id } } });
    if (record.data?.status === 'done') break;
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const removed = await client.DELETE('/v1/plans/{id}', { params: { path: { id: data.id } } });
  assert.equal(removed.response.status, 204);
  const gone = await client.GET('/v1/plans/{id}', { params: { path: { id: data.id } } });
  assert.equal(gone.response.status, 404);
  assert.equal(gone.error?.status, 404);
}

async function list_and_export(id: string): Promise<void> {
  let cursor: string | undefined;
  let seen = 0;
  do {
    const query = cursor === undefined ? { limit: 1, status: 'done' as const } : { limit: 1, status: 'done' as const, cursor };
    const page = await client.GET('/v1/plans', { params: { query } });
    assert.ok(page.data, JSON.stringify(page.error));
    seen += page.data.plans.length;
    cursor = page.data.next_cursor;
  } while (cursor !== undefined);
  assert.ok(seen >= 2);

  const vda = await client.GET('/v1/plans/{id}/export', { params: { path: { id }, query: { format: 'vda5050', max_nodes: 2 } } });
  assert.ok(typeof vda.data === 'object' && 'orders' in vda.data, JSON.stringify(vda.error));
  assert.equal(vda.data.orders[0]?.nodes[0]?.released, true);
  const csv = await client.GET('/v1/plans/{id}/export', { params: { path: { id }, query: { format: 'csv' } }, parseAs: 'text' });
  assert.match(String(csv.data), /^robot,seq,x,y\n/);
  const refused = await client.GET('/v1/plans/{id}/export', { params: { path: { id: 'none' }, query: { format: 'geojson' } } });
  assert.equal(refused.error?.status, 404);
}

async function refusals(): Promise<void> {
  const invalid = await client.POST('/v1/plans', { body: { ...small, robots: [{ id: 'r1', start: [1, 1] }] } });
  assert.equal(invalid.response.status, 422);
  assert.equal(invalid.error?.errors[0]?.path, '/robots/0/start');
  const conflict = await client.POST('/v1/plans', {
    body: { ...small, options: { seed: 7 } },
    params: { header: { 'Idempotency-Key': 'typed-client-1' } },
  });
  assert.equal(conflict.response.status, 422);
}

async function operations(): Promise<void> {
  const health = await client.GET('/healthz');
  assert.equal(health.data?.status, 'ok');
  const ready = await client.GET('/readyz');
  assert.equal(ready.data?.status, 'ready');
  const metrics = await client.GET('/metrics', { parseAs: 'text' });
  assert.match(String(metrics.data), /gridsweep_/);
  const document = await client.GET('/openapi.json');
  assert.equal(document.data?.openapi, '3.1.0');
  const viewer = await client.GET('/', { parseAs: 'text' });
  assert.match(String(viewer.data), /<html/i);
  const allowed = await client.OPTIONS('/v1/plans');
  assert.equal(allowed.response.status, 204);
  assert.equal(allowed.response.headers.get('Allow'), 'GET, HEAD, POST, OPTIONS');
}

const id = await plan_and_read();
await plan_in_metres();
await plan_later();
await list_and_export(id);
await refusals();
await operations();
console.log('typed client: every route answered as its types say');
