// The editable request: a grid of free/obstacle cells, the robots and the
// options, convertible to and from the request body of POST /v1/plans.
//
// A map in metres (map.image, map.occupancy) is sent as it came; the grid
// the editor shows is then only where robots are placed: the map's own
// pixels until a plan brings its coverage grid. Robots keep a `position` in
// metres, the part of them the request carries, and `start` is the cell of
// the grid on show that holds it.

import { MapFileError, cell_at, cell_centre, pixel_grid, round_m } from './world.js';

export const kDefaultOptions = Object.freeze({
  partitioner: 'rpep',
  k1: 0.5,
  k2: 0.5,
  supplemental_paths: 8,
});

export class RequestError extends Error {}

export class PlanRequestModel {
  constructor(rows, cols) {
    this.rows = rows;
    this.cols = cols;
    this.obstacles = new Uint8Array(rows * cols);
    this.robots = [];
    this.options = { ...kDefaultOptions };
    this.world = null; // {map, frame, on_coverage_grid} for a map in metres
    // Each robot's colour, by the robot object rather than its place in the
    // list, so that removing one robot recolours no other. Kept out of the
    // robots themselves so that it never reaches a request or a saved file.
    this.colours_ = new WeakMap();
  }

  // The palette index of robot `index`: its own for as long as it lives.
  colour_of(index) {
    const robot = this.robots[index];
    if (!robot) return index;
    if (!this.colours_.has(robot)) this.colours_.set(robot, this.free_colour_());
    return this.colours_.get(robot);
  }

  // The number robot `index` is shown by (its marker, its list entry, the
  // errors about it): 1-based and, like its colour, its own for as long as
  // it lives, so that removing a robot renumbers no other.
  marker_of(index) {
    return this.colour_of(index) + 1;
  }

  // A copy of everything an edit can change, for undo; robots keep their
  // colours through it.
  snapshot() {
    const copy = (robot) => JSON.parse(JSON.stringify(robot));
    return {
      rows: this.rows,
      cols: this.cols,
      obstacles: this.obstacles.slice(),
      robots: this.robots.map(copy),
      colours: this.robots.map((_, i) => this.colour_of(i)),
      options: { ...this.options },
      world: this.world ? { ...this.world, map: { ...this.world.map }, motion: { ...this.world.motion } } : null,
    };
  }

  restore(snapshot) {
    this.rows = snapshot.rows;
    this.cols = snapshot.cols;
    this.obstacles = snapshot.obstacles.slice();
    this.robots = snapshot.robots.map((robot) => JSON.parse(JSON.stringify(robot)));
    this.colours_ = new WeakMap();
    this.robots.forEach((robot, i) => this.colours_.set(robot, snapshot.colours[i]));
    this.options = { ...snapshot.options };
    this.world = snapshot.world ? { ...snapshot.world, map: { ...snapshot.world.map }, motion: { ...snapshot.world.motion } } : null;
  }

  // The lowest palette index no robot holds.
  free_colour_() {
    const taken = new Set(this.robots.filter((robot) => this.colours_.has(robot)).map((robot) => this.colours_.get(robot)));
    for (let colour = 0; ; ++colour) if (!taken.has(colour)) return colour;
  }

  static from_request(request) {
    if (!request || typeof request !== 'object') {
      throw new RequestError('The file does not hold a JSON object.');
    }
    const map = request.map;
    if (map && (map.image || map.occupancy) && !map.cells) return PlanRequestModel.from_world_request(request);
    if (!map || !Array.isArray(map.cells)) {
      throw new RequestError('The editor reads maps given as "cells" strings, "image" or "occupancy"; this request has none.');
    }
    const rows = map.cells.length;
    const cols = rows > 0 ? map.cells[0].length : 0;
    if (rows === 0 || cols === 0) throw new RequestError('The map has no cells.');
    const model = new PlanRequestModel(rows, cols);
    map.cells.forEach((line, r) => {
      if (typeof line !== 'string' || line.length !== cols) {
        throw new RequestError(`Row ${r} of the map has ${String(line).length} cells, not ${cols}.`);
      }
      for (let c = 0; c < cols; ++c) model.obstacles[r * cols + c] = line[c] === '#' ? 1 : 0;
    });
    model.robots = (request.robots || []).map((robot, i) => ({
      ...robot,
      id: robot.id ?? `r${i + 1}`,
      start: Array.isArray(robot.start) ? [robot.start[0], robot.start[1]] : [0, 0],
    }));
    model.robots.forEach((_, i) => model.colour_of(i));
    // Options the editor has no control for (seed, timeout_ms, ...) travel
    // through unchanged, so a loaded request plans the same when sent back.
    model.options = { ...kDefaultOptions, ...(request.options || {}) };
    return model;
  }

  static from_world_request(request) {
    let grid;
    try {
      grid = pixel_grid(request.map);
    } catch (error) {
      if (error instanceof MapFileError) throw new RequestError(error.message);
      throw error;
    }
    const model = new PlanRequestModel(grid.rows, grid.cols);
    model.obstacles = grid.obstacles;
    // motion: speed_m_per_s and turn_time_s set for the whole fleet.
    model.world = { map: { ...request.map }, frame: grid.frame, on_coverage_grid: false, motion: {} };
    model.robots = (request.robots || []).map((robot, i) => {
      const position = robot.position;
      if (!position || typeof position.x !== 'number' || typeof position.y !== 'number') {
        throw new RequestError(`Robot ${i} has no "position" {x, y}: on a map in metres the editor places robots in metres.`);
      }
      const start = cell_at(grid.frame, [position.x, position.y]);
      if (!start) throw new RequestError(`Robot ${i}'s position (${position.x}, ${position.y}) lies outside the map.`);
      const { start: _cell, ...rest } = robot;
      return { ...rest, id: robot.id ?? `r${i + 1}`, position: { x: position.x, y: position.y }, start };
    });
    model.robots.forEach((_, i) => model.colour_of(i));
    model.options = { ...kDefaultOptions, ...(request.options || {}) };
    return model;
  }

  // Shows the robots on another grid of the same map (the coverage grid of
  // a plan, or the map's pixels again); their positions in metres stay.
  use_grid({ rows, cols, obstacles, frame }, on_coverage_grid, starts = null) {
    this.rows = rows;
    this.cols = cols;
    this.obstacles = obstacles;
    this.world.frame = frame;
    this.world.on_coverage_grid = on_coverage_grid;
    this.robots.forEach((robot, i) => {
      const cell = starts?.[i] ?? cell_at(frame, [robot.position.x, robot.position.y]);
      if (cell) robot.start = [cell[0], cell[1]];
    });
  }

  // Where a robot stands in metres: the centre of a cell, or a position
  // typed in (the server snaps it to its coverage cell).
  set_position(index, x, y) {
    const robot = this.robots[index];
    robot.position = { x, y };
    const cell = cell_at(this.world.frame, [x, y]);
    if (cell) robot.start = cell;
  }

  // Fleet-wide speed or turn time (undefined: none), in place of the
  // robots' own values.
  set_motion(key, value) {
    if (value === undefined) delete this.world.motion[key];
    else this.world.motion[key] = value;
    for (const robot of this.robots) delete robot[key];
  }

  place_(robot, r, c) {
    robot.start = [r, c];
    if (!this.world) return;
    const [x, y] = cell_centre(this.world.frame, [r, c]);
    robot.position = { x: round_m(x), y: round_m(y) };
  }

  to_request() {
    if (this.world) {
      return {
        map: { ...this.world.map },
        robots: this.robots.map(({ start: _cell, ...robot }) => ({ ...robot, ...this.world.motion, position: { ...robot.position } })),
        options: { ...this.options },
      };
    }
    const cells = [];
    for (let r = 0; r < this.rows; ++r) {
      let line = '';
      for (let c = 0; c < this.cols; ++c) line += this.obstacles[r * this.cols + c] ? '#' : '.';
      cells.push(line);
    }
    return {
      map: { rows: this.rows, cols: this.cols, cells },
      robots: this.robots.map((robot) => ({ ...robot, start: [robot.start[0], robot.start[1]] })),
      options: { ...this.options },
    };
  }

  inside(r, c) {
    return r >= 0 && c >= 0 && r < this.rows && c < this.cols;
  }

  is_obstacle(r, c) {
    return this.obstacles[r * this.cols + c] === 1;
  }

  set_obstacle(r, c, blocked) {
    if (!this.inside(r, c)) return false;
    const index = r * this.cols + c;
    const value = blocked ? 1 : 0;
    if (this.obstacles[index] === value) return false;
    this.obstacles[index] = value;
    return true;
  }

  clear_obstacles() {
    this.obstacles.fill(0);
  }

  robot_at(r, c) {
    return this.robots.findIndex((robot) => robot.start[0] === r && robot.start[1] === c);
  }

  next_robot_id() {
    const taken = new Set(this.robots.map((robot) => String(robot.id)));
    for (let n = this.robots.length + 1; ; ++n) {
      if (!taken.has(`r${n}`)) return `r${n}`;
    }
  }

  add_robot(r, c) {
    if (!this.inside(r, c) || this.robot_at(r, c) >= 0) return -1;
    const robot = { id: this.next_robot_id() };
    this.place_(robot, r, c);
    this.colours_.set(robot, this.free_colour_());
    this.robots.push(robot);
    return this.robots.length - 1;
  }

  move_robot(index, r, c) {
    if (!this.inside(r, c)) return false;
    const other = this.robot_at(r, c);
    if (other >= 0 && other !== index) return false;
    this.place_(this.robots[index], r, c);
    return true;
  }

  remove_robot(index) {
    this.robots.forEach((_, i) => this.colour_of(i));
    this.robots.splice(index, 1);
  }

  // Keeps the top-left part of the map; new cells are free, and robots that
  // fall outside are dropped (their count is returned to tell the user).
  resize(rows, cols) {
    const next = new Uint8Array(rows * cols);
    for (let r = 0; r < Math.min(rows, this.rows); ++r) {
      for (let c = 0; c < Math.min(cols, this.cols); ++c) {
        next[r * cols + c] = this.obstacles[r * this.cols + c];
      }
    }
    this.rows = rows;
    this.cols = cols;
    this.obstacles = next;
    const before = this.robots.length;
    this.robots = this.robots.filter((robot) => this.inside(robot.start[0], robot.start[1]));
    return before - this.robots.length;
  }
}
