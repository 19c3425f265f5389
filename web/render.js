// Draws the map and the plan on a canvas. What changes rarely (cells, grid,
// paths) is drawn once into cached layers; a frame of the playback only
// blits them and draws what moves, so 512x512 maps play smoothly.

import { area_rgb, path_rgb, css_rgb, kObstacleRgb, kFreeRgb, kMarkedRgb, kUnassignedRgb } from './colors.js';

const kMaxCellCssPx = 48;
const kMinViewCssPx = 240;

function clamp(value, low, high) {
  return Math.max(low, Math.min(high, value));
}

function make_canvas(width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  return canvas;
}

export class PlanRenderer {
  constructor(canvas, wrap) {
    this.canvas_ = canvas;
    this.wrap_ = wrap;
    this.model_ = null;
    this.plan_ = null;
    this.time_ = 0;
    this.steps_ = null; // per robot, or null: every robot at time_
    this.cursor_ = null;
    this.error_robots_ = new Set();
    this.highlight_ = new Set(); // cells marked for a refusal (r * cols + c)
    this.show_paths_ = true;
    this.cell_px_ = 1;
    this.base_layer_ = null;
    this.path_layer_ = null;
  }

  // plan: a response of DESIGN.md for exactly this model, or null.
  set_scene(model, plan) {
    this.model_ = model;
    this.plan_ = plan;
    this.layout();
  }

  // A robot's palette index: the model's, so colours survive a removal.
  colour_(index) {
    return this.model_?.colour_of ? this.model_.colour_of(index) : index;
  }

  set_time(step) {
    this.time_ = clamp(Math.floor(step), 0, this.last_step());
    this.steps_ = null;
    this.draw();
  }

  // Each robot at its own step: a clock in seconds moves robots of
  // different speeds by different numbers of cells (timeline.js).
  set_steps(steps) {
    this.steps_ = steps;
    this.time_ = Math.max(0, ...steps);
    this.draw();
  }

  step_of_(index, robot) {
    const step = this.steps_ ? this.steps_[index] ?? 0 : this.time_;
    return Math.min(step, robot.path.length - 1);
  }

  set_cursor(cell) {
    this.cursor_ = cell;
    this.draw();
  }

  set_show_paths(show) {
    this.show_paths_ = show;
    this.draw();
  }

  set_error_robots(indexes) {
    this.error_robots_ = new Set(indexes);
    this.draw();
  }

  // Cells to mark (r * cols + c), such as those no robot can reach.
  set_highlight(cells) {
    if (this.highlight_.size === 0 && cells.length === 0) return;
    this.highlight_ = new Set(cells);
    this.canvas_.dataset.highlighted = String(this.highlight_.size);
    if (this.model_) this.render_layers_();
    this.draw();
  }

  last_step() {
    if (!this.plan_) return 0;
    return Math.max(0, ...this.plan_.robots.map((robot) => robot.path.length - 1));
  }

  // Sizes the canvas to the space it has; whole device pixels per cell keep
  // small maps crisp, large maps fall back to fractional cells.
  layout() {
    if (!this.model_) return;
    const { rows, cols } = this.model_;
    const dpr = window.devicePixelRatio || 1;
    const width_css = Math.max(kMinViewCssPx, this.wrap_.clientWidth);
    const top = this.wrap_.getBoundingClientRect().top + window.scrollY;
    const height_css = Math.max(kMinViewCssPx, window.innerHeight - Math.min(top, 200) - 120);
    const cell_css = Math.min(kMaxCellCssPx, width_css / cols, height_css / rows);
    let cell_px = cell_css * dpr;
    if (cell_px >= 2) cell_px = Math.floor(cell_px);
    this.cell_px_ = cell_px;
    this.canvas_.width = Math.max(1, Math.round(cols * cell_px));
    this.canvas_.height = Math.max(1, Math.round(rows * cell_px));
    this.canvas_.style.width = `${this.canvas_.width / dpr}px`;
    this.canvas_.style.height = `${this.canvas_.height / dpr}px`;
    this.canvas_.dataset.rows = rows;
    this.canvas_.dataset.cols = cols;
    this.render_layers_();
    this.draw();
  }

  cell_at(client_x, client_y) {
    if (!this.model_) return null;
    const rect = this.canvas_.getBoundingClientRect();
    const c = Math.floor(((client_x - rect.left) / rect.width) * this.model_.cols);
    const r = Math.floor(((client_y - rect.top) / rect.height) * this.model_.rows);
    return this.model_.inside(r, c) ? [r, c] : null;
  }

  render_layers_() {
    const { width, height } = this.canvas_;
    this.base_layer_ = make_canvas(width, height);
    this.draw_cells_(this.base_layer_.getContext('2d'));
    this.path_layer_ = null;
    if (this.plan_) {
      this.path_layer_ = make_canvas(width, height);
      this.draw_paths_(this.path_layer_.getContext('2d'));
    }
  }

  // The cells are written straight into one ImageData at the canvas's own
  // resolution, a whole pixel at a time through a 32-bit view: scaling a
  // one-pixel-per-cell image with drawImage costs several times more where
  // the canvas has no GPU, and a 512x512 map redraws on every edit.
  draw_cells_(ctx) {
    const { rows, cols, obstacles } = this.model_;
    const colours = this.cell_colours_(rows, cols, obstacles);
    const { width, height } = ctx.canvas;
    const image = ctx.createImageData(width, height);
    const pixels = new Uint32Array(image.data.buffer);
    const column_of = new Int32Array(width);
    for (let x = 0; x < width; ++x) column_of[x] = Math.min(cols - 1, Math.floor((x + 0.5) / this.cell_px_));
    for (let y = 0; y < height; ++y) {
      const row_start = Math.min(rows - 1, Math.floor((y + 0.5) / this.cell_px_)) * cols;
      const line = y * width;
      for (let x = 0; x < width; ++x) pixels[line + x] = colours[row_start + column_of[x]];
    }
    ctx.putImageData(image, 0, 0);
    this.draw_grid_(ctx);
  }

  cell_colours_(rows, cols, obstacles) {
    const little_endian = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
    const pack = ([red, green, blue]) =>
      little_endian ? ((255 << 24) | (blue << 16) | (green << 8) | red) >>> 0 : ((red << 24) | (green << 16) | (blue << 8) | 255) >>> 0;
    const obstacle = pack(kObstacleRgb);
    const free = pack(this.plan_ ? kUnassignedRgb : kFreeRgb);
    const marked = pack(kMarkedRgb);
    const palette = (this.plan_?.robots ?? []).map((_, index) => pack(area_rgb(this.colour_(index))));
    const assignment = this.plan_?.assignment;
    const colours = new Uint32Array(rows * cols);
    for (let r = 0; r < rows; ++r) {
      const owners = assignment?.[r];
      for (let c = 0; c < cols; ++c) {
        const index = r * cols + c;
        const owner = owners ? owners[c] : -1;
        colours[index] = obstacles[index] ? obstacle : this.highlight_.has(index) ? marked : owner >= 0 ? palette[owner] ?? free : free;
      }
    }
    return colours;
  }

  draw_grid_(ctx) {
    const dpr = window.devicePixelRatio || 1;
    if (this.cell_px_ / dpr < 8) return;
    const { rows, cols } = this.model_;
    const size = this.cell_px_;
    ctx.strokeStyle = 'rgba(0, 0, 0, 0.09)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let c = 1; c < cols; ++c) {
      ctx.moveTo(c * size + 0.5, 0);
      ctx.lineTo(c * size + 0.5, rows * size);
    }
    for (let r = 1; r < rows; ++r) {
      ctx.moveTo(0, r * size + 0.5);
      ctx.lineTo(cols * size, r * size + 0.5);
    }
    ctx.stroke();
  }

  centre_(cell) {
    return [(cell[1] + 0.5) * this.cell_px_, (cell[0] + 0.5) * this.cell_px_];
  }

  line_width_() {
    const dpr = window.devicePixelRatio || 1;
    return clamp(this.cell_px_ * 0.16, 1 * dpr, 4 * dpr);
  }

  trace_path_(ctx, path, last_index) {
    if (path.length === 0) return;
    ctx.beginPath();
    const [x0, y0] = this.centre_(path[0]);
    ctx.moveTo(x0, y0);
    for (let i = 1; i <= last_index && i < path.length; ++i) {
      const [x, y] = this.centre_(path[i]);
      ctx.lineTo(x, y);
    }
    ctx.stroke();
  }

  draw_paths_(ctx) {
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    this.plan_.robots.forEach((robot, index) => {
      const colour = css_rgb(path_rgb(this.colour_(index)));
      ctx.strokeStyle = colour;
      ctx.fillStyle = colour;
      ctx.lineWidth = this.line_width_();
      this.trace_path_(ctx, robot.path, robot.path.length - 1);
      this.draw_arrows_(ctx, robot.path);
    });
    this.plan_.robots.forEach((robot, index) => this.draw_start_(ctx, robot.start ?? robot.path[0], index));
  }

  // Chevrons at a spacing in pixels, not in steps, so direction stays
  // visible whether a cell is 2 or 40 pixels wide.
  draw_arrows_(ctx, path) {
    const dpr = window.devicePixelRatio || 1;
    const spacing = Math.max(26 * dpr, this.cell_px_ * 2.5);
    const size = clamp(this.cell_px_ * 0.32, 2.5 * dpr, 9 * dpr);
    let travelled = spacing / 2;
    for (let i = 1; i < path.length; ++i) {
      travelled += this.cell_px_;
      if (travelled < spacing) continue;
      travelled = 0;
      const [xa, ya] = this.centre_(path[i - 1]);
      const [xb, yb] = this.centre_(path[i]);
      const angle = Math.atan2(yb - ya, xb - xa);
      this.draw_chevron_(ctx, (xa + xb) / 2, (ya + yb) / 2, angle, size);
    }
  }

  draw_chevron_(ctx, x, y, angle, size) {
    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(angle);
    ctx.beginPath();
    ctx.moveTo(size, 0);
    ctx.lineTo(-size * 0.8, -size * 0.8);
    ctx.lineTo(-size * 0.3, 0);
    ctx.lineTo(-size * 0.8, size * 0.8);
    ctx.closePath();
    ctx.fill();
    ctx.restore();
  }

  marker_radius_() {
    const dpr = window.devicePixelRatio || 1;
    return clamp(this.cell_px_ * 0.42, 3.5 * dpr, 16 * dpr);
  }

  draw_start_(ctx, start, index) {
    const dpr = window.devicePixelRatio || 1;
    const [x, y] = this.centre_(start);
    const radius = this.marker_radius_();
    ctx.beginPath();
    ctx.arc(x, y, radius, 0, Math.PI * 2);
    ctx.fillStyle = css_rgb(path_rgb(this.colour_(index)));
    ctx.fill();
    ctx.lineWidth = Math.max(1.5 * dpr, radius * 0.22);
    ctx.strokeStyle = this.error_robots_.has(index) ? '#d0021b' : '#ffffff';
    ctx.stroke();
    if (radius >= 7 * dpr) {
      ctx.fillStyle = '#ffffff';
      ctx.font = `bold ${Math.round(radius * 1.05)}px system-ui, sans-serif`;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(String(this.model_?.marker_of ? this.model_.marker_of(index) : index + 1), x, y + radius * 0.05);
    }
  }

  draw_robot_at_(ctx, cell, index) {
    const dpr = window.devicePixelRatio || 1;
    const [x, y] = this.centre_(cell);
    const half = this.marker_radius_() * 0.8;
    ctx.fillStyle = '#ffffff';
    ctx.strokeStyle = css_rgb(path_rgb(this.colour_(index)));
    ctx.lineWidth = Math.max(1.5 * dpr, half * 0.45);
    ctx.beginPath();
    ctx.rect(x - half, y - half, half * 2, half * 2);
    ctx.fill();
    ctx.stroke();
  }

  draw_cursor_(ctx) {
    if (!this.cursor_) return;
    const dpr = window.devicePixelRatio || 1;
    const size = this.cell_px_;
    ctx.strokeStyle = '#d0021b';
    ctx.lineWidth = Math.max(2 * dpr, size * 0.08);
    ctx.strokeRect(this.cursor_[1] * size, this.cursor_[0] * size, size, size);
  }

  draw() {
    if (!this.model_ || !this.base_layer_) return;
    const ctx = this.canvas_.getContext('2d');
    ctx.clearRect(0, 0, this.canvas_.width, this.canvas_.height);
    ctx.drawImage(this.base_layer_, 0, 0);
    if (this.plan_) {
      this.draw_plan_frame_(ctx);
    } else {
      this.model_.robots.forEach((robot, index) => {
        if (this.model_.inside(robot.start[0], robot.start[1])) this.draw_start_(ctx, robot.start, index);
      });
    }
    this.draw_cursor_(ctx);
  }

  draw_plan_frame_(ctx) {
    const finished = this.plan_.robots.every((robot, index) => this.step_of_(index, robot) >= robot.path.length - 1);
    if (!this.show_paths_) {
      this.plan_.robots.forEach((robot, index) => this.draw_start_(ctx, robot.start ?? robot.path[0], index));
    } else if (finished) {
      ctx.drawImage(this.path_layer_, 0, 0);
    } else {
      ctx.globalAlpha = 0.3;
      ctx.drawImage(this.path_layer_, 0, 0);
      ctx.globalAlpha = 1;
      ctx.lineJoin = 'round';
      ctx.lineCap = 'round';
      ctx.lineWidth = this.line_width_() * 1.3;
      this.plan_.robots.forEach((robot, index) => {
        ctx.strokeStyle = css_rgb(path_rgb(this.colour_(index)));
        this.trace_path_(ctx, robot.path, this.step_of_(index, robot));
      });
    }
    this.plan_.robots.forEach((robot, index) => {
      if (robot.path.length === 0) return;
      this.draw_robot_at_(ctx, robot.path[this.step_of_(index, robot)], index);
    });
  }
}
