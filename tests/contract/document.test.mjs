// The OpenAPI document on its own, as integrators' tools read it: valid
// against the OAS 3.1 schema (@seriousme/openapi-schema-validator), lint
// clean under Redocly's recommended rules (redocly.yaml), every operation
// named and tagged, every schema compilable by ajv.
//
//   node document.test.mjs
//
// Exit code 77 when the npm tools are missing (scripts/setup.sh installs them).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';

import { import_or_skip, kDocumentPath, kHere, make_validator, read_document } from './support.mjs';

const { Validator } = await import_or_skip('@seriousme/openapi-schema-validator');
const document = read_document();
const kMethods = ['get', 'put', 'post', 'delete', 'options', 'head', 'patch', 'trace'];

function operations() {
  const list = [];
  for (const [route, item] of Object.entries(document.paths)) {
    for (const method of kMethods) if (item[method]) list.push({ route, method, operation: item[method] });
  }
  return list;
}

test('the document is valid OpenAPI 3.1', async () => {
  const result = await new Validator().validate(structuredClone(document));
  assert.equal(document.openapi, '3.1.0');
  assert.deepEqual(result.errors ?? [], []);
  assert.equal(result.valid, true);
});

test('Redocly lints the document clean, warnings included', () => {
  const redocly = path.join(kHere, 'node_modules', '.bin', 'redocly');
  const run = spawnSync(redocly, ['lint', '--config', path.join(kHere, 'redocly.yaml'), '--format', 'stylish', kDocumentPath], {
    encoding: 'utf8',
    env: { ...process.env, REDOCLY_TELEMETRY: 'off', REDOCLY_SUPPRESS_UPDATE_NOTICE: 'true' },
  });
  const output = `${run.stdout}\n${run.stderr}`;
  assert.equal(run.status, 0, output);
  assert.match(output, /Your API description is valid/, output);
  assert.doesNotMatch(output, /You have \d+ warnings?/, output);
});

test('every operation has a unique operationId and a declared tag', () => {
  const declared_tags = new Set(document.tags.map((t) => t.name));
  const ids = new Set();
  for (const { route, method, operation } of operations()) {
    const where = `${method} ${route}`;
    assert.match(operation.operationId ?? '', /^[a-z][A-Za-z]+$/, `${where} has no operationId`);
    assert.ok(!ids.has(operation.operationId), `${where}: operationId ${operation.operationId} is used twice`);
    ids.add(operation.operationId);
    assert.ok(operation.tags?.length > 0, `${where} has no tag`);
    for (const tag of operation.tags) assert.ok(declared_tags.has(tag), `${where}: tag ${tag} is not declared`);
  }
  assert.ok(document.servers?.length > 0, 'the document names no server');
});

test('every route answers OPTIONS, 400 and 405, and every answer names X-Request-Id', () => {
  for (const [route, item] of Object.entries(document.paths)) {
    assert.ok(item.options, `${route} declares no OPTIONS`);
    for (const method of kMethods.filter((m) => m !== 'options' && item[m])) {
      for (const status of ['400', '405']) {
        assert.ok(item[method].responses[status], `${method} ${route} does not declare ${status}`);
      }
    }
  }
  const resolve = (node) => (node.$ref ? resolve(node.$ref.slice(2).split('/').reduce((at, p) => at[p], document)) : node);
  for (const { route, method, operation } of operations()) {
    for (const [status, response] of Object.entries(operation.responses)) {
      assert.ok(resolve(response).headers?.['X-Request-Id'], `${method} ${route} ${status} does not name X-Request-Id`);
    }
  }
});

test('the request schemas are as strict as the service: unknown fields are refused', () => {
  const schemas = document.components.schemas;
  for (const name of ['PlanRequest', 'PlanOptions', 'DarpOptions', 'RobotRequest', 'CellsMap', 'OccupancyWorldMap', 'ImageWorldMap', 'OccupancyMap', 'ImageMap']) {
    assert.equal(schemas[name].additionalProperties, false, `${name} accepts unknown fields`);
  }
  for (const [name, option] of Object.entries(schemas.PlanOptions.properties)) {
    if (name === 'darp') continue;
    assert.ok('default' in option, `options.${name} has no default`);
    if (option.type === 'number' || option.type === 'integer') {
      assert.ok('minimum' in option && 'maximum' in option, `options.${name} has no range`);
    }
  }
});

test('ajv compiles every schema of the document', async () => {
  const validator = await make_validator(document);
  for (const name of Object.keys(document.components.schemas)) {
    assert.doesNotThrow(() => validator.errors_of(`/components/schemas/${name}`, {}), name);
  }
});
