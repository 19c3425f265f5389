// Browser tests of the web viewer: Debian's headless Chromium, driven by
// playwright-core, against a real `gridsweep serve` on loopback that this
// script starts with a temporary data directory and the source web/ folder.
//
//   node viewer.test.mjs --gridsweep PATH [--web-dir DIR] [--artifacts DIR]
//
// Exit code 77 (ctest's SKIP_RETURN_CODE) when Chromium or playwright-core is
// missing, so a machine without them reports a skip, not a pass.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { free_port, sleep, wait_until_up } from '../support/live_server.mjs';

const kHere = path.dirname(fileURLToPath(import.meta.url));
const kChromium = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
const kChromiumArgs = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
const kSkip = 77;
// Chromium logs every non-2xx fetch as a console error; the tests that ask
// for an error on purpose expect exactly their lines: a 422 for a robot on
// an obstacle and one for a robot on a blocked coverage cell, a 404 for an
// unknown plan, a 400 for a refused export, two 422s for cells no robot
// reaches (unreachable fixes), and a third 422 for a robot on
// an obstacle after another's removal.
const kExpectedErrors = [
  [/Failed to load resource: the server responded with a status of 422/, 5],
  [/Failed to load resource: the server responded with a status of 404/, 1],
  [/Failed to load resource: the server responded with a status of 400/, 1],
];
// The media type each export is served as.
const kExportTypes = {
  vda5050: /^application\/json\b/,
  nav_path: /^application\/json\b/,
  geojson: /^application\/geo\+json\b/,
  csv: /^text\/csv\b/,
};

function argument(name, fallback) {
  const index = process.argv.indexOf(`--${name}`);
  return index > 0 && index + 1 < process.argv.length ? process.argv[index + 1] : fallback;
}

const kBinary = argument('gridsweep', process.env.GRIDSWEEP_BIN);
const kWebDir = path.resolve(argument('web-dir', path.join(kHere, '..', '..', 'web')));
const kArtifacts = path.resolve(argument('artifacts', path.join(kHere, '..', '..', 'artifacts', 'web')));

let playwright;
try {
  playwright = await import('playwright-core');
} catch {
  console.log('SKIP: playwright-core is not installed; run `npm ci` in tests/web');
  process.exit(kSkip);
}
if (!fs.existsSync(kChromium)) {
  console.log(`SKIP: no Chromium at ${kChromium}; apt-get install -y chromium`);
  process.exit(kSkip);
}
if (!kBinary && !process.env.GRIDSWEEP_BASE_URL) {
  console.error('usage: node viewer.test.mjs --gridsweep PATH_TO_GRIDSWEEP');
  process.exit(2);
}

// ---------------------------------------------------------------- server

async function start_server() {
  if (process.env.GRIDSWEEP_BASE_URL) return { base_url: process.env.GRIDSWEEP_BASE_URL, process: null };
  const port = await free_port();
  const data_dir = fs.mkdtempSync(path.join(os.tmpdir(), 'gridsweep-web-'));
  const args = ['serve', '--host', '127.0.0.1', '--port', String(port), '--data-dir', data_dir, '--web-dir', kWebDir];
  const child = spawn(kBinary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  const log = fs.createWriteStream(path.join(kArtifacts, 'server.log'));
  child.stdout.pipe(log);
  child.stderr.pipe(log);
  const base_url = `http://127.0.0.1:${port}`;
  await wait_until_up(base_url, child);
  return { base_url, process: child, data_dir };
}

async function stop_server(server) {
  if (!server?.process) return;
  const exited = new Promise((resolve) => server.process.once('exit', resolve));
  server.process.kill('SIGTERM');
  await Promise.race([exited, sleep(10000)]);
  if (server.process.exitCode === null) server.process.kill('SIGKILL');
  fs.rmSync(server.data_dir, { recursive: true, force: true });
}

// ---------------------------------------------------------------- page helpers

let server;
let browser;
let context;
let page; // the page that plans, edits and errs, in test order
const console_errors = [];

async function open_page(url) {
  const opened = await context.newPage();
  opened.on('console', (message) => {
    if (message.type() === 'error') console_errors.push({ url, text: message.text() });
  });
  opened.on('pageerror', (error) => console_errors.push({ url, text: `page error: ${error.message}` }));
  await opened.goto(url);
  await opened.waitForSelector('#plan-canvas[data-rows]');
  return opened;
}

async function screenshot(target, name) {
  await target.screenshot({ path: path.join(kArtifacts, name), fullPage: true });
}

async function canvas_size(target) {
  return target.evaluate(() => {
    const canvas = document.getElementById('plan-canvas');
    return { rows: Number(canvas.dataset.rows), cols: Number(canvas.dataset.cols) };
  });
}

// The colour drawn near the top-left corner of a cell: away from the path
// line and the markers, which run through the cell's centre. Cells of a few
// pixels are read at their centre, the only pixel that is surely theirs.
async function cell_pixel(target, r, c, fx = 0.12, fy = 0.12) {
  return target.evaluate(
    ([r_, c_, fx_, fy_]) => {
      const canvas = document.getElementById('plan-canvas');
      const rows = Number(canvas.dataset.rows);
      const cols = Number(canvas.dataset.cols);
      const tiny = canvas.width / cols < 4;
      const x = Math.floor(((c_ + (tiny ? 0.5 : fx_)) * canvas.width) / cols);
      const y = Math.floor(((r_ + (tiny ? 0.5 : fy_)) * canvas.height) / rows);
      return Array.from(canvas.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3));
    },
    [r, c, fx, fy],
  );
}

// The canvas is scrolled into view first: a click on a control lower in
// the panel (a robot's remove button) may have scrolled it away.
async function click_cell(target, r, c) {
  await target.locator('#plan-canvas').scrollIntoViewIfNeeded();
  const { rows, cols } = await canvas_size(target);
  const box = await target.locator('#plan-canvas').boundingBox();
  await target.mouse.click(box.x + ((c + 0.5) * box.width) / cols, box.y + ((r + 0.5) * box.height) / rows);
}

async function hover_cell(target, r, c) {
  await target.locator('#plan-canvas').scrollIntoViewIfNeeded();
  const { rows, cols } = await canvas_size(target);
  const box = await target.locator('#plan-canvas').boundingBox();
  await target.mouse.move(box.x + ((c + 0.5) * box.width) / cols, box.y + ((r + 0.5) * box.height) / rows);
}

async function metric(target, key) {
  return target.locator(`#metrics tr[data-metric="${key}"] td`).textContent();
}

// The record of a plan once it is done or failed, read by the test itself.
async function settled_record(id) {
  for (let waited = 0; waited < 120000; waited += 100) {
    const record = await (await fetch(`${server.base_url}/v1/plans/${encodeURIComponent(id)}`)).json();
    if (record.status === 'done' || record.status === 'failed') return record;
    await sleep(100);
  }
  throw new Error(`plan ${id} did not finish`);
}

// Clicks the plan button and returns the exchange as a synchronous POST
// would have answered it: the page plans with `Prefer: respond-async`, so a
// 202 is followed to the plan's record (200 and the plan when done, the
// problem and its status when failed) and to the page's drawing of it. A
// request refused at once is the POST's own answer.
async function plan_with_click(target) {
  const [response] = await Promise.all([
    target.waitForResponse((r) => r.url().endsWith('/v1/plans') && r.request().method() === 'POST'),
    target.click('#plan-button'),
  ]);
  const request = response.request().postDataJSON();
  assert.equal(response.request().headers().prefer, 'respond-async', 'the page plans asynchronously');
  const answer = await response.json();
  if (response.status() !== 202) return { status: response.status(), body: answer, request };
  assert.equal(response.headers()['preference-applied'], 'respond-async');
  assert.ok(response.headers().location?.endsWith(`/v1/plans/${answer.id}`), `Location names the plan: ${response.headers().location}`);
  const record = await settled_record(answer.id);
  await target.waitForFunction(() => !document.getElementById('plan-button').hasAttribute('aria-busy'));
  if (record.status === 'done') return { status: 200, body: record.result, request };
  return { status: record.error.status, body: record.error, request };
}

async function wait_for_metric(target, key, expected) {
  await target.waitForFunction(
    ([key_, expected_]) => document.querySelector(`#metrics tr[data-metric="${key_}"] td`)?.textContent === expected_,
    [key, String(expected)],
  );
}

function starts_of(response) {
  return new Set(response.robots.map((robot) => `${robot.start[0]},${robot.start[1]}`));
}

// Up to `count` cells per robot, spread over its sub-area, `margin` cells or
// more from any start or path end so that no marker covers them (markers
// keep a few pixels of size however small the cells are).
function sample_cells(response, count, margin = 1) {
  const markers = response.robots.flatMap((robot) => [robot.start, robot.path[robot.path.length - 1]]);
  const near_start = (r, c) => markers.some((cell) => Math.max(Math.abs(cell[0] - r), Math.abs(cell[1] - c)) < margin);
  const cells = response.robots.map(() => []);
  response.assignment.forEach((row, r) =>
    row.forEach((owner, c) => {
      if (owner >= 0 && !near_start(r, c)) cells[owner].push([r, c]);
    }),
  );
  return cells.map((list) => {
    const step = Math.max(1, Math.floor(list.length / count));
    return list.filter((_, i) => i % step === 0).slice(0, count);
  });
}

// Clicks an export button; returns the HTTP exchange and the saved file.
async function download_export(target, format) {
  const [download, response] = await Promise.all([
    target.waitForEvent('download'),
    target.waitForResponse((r) => r.url().includes('/export?') && new URL(r.url()).searchParams.get('format') === format),
    target.click(`.export-button[data-format="${format}"]`),
  ]);
  const text = fs.readFileSync(await download.path(), 'utf8');
  return { download, status: response.status(), headers: response.headers(), text };
}

// Every format downloads with the server's media type and file name, and
// holds what its format promises for this plan's robots.
async function check_exports(target, plan) {
  for (const [format, type] of Object.entries(kExportTypes)) {
    const exchange = await download_export(target, format);
    assert.equal(exchange.status, 200, `${format}: ${exchange.text}`);
    assert.match(exchange.headers['content-type'], type, `${format} is served as its media type`);
    assert.ok(exchange.text.length > 0, `${format} has content`);
    const named = /filename="?([^";]+)"?/.exec(exchange.headers['content-disposition'] ?? '');
    if (named) assert.equal(exchange.download.suggestedFilename(), named[1], `${format} is saved under the server's name`);
    const robots = plan.robots.map((robot) => String(robot.id));
    if (format === 'csv') {
      const lines = exchange.text.trim().split(/\r?\n/);
      assert.match(lines[0], /robot.*seq.*x.*y/, 'the CSV has its header');
      const named_robots = new Set(lines.slice(1).map((line) => line.split(',')[0]));
      assert.deepEqual([...named_robots].sort(), [...robots].sort(), 'the CSV has rows of every robot');
      continue;
    }
    const document_ = JSON.parse(exchange.text);
    if (format === 'vda5050') {
      assert.equal(document_.orders.length, robots.length, 'one VDA 5050 order a robot');
      for (const order of document_.orders) assert.ok(order.nodes.length > 0 && order.nodes[0].nodePosition, 'orders have positioned nodes');
    }
    if (format === 'geojson') {
      const lines = document_.features.filter((feature) => feature.geometry?.type === 'LineString');
      assert.equal(lines.length, robots.length, 'a LineString a robot');
    }
  }
}

function same_rgb(a, b) {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

// Every sampled cell of a robot has the robot's one colour, and no two robots
// share a colour; obstacles are dark and unlike any sub-area.
async function check_sub_area_colours(target, response) {
  const cell_px = await target.evaluate(() => {
    const canvas = document.getElementById('plan-canvas');
    return canvas.width / Number(canvas.dataset.cols);
  });
  // A marker reaches about 4.5 px from its cell centre at any cell size.
  const samples = sample_cells(response, 4, cell_px >= 8 ? 1 : Math.ceil(6 / cell_px) + 1);
  const colours = [];
  for (const [index, cells] of samples.entries()) {
    assert.ok(cells.length > 0, `robot ${index}'s sub-area has a cell away from the starts`);
    const first = await cell_pixel(target, ...cells[0]);
    for (const cell of cells.slice(1)) {
      const pixel = await cell_pixel(target, ...cell);
      assert.deepEqual(pixel, first, `cell [${cell}] of robot ${index} is drawn in robot ${index}'s colour`);
    }
    colours.push(first);
  }
  for (let a = 0; a < colours.length; ++a) {
    for (let b = a + 1; b < colours.length; ++b) {
      assert.ok(!same_rgb(colours[a], colours[b]), `robots ${a} and ${b} have distinct colours, both ${colours[a]}`);
    }
  }
  const obstacle = response.assignment.flatMap((row, r) => row.map((owner, c) => [owner, r, c])).find(([owner]) => owner === -1);
  if (obstacle) {
    const dark = await cell_pixel(target, obstacle[1], obstacle[2], 0.5, 0.5);
    assert.ok(dark[0] + dark[1] + dark[2] < 200, `obstacle [${obstacle[1]},${obstacle[2]}] is dark, got ${dark}`);
    for (const colour of colours) assert.ok(!same_rgb(colour, dark), 'no sub-area is drawn in the obstacle colour');
  }
  return colours;
}

// A free cell, not a start, with its 8 neighbours free: blocking it cannot
// cut any free cell off from the robots.
function interior_free_cell(response) {
  const starts = starts_of(response);
  const { assignment } = response;
  for (let r = 1; r + 1 < assignment.length; ++r) {
    for (let c = 1; c + 1 < assignment[r].length; ++c) {
      let open = true;
      for (let dr = -1; dr <= 1 && open; ++dr) {
        for (let dc = -1; dc <= 1 && open; ++dc) {
          if (assignment[r + dr][c + dc] < 0 || starts.has(`${r + dr},${c + dc}`)) open = false;
        }
      }
      if (open && r > assignment.length / 3) return [r, c];
    }
  }
  throw new Error('no interior free cell in the example');
}

// ---------------------------------------------------------------- the tests

before(async () => {
  fs.mkdirSync(kArtifacts, { recursive: true });
  server = await start_server();
  browser = await playwright.chromium.launch({ executablePath: kChromium, headless: true, args: kChromiumArgs });
  context = await browser.newContext({ viewport: { width: 1440, height: 960 }, acceptDownloads: true });
});

after(async () => {
  await browser?.close();
  await stop_server(server);
});

const shared = {};

test('the page opens with an example loaded and the first click plans it', async () => {
  page = await open_page(`${server.base_url}/`);
  const examples = await page.locator('#example-select option').count();
  assert.ok(examples >= 3, `a few examples to choose from, got ${examples}`);
  assert.match(await page.locator('#metrics').textContent(), /Plan the map/);

  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  const { metrics } = exchange.body;
  await wait_for_metric(page, 'llp', metrics.llp);
  assert.equal(await metric(page, 'tpt'), String(metrics.tpt));
  assert.equal(await metric(page, 'lower_bound'), String(metrics.lower_bound));
  assert.equal(await metric(page, 'free_cells'), String(metrics.free_cells));
  assert.equal(await metric(page, 'llp_ratio'), (metrics.llp / metrics.lower_bound).toFixed(3));
  assert.ok(await page.locator('#metrics tr[data-metric="total_ms"]').count(), 'planning ms is shown');
  // Every figure and option has a short help, and a cells map reads in cells.
  const untitled = await page.$$eval('#metrics tr', (rows) => rows.filter((row) => !row.title).map((row) => row.dataset.metric));
  assert.deepEqual(untitled, [], 'every figure has a help');
  assert.match(await page.locator('#metrics tr[data-metric="llp"] th').textContent(), /\(cells\)/);
  assert.match(await page.locator('#metrics tr[data-metric="lower_bound"]').getAttribute('title'), /no plan/);
  const bare_options = await page.$$eval('fieldset.group .option-grid > label', (labels) => labels.filter((label) => !label.title).map((label) => label.textContent));
  assert.deepEqual(bare_options, [], 'every option has a help');
  assert.ok((await page.locator('#options-help dt').count()) >= 6, 'the options\' help is also a list');
  const legend = (await page.locator('.legend').textContent()).replace(/\s+/g, ' ');
  for (const mark of [/Start/, /Position at the time shown/, /arrows in its direction/]) assert.match(legend, mark, 'the legend names the marks');
  // The robot list's numbers are the markers' numbers.
  assert.deepEqual(await page.$$eval('#robot-list .swatch', (swatches) => swatches.map((swatch) => swatch.textContent)), exchange.body.robots.map((_, i) => String(i + 1)));

  const rows = page.locator('#robot-table tbody tr');
  assert.equal(await rows.count(), exchange.body.robots.length);
  for (const [index, robot] of exchange.body.robots.entries()) {
    const cells = await rows.nth(index).locator('td').allTextContents();
    assert.deepEqual(cells.slice(0, 3), [String(robot.area_cells), String(robot.length), String(robot.turns)], `robot ${robot.id}'s row`);
  }
  assert.ok(page.url().includes(`plan=${exchange.body.id}`), 'the address names the stored plan');
  shared.first = exchange.body;
  await screenshot(page, 'viewer-first-plan.png');
});

test('the canvas shows each sub-area in its own colour', async () => {
  await check_sub_area_colours(page, shared.first);
});

test('each export format of the plan downloads under the server\'s name and type', async () => {
  assert.equal(await page.locator('.export-button:disabled').count(), 0, 'the exports are offered once the plan is stored');
  await check_exports(page, shared.first);
});

test('a refused export shows the API\'s problem', async () => {
  await page.fill('#max-nodes-input', '0');
  const exchange = await Promise.all([
    page.waitForResponse((r) => r.url().includes('/export?')),
    page.click('.export-button[data-format="vda5050"]'),
  ]).then(([response]) => response);
  assert.equal(exchange.status(), 400);
  const problem = await exchange.json();
  await page.locator('#error-banner:not([hidden])').waitFor();
  const at_input = problem.errors?.find((error) => error.path === '/query/max_nodes');
  assert.ok(at_input, `the problem names the query parameter: ${JSON.stringify(problem)}`);
  const banner = await page.locator('#error-banner').textContent();
  assert.ok(banner.includes(`VDA 5050 base nodes: ${at_input.message}`), `the banner names the field by its label: ${banner}`);
  assert.ok((await page.locator('#max-nodes-input + .field-error').textContent()).includes(at_input.message), 'its message sits by the input');
  await screenshot(page, 'viewer-export-refused.png');
  await page.fill('#max-nodes-input', '');
});

test('hovering a cell tells its coordinates and owner', async () => {
  const [r, c] = sample_cells(shared.first, 1)[1][0];
  await hover_cell(page, r, c);
  const text = await page.locator('#hover-info').textContent();
  assert.match(text, new RegExp(`Row ${r}, col ${c}`));
  assert.ok(text.includes(`robot ${shared.first.robots[1].id}`), `owner named in "${text}"`);
});

test('the time slider and play button move every robot step by step', async () => {
  const robot = shared.first.robots[0];
  const step = robot.path.findIndex((cell, i) => i > 2 && (cell[0] !== robot.start[0] || cell[1] !== robot.start[1]));
  await page.locator('#time-slider').fill(String(step));
  const last = Math.max(...shared.first.robots.map((r) => r.path.length - 1));
  assert.equal(await page.locator('#time-label').textContent(), `step ${step} / ${last}`);
  const [r, c] = robot.path[step];
  assert.deepEqual(await cell_pixel(page, r, c, 0.5, 0.5), [255, 255, 255], `robot ${robot.id}'s marker sits on [${r},${c}] at step ${step}`);
  assert.match(await page.locator('#robot-table tbody tr').first().locator('.robot-state').textContent(), /sweeping/);

  await page.locator('#time-slider').fill('0');
  await page.click('#play-button');
  await page.waitForFunction(() => Number(document.getElementById('time-slider').value) > 3);
  await page.click('#play-button');
  const paused = Number(await page.locator('#time-slider').inputValue());
  assert.ok(paused > 3 && paused <= last, `playing advanced the slider to ${paused}`);
  await page.locator('#time-slider').fill(String(last));
  assert.match(await page.locator('#robot-table tr.last .robot-state').first().textContent(), /finishes last/);
});

test('editing an obstacle and planning again changes the plan', async () => {
  const [r, c] = interior_free_cell(shared.first);
  const before_pixel = await cell_pixel(page, r, c);
  await page.check('input[name="tool"][value="obstacle"]');
  await click_cell(page, r, c);
  assert.match(await page.locator('#metrics').textContent(), /Plan the map/, 'the old plan is dropped after an edit');
  const after_pixel = await cell_pixel(page, r, c, 0.5, 0.5);
  assert.ok(after_pixel[0] + after_pixel[1] + after_pixel[2] < 200, `[${r},${c}] is drawn as an obstacle, was ${before_pixel}`);

  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.equal(exchange.request.map.cells[r][c], '#', 'the request holds the new obstacle');
  assert.equal(shared.first.assignment[r][c] >= 0, true);
  assert.equal(exchange.body.assignment[r][c], -1, 'the new plan leaves the obstacle out');
  assert.equal(exchange.body.metrics.free_cells, shared.first.metrics.free_cells - 1);
  assert.notDeepEqual(exchange.body.assignment, shared.first.assignment);
  await wait_for_metric(page, 'free_cells', exchange.body.metrics.free_cells);
  await wait_for_metric(page, 'llp', exchange.body.metrics.llp);
  shared.edited = { ...exchange.body, obstacle: [r, c] };
  await screenshot(page, 'viewer-edited.png');
});

test('/?plan=ID opens the stored plan and the recent list links to it', async () => {
  const { id } = shared.edited;
  const stored = await (await fetch(`${server.base_url}/v1/plans/${id}`)).json();
  assert.equal(stored.status, 'done');
  const viewer = await open_page(`${server.base_url}/?plan=${encodeURIComponent(id)}`);
  await wait_for_metric(viewer, 'llp', stored.result.metrics.llp);
  assert.equal(await metric(viewer, 'free_cells'), String(stored.result.metrics.free_cells));
  const [r, c] = shared.edited.obstacle;
  const pixel = await cell_pixel(viewer, r, c, 0.5, 0.5);
  assert.ok(pixel[0] + pixel[1] + pixel[2] < 200, 'the stored request is drawn, with its obstacle');
  await check_sub_area_colours(viewer, stored.result);
  await viewer.waitForSelector(`#recent-plans a[href="?plan=${id}"]`);
  await viewer.waitForSelector(`#recent-plans a[href="?plan=${shared.first.id}"]`);
  // Plans are named by their map and size, and the one on show is marked.
  const example = await viewer.locator('#example-select option:not([data-stored])').first().textContent();
  const entry = (plan_id) => viewer.locator(`#recent-plans li[data-id="${plan_id}"]`);
  assert.equal(await entry(id).locator('a').textContent(), `${example}, 40×40 cells`);
  const marked = async (plan_id) =>
    Boolean((await entry(plan_id).getAttribute('class'))?.includes('open')) && (await entry(plan_id).locator('a').getAttribute('aria-current')) === 'true';
  await viewer.waitForFunction((plan_id) => document.querySelector(`#recent-plans li[data-id="${plan_id}"]`)?.classList.contains('open'), id);
  assert.equal(await marked(id), true, 'the plan on show is marked');
  assert.equal(await marked(shared.first.id), false);
  assert.match(await entry(id).textContent(), /on show/);
  await screenshot(viewer, 'viewer-stored-plan.png');

  await viewer.click(`#recent-plans a[href="?plan=${shared.first.id}"]`);
  await wait_for_metric(viewer, 'free_cells', shared.first.metrics.free_cells);
  assert.ok(viewer.url().endsWith(`?plan=${shared.first.id}`));
  assert.equal(await marked(shared.first.id), true, 'the mark follows the plan opened');
  assert.equal(await marked(id), false);
  await viewer.close();
});

test('an invalid edit shows the API\'s message next to the robot at fault', async () => {
  const robot = shared.edited.robots[1];
  await page.check('input[name="tool"][value="obstacle"]');
  await click_cell(page, robot.start[0], robot.start[1]);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 422);
  const at_fault = exchange.body.errors.find((error) => error.path.startsWith('/robots/1'));
  assert.ok(at_fault, `the problem names robot 1: ${JSON.stringify(exchange.body)}`);
  const entry = page.locator('#robot-list > li').nth(1);
  await entry.locator('.field-error').first().waitFor();
  assert.ok((await entry.locator('.field-error').allTextContents()).some((text) => text.includes(at_fault.message)));
  // The robot is named as the page shows it (its marker, 2, and its id),
  // never by the request's 0-based pointer, and the sentence says what to do.
  const banner = await page.locator('#error-banner').textContent();
  assert.ok(banner.includes(`Robot 2 (${robot.id}), start cell: ${at_fault.message}`), `the banner names the robot: ${banner}`);
  assert.match(banner, /Move the robot to a free cell/);
  assert.doesNotMatch(banner, /\/robots\//, 'no JSON Pointer in the banner');
  assert.equal(await entry.locator('.swatch').textContent(), '2', 'the list shows the marker number');
  assert.equal(await page.locator('#robot-list > li').nth(0).locator('.field-error').count(), 0, 'the first robot is not blamed');
  await screenshot(page, 'viewer-invalid.png');
  // Undo the edit so the next tests start from a valid map.
  await click_cell(page, robot.start[0], robot.start[1]);
});

test('options reach the request', async () => {
  await page.selectOption('#partitioner-select', 'voronoi');
  await page.fill('#k1-input', '0.7');
  await page.fill('#k2-input', '0.3');
  await page.fill('#supplemental-input', '4');
  await page.locator('#supplemental-input').blur();
  const exchange = await plan_with_click(page);
  assert.equal(exchange.request.options.partitioner, 'voronoi');
  assert.equal(exchange.request.options.k1, 0.7);
  assert.equal(exchange.request.options.k2, 0.3);
  assert.equal(exchange.request.options.supplemental_paths, 4);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.equal(exchange.body.algorithm.partitioner, 'voronoi');
  await wait_for_metric(page, 'llp', exchange.body.metrics.llp);
  await page.selectOption('#partitioner-select', 'rpep');
});

test('the pattern reaches the request and the figures say which one made the plan', async () => {
  await page.selectOption('#pattern-select', 'lanes');
  const lanes = await plan_with_click(page);
  assert.equal(lanes.request.options.pattern, 'lanes');
  assert.equal(lanes.status, 200, JSON.stringify(lanes.body));
  assert.equal(lanes.body.algorithm.path_planner, 'lanes');
  await page.locator('[data-metric="pattern"]').filter({ hasText: 'lanes' }).waitFor();
  await screenshot(page, 'viewer-lanes.png');
  await page.selectOption('#pattern-select', 'auto');
  const auto = await plan_with_click(page);
  assert.equal(auto.request.options.pattern, undefined, 'auto is the default and is left out');
  await page.locator('[data-metric="pattern"]').filter({ hasText: 'won under auto' }).waitFor();
});

test('a request saved from the page loads back into the editor', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-button')]);
  const saved = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.equal(saved.map.rows, shared.first.assignment.length);
  assert.equal(saved.robots.length, shared.first.robots.length);
  saved.robots[0].id = 'loaded-robot';
  saved.robots.pop();
  const file = path.join(kArtifacts, 'loaded-request.json');
  fs.writeFileSync(file, JSON.stringify(saved));
  await page.setInputFiles('#load-file', file);
  await page.waitForFunction(() => document.querySelector('#robot-list input')?.value === 'loaded-robot');
  assert.equal(await page.locator('#robot-list > li').count(), saved.robots.length);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.deepEqual(exchange.request.map, saved.map);
  assert.equal(exchange.body.robots[0].id, 'loaded-robot');
});

test('a plan saved from the page loads back with its plan drawn', async () => {
  await page.selectOption('#example-select', 'tiny-10-2.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-plan-button')]);
  const saved = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.deepEqual(saved.request, exchange.request, 'the file holds the request as it was sent');
  assert.deepEqual(saved.result.assignment, exchange.body.assignment, 'and the plan');
  const file = path.join(kArtifacts, 'saved-plan.json');
  fs.writeFileSync(file, JSON.stringify(saved));
  // Another map first, so that what shows next comes from the file.
  await page.selectOption('#example-select', 'aisles-16-24-3.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '16');
  await page.setInputFiles('#load-file', file);
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  await wait_for_metric(page, 'llp', exchange.body.metrics.llp);
  assert.equal(await page.locator('#robot-list > li').count(), exchange.request.robots.length);
  assert.match(await page.locator('#status').textContent(), /Loaded saved-plan\.json/);
  await check_sub_area_colours(page, exchange.body);
  await screenshot(page, 'viewer-saved-plan-loaded.png');
  // Planning it again sends the same request.
  const again = await plan_with_click(page);
  assert.deepEqual(again.request, exchange.request);
});

test('robots are placed, moved and removed on the map', async () => {
  await page.selectOption('#example-select', 'tiny-10-2.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  await page.check('input[name="tool"][value="robot"]');
  await click_cell(page, 5, 4);
  assert.equal(await page.locator('#robot-list > li').count(), 3);
  const { rows, cols } = await canvas_size(page);
  const box = await page.locator('#plan-canvas').boundingBox();
  const at = (r, c) => [box.x + ((c + 0.5) * box.width) / cols, box.y + ((r + 0.5) * box.height) / rows];
  await page.mouse.move(...at(5, 4));
  await page.mouse.down();
  await page.mouse.move(...at(6, 5), { steps: 4 });
  await page.mouse.move(...at(6, 6), { steps: 4 });
  await page.mouse.up();
  const moved = page.locator('#robot-list > li').nth(2).locator('input[type="number"]');
  assert.deepEqual([await moved.nth(0).inputValue(), await moved.nth(1).inputValue()], ['6', '6']);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.deepEqual(exchange.body.robots[2].start, [6, 6]);
  await check_sub_area_colours(page, exchange.body);
  await screenshot(page, 'viewer-tiny.png');
  await page.check('input[name="tool"][value="remove"]');
  await click_cell(page, 6, 6);
  assert.equal(await page.locator('#robot-list > li').count(), 2);
});

test('the map can be edited from the keyboard', async () => {
  await page.check('input[name="tool"][value="obstacle"]');
  await page.focus('#plan-canvas');
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowDown', 'ArrowRight', 'ArrowRight']) await page.keyboard.press(key);
  assert.match(await page.locator('#hover-info').textContent(), /Row 1, col 4 · free/);
  await page.keyboard.press('Space');
  assert.match(await page.locator('#hover-info').textContent(), /Row 1, col 4 · obstacle/);
  await page.check('input[name="tool"][value="robot"]');
  await page.focus('#plan-canvas');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Space');
  const entries = page.locator('#robot-list > li');
  assert.equal(await entries.count(), 3);
  const start = entries.nth(2).locator('input[type="number"]');
  assert.deepEqual([await start.nth(0).inputValue(), await start.nth(1).inputValue()], ['2', '4']);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.equal(exchange.request.map.cells[1][4], '#');
  assert.deepEqual(exchange.request.robots[2].start, [2, 4]);
});

test('resizing keeps the top-left of the map and drops robots outside it', async () => {
  await page.fill('#rows-input', '12');
  await page.fill('#cols-input', '14');
  await page.click('#resize-button');
  assert.deepEqual(await canvas_size(page), { rows: 12, cols: 14 });
  let exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.equal(exchange.request.map.cells.length, 12);
  assert.equal(exchange.request.map.cells[0].length, 14);
  assert.equal(exchange.request.map.cells[1][4], '#', 'the cells inside the old map are kept');
  assert.equal(exchange.body.assignment.length, 12);

  await page.fill('#rows-input', '6');
  await page.fill('#cols-input', '6');
  await page.click('#resize-button');
  assert.equal(await page.locator('#robot-list > li').count(), 2, 'the robot at [9, 9] is gone');
  assert.match(await page.locator('#status').textContent(), /1 robot\(s\) outside it were removed/);
  exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.deepEqual(exchange.request.robots.map((robot) => robot.start), [[0, 0], [2, 4]]);
});

// A map_server pair made here: 40x30 pixels of 5 cm, free (254) but for a
// black 10x10 block and one grey (unknown) pixel. With coverage cells of
// 25 cm (5 pixels) the coverage grid is 6 rows by 8 columns, and the blocked
// cells are the block's four and the grey pixel's one.
const kPgmMap = {
  width: 40,
  height: 30,
  resolution: 0.05,
  origin: [-1.0, -0.5, 0.0],
  coverage_cell_m: 0.25,
  blocked: ['2,3', '2,4', '3,3', '3,4', '0,7'],
};

function write_map_pair(dir) {
  const { width, height } = kPgmMap;
  const pixels = new Uint8Array(width * height).fill(254);
  for (let r = 10; r < 20; ++r) for (let c = 15; c < 25; ++c) pixels[r * width + c] = 0;
  pixels[1 * width + 38] = 128;
  const header = Buffer.from(`P5\n# made by viewer.test.mjs\n${width} ${height}\n255\n`, 'ascii');
  const pgm = Buffer.concat([header, Buffer.from(pixels)]);
  const pgm_path = path.join(dir, 'room.pgm');
  const yaml_path = path.join(dir, 'room.yaml');
  fs.writeFileSync(pgm_path, pgm);
  fs.writeFileSync(
    yaml_path,
    [
      'image: room.pgm  # next to this file',
      `resolution: ${kPgmMap.resolution}`,
      `origin: [${kPgmMap.origin.join(', ')}]`,
      'negate: 0',
      'occupied_thresh: 0.65',
      'free_thresh: 0.196',
      '',
    ].join('\n'),
  );
  return { pgm_path, yaml_path, pgm_base64: pgm.toString('base64') };
}

test('removing a robot keeps the others\' ids and colours', async () => {
  await page.selectOption('#example-select', 'tiny-10-2.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  await page.check('input[name="tool"][value="robot"]');
  await click_cell(page, 5, 4);
  const robots = () =>
    page.$$eval('#robot-list > li', (entries) =>
      entries.map((entry) => ({ id: entry.querySelector('input[type="text"]').value, colour: entry.querySelector('.swatch').style.background })),
    );
  const before = await robots();
  assert.equal(before.length, 3);
  await page.click('#robot-list > li .remove-robot');
  const after = await robots();
  assert.deepEqual(after, before.slice(1), 'the robots left keep their ids and swatch colours');
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  // The sub-areas are drawn in the colours the list shows.
  const cells = sample_cells(exchange.body, 2, 1);
  for (const [index, robot] of after.entries()) {
    const pixel = await cell_pixel(page, ...cells[index][0]);
    assert.equal(`rgb(${pixel.join(', ')})`, robot.colour, `robot ${robot.id}'s sub-area has its colour`);
  }
  await screenshot(page, 'viewer-removed-robot-keeps-colour.png');
  // A new robot takes the colour that the removed one freed.
  await click_cell(page, 1, 1);
  const added = await robots();
  assert.equal(added.length, 3);
  assert.equal(added[2].colour, before[0].colour);
});

test('after a removal, errors name the robots by the markers they kept', async () => {
  await page.selectOption('#example-select', 'tiny-10-2.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  await page.waitForFunction(() => document.getElementById('undo-button').disabled && document.getElementById('robot-list').children.length === 2);
  await page.check('input[name="tool"][value="robot"]');
  await click_cell(page, 5, 4);
  const markers = () => page.$$eval('#robot-list > li .swatch', (swatches) => swatches.map((swatch) => swatch.textContent));
  assert.deepEqual(await markers(), ['1', '2', '3']);
  await page.click('#robot-list > li .remove-robot');
  assert.deepEqual(await markers(), ['2', '3'], 'the robots left keep their marker numbers');
  const ids = await page.$$eval('#robot-list > li input[type="text"]', (inputs) => inputs.map((input) => input.value));
  // Block the start of the robot now second in the request (marker 3).
  await page.check('input[name="tool"][value="obstacle"]');
  await click_cell(page, 5, 4);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 422, JSON.stringify(exchange.body));
  assert.ok(exchange.body.errors.some((error) => error.path.startsWith('/robots/1')), JSON.stringify(exchange.body));
  await page.locator('#error-banner:not([hidden])').waitFor();
  const banner = await page.locator('#error-banner').textContent();
  assert.match(banner, new RegExp(`Robot 3 \\(${ids[1]}\\), start cell: `), `the banner names the robot by its marker: ${banner}`);
  assert.doesNotMatch(banner, /\/robots\//);
  const entry = page.locator('#robot-list > li').nth(1);
  assert.match(await entry.locator('.field-error').first().textContent(), /^Robot 3 .*Move the robot to a free cell/);
  await screenshot(page, 'viewer-error-names-marker.png');
  await click_cell(page, 5, 4);
  await page.check('input[name="tool"][value="inspect"]');
});

test('undo restores a removed robot with its id and colour, and redo removes it again', async () => {
  await page.selectOption('#example-select', 'tiny-10-2.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
  const robots = () =>
    page.$$eval('#robot-list > li', (entries) =>
      entries.map((entry) => ({ id: entry.querySelector('input[type="text"]').value, colour: entry.querySelector('.swatch').style.background })),
    );
  // Loading the example is asynchronous (a fetch); a fresh history disables Undo.
  await page.waitForFunction(() => document.getElementById('undo-button').disabled);
  const before = await robots();
  await page.click('#robot-list > li .remove-robot');
  assert.equal((await robots()).length, before.length - 1);
  // An obstacle painted by a drag is one edit.
  await page.check('input[name="tool"][value="obstacle"]');
  const { rows, cols } = await canvas_size(page);
  const box = await page.locator('#plan-canvas').boundingBox();
  const at = (r, c) => [box.x + ((c + 0.5) * box.width) / cols, box.y + ((r + 0.5) * box.height) / rows];
  const free_before = await cell_pixel(page, 0, 5, 0.5, 0.5);
  await page.mouse.move(...at(0, 5));
  await page.mouse.down();
  await page.mouse.move(...at(0, 7), { steps: 4 });
  await page.mouse.up();
  assert.notDeepEqual(await cell_pixel(page, 0, 6, 0.5, 0.5), free_before, 'the drag drew a wall');
  await page.click('#undo-button');
  assert.deepEqual(await cell_pixel(page, 0, 6, 0.5, 0.5), free_before, 'one undo takes the whole drag back');
  await page.click('#undo-button');
  assert.deepEqual(await robots(), before, 'the removed robot is back with its id and colour');
  await screenshot(page, 'viewer-undo-restores-robot.png');
  assert.equal(await page.locator('#undo-button').isDisabled(), true);
  await page.click('#redo-button');
  assert.deepEqual(await robots(), before.slice(1), 'redo removes it again');
  await page.focus('#plan-canvas');
  await page.keyboard.press('Control+z');
  assert.deepEqual(await robots(), before, 'Ctrl+Z undoes too');
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.equal(exchange.request.robots.length, before.length);
  await page.check('input[name="tool"][value="inspect"]');
});

test('a PGM + YAML pair loads, and its plan is drawn on the coverage grid', async () => {
  const pair = write_map_pair(kArtifacts);
  await page.setInputFiles('#load-map-files', [pair.yaml_path, pair.pgm_path]);
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '30');
  assert.deepEqual(await canvas_size(page), { rows: 30, cols: 40 }, 'the map\'s own pixels are shown until a plan');
  assert.equal(await page.locator('#world-fields').isVisible(), true);
  assert.equal(await page.locator('input[name="tool"][value="obstacle"]').isDisabled(), true, 'the map\'s obstacles are not edited here');
  assert.equal(await page.locator('#robot-list > li').count(), 0);
  const black = await cell_pixel(page, 15, 20, 0.5, 0.5);
  assert.ok(black[0] + black[1] + black[2] < 200, `the black block is drawn as an obstacle, got ${black}`);

  await page.fill('#cell-m-input', String(kPgmMap.coverage_cell_m));
  await page.locator('#cell-m-input').blur();
  await page.fill('#speed-input', '0.5');
  await page.locator('#speed-input').blur();
  await page.check('input[name="tool"][value="robot"]');

  // Pixel [0, 36] is free, but its coverage cell [0, 7] holds the grey pixel.
  await click_cell(page, 0, 36);
  const refused = await plan_with_click(page);
  assert.equal(refused.status, 422, JSON.stringify(refused.body));
  const at_fault = refused.body.errors.find((error) => error.path.startsWith('/robots/0'));
  assert.ok(at_fault, `the problem names robot 0: ${JSON.stringify(refused.body)}`);
  const entry = page.locator('#robot-list > li').first();
  await entry.locator('.field-error').first().waitFor();
  assert.ok((await entry.locator('.field-error').allTextContents()).some((text) => text.includes(at_fault.message)));
  await screenshot(page, 'viewer-pgm-blocked-robot.png');
  await page.click('#robot-list > li .remove-robot');

  await click_cell(page, 2, 2);
  await click_cell(page, 27, 37);
  assert.equal(await page.locator('#robot-list > li').count(), 2);
  await screenshot(page, 'viewer-pgm-loaded.png');

  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  const { image } = exchange.request.map;
  assert.equal(image.pgm_base64, pair.pgm_base64, 'the PGM is sent byte for byte');
  assert.equal(image.resolution, kPgmMap.resolution);
  assert.deepEqual(image.origin, kPgmMap.origin);
  assert.equal(image.negate, 0);
  assert.equal(image.free_thresh, 0.196);
  assert.equal(exchange.request.map.coverage_cell_m, kPgmMap.coverage_cell_m);
  // Pixel centres: x = -1 + (col + 0.5) * 0.05, y = -0.5 + (30 - row - 0.5) * 0.05.
  assert.deepEqual(exchange.request.robots.map((robot) => robot.position), [{ x: -0.875, y: 0.875 }, { x: 0.875, y: -0.375 }]);
  assert.ok(exchange.request.robots.every((robot) => robot.speed_m_per_s === 0.5 && robot.start === undefined));

  const { body } = exchange;
  assert.equal(body.assignment.length, 6);
  assert.equal(body.assignment[0].length, 8);
  assert.deepEqual(body.robots.map((robot) => robot.start), [[0, 0], [5, 7]], 'positions snap to their coverage cells');
  const blocked = body.assignment.flatMap((row, r) => row.map((owner, c) => [owner, `${r},${c}`])).filter(([owner]) => owner < 0);
  assert.deepEqual(blocked.map(([, cell]) => cell).sort(), [...kPgmMap.blocked].sort());
  assert.deepEqual(
    { rows: body.map_frame.rows, cols: body.map_frame.cols, cell: body.map_frame.coverage_cell_m, origin: body.map_frame.origin },
    { rows: 6, cols: 8, cell: kPgmMap.coverage_cell_m, origin: kPgmMap.origin },
  );

  await wait_for_metric(page, 'makespan_m', body.metrics.makespan_m.toFixed(2));
  assert.deepEqual(await canvas_size(page), { rows: 6, cols: 8 }, 'the plan is drawn on the 6x8 coverage grid');
  for (const cell of kPgmMap.blocked) {
    const [r, c] = cell.split(',').map(Number);
    const pixel = await cell_pixel(page, r, c, 0.5, 0.5);
    assert.ok(pixel[0] + pixel[1] + pixel[2] < 200, `blocked coverage cell [${cell}] is drawn dark, got ${pixel}`);
  }
  await check_sub_area_colours(page, body);
  assert.equal(await metric(page, 'area_m2'), body.metrics.area_m2.toFixed(2));
  assert.equal(await metric(page, 'lower_bound_m'), body.metrics.lower_bound_m.toFixed(2));
  const first_row = await page.locator('#robot-table tbody tr').first().locator('td[data-figure]').allTextContents();
  assert.deepEqual(first_row, [body.robots[0].path_length_m.toFixed(2), body.robots[0].estimated_duration_s.toFixed(1)]);
  shared.pgm = body;
  await screenshot(page, 'viewer-pgm-plan.png');
});

test('on the coverage grid robots move by whole cells, in metres through map_frame', async () => {
  await click_cell(page, 5, 0);
  const entries = page.locator('#robot-list > li');
  assert.equal(await entries.count(), 3);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  // The centre of coverage cell [5, 0]: x = -1 + 0.5 * 0.25, y = -0.5 + 0.5 * 0.25.
  assert.deepEqual(exchange.request.robots[2].position, { x: -0.875, y: -0.375 });
  assert.deepEqual(exchange.body.robots[2].start, [5, 0]);
  assert.deepEqual(await canvas_size(page), { rows: 6, cols: 8 });
  await wait_for_metric(page, 'makespan_m', exchange.body.metrics.makespan_m.toFixed(2));
  shared.pgm = exchange.body;
  await screenshot(page, 'viewer-pgm-three-robots.png');
});

test('the exports of a plan in metres download too', async () => {
  await check_exports(page, shared.pgm);
});

test('a stored plan of a PGM map opens on its coverage grid', async () => {
  const viewer = await open_page(`${server.base_url}/?plan=${encodeURIComponent(shared.pgm.id)}`);
  await wait_for_metric(viewer, 'makespan_m', shared.pgm.metrics.makespan_m.toFixed(2));
  assert.deepEqual(await canvas_size(viewer), { rows: 6, cols: 8 });
  await check_sub_area_colours(viewer, shared.pgm);
  await viewer.close();
});

test('a YAML the page cannot read is named with its line', async () => {
  const file = path.join(kArtifacts, 'block-list.yaml');
  fs.writeFileSync(file, 'image: room.pgm\nresolution: 0.05\norigin:\n  - 0\n  - 0\n  - 0\n');
  await page.setInputFiles('#load-map-files', [file, path.join(kArtifacts, 'room.pgm')]);
  await page.locator('#error-banner:not([hidden])').waitFor();
  assert.match(await page.locator('#error-banner').textContent(), /Line 3: "origin" has no value on its line/);
  assert.deepEqual(await canvas_size(page), { rows: 6, cols: 8 }, 'the map on show stays');
});

test('a request file with map.occupancy loads with its rows flipped and plans as sent', async () => {
  // 20x12 pixels of 10 cm, one occupied pixel at the bottom-left (data row
  // 0 is the bottom); cells of 40 cm make a 3x5 coverage grid.
  const width = 20;
  const height = 12;
  const data = Array(width * height).fill(0);
  data[0] = 100;
  const map = { occupancy: { width, height, resolution: 0.1, origin: [0, 0, 0], data }, coverage_cell_m: 0.4 };
  const request = { map, robots: [{ id: 'a', position: { x: 1.9, y: 1.1 } }], options: { unreachable: 'ignore' } };
  const file = path.join(kArtifacts, 'occupancy-request.json');
  fs.writeFileSync(file, JSON.stringify(request));
  await page.setInputFiles('#load-file', file);
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '12');
  const bottom_left = await cell_pixel(page, 11, 0, 0.5, 0.5);
  assert.ok(bottom_left[0] + bottom_left[1] + bottom_left[2] < 200, `data row 0 is drawn at the bottom, got ${bottom_left}`);
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  assert.deepEqual(exchange.request.map, map, 'the map goes out as loaded');
  assert.deepEqual(exchange.request.robots[0].position, { x: 1.9, y: 1.1 }, 'an unmoved robot keeps its position');
  assert.equal(exchange.body.assignment.length, 3);
  assert.equal(exchange.body.assignment[0].length, 5);
  assert.equal(exchange.body.assignment[2][0], -1, 'the bottom-left coverage cell is blocked');
  assert.deepEqual(exchange.body.robots[0].start, [0, 4]);
  await wait_for_metric(page, 'makespan_m', exchange.body.metrics.makespan_m.toFixed(2));
  assert.deepEqual(await canvas_size(page), { rows: 3, cols: 5 });
});

test('a plan in metres reads in metres and seconds, its slider runs in seconds and the slowest robot finishes last', async () => {
  // 20x10 free pixels of 10 cm; cells of 20 cm make a 5x10 coverage grid.
  // Both robots plan at the same speed (speed 1), so their speeds in m/s
  // change their durations and not the plan.
  const width = 20;
  const height = 10;
  const map = { occupancy: { width, height, resolution: 0.1, origin: [0, 0, 0], data: Array(width * height).fill(0) }, coverage_cell_m: 0.2 };
  const plan_with_speeds = async (speeds) => {
    const robots = [
      { id: 'left', position: { x: 0.1, y: 0.5 }, speed: 1, speed_m_per_s: speeds[0] },
      { id: 'right', position: { x: 1.9, y: 0.5 }, speed: 1, speed_m_per_s: speeds[1] },
    ];
    const file = path.join(kArtifacts, 'speeds-request.json');
    fs.writeFileSync(file, JSON.stringify({ map, robots, options: { unreachable: 'ignore' } }));
    await page.setInputFiles('#load-file', file);
    await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
    const exchange = await plan_with_click(page);
    assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
    return exchange.body;
  };
  const even = await plan_with_speeds([0.5, 0.5]);
  const lengths = even.robots.map((robot) => robot.path.length);
  // The robot with the shorter path (or the first, on a tie) is made slow.
  const slow = lengths[0] <= lengths[1] ? 0 : 1;
  const fast = 1 - slow;
  const speeds = slow === 0 ? [0.1, 0.5] : [0.5, 0.1];
  const body = await plan_with_speeds(speeds);
  assert.deepEqual(body.assignment, even.assignment, 'the speeds in m/s leave the plan unchanged');
  const durations = body.robots.map((robot, i) => ((robot.path.length - 1) * 0.2) / speeds[i]);
  body.robots.forEach((robot, i) => assert.ok(Math.abs(robot.estimated_duration_s - durations[i]) < 1e-6, `${robot.id}'s duration`));
  const makespan = Math.max(...durations);
  assert.equal(durations.indexOf(makespan), slow);

  // One unit system: metres and seconds, no figure in cells.
  await wait_for_metric(page, 'makespan_s', makespan.toFixed(1));
  for (const key of ['llp', 'lower_bound', 'total_length', 'makespan_time']) {
    assert.equal(await page.locator(`#metrics tr[data-metric="${key}"]`).count(), 0, `no ${key} in cells`);
  }
  assert.match(await page.locator('#metrics tr[data-metric="makespan_m"] th').textContent(), /\(m\)/);
  assert.equal(await metric(page, 'total_length_m'), body.robots.reduce((total, robot) => total + robot.path_length_m, 0).toFixed(2));
  assert.equal(await page.locator('#length-head').isHidden(), true, 'no length in cells in the robot table');
  assert.match(await page.locator('#status').textContent(), new RegExp(`makespan ${makespan.toFixed(1)} s`));

  // Finishes last by duration: the slow robot, though its path is not longer.
  const rows = page.locator('#robot-table tbody tr');
  assert.match(await rows.nth(slow).locator('.robot-state').textContent(), /finishes last/);
  assert.match(await rows.nth(fast).locator('.robot-state').textContent(), /^done$/);
  // On a tie in cells only the durations tell the robots apart.
  console.log(`speeds: slow robot ${body.robots[slow].id} path ${lengths[slow]} cells, fast ${lengths[fast]} cells`);

  // The slider in seconds: at 2 s the fast robot has gone 5 cells, the slow one 1.
  const slider = page.locator('#time-slider');
  assert.equal(await slider.getAttribute('max'), String(Math.ceil(makespan * 10 - 1e-9)));
  assert.equal(await page.locator('#time-label').textContent(), `${makespan.toFixed(1)} s / ${makespan.toFixed(1)} s`);
  await slider.fill('20');
  assert.equal(await page.locator('#time-label').textContent(), `2.0 s / ${makespan.toFixed(1)} s`);
  for (const [robot, step] of [[fast, 5], [slow, 1]]) {
    const [r, c] = body.robots[robot].path[step];
    assert.deepEqual(await cell_pixel(page, r, c, 0.5, 0.5), [255, 255, 255], `robot ${body.robots[robot].id} is on [${r},${c}] at 2 s`);
  }
  assert.match(await rows.nth(slow).locator('.robot-state').textContent(), /sweeping/);
  await screenshot(page, 'viewer-seconds-slider.png');
  await slider.fill(await slider.getAttribute('max'));
  assert.match(await rows.nth(slow).locator('.robot-state').textContent(), /finishes last/);
});

// 512x512 cells, 16 walled rooms of 32x32 with a pillar each and a robot
// in each: the whole canvas at about a pixel a cell, with a free-cell count
// (16,128) that plans in seconds.
function rooms_512_request() {
  const size = 512;
  const step = 128;
  const room = 32;
  const rows = Array.from({ length: size }, () => Array(size).fill('#'));
  const robots = [];
  for (let i = 0; i < 4; ++i) {
    for (let j = 0; j < 4; ++j) {
      const top = i * step + 48;
      const left = j * step + 48;
      for (let r = top; r < top + room; ++r) for (let c = left; c < left + room; ++c) rows[r][c] = '.';
      for (let r = top + 8; r < top + 12; ++r) for (let c = left + 20; c < left + 24; ++c) rows[r][c] = '#';
      robots.push({ id: `room${i}${j}`, start: [top + room - 1, left] });
    }
  }
  return { map: { rows: size, cols: size, cells: rows.map((row) => row.join('')) }, robots };
}

// Milliseconds of a playback frame (slider input) and of a full redraw
// (window resize), median of 7, printed as figures and never asserted.
async function draw_timings(target) {
  return target.evaluate(() => {
    const slider = document.getElementById('time-slider');
    const median = (values) => values.sort((a, b) => a - b)[Math.floor(values.length / 2)];
    const time = (action) => {
      const start = performance.now();
      action();
      return performance.now() - start;
    };
    const frames = [];
    const redraws = [];
    for (let i = 0; i < 7; ++i) {
      frames.push(time(() => {
        slider.value = String(Math.floor((Number(slider.max) * (i + 1)) / 9));
        slider.dispatchEvent(new Event('input'));
      }));
      redraws.push(time(() => window.dispatchEvent(new Event('resize'))));
    }
    slider.value = slider.max;
    slider.dispatchEvent(new Event('input'));
    return { frame_ms: median(frames), redraw_ms: median(redraws) };
  });
}

test('large maps plan and draw: 128x128 with 16 robots, then 512x512', async (t) => {
  await page.selectOption('#example-select', 'blocks-128-16.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '128');
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
  await wait_for_metric(page, 'llp', exchange.body.metrics.llp);
  await check_sub_area_colours(page, exchange.body);
  await screenshot(page, 'viewer-128.png');

  const file = path.join(kArtifacts, 'rooms-512-16.json');
  fs.writeFileSync(file, JSON.stringify(rooms_512_request()));
  await page.setInputFiles('#load-file', file);
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '512');
  const big = await plan_with_click(page);
  assert.equal(big.status, 200, JSON.stringify(big.body));
  assert.equal(big.request.map.cells.length, 512);
  await wait_for_metric(page, 'llp', big.body.metrics.llp);
  const timings = await draw_timings(page);
  t.diagnostic(`512x512 canvas: playback frame ${timings.frame_ms.toFixed(1)} ms, full redraw ${timings.redraw_ms.toFixed(1)} ms (median of 7)`);
  await screenshot(page, 'viewer-512.png');
  // At 512x512 a cell is about a pixel, so the paths cover the sub-areas:
  // the colours are read with the paths hidden.
  await page.uncheck('#show-paths');
  await check_sub_area_colours(page, big.body);
  await screenshot(page, 'viewer-512-areas.png');
  await page.check('#show-paths');
});

// gridsweep_plans_total{outcome="cancelled"} of /metrics.
async function cancelled_count() {
  const text = await (await fetch(`${server.base_url}/metrics`)).text();
  const line = text.split('\n').find((entry) => entry.startsWith('gridsweep_plans_total{outcome="cancelled"}'));
  return line ? Number(line.split(' ').pop()) : 0;
}

test('an async plan shows that it is running and for how long, and Cancel stops it', async () => {
  await page.selectOption('#example-select', 'blocks-128-16.json');
  await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '128');
  await page.selectOption('#partitioner-select', 'darp');
  await page.fill('#budget-input', '120');
  await page.locator('#budget-input').blur();
  const cancelled_before = await cancelled_count();
  const [posted] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/v1/plans') && r.request().method() === 'POST'),
    page.click('#plan-button'),
  ]);
  assert.equal(posted.status(), 202);
  assert.equal(posted.request().postDataJSON().options.timeout_ms, 120000, 'the budget goes out in milliseconds');
  const { id } = await posted.json();
  // The progress line names the plan, its state and the seconds it has run.
  await page.waitForFunction(() => {
    const text = document.getElementById('plan-progress-text').textContent;
    const seconds = Number(/· ([0-9.]+) s/.exec(text)?.[1]);
    return /running/.test(text) && seconds >= 1.5;
  });
  const progress = await page.locator('#plan-progress-text').textContent();
  assert.match(progress, new RegExp(`^Plan ${id}: running · [0-9.]+ s \\(budget 120\\.0 s\\)$`));
  assert.equal(await page.locator('#plan-button').isDisabled(), true, 'one plan at a time');
  await screenshot(page, 'viewer-async-running.png');

  const [deleted] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith(`/v1/plans/${id}`) && r.request().method() === 'DELETE'),
    page.click('#cancel-button'),
  ]);
  assert.equal(deleted.status(), 204);
  await page.locator('#plan-progress').waitFor({ state: 'hidden' });
  await page.waitForFunction(() => /cancelled after/.test(document.getElementById('status').textContent));
  assert.match(await page.locator('#metrics').textContent(), /Plan the map/, 'no plan is drawn');
  assert.equal(await page.locator('#plan-button').isDisabled(), false);
  await screenshot(page, 'viewer-async-cancelled.png');
  // The server stopped the planner (the plan ends as cancelled in its
  // figures, long before its budget) and keeps no record of it.
  assert.equal((await fetch(`${server.base_url}/v1/plans/${id}`)).status, 404);
  for (let waited = 0; (await cancelled_count()) === cancelled_before; waited += 100) {
    assert.ok(waited < 20000, 'the cancelled plan stops within 20 s');
    await sleep(100);
  }
  const list = await (await fetch(`${server.base_url}/v1/plans?limit=50`)).json();
  assert.ok(!list.plans.some((plan) => plan.id === id), 'the cancelled plan is not listed');
});

test('a stored plan opened while it runs shows its progress, and Cancel stops it', async () => {
  // Posted by another client (DARP on 128x128 runs for half a minute): the
  // page learns of it only from its address.
  const request = JSON.parse(fs.readFileSync(path.join(kHere, '..', '..', 'web', 'examples', 'blocks-128-16.json'), 'utf8'));
  request.options = { ...request.options, partitioner: 'darp', timeout_ms: 120000 };
  const posted = await fetch(`${server.base_url}/v1/plans`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Prefer: 'respond-async' },
    body: JSON.stringify(request),
  });
  assert.equal(posted.status, 202);
  const { id } = await posted.json();
  await page.goto(`${server.base_url}/?plan=${id}`);
  await page.waitForFunction((plan) => new RegExp(`^Plan ${plan}: (queued|running) · `).test(document.getElementById('plan-progress-text').textContent), id);
  await screenshot(page, 'viewer-stored-running.png');
  const [deleted] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith(`/v1/plans/${id}`) && r.request().method() === 'DELETE'),
    page.click('#cancel-button'),
  ]);
  assert.equal(deleted.status(), 204);
  await page.locator('#plan-progress').waitFor({ state: 'hidden' });
  assert.equal((await fetch(`${server.base_url}/v1/plans/${id}`)).status, 404);
});

test('a plan that misses its time budget says so and what to do', async () => {
  await page.fill('#budget-input', '0.2');
  await page.locator('#budget-input').blur();
  const exchange = await plan_with_click(page);
  assert.equal(exchange.status, 504, JSON.stringify(exchange.body));
  await page.locator('#error-banner:not([hidden])').waitFor();
  const banner = await page.locator('#error-banner').textContent();
  assert.ok(banner.includes(exchange.body.detail), `the server's sentence is shown: ${banner}`);
  assert.match(banner, /time budget/i, 'the banner says what to change');
  await screenshot(page, 'viewer-budget-missed.png');
  await page.fill('#budget-input', '');
  await page.locator('#budget-input').blur();
  await page.selectOption('#partitioner-select', 'rpep');
});

test('cells no robot reaches are marked, and either fix plans', async () => {
  // A wall cuts the right-hand three columns off the only robot.
  const cells = ['..#...', '..#...', '..#...', '..#...'];
  const file = path.join(kArtifacts, 'unreachable-request.json');
  fs.writeFileSync(file, JSON.stringify({ map: { rows: 4, cols: 6, cells }, robots: [{ id: 'r1', start: [0, 0] }] }));
  const refuse_then = async () => {
    await page.setInputFiles('#load-file', file);
    await page.waitForFunction(() => document.getElementById('plan-canvas').dataset.cols === '6');
    const refused = await plan_with_click(page);
    assert.equal(refused.status, 422, JSON.stringify(refused.body));
    await page.locator('#error-banner:not([hidden])').waitFor();
    assert.equal(await page.locator('#plan-canvas').getAttribute('data-highlighted'), '12', 'the 12 cut-off cells are marked');
  };
  await refuse_then();
  await screenshot(page, 'viewer-unreachable-marked.png');
  // Plan without them: the same map, planned with unreachable "ignore".
  const [ignored] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/v1/plans') && r.request().method() === 'POST'),
    page.click('#ignore-unreachable'),
  ]);
  assert.equal(ignored.request().postDataJSON().options.unreachable, 'ignore');
  await page.waitForFunction(() => /Planned:/.test(document.getElementById('status').textContent));
  assert.equal(await metric(page, 'unreachable_cells'), '12');
  // Block them: an edit (Undo takes it back), then the plan covers the rest.
  await refuse_then();
  await page.click('#block-unreachable');
  assert.equal(await page.locator('#plan-canvas').getAttribute('data-highlighted'), '0');
  const blocked = await plan_with_click(page);
  assert.equal(blocked.status, 200, JSON.stringify(blocked.body));
  assert.deepEqual(blocked.request.map.cells, ['..####', '..####', '..####', '..####']);
  await page.click('#undo-button');
  assert.equal(await page.evaluate(() => document.getElementById('plan-canvas').dataset.cols), '6');
});

test('an unknown plan id shows the API\'s 404 over an example map', async () => {
  const viewer = await open_page(`${server.base_url}/?plan=no-such-plan`);
  await viewer.locator('#error-banner:not([hidden])').waitFor();
  const problem = await (await fetch(`${server.base_url}/v1/plans/no-such-plan`)).json();
  assert.ok((await viewer.locator('#error-banner').textContent()).includes(problem.detail));
  await viewer.waitForFunction(() => document.getElementById('robot-list').children.length > 0);
  assert.ok((await viewer.locator('#example-select').inputValue()).endsWith('.json'), 'an example is loaded');
  await viewer.close();
});

test('on a phone, looking is the default: a swipe on the map scrolls and a tap inspects, neither edits', async () => {
  const phone_context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const phone = await phone_context.newPage();
  phone.on('pageerror', (error) => console_errors.push({ url: 'phone', text: `page error: ${error.message}` }));
  try {
    await phone.goto(`${server.base_url}/`);
    await phone.waitForSelector('#plan-canvas[data-rows]');
    await phone.selectOption('#example-select', 'tiny-10-2.json');
    await phone.waitForFunction(() => document.getElementById('plan-canvas').dataset.rows === '10');
    assert.equal(await phone.locator('input[name="tool"]:checked').getAttribute('value'), 'inspect');
    const exchange = await plan_with_click(phone);
    assert.equal(exchange.status, 200, JSON.stringify(exchange.body));
    await wait_for_metric(phone, 'llp', exchange.body.metrics.llp);
    const saved_request = async () => {
      const [download] = await Promise.all([phone.waitForEvent('download'), phone.click('#save-button')]);
      return JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
    };
    const before = await saved_request();
    // A swipe up over the map, as a thumb scrolls the page.
    await phone.locator('#plan-canvas').scrollIntoViewIfNeeded();
    const scrolled_before = await phone.evaluate(() => window.scrollY);
    const box = await phone.locator('#plan-canvas').boundingBox();
    const x = box.x + box.width / 2;
    const cdp = await phone_context.newCDPSession(phone);
    // A finger moving down the map: the page scrolls up, if nothing takes it.
    const swipe_y = [box.y + 20, box.y + box.height - 20];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: swipe_y[0] }] });
    for (let i = 1; i <= 10; ++i) {
      const y = swipe_y[0] + ((swipe_y[1] - swipe_y[0]) * i) / 10;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await phone.waitForTimeout(300);
    const scrolled_after = await phone.evaluate(() => window.scrollY);
    console.log(`phone swipe: scrollY ${scrolled_before} -> ${scrolled_after}`);
    assert.notEqual(scrolled_after, scrolled_before, 'the swipe scrolled the page');
    await screenshot(phone, 'viewer-phone-after-swipe.png');
    // A tap on a cell of a sub-area tells the cell, its robot and its step.
    await phone.locator('#plan-canvas').scrollIntoViewIfNeeded();
    const [r, c] = sample_cells(exchange.body, 1, 1)[0][0];
    const owner = exchange.body.assignment[r][c];
    const tap_box = await phone.locator('#plan-canvas').boundingBox();
    await phone.touchscreen.tap(tap_box.x + ((c + 0.5) * tap_box.width) / 10, tap_box.y + ((r + 0.5) * tap_box.height) / 10);
    const step = exchange.body.robots[owner].path.findIndex((cell) => cell[0] === r && cell[1] === c);
    const info = await phone.locator('#hover-info').textContent();
    assert.match(info, new RegExp(`Row ${r}, col ${c}`));
    assert.match(info, new RegExp(`robot ${exchange.body.robots[owner].id}`));
    assert.match(info, new RegExp(`swept at step ${step} of `));
    await screenshot(phone, 'viewer-phone-tap-inspects.png');
    assert.doesNotMatch(await phone.locator('#metrics').textContent(), /Plan the map/, 'the plan is still shown');
    assert.deepEqual(await saved_request(), before, 'neither the swipe nor the tap changed the request');
  } finally {
    await phone_context.close();
  }
});

test('no console errors on any page', () => {
  const unexpected = console_errors.filter((error) => !kExpectedErrors.some(([pattern]) => pattern.test(error.text)));
  assert.deepEqual(unexpected, []);
  for (const [pattern, times] of kExpectedErrors) {
    const count = console_errors.filter((error) => pattern.test(error.text)).length;
    assert.ok(count <= times, `${pattern} is logged ${times} times at most, got ${JSON.stringify(console_errors)}`);
  }
});
