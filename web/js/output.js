// What the page shows of the runs: the track, the time plots, the readouts
// (a column per run), the names of the runs in the legends, and the CSV
// download. It draws what the runs hold and computes nothing of the model.

import { cssColor, watchResize } from './canvas.js';
import { COLORS, DEG_PER_RAD, PLOTS } from './constants.js';
import { lawsCsv } from './history.js';
import { TimePlot } from './plot.js';
import { TrackView } from './view.js';

const $ = (id) => document.getElementById(id);

/** Readout text: the value itself, 6 significant digits, parseable. */
export function formatValue(name, v) {
  if (!Number.isFinite(v)) return String(v);
  if (name === 't') return v.toFixed(2);
  if (v === 0) return '0';
  return String(Number(v.toPrecision(6)));
}

/** A law's name as the page writes it. */
const lawLabel = (law) => law.replaceAll('_', ' ');

export class Output {
  /** @param {string[]} fields the frame fields, in order */
  constructor(fields) {
    this.index = Object.fromEntries(fields.map((name, i) => [name, i]));
    this.view = new TrackView($('track'));
    this.plots = PLOTS.map(({ id, series }) => new TimePlot($(id), series));
    this.runColors = COLORS.runs.map(cssColor);
    // The observer's estimates have readouts only for a law that runs it;
    // an angle marked data-display="deg" is shown in degrees.
    this.readouts = [...document.querySelectorAll('[data-readout]')].map((el) => ({
      el,
      name: el.dataset.readout,
      run: Number(el.dataset.run ?? 0),
      observer: el.closest('.observer-row') !== null,
      scale: el.dataset.display === 'deg' ? DEG_PER_RAD : 1,
    }));
  }

  /** Calls `callback` when a canvas changes size or the screen its pixel ratio. */
  watchResize(callback) {
    return watchResize([this.view.canvas, ...this.plots.map((p) => p.canvas)], callback);
  }

  /** Follows a change of size or pixel ratio; true if a canvas changed. */
  resize() {
    let changed = this.view.resize();
    for (const p of this.plots) changed = p.resize() || changed;
    return changed;
  }

  /** Names the runs in the legends and the readouts' columns; the observer's rows only for a law that has it. */
  label(runs) {
    const names = runs.map((r) => lawLabel(r.law));
    const compare = runs.length > 1;
    $('legend-run-0').textContent = compare ? names[0] : 'vehicle trail';
    $('legend-run-1').textContent = names[1] ?? '';
    $('plots-run-0').textContent = names[0];
    $('plots-run-1').textContent = names[1] ?? '';
    $('readout-run-0').textContent = compare ? names[0] : '';
    $('readout-run-1').textContent = names[1] ?? '';
    for (const row of document.querySelectorAll('.observer-row')) {
      row.hidden = !runs.some((r) => r.observer);
    }
  }

  /**
   * A new run: the reference path, flat `[x0, y0, x1, y1, ...]` (m), and
   * the run's length, s.
   */
  newRun(path, duration) {
    this.view.setPath(path);
    for (const p of this.plots) p.duration = duration;
  }

  /** What the canvases draw: each run, coloured by law when comparing. */
  traces(runs) {
    const compare = runs.length > 1;
    return runs.map((r, i) => ({
      history: r.history,
      current: r.current,
      color: compare ? this.runColors[i] : undefined,
      law: compare ? r.law : undefined,
    }));
  }

  /** Draws the runs; the current's arrow is that of the first run's Sim (the runs share their water). */
  draw(runs) {
    const traces = this.traces(runs);
    const sim = runs[0].sim;
    this.view.draw(traces, { speed: sim.currentSpeed, direction: sim.currentDirection });
    for (const p of this.plots) p.draw(traces);
    for (const { el, name, run: i, observer, scale } of this.readouts) {
      const run = runs[i];
      if (!run) continue;
      el.textContent = observer && !run.observer ? '—' : formatValue(name, scale * run.current[this.index[name]]);
    }
    // The mission's leg being tracked (the module's, 1-based), if there is a mission.
    const leg = sim.leg;
    $('wp-leg').textContent = leg > 0 ? String(leg) : '–';
    // For tests and tools: each run's law, state and time.
    document.body.dataset.runs = runs
      .map((r) => `${r.law}:${r.sim.finished ? 'finished' : r.stopText ? 'stopped' : 'open'}:${r.sim.time.toFixed(2)}`)
      .join(' ');
  }

  /**
   * Downloads the frames as CSV: one run as its frame fields; the compare
   * view as one file with a `law` column first and the rows of each law in
   * turn. Named after the scenario, the law (or `compare`) and the time `t`
   * (s).
   */
  download(runs, scenario, t) {
    const compare = runs.length > 1;
    const csv = compare ? lawsCsv(runs) : runs[0].history.toCsv();
    const blob = new Blob([csv], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    const what = compare ? 'compare' : runs[0].sim.controller;
    a.download = `auv-${scenario}-${what}-t${t.toFixed(1)}s.csv`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  }
}
