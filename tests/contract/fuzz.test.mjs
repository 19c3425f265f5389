// A schema-driven fuzzer of POST /v1/plans: request bodies generated from
// the document's PlanRequest schema (seeded, so a failure repeats) are sent
// to a live service. A body the schema accepts must plan (200) or be refused
// as semantically invalid (422: the schema cannot say that starts must be
// free cells or that rows match cells); a body it refuses must get a 4xx
// problem. Every answer must also fit what the route declares.
//
//   node fuzz.test.mjs --gridsweep PATH [--count N] [--seed S]
//
// Exit code 77 when the npm tools are missing (scripts/setup.sh installs them).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { answer_violations, argument, make_validator, read_document, start_server, stop_server } from './support.mjs';

const kBinary = argument('gridsweep', process.env.GRIDSWEEP_BIN);
const kCount = Number(argument('count', '120'));
const kSeed = Number(argument('seed', '23'));

const document = read_document();
const validator = await make_validator(document);
let server;

before(async () => {
  server = await start_server(kBinary, ['--workers', '2', '--max-threads', '1']);
});

after(async () => {
  await stop_server(server);
});

// mulberry32: a small seeded generator, so a run repeats from its seed.
function random_source(seed) {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function resolve(schema) {
  while (schema.$ref) schema = schema.$ref.slice(2).split('/').reduce((at, part) => at[part], document);
  return schema;
}

// An instance of `schema`, small enough to plan at once: sizes and counts
// stay near their lower bounds, numbers anywhere in their range.
function generate(schema, rnd, depth = 0) {
  schema = resolve(schema);
  const pick = (list) => list[Math.floor(rnd() * list.length)];
  if (schema.oneOf || schema.anyOf) return generate(pick(schema.oneOf ?? schema.anyOf), rnd, depth + 1);
  if (schema.const !== undefined) return schema.const;
  if (schema.enum) return pick(schema.enum);
  const type = Array.isArray(schema.type) ? pick(schema.type) : schema.type;
  switch (type) {
    case 'object': {
      const value = {};
      for (const [name, property] of Object.entries(schema.properties ?? {})) {
        const required = (schema.required ?? []).includes(name);
        if (required || (depth < 4 && rnd() < 0.5)) value[name] = generate(property, rnd, depth + 1);
      }
      return value;
    }
    case 'array': {
      const min = schema.minItems ?? 0;
      const max = Math.min(schema.maxItems ?? min + 3, min + 3);
      const length = min + Math.floor(rnd() * (max - min + 1));
      return Array.from({ length }, () => generate(schema.items ?? {}, rnd, depth + 1));
    }
    case 'integer': {
      const min = schema.minimum ?? 0;
      const max = Math.min(schema.maximum ?? min + 5, min + (rnd() < 0.8 ? 5 : 1e6));
      return Math.floor(min + rnd() * (max - min + 1));
    }
    case 'number': {
      const min = schema.minimum ?? -10;
      const max = schema.maximum ?? 10;
      return min + rnd() * (max - min);
    }
    case 'boolean':
      return rnd() < 0.5;
    case 'string': {
      if (schema.pattern === '^[.#]+$') return Array.from({ length: 1 + Math.floor(rnd() * 5) }, () => (rnd() < 0.8 ? '.' : '#')).join('');
      if (schema.contentEncoding === 'base64') return Buffer.from('P5\n2 2\n255\n\0\0\0\0', 'latin1').toString('base64');
      if (schema.pattern) return 'map';
      return `s${Math.floor(rnd() * 1000)}`;
    }
    default:
      return null;
  }
}

// A mostly valid request, to reach the parser's checks beyond the schema's.
function valid_request(rnd) {
  const request = generate(document.components.schemas.PlanRequest, rnd);
  if (rnd() < 0.5) {
    const rows = 1 + Math.floor(rnd() * 6);
    const cols = 1 + Math.floor(rnd() * 6);
    request.map = { rows, cols, cells: Array.from({ length: rows }, () => '.'.repeat(cols)) };
    request.robots = [{ id: 'a', start: [0, 0] }];
    if (rows * cols > 1 && rnd() < 0.5) request.robots.push({ id: 'b', start: [rows - 1, cols - 1] });
  }
  // A deadline of a few milliseconds is a 504 by design; deadlines have
  // their own tests, so every generated plan gets time to finish.
  if (request.options?.timeout_ms !== undefined) request.options.timeout_ms = Math.max(request.options.timeout_ms, 5000);
  return request;
}

// A request the schema refuses: one mutation of a valid one.
function invalid_request(rnd) {
  const request = valid_request(rnd);
  const mutations = [
    () => { request.unexpected = 1; },
    () => { delete request.robots; },
    () => { request.robots = []; },
    () => { request.options = { ...request.options, k1: 1 + rnd() }; },
    () => { request.options = { ...request.options, supplemental_paths: 65 + Math.floor(rnd() * 100) }; },
    () => { request.options = { ...request.options, timeout_ms: 0 }; },
    () => { request.options = { ...request.options, partitioner: 'kmeans' }; },
    () => { request.options = { ...request.options, typo: true }; },
    () => { request.map = { rows: 0, cols: 1, cells: [] }; },
    () => { request.map = 'map'; },
    () => { request.robots = [{ id: '', start: [0, 0] }]; },
    () => { request.robots = [{ id: 'a', start: [0] }]; },
  ];
  mutations[Math.floor(rnd() * mutations.length)]();
  return request;
}

async function send(body) {
  const response = await fetch(`${server.base_url}/v1/plans`, {
    method: 'POST', body: JSON.stringify(body), headers: { 'Content-Type': 'application/json' },
  });
  const text = await response.text();
  const violations = answer_violations(document, validator, {
    method: 'POST', route: '/v1/plans', status: response.status, headers: response.headers, body: text,
  });
  return { status: response.status, text, violations };
}

test('schema-valid bodies plan or are a 422, schema-invalid ones a 4xx problem', async () => {
  const rnd = random_source(kSeed);
  const outcomes = {};
  for (let i = 0; i < kCount; ++i) {
    const valid = i % 2 === 0;
    const body = valid ? valid_request(rnd) : invalid_request(rnd);
    const schema_errors = validator.errors_of('/components/schemas/PlanRequest', body);
    const where = `seed ${kSeed} case ${i}: ${JSON.stringify(body).slice(0, 300)}`;
    if (valid && schema_errors.length > 0) continue;  // a generated body the schema refuses is tried as invalid below
    if (!valid) assert.notDeepEqual(schema_errors, [], `the mutation left a schema-valid body: ${where}`);
    const answer = await send(body);
    assert.deepEqual(answer.violations, [], where);
    const expected = valid ? [200, 422] : [400, 422];
    assert.ok(expected.includes(answer.status), `${answer.status} ${answer.text.slice(0, 300)} for ${where}`);
    const key = `${valid ? 'valid' : 'invalid'} ${answer.status}`;
    outcomes[key] = (outcomes[key] ?? 0) + 1;
  }
  console.log('outcomes', JSON.stringify(outcomes));
  assert.ok((outcomes['valid 200'] ?? 0) > 0, 'no generated body was planned');
});
