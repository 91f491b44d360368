// A time plot of a few frame fields over the whole run (0 to the duration),
// scaled to the range of the data so far. Each series is reduced to a
// min/max envelope per pixel column, so a long run costs one pass.

const PAD = { left: 58, right: 10, top: 10, bottom: 22 };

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
   * @param {{field: string, label: string, color: string}[]} series
   */
  constructor(canvas, series) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.series = series;
    this.duration = 500;
  }

  /** @param {import('./history.js').History} history */
  draw(history) {
    const { ctx, canvas: c } = this;
    ctx.clearRect(0, 0, c.width, c.height);
    const w = c.width - PAD.left - PAD.right;
    const h = c.height - PAD.top - PAD.bottom;
    const s = history.stride;
    const d = history.data;
    const it = history.column('t');
    const cols = this.series.map((sr) => history.column(sr.field));
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = 0; i < history.length; i++) {
      for (const col of cols) {
        const v = d[i * s + col];
        if (Number.isFinite(v)) {
          if (v < lo) lo = v;
          if (v > hi) hi = v;
        }
      }
    }
    if (!Number.isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) { lo -= 1e-12 + Math.abs(lo) * 0.1; hi += 1e-12 + Math.abs(hi) * 0.1; }
    const span = hi - lo;
    lo -= 0.05 * span;
    hi += 0.05 * span;
    const X = (t) => PAD.left + (t / this.duration) * w;
    const Y = (v) => PAD.top + (1 - (v - lo) / (hi - lo)) * h;

    // Axes and ticks.
    ctx.font = '11px system-ui, sans-serif';
    ctx.strokeStyle = '#e7eaee';
    ctx.fillStyle = '#5b6570';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const v of niceTicks(lo, hi, 4)) {
      ctx.moveTo(PAD.left, Y(v)); ctx.lineTo(PAD.left + w, Y(v));
      ctx.fillText(label(v), 4, Y(v) + 4);
    }
    for (const t of niceTicks(0, this.duration, 5)) {
      ctx.moveTo(X(t), PAD.top); ctx.lineTo(X(t), PAD.top + h);
      ctx.fillText(String(t), X(t) - 8, c.height - 6);
    }
    ctx.stroke();
    ctx.strokeStyle = '#9aa3ad';
    ctx.strokeRect(PAD.left, PAD.top, w, h);

    // Series as per-column envelopes.
    const columns = Math.max(1, Math.floor(w));
    this.series.forEach((sr, k) => {
      const col = cols[k];
      const mins = new Float64Array(columns).fill(Infinity);
      const maxs = new Float64Array(columns).fill(-Infinity);
      for (let i = 0; i < history.length; i++) {
        const v = d[i * s + col];
        if (!Number.isFinite(v)) continue;
        const j = Math.min(columns - 1, Math.max(0, Math.floor((d[i * s + it] / this.duration) * columns)));
        if (v < mins[j]) mins[j] = v;
        if (v > maxs[j]) maxs[j] = v;
      }
      ctx.strokeStyle = sr.color;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      let started = false;
      for (let j = 0; j < columns; j++) {
        if (mins[j] > maxs[j]) continue;
        const x = PAD.left + j + 0.5;
        if (!started) { ctx.moveTo(x, Y(mins[j])); started = true; } else ctx.lineTo(x, Y(mins[j]));
        if (maxs[j] !== mins[j]) ctx.lineTo(x, Y(maxs[j]));
      }
      ctx.stroke();
      ctx.fillStyle = sr.color;
      ctx.fillText(sr.label, PAD.left + 8 + k * 60, PAD.top + 12);
    });
  }
}
