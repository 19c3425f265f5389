// Requests in and out of the page: the examples, request files, map_server
// map pairs, and downloads of requests, plans and exports.

import { ApiError, get_export } from './api.js';
import { PlanRequestModel, RequestError } from './model.js';
import { MapFileError, bytes_to_base64, decode_pgm, read_map_yaml } from './world.js';
import { el, hide_errors, set_status, show_error, state } from './page.js';
import { adopt_coverage_grid, set_model } from './scene.js';

// The file a format is saved as when the server names none.
const kExportExtensions = { vda5050: 'json', nav_path: 'json', geojson: 'geojson', csv: 'csv' };
const kDefaultCoverageCellM = 0.5;

// A map that is not one of the examples (a stored plan, a loaded file) gets
// its own entry, so the select never names a map that is not shown.
export function mark_other_in_select(text) {
  const select = el('example-select');
  let option = select.querySelector('option[data-stored]');
  if (!option) {
    option = document.createElement('option');
    option.dataset.stored = 'true';
    option.value = '';
    select.prepend(option);
  }
  option.textContent = text;
  select.value = '';
}

export async function load_example(file, { keep_errors = false } = {}) {
  if (!keep_errors) hide_errors();
  const response = await fetch(`examples/${file}`);
  if (!response.ok) {
    show_error(new Error(`The example ${file} could not be loaded (HTTP ${response.status}).`));
    return;
  }
  const model = PlanRequestModel.from_request(await response.json());
  el('example-select').querySelector('option[data-stored]')?.remove();
  el('example-select').value = file;
  state.edits += 1;
  set_model(model, null);
  history.replaceState(null, '', location.pathname);
  set_status(`Example loaded: ${model.rows}×${model.cols}, ${model.robots.length} robots. Press “Plan coverage”.`);
}

export async function load_examples() {
  const response = await fetch('examples/index.json');
  const examples = response.ok ? await response.json() : [];
  const select = el('example-select');
  for (const example of examples) {
    const option = document.createElement('option');
    option.value = example.file;
    option.textContent = example.title;
    select.appendChild(option);
  }
  return examples;
}

export function download(filename, value) {
  save_blob(filename, new Blob([JSON.stringify(value, null, 1) + '\n'], { type: 'application/json' }));
}

function save_blob(filename, blob) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = filename;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 0);
}

export async function load_file(file) {
  hide_errors();
  try {
    const document_ = JSON.parse(await file.text());
    // A file of Save plan is a plan record ({id, status, request, result});
    // any other is a request.
    const record = document_?.request && document_?.result ? document_ : null;
    const model = PlanRequestModel.from_request(record ? record.request : document_);
    if (model.world) model.world.name = file.name;
    state.edits += 1;
    if (record) adopt_coverage_grid(model, record.result);
    set_model(model, record ? { id: record.id ?? null, response: record.result } : null);
    history.replaceState(null, '', location.pathname);
    mark_other_in_select(`File ${file.name}`);
    set_status(`Loaded ${file.name}: ${model.rows}×${model.cols}, ${model.robots.length} robots.`);
  } catch (error) {
    if (!(error instanceof RequestError || error instanceof SyntaxError)) throw error;
    show_error(new Error(`${file.name} is not a request the editor can read: ${error.message}`));
  }
}

// The footprint is the robot's, not the map's: a cell size chosen for the
// last map stays for the next one.
function coverage_cell_for(resolution) {
  const typed = Number(el('cell-m-input').value);
  if (state.model?.world && typed > 0) return typed;
  return Math.max(kDefaultCoverageCellM, resolution);
}

// map_server's pair: the YAML, and the PGM its `image` names. The PGM goes
// into the request byte for byte; the page decodes it only to draw it.
async function read_map_pair(files) {
  const yamls = files.filter((file) => /\.ya?ml$/i.test(file.name));
  const images = files.filter((file) => !/\.ya?ml$/i.test(file.name));
  if (yamls.length !== 1) throw new MapFileError(`Choose one YAML file with the PGM (got ${yamls.length} YAML files).`);
  const yaml = read_map_yaml(await yamls[0].text());
  const wanted = yaml.image_file.split(/[\\/]/).pop();
  if (!/\.pgm$/i.test(wanted)) throw new MapFileError(`${yamls[0].name} names the image "${yaml.image_file}"; the page reads PGM images only, so convert it to PGM (P5 or P2) and name it in the YAML.`);
  const image = images.find((file) => file.name === wanted) ?? (images.length === 1 ? images[0] : null);
  if (!image) throw new MapFileError(`${yamls[0].name} names the image "${wanted}": choose it together with the YAML.`);
  const bytes = new Uint8Array(await image.arrayBuffer());
  const pgm = decode_pgm(bytes);
  const renamed = image.name === wanted ? '' : ` (the YAML names ${wanted})`;
  const request_map = {
    image: { pgm_base64: bytes_to_base64(bytes), ...yaml.image },
    coverage_cell_m: coverage_cell_for(yaml.image.resolution),
  };
  return { request_map, pgm, name: `${yamls[0].name} + ${image.name}${renamed}`, ignored: yaml.ignored };
}

export async function load_map_files(files) {
  hide_errors();
  try {
    const { request_map, pgm, name, ignored } = await read_map_pair(files);
    // Real maps have specks of free space no robot reaches; a plan leaves
    // them out instead of refusing the map.
    const options = { ...state.model.options, unreachable: 'ignore' };
    const model = PlanRequestModel.from_request({ map: request_map, robots: [], options });
    model.world.name = name;
    state.edits += 1;
    set_model(model, null);
    history.replaceState(null, '', location.pathname);
    mark_other_in_select(`Map ${name}`);
    const skipped = ignored.length ? ` (not read: ${ignored.join(', ')})` : '';
    set_status(`Loaded ${name}: ${pgm.width}×${pgm.height} pixels of ${request_map.image.resolution} m${skipped}. Place robots on it, then plan.`);
  } catch (error) {
    if (!(error instanceof MapFileError || error instanceof RequestError)) throw error;
    show_error(new Error(`The map could not be loaded: ${error.message}`), 'The map was not loaded');
  }
}

export async function export_plan(format) {
  const id = state.plan?.id;
  if (!id) return;
  hide_errors();
  set_status(`Exporting plan ${id} as ${format}…`);
  try {
    const { blob, filename } = await get_export(id, format, el('max-nodes-input').value.trim());
    save_blob(filename ?? `gridsweep-plan-${id}.${kExportExtensions[format] ?? 'txt'}`, blob);
    set_status(`Plan ${id} exported as ${format} (${blob.size} bytes).`);
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    show_error(error, `The ${format} export failed`);
  }
}
