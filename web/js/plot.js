// A time plot of a few frame fields over the whole run (0 to the duration),
// scaled to the range of the data so far. Each series is reduced to a
// min/max envelope per device pixel column, so a long run costs one pass.
// With one run each series has its own colour; with several (the compare
// view) the colour is the run's and the series are told apart by their dash.
// Drawn at the device pixel ratio (canvas.js); coordinates are CSS pixels.

import { cssColor, HiDpiCanvas } from './canvas.js';
import { CANVAS_FONT, COLORS } from './constants.js';

export const PAD = { left: 58, right: 10, top: 10, bottom: 22 };

// Dash of each series when the colour is the run's (CSS px).
const DASHES = [[], [6, 4], [2, 3]];

function niceTicks(lo, hi, count) {
  const raw = (hi - lo) / count;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(v);
  return ticks;
}

function label(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e4 || a < 1e-3 ? v.toExponential(1) : String(Number(v.toPrecision(4)));
}

export class TimePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{field: string, label: string, color: string}[]} series the
   *   frame field, its label and its colour (a custom property of style.css)
   */
  constructor(canvas, series) {
    this.canvas = canvas;
    this.surface = new HiDpiCanvas(canvas);
    this.ctx = this.surface.ctx;
    this.series = series.map((s) => ({ ...s, color: cssColor(s.color) }));
    this.colors = { grid: cssColor(COLORS.grid), text: cssColor(COLORS.text), frame: cssColor(COLORS.frame) };
    this.duration = 500; // s, until the run's is set
  }

  /** Follows a change of CSS size or pixel ratio; true if it changed. */
  resize() {
    return this.surface.resize();
  }

  /**
   * Draws the series of each run. A trace without `color` (a single run)
   * uses the series' own colours.
   * @param {{history: import('./history.js').History, color?: string, law?: string}[]} traces
   */
  draw(traces) {
    const { ctx } = this;
    this.surface.begin();
    const c = { width: this.surface.width, height: this.surface.height };
    const w = c.width - PAD.left - PAD.right;
    const h = c.height - PAD.top - PAD.bottom;
    let lo = Infinity;
    let hi = -Infinity;
    for (const { history } of traces) {
      const s = history.stride;
      const d = history.data;
      const cols = this.series.map((sr) => history.column(sr.field));
      for (let i = 0; i < history.length; i++) {
        for (const col of cols) {
          const v = d[i * s + col];
          if (Number.isFinite(v)) {
            if (v < lo) lo = v;
            if (v > hi) hi = v;
          }
        }
      }
    }
    if (!Number.isFinite(lo)) {
      lo = -1;
      hi = 1;
    }
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) {
      lo -= 1e-12 + Math.abs(lo) * 0.1;
      hi += 1e-12 + Math.abs(hi) * 0.1;
    }
    const span = hi - lo;
    lo -= 0.05 * span;
    hi += 0.05 * span;
    const X = (t) => PAD.left + (t / this.duration) * w;
    const Y = (v) => PAD.top + (1 - (v - lo) / (hi - lo)) * h;

    // Axes and ticks.
    ctx.font = CANVAS_FONT;
    ctx.strokeStyle = this.colors.grid;
    ctx.fillStyle = this.colors.text;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const v of niceTicks(lo, hi, 4)) {
      ctx.moveTo(PAD.left, Y(v));
      ctx.lineTo(PAD.left + w, Y(v));
      ctx.fillText(label(v), 4, Y(v) + 4);
    }
    for (const t of niceTicks(0, this.duration, 5)) {
      ctx.moveTo(X(t), PAD.top);
      ctx.lineTo(X(t), PAD.top + h);
      ctx.fillText(String(t), X(t) - 8, c.height - 6);
    }
    ctx.stroke();
    ctx.strokeStyle = this.colors.frame;
    ctx.strokeRect(PAD.left, PAD.top, w, h);

    // Series as envelopes per device pixel column.
    const k = this.surface.ratio;
    const columns = Math.max(1, Math.floor(w * k));
    const drawn = [];
    for (const trace of traces) {
      const { history } = trace;
      const s = history.stride;
      const d = history.data;
      const it = history.column('t');
      this.series.forEach((sr, n) => {
        const col = history.column(sr.field);
        const mins = new Float64Array(columns).fill(Infinity);
        const maxs = new Float64Array(columns).fill(-Infinity);
        for (let i = 0; i < history.length; i++) {
          const v = d[i * s + col];
          if (!Number.isFinite(v)) continue;
          const j = Math.min(columns - 1, Math.max(0, Math.floor((d[i * s + it] / this.duration) * columns)));
          if (v < mins[j]) mins[j] = v;
          if (v > maxs[j]) maxs[j] = v;
        }
        ctx.strokeStyle = trace.color ?? sr.color;
        ctx.setLineDash(trace.color ? DASHES[n % DASHES.length] : []);
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        let points = 0;
        for (let j = 0; j < columns; j++) {
          if (mins[j] > maxs[j]) continue;
          const x = PAD.left + (j + 0.5) / k;
          if (points++ === 0) ctx.moveTo(x, Y(mins[j]));
          else ctx.lineTo(x, Y(mins[j]));
          if (maxs[j] !== mins[j]) ctx.lineTo(x, Y(maxs[j]));
        }
        ctx.stroke();
        if (points >= 2) drawn.push(trace.law ? `${trace.law}:${sr.field}` : sr.field);
      });
    }
    ctx.setLineDash([]);
    // Labels: in the series' colours for one run; for several, in the text
    // colour beside a sample of each series' dash (the page's legend names
    // the runs' colours).
    const several = traces.some((t) => t.color);
    this.series.forEach((sr, n) => {
      const x = PAD.left + 8 + n * 60;
      if (several) {
        ctx.strokeStyle = this.colors.text;
        ctx.setLineDash(DASHES[n % DASHES.length]);
        ctx.beginPath();
        ctx.moveTo(x, PAD.top + 8);
        ctx.lineTo(x + 18, PAD.top + 8);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = this.colors.text;
        ctx.fillText(sr.label, x + 22, PAD.top + 12);
      } else {
        ctx.fillStyle = sr.color;
        ctx.fillText(sr.label, x, PAD.top + 12);
      }
    });
    // What was drawn, for tests and tools: `law:field` per curve of a run
    // in the compare view, `field` with one run.
    this.canvas.dataset.curves = drawn.join(',');
  }
}
