// What the contract tests share: the document, a JSON Schema validator (ajv)
// over its schemas, the check of one HTTP answer against the route it came
// from, and a real `gridsweep serve` on a free loopback port.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { free_port, sleep, wait_until_up } from '../support/live_server.mjs';

export { sleep };

export const kHere = path.dirname(fileURLToPath(import.meta.url));
export const kSourceDir = path.resolve(kHere, '..', '..');
export const kDocumentPath = path.join(kSourceDir, 'api', 'openapi.json');

export function argument(name, fallback) {
  const index = process.argv.indexOf(`--${name}`);
  return index > 0 && index + 1 < process.argv.length ? process.argv[index + 1] : fallback;
}

// ctest's SKIP_RETURN_CODE: a machine without the npm tools reports a skip.
export async function import_or_skip(name) {
  try {
    return await import(name);
  } catch {
    console.log(`skip: ${name} is not installed (run scripts/setup.sh)`);
    process.exit(77);
  }
}

export function read_document() {
  return JSON.parse(fs.readFileSync(kDocumentPath, 'utf8'));
}

// Every object schema that lists its properties gets additionalProperties:
// false, unless it says otherwise: an answer field the document does not
// name then fails the check, so the document lists every field the service
// sends, while clients stay free to accept new ones.
function closed(schema) {
  if (Array.isArray(schema)) return schema.map(closed);
  if (schema === null || typeof schema !== 'object') return schema;
  const copy = {};
  for (const [key, value] of Object.entries(schema)) copy[key] = closed(value);
  if (copy.type === 'object' && copy.properties && !('additionalProperties' in copy)) {
    copy.additionalProperties = false;
  }
  return copy;
}

// A validator of `#/components/schemas/NAME` and of inline schemas of the
// document, with every object closed.
export async function make_validator(document) {
  const { default: Ajv2020 } = await import_or_skip('ajv/dist/2020.js');
  const { default: addFormats } = await import_or_skip('ajv-formats');
  const ajv = new Ajv2020({ strict: false, allErrors: true, validateFormats: true });
  addFormats(ajv);
  const closed_document = closed(document);
  closed_document.$id = 'gridsweep-openapi';
  ajv.addSchema(closed_document);
  const cache = new Map();
  const compile = (pointer) => {
    if (!cache.has(pointer)) cache.set(pointer, ajv.compile({ $ref: `gridsweep-openapi#${pointer}` }));
    return cache.get(pointer);
  };
  const errors = (validate, value) =>
    validate(value) ? [] : validate.errors.map((e) => `${e.instancePath || '/'} ${e.message} ${JSON.stringify(e.params)}`);
  return {
    // `pointer` into the document, e.g. /components/schemas/PlanRequest.
    errors_of: (pointer, value) => errors(compile(pointer), value),
    // A schema without $ref (a header's).
    errors_of_inline: (schema, value) => errors(ajv.compile(schema), value),
  };
}

const escape_pointer = (text) => text.replaceAll('~', '~0').replaceAll('/', '~1');

function resolve(document, node) {
  while (node && node.$ref) {
    node = node.$ref
      .slice(2)
      .split('/')
      .reduce((at, part) => at[part.replaceAll('~1', '/').replaceAll('~0', '~')], document);
  }
  return node;
}

// The reasons an answer breaks what the document declares for `method` on
// `route` (a path template of the document): its status must be declared,
// each required header present, its media type declared and its body valid
// against that media type's schema. Empty when it conforms.
export function answer_violations(document, validator, { method, route, status, headers, body }) {
  const where = `${method} ${route} ${status}`;
  const item = document.paths[route];
  if (!item) return [`${where}: the document has no path ${route}`];
  const operation_name = method === 'HEAD' ? 'get' : method.toLowerCase();
  const operation = item[operation_name];
  // A method the route does not serve is answered as every 405 is declared.
  const not_served = { responses: { 405: { $ref: '#/components/responses/MethodNotAllowed' } } };
  if (!operation && status !== 405) return [`${where}: the document has no ${method} on ${route}`];
  const declared = (operation ?? not_served).responses[String(status)];
  if (!declared) return [`${where}: status ${status} is not declared`];
  const response = resolve(document, declared);
  const problems = [];
  for (const [name, header_ref] of Object.entries(response.headers ?? {})) {
    const header = resolve(document, header_ref);
    const value = headers.get(name);
    if (value === null) {
      if (header.required) problems.push(`${where}: header ${name} is missing`);
      continue;
    }
    const schema = header.schema ?? {};
    const typed = schema.type === 'integer' ? Number(value) : value;
    for (const e of validator.errors_of_inline(schema, typed)) problems.push(`${where}: header ${name}: ${e}`);
  }
  const content_type = (headers.get('content-type') ?? '').split(';')[0].trim().toLowerCase();
  if (!response.content) {
    if (body.length > 0 && method !== 'HEAD') problems.push(`${where}: a body where none is declared`);
    return problems;
  }
  if (method === 'HEAD') return problems;
  const media = response.content[content_type];
  if (!media) return [...problems, `${where}: media type '${content_type}' is not declared`];
  const base = declared.$ref
    ? `${declared.$ref.slice(1)}/content/${escape_pointer(content_type)}/schema`
    : `/paths/${escape_pointer(route)}/${operation_name}/responses/${status}/content/${escape_pointer(content_type)}/schema`;
  let value = body;
  if (content_type.endsWith('json')) {
    try {
      value = JSON.parse(body);
    } catch (e) {
      return [...problems, `${where}: the body is not JSON: ${e.message}`];
    }
  }
  for (const e of validator.errors_of(base, value)) problems.push(`${where}: ${e}`);
  return problems;
}

// `gridsweep serve` with a temporary data directory; `extra` are more flags.
export async function start_server(binary, extra = []) {
  if (!binary) throw new Error('pass --gridsweep PATH');
  const port = await free_port();
  const data_dir = fs.mkdtempSync(path.join(os.tmpdir(), 'gridsweep-contract-'));
  const args = ['serve', '--host', '127.0.0.1', '--port', String(port), '--data-dir', data_dir,
    '--web-dir', path.join(kSourceDir, 'web'), '--workers', '2', ...extra];
  const child = spawn(binary, args, { stdio: ['ignore', 'ignore', 'pipe'] });
  let log = '';
  child.stderr.on('data', (chunk) => { log += chunk; });
  const base_url = `http://127.0.0.1:${port}`;
  await wait_until_up(base_url, child, '/readyz');
  return { base_url, port, child, data_dir, log: () => log };
}

export async function stop_server(server) {
  if (!server) return;
  const exited = new Promise((resolve) => server.child.once('exit', resolve));
  server.child.kill('SIGTERM');
  await Promise.race([exited, sleep(10000)]);
  if (server.child.exitCode === null) server.child.kill('SIGKILL');
  fs.rmSync(server.data_dir, { recursive: true, force: true });
}
