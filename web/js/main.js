// The page: loads the wasm module, wires the controls to one Sim (one run)
// or two (the compare view: the paper's law and the compensated law on the
// same scenario, advanced together), runs the loop and draws. Every number
// shown comes from a Sim (the Rust core); this file only schedules, stores
// and draws.

import { History, lawsCsv } from './history.js';
import { TrackView, cssColor } from './view.js';
import { TimePlot } from './plot.js';
import { watchResize } from './canvas.js';

// "As fast as possible": step in chunks for this long per animation frame,
// then draw.
const MAX_SPEED_BUDGET_MS = 20;
const MAX_SPEED_CHUNK = 2000; // internal steps, 20 s of simulated time
// The reference path is sampled every this many seconds for drawing.
const PATH_DT = 0.2;
// Inputs of the model's parameters carry its public name as data-param.
const GAIN_INPUTS = 'fieldset.gains input[data-param]';
const DIST_INPUTS = 'fieldset.disturbance input[data-param]';
const OBSERVER_INPUTS = 'fieldset.observer input[data-param]';
// The compare view: the paper's law and the compensated law, in this order.
const COMPARED = ['backstepping', 'compensated'];
// Frame fields shown only for a run of the compensated law.
const OBSERVER_READOUTS = ['tau_dis_u_hat', 'tau_dis_v_hat', 'tau_dis_r_hat'];

const $ = (id) => document.getElementById(id);

function setState(state) {
  document.body.dataset.state = state;
}

function showMessage(kind, text) {
  const box = $('message');
  box.dataset.kind = kind;
  $('message-text').textContent = text;
  box.hidden = false;
}

function clearMessage(...kinds) {
  const box = $('message');
  if (kinds.length === 0 || kinds.includes(box.dataset.kind)) {
    box.hidden = true;
    box.dataset.kind = '';
    $('message-text').textContent = '';
  }
}

/** Readout text: the value itself, 6 significant digits, parseable. */
export function formatValue(name, v) {
  if (!Number.isFinite(v)) return String(v);
  if (name === 't') return v.toFixed(2);
  if (v === 0) return '0';
  return String(Number(v.toPrecision(6)));
}

async function loadWasm() {
  if (typeof WebAssembly !== 'object') {
    throw new Error('this browser has no WebAssembly support');
  }
  const wasm = await import('../pkg/auv_web.js');
  await wasm.default();
  return wasm;
}

/** One run: its Sim, its recorded frames and whether it stopped. */
class Run {
  constructor(wasm, fields, config) {
    this.sim = new wasm.Sim(config);
    this.law = this.sim.controller;
    this.history = new History(fields);
    this.current = this.sim.current();
    // Set when the run stopped on an error during this Play; a stopped run
    // is not stepped again until Play, a reset or a change of parameters.
    this.halted = false;
    this.stopText = '';
  }

  /** Whether the loop should step it. */
  get active() {
    return !this.halted && !this.sim.finished;
  }

  pull() {
    const frames = this.sim.takeFrames();
    if (frames.length > 0) this.history.append(frames);
    this.current = this.sim.current();
  }
}

class App {
  constructor(wasm) {
    this.wasm = wasm;
    this.fields = wasm.frameFields();
    this.index = Object.fromEntries(this.fields.map((name, i) => [name, i]));
    this.view = new TrackView($('track'));
    this.view.onchange = () => this.requestDraw();
    this.plots = [
      new TimePlot($('plot-pos'), [
        { field: 'x_e', label: 'x_e', color: '#1f6fd1' },
        { field: 'y_e', label: 'y_e', color: '#e8590c' },
      ]),
      new TimePlot($('plot-psi'), [{ field: 'psi_e', label: 'ψ_e', color: '#2b8a3e' }]),
      new TimePlot($('plot-rpm'), [
        { field: 'n_p', label: 'n_p', color: '#c2255c' },
        { field: 'n_s', label: 'n_s', color: '#5f3dc4' },
      ]),
    ];
    this.runColors = [cssColor('--trail', '#e8590c'), cssColor('--trail-2', '#9c36b5')];
    this.readouts = [...document.querySelectorAll('[data-readout]')];
    this.runs = [];
    this.running = false;
    this.raf = 0;
    this.speed = $('speed').value;
    this.carry = 0; // simulated seconds owed to real time
    this.lastWall = 0;
    this.runStart = null; // wall clock when a run was started from t = 0

    this.fillMenu($('scenario'), wasm.scenarios(), 'scenario');
    this.fillMenu($('controller'), wasm.controllers(), 'controller');
    this.fillInputs(GAIN_INPUTS, wasm.defaultGains());
    this.fillInputs(OBSERVER_INPUTS, wasm.defaultObserver());
    const d = wasm.paperDisturbance();
    document.querySelectorAll(DIST_INPUTS).forEach((el, i) => { el.value = d[i]; });
    document.body.dataset.view = $('view').value;
    this.makeRuns({ scenario: $('scenario').value, gains: this.readInputs(GAIN_INPUTS), observer: this.readInputs(OBSERVER_INPUTS) });
    // A browser may restore the form on reload or Back: run what it shows.
    this.applyDisturbance();
    this.guard((sim) => sim.setSaturation($('saturate').checked));
    this.wire();
    this.newRun();
    watchResize([this.view.canvas, ...this.plots.map((p) => p.canvas)], () => this.resize());
    clearMessage('wasm'); // the load-timeout notice, if the module was slow
    setState('ready');
    this.status('Ready.');
  }

  /** The first run's Sim: the single run's, or the paper's law when comparing. */
  get sim() {
    return this.runs[0].sim;
  }

  /** Latest time of the runs, s. */
  get time() {
    return Math.max(...this.runs.map((r) => r.sim.time));
  }

  // ---- controls -----------------------------------------------------------

  wire() {
    $('play').addEventListener('click', () => (this.running ? this.pause() : this.play()));
    $('step').addEventListener('click', () => this.singleStep());
    $('reset').addEventListener('click', () => this.reset());
    $('speed').addEventListener('change', () => {
      this.speed = $('speed').value;
      this.carry = 0;
      this.runStart = null;
    });
    $('scenario').addEventListener('change', () => this.rebuild({ scenario: $('scenario').value }));
    $('controller').addEventListener('change', () => this.rebuild({}));
    $('view').addEventListener('change', () => {
      document.body.dataset.view = $('view').value;
      this.rebuild({});
    });
    document.querySelectorAll(GAIN_INPUTS).forEach((el) => el.addEventListener('change', () => this.applyGains()));
    document.querySelectorAll(OBSERVER_INPUTS).forEach((el) => el.addEventListener('change', () => this.applyObserver()));
    $('gains-default').addEventListener('click', () => { this.fillInputs(GAIN_INPUTS, this.wasm.defaultGains()); this.applyGains(); });
    $('gains-printed').addEventListener('click', () => { this.fillInputs(GAIN_INPUTS, this.wasm.printedGains()); this.applyGains(); });
    $('dist-on').addEventListener('change', () => this.applyDisturbance());
    document.querySelectorAll(DIST_INPUTS).forEach((el) => el.addEventListener('change', () => this.applyDisturbance()));
    $('saturate').addEventListener('change', () => this.guard((sim) => sim.setSaturation($('saturate').checked)));
    $('download').addEventListener('click', () => this.download());
    $('fit').addEventListener('click', () => { this.view.fit(); this.requestDraw(); });
    $('message-close').addEventListener('click', () => clearMessage());
    for (const id of ['play', 'step', 'reset', 'download']) $(id).disabled = false;
  }

  /** A menu from the module's list of `{name, description}`, in order. */
  fillMenu(select, list, what) {
    this.descriptions ??= {};
    this.descriptions[what] = {};
    for (const { name, description } of list) {
      const option = document.createElement('option');
      option.value = name;
      option.textContent = name.replaceAll('_', ' ');
      option.title = description;
      select.append(option);
      this.descriptions[what][name] = description;
    }
    this.describe();
  }

  describe() {
    for (const what of Object.keys(this.descriptions)) {
      $(`${what}-description`).textContent = this.descriptions[what][$(what).value] ?? '';
    }
  }

  /** The laws to run: the chosen one, or the two compared. */
  laws() {
    if ($('view').value !== 'compare') return [$('controller').value];
    return COMPARED.filter((law) => law in this.descriptions.controller);
  }

  /**
   * New runs from `base` (a configuration object without the controller),
   * one per law of laws(); the old ones are freed.
   */
  makeRuns(base) {
    const runs = this.laws().map((law) => new Run(this.wasm, this.fields, { ...base, controller: law }));
    for (const r of this.runs) r.sim.free();
    this.runs = runs;
    const names = runs.map((r) => r.law.replaceAll('_', ' '));
    const compare = runs.length > 1;
    $('legend-run-0').textContent = compare ? names[0] : 'vehicle trail';
    $('legend-run-1').textContent = names[1] ?? '';
    $('plots-run-0').textContent = names[0];
    $('plots-run-1').textContent = names[1] ?? '';
    $('readout-run-0').textContent = compare ? names[0] : '';
    $('readout-run-1').textContent = names[1] ?? '';
    for (const row of document.querySelectorAll('.observer-row')) {
      row.hidden = !runs.some((r) => r.law === 'compensated');
    }
  }

  /** Inputs of `selector` from an object keyed by their public names. */
  fillInputs(selector, values) {
    for (const el of document.querySelectorAll(selector)) el.value = values[el.dataset.param];
  }

  readInputs(selector) {
    const g = {};
    for (const el of document.querySelectorAll(selector)) g[el.dataset.param] = el.valueAsNumber;
    return g;
  }

  /**
   * Runs a parameter change on every run's Sim; a refused value is
   * reported and marked (the runs share their parameters, so the first
   * refuses what any would). On success only the marks of `fields` (the
   * inputs the change read) are cleared, and the message once no field is
   * marked.
   */
  guard(change, fields = []) {
    try {
      for (const run of this.runs) change(run.sim);
    } catch (e) {
      this.invalid(e);
      return false;
    }
    for (const id of fields) $(id).removeAttribute('aria-invalid');
    if (!document.querySelector('[aria-invalid]')) clearMessage('input');
    // A run stopped at the margin may go on with the new values.
    const stopped = this.runs.filter((r) => r.stopText);
    if (!this.running && stopped.length > 0 && stopped.every((r) => !r.sim.errorKind)) {
      for (const r of stopped) { r.halted = false; r.stopText = ''; }
      clearMessage('margin', 'stopped');
      if (!this.runs.every((r) => r.sim.finished)) {
        setState('paused');
        this.status(`Paused at t = ${this.time.toFixed(2)} s.`);
      }
    }
    for (const r of this.runs) r.current = r.sim.current();
    this.refresh();
    return true;
  }

  /**
   * Reports a refusal of the module and marks the input of the refused
   * parameter, found by the error's `param` field (its public name).
   */
  invalid(e) {
    if (!e?.kind) throw e; // not a refusal of the model: a bug, reported by the page
    showMessage('input', `Invalid input: ${e.message}. The previous value stays in effect.`);
    if (e.kind !== 'param') return;
    const input = document.querySelector(`input[data-param="${CSS.escape(e.param)}"]`);
    input?.setAttribute('aria-invalid', 'true');
  }

  applyGains() {
    const ids = [...document.querySelectorAll(GAIN_INPUTS)].map((el) => el.id);
    const gains = this.readInputs(GAIN_INPUTS);
    this.guard((sim) => sim.setGains(gains), ids);
  }

  applyObserver() {
    const ids = [...document.querySelectorAll(OBSERVER_INPUTS)].map((el) => el.id);
    const observer = this.readInputs(OBSERVER_INPUTS);
    this.guard((sim) => sim.setObserver(observer), ids);
  }

  applyDisturbance() {
    const inputs = [...document.querySelectorAll(DIST_INPUTS)];
    const on = $('dist-on').checked;
    const d = on ? inputs.map((el) => el.valueAsNumber) : [0, 0, 0];
    this.guard((sim) => sim.setDisturbance(d[0], d[1], d[2]), on ? inputs.map((el) => el.id) : []);
  }

  /**
   * New runs (another scenario, controller or view) with the parameters in
   * effect, `changes` applied; from t = 0.
   */
  rebuild(changes) {
    this.pause();
    this.describe();
    try {
      this.makeRuns({ ...this.sim.config, ...changes });
    } catch (e) {
      this.invalid(e);
      return;
    }
    clearMessage('margin', 'stopped');
    this.newRun();
    setState('ready');
    this.status('Ready.');
  }

  // ---- running --------------------------------------------------------------

  newRun() {
    for (const r of this.runs) {
      r.history.clear();
      r.halted = false;
      r.stopText = '';
    }
    this.view.setPath(this.sim.referencePath(PATH_DT));
    for (const p of this.plots) p.duration = this.sim.duration;
    this.runStart = null;
    this.pull();
    this.refresh();
  }

  play() {
    if (this.runs.every((r) => r.sim.finished)) {
      this.status(`Finished at t = ${this.time.toFixed(2)} s; press Reset to run again.`);
      return;
    }
    // A stopped run tries again (and stops again unless a value changed).
    for (const r of this.runs) r.halted = false;
    this.running = true;
    this.carry = 0;
    this.lastWall = performance.now();
    this.runStart = this.runs.every((r) => r.sim.time === 0) ? this.lastWall : null;
    $('play').textContent = 'Pause';
    setState('running');
    this.status(`Running (${this.speedLabel()}).`);
    this.requestDraw();
  }

  pause() {
    if (!this.running) return;
    this.running = false;
    this.runStart = null;
    $('play').textContent = 'Play';
    setState('paused');
    this.status(`Paused at t = ${this.time.toFixed(2)} s.`);
  }

  reset() {
    this.pause();
    for (const r of this.runs) r.sim.reset();
    clearMessage('margin', 'stopped');
    this.newRun();
    setState('ready');
    this.status('Ready.');
  }

  singleStep() {
    this.pause();
    for (const r of this.runs) r.halted = false;
    this.stepRuns(this.sim.recordEvery);
    if (this.runs.some((r) => r.active)) {
      setState('paused');
      this.status(`Paused at t = ${this.time.toFixed(2)} s.`);
    } else {
      this.done();
    }
    this.refresh();
  }

  speedLabel() {
    return this.speed === 'max' ? 'as fast as possible' : this.speed === '1' ? 'real time' : `×${this.speed}`;
  }

  /**
   * Takes `n` internal steps in every active run and collects the frames;
   * a run that stops is reported and halted, the others go on.
   */
  stepRuns(n) {
    for (const run of this.runs) {
      if (!run.active) continue;
      try {
        run.sim.step(n);
      } catch (e) {
        run.pull();
        this.runStopped(run, e);
        continue;
      }
      run.pull();
    }
  }

  /** Steps the runs for this animation frame; true while any is active. */
  advance(now) {
    if (this.speed === 'max') {
      const t0 = performance.now();
      do {
        this.stepRuns(MAX_SPEED_CHUNK);
      } while (this.runs.some((r) => r.active) && performance.now() - t0 < MAX_SPEED_BUDGET_MS);
    } else {
      // Real time times the speed; a long pause between frames (a hidden
      // tab) counts as at most 0.1 s. The runs share the step size.
      const wall = Math.min(0.1, Math.max(0, (now - this.lastWall) / 1000));
      this.lastWall = now;
      this.carry += Number(this.speed) * wall;
      const h = this.sim.stepSize;
      const n = Math.floor(this.carry / h + 1e-9);
      if (n > 0) {
        this.carry -= n * h;
        this.stepRuns(n);
      }
    }
    return this.runs.some((r) => r.active);
  }

  pull() {
    for (const r of this.runs) r.pull();
  }

  /** Every run has finished or stopped. */
  done() {
    const wallMs = this.runStart === null ? null : performance.now() - this.runStart;
    this.running = false;
    this.runStart = null;
    $('play').textContent = 'Play';
    const stopped = this.runs.filter((r) => r.stopText);
    const notes = this.runs.length > 1
      ? stopped.map((r) => ` The ${r.law} run stopped at t = ${r.sim.time.toFixed(2)} s.`).join('')
      : '';
    if (this.runs.some((r) => r.sim.finished)) {
      setState('finished');
      if (wallMs !== null) document.body.dataset.runWallMs = wallMs.toFixed(1);
      const wall = wallMs === null ? '' : ` in ${(wallMs / 1000).toFixed(3)} s of wall time`;
      this.status(`Finished: ${this.sim.duration} s simulated${wall}.${notes}`);
    } else {
      setState('stopped');
      this.status(`Stopped at t = ${this.time.toFixed(2)} s.`);
    }
  }

  /** Reports the stop of one run; with several, the message names its law. */
  runStopped(run, e) {
    const kind = e?.kind;
    if (!kind) throw e; // not a refusal of the model: a bug, reported by the page
    run.halted = true;
    if (kind === 'margin') {
      // The error's fields: the K2 in use and the K2 at which D_r vanishes.
      const advice = Number.isFinite(e.k2Bound)
        ? `K2 = ${e.k2} is too large at this speed: D_r vanishes at K2 = ${e.k2Bound.toFixed(3)} ` +
          '(docs/paper-notes.md section 3). Set K2 well below that and press Play, or Reset.'
        : 'Change a value and press Play, or Reset.';
      run.stopText = `The controller stopped at its margin: ${e.message}. ${advice}`;
    } else {
      run.stopText = `The run stopped: ${e.message}. Change a value and press Play, or Reset.`;
    }
    const stopped = this.runs.filter((r) => r.stopText);
    const text = this.runs.length > 1
      ? stopped.map((r) => `${r.law}: ${r.stopText}`).join('\n')
      : run.stopText;
    showMessage(stopped.some((r) => r.sim.errorKind === 'margin') ? 'margin' : 'stopped', text);
  }

  tick(now) {
    this.raf = 0;
    if (this.running && !this.advance(now)) this.done();
    this.draw();
    if (this.running) this.requestDraw();
  }

  requestDraw() {
    if (!this.raf) this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  /** Shows a change at once when paused; the loop shows it when running. */
  refresh() {
    if (this.running) this.requestDraw();
    else this.draw();
  }

  /** A canvas changed size, or the screen its pixel ratio: redraw sharp. */
  resize() {
    let changed = this.view.resize();
    for (const p of this.plots) changed = p.resize() || changed;
    if (changed) this.refresh();
  }

  // ---- output -----------------------------------------------------------------

  /** What the canvases draw: each run, coloured by law when comparing. */
  traces() {
    const compare = this.runs.length > 1;
    return this.runs.map((r, i) => ({
      history: r.history,
      current: r.current,
      color: compare ? this.runColors[i] : undefined,
      law: compare ? r.law : undefined,
    }));
  }

  draw() {
    const traces = this.traces();
    this.view.draw(traces);
    for (const p of this.plots) p.draw(traces);
    for (const el of this.readouts) {
      const name = el.dataset.readout;
      const run = this.runs[Number(el.dataset.run ?? 0)];
      if (!run) continue;
      el.textContent = OBSERVER_READOUTS.includes(name) && run.law !== 'compensated'
        ? '—'
        : formatValue(name, run.current[this.index[name]]);
    }
    // For tests and tools: each run's law, state and time.
    document.body.dataset.runs = this.runs
      .map((r) => `${r.law}:${r.sim.finished ? 'finished' : r.stopText ? 'stopped' : 'open'}:${r.sim.time.toFixed(2)}`)
      .join(' ');
  }

  status(text) {
    $('status').textContent = text;
  }

  /**
   * The frames as CSV: one run as its frame fields; the compare view as
   * one file with a `law` column first and the rows of each law in turn.
   */
  download() {
    const compare = this.runs.length > 1;
    const csv = compare ? lawsCsv(this.runs) : this.runs[0].history.toCsv();
    const blob = new Blob([csv], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    const what = compare ? 'compare' : this.sim.controller;
    a.download = `auv-${$('scenario').value}-${what}-t${this.time.toFixed(1)}s.csv`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  }
}

function reportBug(err) {
  const text = err instanceof Error ? err.message : String(err);
  showMessage('bug', `Internal error: ${text}. Please reload the page.`);
  setState('failed');
}

window.addEventListener('error', (e) => reportBug(e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => reportBug(e.reason));

async function main() {
  let wasm;
  try {
    wasm = await loadWasm();
  } catch (e) {
    showMessage('wasm',
      `WebAssembly failed to load (${e.message}). The simulation runs only as WebAssembly: ` +
      'use a current browser and open the page through a web server (make serve), not as a file.');
    setState('failed');
    $('status').textContent = 'Not running.';
    return;
  }
  window.auvApp = new App(wasm);
}

main();
