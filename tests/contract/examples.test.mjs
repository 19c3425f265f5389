// Every file of docs/examples checked by ajv against the schema it is an
// example of: requests against PlanRequest, answers of `gridsweep plan`
// against PlanResult, problem documents against Problem, and the fleet
// exports against their export schemas. Objects are closed, as for live
// answers, so an example field the document does not name fails.
//
//   node examples.test.mjs
//
// Exit code 77 when the npm tools are missing (scripts/setup.sh installs them).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { kSourceDir, make_validator, read_document } from './support.mjs';

const kExamples = path.join(kSourceDir, 'docs', 'examples');
const document = read_document();
const validator = await make_validator(document);

// The schema each kind of example file is an instance of, by its name.
const kSchemaOf = [
  [/\.request\.json$/, 'PlanRequest'],
  [/\.response\.json$/, 'PlanResult'],
  [/\.problem\.json$/, 'Problem'],
  [/\.vda5050(\.[a-z_0-9]+)?\.json$/, 'Vda5050Export'],
  [/\.nav_path\.json$/, 'NavPathExport'],
  [/\.geojson$/, 'GeoJsonExport'],
];

function example_files(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const file = path.join(dir, entry.name);
    return entry.isDirectory() ? example_files(file) : [file];
  });
}

test('every JSON example fits its schema', () => {
  let count = 0;
  for (const file of example_files(kExamples)) {
    const match = kSchemaOf.find(([pattern]) => pattern.test(file));
    if (!match) continue;
    const errors = validator.errors_of(`/components/schemas/${match[1]}`, JSON.parse(fs.readFileSync(file, 'utf8')));
    const where = `${path.relative(kSourceDir, file)} against ${match[1]}`;
    // A request whose answer is a problem document is one the schema refuses too.
    if (file.endsWith('.request.json') && fs.existsSync(file.replace(/\.request\.json$/, '.problem.json'))) {
      assert.notDeepEqual(errors, [], `${where}: the service refuses it, the schema does not`);
    } else {
      assert.deepEqual(errors, [], where);
    }
    ++count;
  }
  assert.ok(count >= 15, `only ${count} examples were checked`);
});

test('every CSV export has the declared header', () => {
  const csv = example_files(kExamples).filter((f) => f.endsWith('.csv'));
  assert.ok(csv.length > 0);
  const pattern = new RegExp(document.paths['/v1/plans/{id}/export'].get.responses['200'].content['text/csv'].schema.pattern);
  for (const file of csv) assert.match(fs.readFileSync(file, 'utf8'), pattern, file);
});

test('the schemas refuse what the service refuses', () => {
  const small = JSON.parse(fs.readFileSync(path.join(kExamples, 'small.request.json'), 'utf8'));
  const refused = [
    { ...small, extra: true },
    { ...small, robots: [] },
    { ...small, options: { k1: 1.5 } },
    { ...small, options: { supplemental_paths: 65 } },
    { ...small, options: { timeout_ms: 0 } },
    { ...small, options: { typo: 1 } },
    { ...small, options: { darp: { max_iter: 0 } } },
    { ...small, robots: [{ id: 'r1', start: [0, 0], turn_time_s: 0 }] },
    { ...small, robots: [{ id: 'r1' }] },
  ];
  for (const body of refused) {
    assert.notDeepEqual(validator.errors_of('/components/schemas/PlanRequest', body), [], JSON.stringify(body));
  }
});
