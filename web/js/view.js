// The track canvas: reference path, the trail of each run, reference point
// and each vehicle drawn to scale as an oriented hull, and in the top right
// corner an arrow where the ocean current flows, with its speed and
// direction. Earth frame with x to the right and y up; the heading psi and
// the current's direction turn from x towards y. Auto-fit until the user
// pans (drag) or zooms (wheel); "Fit view" returns to auto-fit, which keeps
// the track out of the arrow's corner. With a mission editor active
// (mission.js), a click adds a waypoint and a drag on one moves it. Drawn at the device pixel ratio
// (canvas.js); coordinates below are CSS pixels.

import { cssColor, HiDpiCanvas } from './canvas.js';
import {
  CANVAS_FONT,
  COLORS,
  CURRENT_ARROW,
  DEG_PER_RAD,
  HULL_BEAM,
  HULL_LENGTH,
  HULL_RING_BELOW,
  MAX_SCALE,
  MIN_SCALE,
  MISSION_AREA,
  PATH_GAP,
} from './constants.js';

export class TrackView {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.surface = new HiDpiCanvas(canvas);
    this.ctx = this.surface.ctx;
    this.path = new Float64Array(0);
    this.autoFit = true;
    // View: world point (cx, cy) at the canvas centre, `scale` px per metre.
    this.cx = 0;
    this.cy = 0;
    this.scale = 10;
    // The ocean current drawn: speed (m/s) and direction (rad), and where
    // its arrow was drawn ({tail, tip, box} in CSS px), null in still water.
    this.current = { speed: 0, direction: 0 };
    this.arrow = null;
    this.colors = {
      path: cssColor(COLORS.path),
      trail: cssColor(COLORS.runs[0]),
      hull: cssColor(COLORS.hull),
      grid: cssColor(COLORS.grid),
      text: cssColor(COLORS.text),
      current: cssColor(COLORS.current),
      panel: cssColor(COLORS.panel),
    };
    /** The waypoint editor drawn over the track and taking its clicks, or null. */
    this.editor = null;
    this.installPanZoom();
  }

  /** Sets the reference path, flat [x0, y0, x1, y1, ...] in m. */
  setPath(path) {
    this.path = path;
  }

  fit() {
    this.autoFit = true;
  }

  /** Drawing width and height, CSS px. */
  get width() {
    return this.surface.width;
  }

  get height() {
    return this.surface.height;
  }

  /** Follows a change of CSS size or pixel ratio; true if it changed. */
  resize() {
    return this.surface.resize();
  }

  installPanZoom() {
    const c = this.canvas;
    let drag = null;
    const at = (e) => {
      const rect = c.getBoundingClientRect();
      return [e.clientX - rect.left - c.clientLeft, e.clientY - rect.top - c.clientTop];
    };
    const editor = () => (this.editor?.active ? this.editor : null);
    c.addEventListener('pointerdown', (e) => {
      // On a waypoint of the editor, the drag moves it; elsewhere it pans.
      const point = editor()?.hit(this, ...at(e)) ?? -1;
      drag = { x: e.clientX, y: e.clientY, cx: this.cx, cy: this.cy, point, moved: false };
      if (point >= 0) {
        this.editor.selected = point;
        this.holdFit = true;
        this.onchange?.();
      }
      c.setPointerCapture(e.pointerId);
      c.classList.add('dragging');
    });
    c.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const dx = e.clientX - drag.x;
      const dy = e.clientY - drag.y;
      if (!drag.moved && Math.hypot(dx, dy) < 3) return;
      drag.moved = true;
      if (drag.point >= 0) {
        this.editor.move(drag.point, ...this.toWorld(...at(e)), false);
      } else {
        this.autoFit = false;
        this.cx = drag.cx - dx / this.scale;
        this.cy = drag.cy + dy / this.scale;
      }
      this.onchange?.();
    });
    const end = (e, cancelled) => {
      if (drag && !cancelled && editor()) {
        if (drag.point >= 0 && drag.moved) this.editor.move(drag.point, ...this.toWorld(...at(e)), true);
        else if (drag.point < 0 && !drag.moved) this.editor.add(...this.toWorld(...at(e)));
      }
      this.holdFit = false;
      drag = null;
      c.classList.remove('dragging');
    };
    c.addEventListener('pointerup', (e) => end(e, false));
    c.addEventListener('pointercancel', (e) => end(e, true));
    c.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const rect = c.getBoundingClientRect();
        const px = e.clientX - rect.left - c.clientLeft;
        const py = e.clientY - rect.top - c.clientTop;
        const [wx, wy] = this.toWorld(px, py);
        const factor = Math.exp(-e.deltaY * 0.0015);
        this.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, this.scale * factor));
        // Keep the point under the cursor fixed.
        this.cx = wx - (px - this.width / 2) / this.scale;
        this.cy = wy + (py - this.height / 2) / this.scale;
        this.autoFit = false;
        this.onchange?.();
      },
      { passive: false },
    );
  }

  /** World point (m) to canvas point (CSS px). */
  toScreen(x, y) {
    return [this.width / 2 + (x - this.cx) * this.scale, this.height / 2 - (y - this.cy) * this.scale];
  }

  /** Canvas point (CSS px) to world point (m). */
  toWorld(px, py) {
    return [this.cx + (px - this.width / 2) / this.scale, this.cy - (py - this.height / 2) / this.scale];
  }

  fitTo(traces) {
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    const take = (x, y) => {
      if (!Number.isFinite(x) || !Number.isFinite(y)) return;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    };
    for (let i = 0; i < this.path.length; i += 2) take(this.path[i], this.path[i + 1]);
    if (this.editor?.active) {
      // The area a mission is drawn in stays in view, so that the track
      // does not jump under the pointer while waypoints are added.
      const [ax0, ax1, ay0, ay1] = MISSION_AREA;
      take(ax0, ay0);
      take(ax1, ay1);
      for (const [x, y] of this.editor.points) take(x, y);
    }
    for (const { history } of traces) {
      if (history.length === 0) continue;
      const [ix, iy] = [history.column('x'), history.column('y')];
      const s = history.stride;
      for (let i = 0; i < history.length; i++) take(history.data[i * s + ix], history.data[i * s + iy]);
    }
    if (!Number.isFinite(x0)) {
      [x0, x1, y0, y1] = [-10, 10, -10, 10];
    }
    const w = Math.max(x1 - x0, 2);
    const h = Math.max(y1 - y0, 2);
    // The area fitted to, [width, height, its centre's offset from the
    // canvas centre right and down] (CSS px): the whole canvas, or with the
    // current's arrow, below its badge or left of it, whichever gives the
    // larger scale.
    const { width: W, height: H } = this;
    const areas = [[W, H, 0, 0]];
    if (this.current.speed > 0) {
      const { width, height, margin } = CURRENT_ARROW;
      const [bw, bh] = [width + 2 * margin, height + 2 * margin];
      areas[0] = [W, H - bh, 0, bh / 2];
      areas.push([W - bw, H, -bw / 2, 0]);
    }
    const fits = areas.map(([aw, ah, dx, dy]) => ({ scale: 0.9 * Math.min(aw / w, ah / h), dx, dy }));
    const best = fits.reduce((a, b) => (b.scale > a.scale ? b : a));
    this.scale = best.scale;
    this.cx = (x0 + x1) / 2 - best.dx / best.scale;
    this.cy = (y0 + y1) / 2 + best.dy / best.scale;
  }

  /**
   * Draws everything: the path, then for each run its trail (in its
   * colour, or the page's trail colour) and its vehicle at the current
   * frame, and the arrow of the ocean `current` (`{speed, direction}`, m/s
   * and rad, the module's) unless the water is still.
   * @param {{history: import('./history.js').History, current: Float64Array|null, color?: string}[]} traces
   * @param {{speed: number, direction: number}} [current]
   */
  draw(traces, current = { speed: 0, direction: 0 }) {
    this.current = current;
    if (this.autoFit && !this.holdFit) this.fitTo(traces);
    this.surface.begin();
    this.drawGrid();
    this.drawPath();
    this.editor?.draw(this);
    for (const t of traces) this.drawTrail(t.history, t.color ?? this.colors.trail);
    traces.forEach((t, i) => {
      if (t.current) this.drawVehicle(t.history, t.current, i === 0);
    });
    this.drawScaleBar();
    this.drawCurrent();
    this.canvas.dataset.trails = String(traces.filter((t) => t.history.length >= 2).length);
    // For tests and tools: the current drawn, `speed direction` (m/s, rad), or empty.
    this.canvas.dataset.current = this.arrow ? `${current.speed} ${current.direction}` : '';
  }

  /**
   * The current's arrow in the top right corner, on a badge that covers the
   * grid: pointing where the water flows, its speed and direction below it.
   */
  drawCurrent() {
    const { speed, direction } = this.current;
    if (!(speed > 0)) {
      this.arrow = null;
      return;
    }
    const { ctx } = this;
    const { length, width, height, margin } = CURRENT_ARROW;
    const box = [this.width - margin - width, margin, this.width - margin, margin + height];
    const [cx, cy] = [(box[0] + box[2]) / 2, box[1] + 4 + length / 2];
    // Screen y points down: the direction turns from x towards y, upwards.
    const [ux, uy] = [Math.cos(direction), -Math.sin(direction)];
    const tail = [cx - (ux * length) / 2, cy - (uy * length) / 2];
    const tip = [cx + (ux * length) / 2, cy + (uy * length) / 2];
    ctx.fillStyle = this.colors.panel;
    ctx.fillRect(box[0], box[1], width, height);
    ctx.strokeStyle = this.colors.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(cx, cy, length / 2 + 3, 0, 2 * Math.PI);
    ctx.stroke();
    // The shaft up to the head, then the head: 10 px long, 10 px wide.
    const head = 10;
    ctx.strokeStyle = this.colors.current;
    ctx.fillStyle = this.colors.current;
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    ctx.moveTo(...tail);
    ctx.lineTo(tip[0] - ux * head, tip[1] - uy * head);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(...tip);
    ctx.lineTo(tip[0] - ux * head - (uy * head) / 2, tip[1] - uy * head + (ux * head) / 2);
    ctx.lineTo(tip[0] - ux * head + (uy * head) / 2, tip[1] - uy * head - (ux * head) / 2);
    ctx.closePath();
    ctx.fill();
    // Speed as given; direction in degrees in [0, 360), to 0.1 deg.
    const deg = Number((direction * DEG_PER_RAD).toFixed(1));
    const shown = Number((((deg % 360) + 360) % 360).toFixed(1));
    ctx.font = CANVAS_FONT;
    ctx.fillStyle = this.colors.text;
    ctx.textAlign = 'center';
    ctx.fillText(`${Number(speed.toPrecision(4))} m/s, ${shown}°`, cx, box[3] - 4);
    ctx.textAlign = 'start';
    this.arrow = { tail, tip, box };
  }

  gridStep() {
    // A grid line every 1, 2 or 5 x 10^k m, about 80 px apart.
    const raw = 80 / this.scale;
    const p = 10 ** Math.floor(Math.log10(raw));
    return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
  }

  drawGrid() {
    const { ctx } = this;
    const c = { width: this.width, height: this.height };
    const step = this.gridStep();
    const [wx0, wy1] = this.toWorld(0, 0);
    const [wx1, wy0] = this.toWorld(c.width, c.height);
    ctx.strokeStyle = this.colors.grid;
    ctx.lineWidth = 1;
    ctx.fillStyle = this.colors.text;
    ctx.font = CANVAS_FONT;
    ctx.beginPath();
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const [px] = this.toScreen(x, 0);
      ctx.moveTo(px, 0);
      ctx.lineTo(px, c.height);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const [, py] = this.toScreen(0, y);
      ctx.moveTo(0, py);
      ctx.lineTo(c.width, py);
    }
    ctx.stroke();
    ctx.fillText('x →', c.width - 30, c.height - 8);
    ctx.fillText('y ↑', 6, 14);
  }

  drawPath() {
    const { ctx, path } = this;
    // For tests and tools: how many points of the reference path are drawn.
    this.canvas.dataset.pathPoints = String(path.length >= 4 ? path.length / 2 : 0);
    if (path.length < 4) return;
    ctx.strokeStyle = this.colors.path;
    ctx.lineWidth = 2;
    ctx.setLineDash([]);
    ctx.beginPath();
    let [px, py] = [path[0], path[1]];
    ctx.moveTo(...this.toScreen(px, py));
    for (let i = 2; i < path.length; i += 2) {
      const [x, y] = [path[i], path[i + 1]];
      if (Math.hypot(x - px, y - py) > PATH_GAP) ctx.moveTo(...this.toScreen(x, y));
      else ctx.lineTo(...this.toScreen(x, y));
      [px, py] = [x, y];
    }
    ctx.stroke();
  }

  drawTrail(history, color) {
    if (history.length < 2) return;
    const { ctx } = this;
    const [ix, iy] = [history.column('x'), history.column('y')];
    const s = history.stride;
    const d = history.data;
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(...this.toScreen(d[ix], d[iy]));
    for (let i = 1; i < history.length; i++) ctx.lineTo(...this.toScreen(d[i * s + ix], d[i * s + iy]));
    ctx.stroke();
  }

  /** The hull at frame `f`, and the reference point unless `reference` is false. */
  drawVehicle(history, f, reference = true) {
    const { ctx } = this;
    const at = (name) => f[history.column(name)];
    const [x, y, psi] = [at('x'), at('y'), at('psi')];
    const [xd, yd] = [at('x_d'), at('y_d')];
    if (![x, y, psi].every(Number.isFinite)) return;
    if (reference) {
      ctx.fillStyle = this.colors.path;
      ctx.beginPath();
      ctx.arc(...this.toScreen(xd, yd), 3.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    // Hull in body coordinates (m): torpedo with a pointed bow at +x.
    const L = HULL_LENGTH;
    const B = HULL_BEAM;
    const [sx, sy] = this.toScreen(x, y);
    ctx.save();
    ctx.translate(sx, sy);
    ctx.rotate(-psi); // screen y points down
    ctx.scale(this.scale, this.scale);
    ctx.beginPath();
    ctx.moveTo(L / 2, 0);
    ctx.quadraticCurveTo(L / 2 - 0.1 * L, B / 2, L / 4, B / 2);
    ctx.lineTo(-L / 2 + 0.05 * L, B / 2);
    ctx.lineTo(-L / 2, B / 4);
    ctx.lineTo(-L / 2, -B / 4);
    ctx.lineTo(-L / 2 + 0.05 * L, -B / 2);
    ctx.lineTo(L / 4, -B / 2);
    ctx.quadraticCurveTo(L / 2 - 0.1 * L, -B / 2, L / 2, 0);
    ctx.closePath();
    ctx.fillStyle = this.colors.hull;
    ctx.fill();
    ctx.restore();
    // When the hull is only a few pixels long, a ring marks where it is.
    if (L * this.scale < HULL_RING_BELOW) {
      ctx.strokeStyle = this.colors.hull;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(sx, sy, 12, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  drawScaleBar() {
    const { ctx } = this;
    const step = this.gridStep();
    const len = step * this.scale;
    const y = this.height - 14;
    ctx.strokeStyle = this.colors.text;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(12, y);
    ctx.lineTo(12 + len, y);
    ctx.stroke();
    ctx.fillStyle = this.colors.text;
    ctx.fillText(`${step} m`, 12 + len + 6, y + 4);
  }
}
