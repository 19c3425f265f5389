// A TypeScript client generated from api/openapi.json, as integrators build
// one: openapi-typescript writes the types, tsc compiles typed-client/
// client.ts against them in strict mode (a field or parameter the document
// lacks fails the build), and the compiled client runs every route against
// a live `gridsweep serve`.
//
//   node typed_client.test.mjs --gridsweep PATH
//
// Exit code 77 when the npm tools are missing (scripts/setup.sh installs them).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { argument, kDocumentPath, kHere, start_server, stop_server } from './support.mjs';

const kBin = path.join(kHere, 'node_modules', '.bin');
if (!fs.existsSync(path.join(kBin, 'tsc')) || !fs.existsSync(path.join(kBin, 'openapi-typescript'))) {
  console.log('skip: tsc or openapi-typescript is not installed (run scripts/setup.sh)');
  process.exit(77);
}

const kBinary = argument('gridsweep', process.env.GRIDSWEEP_BIN);
let server;
let work;

before(async () => {
  // The client is built outside the source tree; node_modules is linked so
  // that both tsc and node resolve openapi-fetch.
  work = fs.mkdtempSync(path.join(os.tmpdir(), 'gridsweep-typed-client-'));
  fs.symlinkSync(path.join(kHere, 'node_modules'), path.join(work, 'node_modules'), 'dir');
  fs.copyFileSync(path.join(kHere, 'typed-client', 'client.ts'), path.join(work, 'client.ts'));
  fs.writeFileSync(path.join(work, 'package.json'), JSON.stringify({ type: 'module', private: true }));
  server = await start_server(kBinary);
});

after(async () => {
  await stop_server(server);
  if (work) fs.rmSync(work, { recursive: true, force: true });
});

function run(command, args) {
  const result = spawnSync(command, args, { cwd: work, encoding: 'utf8', timeout: 240000 });
  return { status: result.status, output: `${result.stdout}\n${result.stderr}` };
}

test('openapi-typescript generates the types, tsc compiles the client, and it runs every route', () => {
  // Request fields with a default stay optional (by default openapi-typescript
  // makes them required, which is valid too but makes a client send them all).
  const generated = run(path.join(kBin, 'openapi-typescript'), [kDocumentPath, '--default-non-nullable', 'false', '-o', path.join(work, 'schema.d.ts')]);
  assert.equal(generated.status, 0, generated.output);
  const compiled = run(path.join(kBin, 'tsc'), [
    '--strict', '--noUncheckedIndexedAccess', '--exactOptionalPropertyTypes', '--target', 'es2022',
    '--module', 'nodenext', '--moduleResolution', 'nodenext', '--skipLibCheck', '--outDir', work, 'client.ts',
  ]);
  assert.equal(compiled.status, 0, compiled.output);
  const ran = run(process.execPath, [path.join(work, 'client.js'), server.base_url]);
  assert.equal(ran.status, 0, ran.output);
  assert.match(ran.output, /every route answered/);
});
