// Early rejections reach the clients integrators use: a body over the
// server's limit is refused before it is read, and Node's fetch, Python's
// urllib and curl (with and without Expect: 100-continue) all read the 413
// problem document instead of a broken pipe or a reset. Each client tries
// three times, since a reset is a race the client sometimes wins.
//
//   node clients.test.mjs --gridsweep PATH
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { argument, kSourceDir, start_server, stop_server } from './support.mjs';

const kBinary = argument('gridsweep', process.env.GRIDSWEEP_BIN);
const kLimit = 1 << 20;
const kBodyBytes = 8 << 20;
const kTries = 3;
let server;
let body_file;

before(async () => {
  server = await start_server(kBinary, ['--max-body-bytes', String(kLimit)]);
  body_file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'gridsweep-clients-')), 'body.json');
  fs.writeFileSync(body_file, 'x'.repeat(kBodyBytes));
});

after(async () => {
  await stop_server(server);
  fs.rmSync(path.dirname(body_file), { recursive: true, force: true });
});

function expect_413(status, body, who) {
  assert.equal(status, 413, `${who}: ${body}`);
  const problem = JSON.parse(body);
  assert.equal(problem.status, 413, who);
  assert.match(problem.detail, new RegExp(`${kBodyBytes} bytes`), who);
}

test("Node's fetch reads the 413", async () => {
  const body = fs.readFileSync(body_file);
  for (let i = 0; i < kTries; ++i) {
    const response = await fetch(`${server.base_url}/v1/plans`, { method: 'POST', body, headers: { 'Content-Type': 'application/json' } });
    expect_413(response.status, await response.text(), `fetch try ${i + 1}`);
  }
});

test("Python's urllib reads the 413", () => {
  const script = `
import sys, urllib.request, urllib.error
body = open(sys.argv[2], 'rb').read()
request = urllib.request.Request(sys.argv[1], data=body, headers={'Content-Type': 'application/json'})
try:
    urllib.request.urlopen(request, timeout=30)
    print(200)
except urllib.error.HTTPError as e:
    print(e.code)
    print(e.read().decode())
`;
  for (let i = 0; i < kTries; ++i) {
    const run = spawnSync('python3', ['-c', script, `${server.base_url}/v1/plans`, body_file], { encoding: 'utf8', timeout: 60000 });
    assert.equal(run.status, 0, run.stderr);
    const [status, ...rest] = run.stdout.split('\n');
    expect_413(Number(status), rest.join('\n'), `urllib try ${i + 1}`);
  }
});

function curl(extra) {
  const args = ['-sS', '--max-time', '30', '-w', '\n%{http_code}', '-H', 'Content-Type: application/json', '--data-binary', `@${body_file}`, ...extra, `${server.base_url}/v1/plans`];
  const run = spawnSync('curl', args, { encoding: 'utf8', timeout: 60000 });
  if (run.error?.code === 'ENOENT') return null;
  assert.equal(run.status, 0, run.stderr);
  const lines = run.stdout.split('\n');
  return { status: Number(lines.pop()), body: lines.join('\n') };
}

test('curl reads the 413 in place of 100 Continue, and without Expect', (t) => {
  if (curl([]) === null) return t.skip('curl is not installed');
  for (let i = 0; i < kTries; ++i) {
    const waiting = curl(['-H', 'Expect: 100-continue']);
    expect_413(waiting.status, waiting.body, `curl with Expect, try ${i + 1}`);
    const sending = curl(['-H', 'Expect:']);
    expect_413(sending.status, sending.body, `curl without Expect, try ${i + 1}`);
  }
});

test('the service still plans after the refusals', async () => {
  const small = fs.readFileSync(path.join(kSourceDir, 'docs', 'examples', 'small.request.json'));
  const response = await fetch(`${server.base_url}/v1/plans`, { method: 'POST', body: small, headers: { 'Content-Type': 'application/json' } });
  assert.equal(response.status, 200, await response.text());
});
