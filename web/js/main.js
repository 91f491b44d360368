// The page: loads the wasm module, wires the controls to a Sim, runs the
// loop and draws. Every number shown comes from the Sim (the Rust core);
// this file only schedules, stores and draws.

import { History } from './history.js';
import { TrackView } from './view.js';
import { TimePlot } from './plot.js';

// "As fast as possible": step in chunks for this long per animation frame,
// then draw.
const MAX_SPEED_BUDGET_MS = 20;
const MAX_SPEED_CHUNK = 2000; // internal steps, 20 s of simulated time
// The reference path is sampled every this many seconds for drawing.
const PATH_DT = 0.2;
// Inputs of the model's parameters carry its public name as data-param.
const GAIN_INPUTS = 'fieldset.gains input[data-param]';
const DIST_INPUTS = 'fieldset.disturbance input[data-param]';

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

class App {
  constructor(wasm) {
    this.wasm = wasm;
    this.fields = wasm.frameFields();
    this.history = new History(this.fields);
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
    this.readouts = [...document.querySelectorAll('[data-readout]')];
    this.running = false;
    this.raf = 0;
    this.speed = $('speed').value;
    this.carry = 0; // simulated seconds owed to real time
    this.lastWall = 0;
    this.runStart = null; // wall clock when a run was started from t = 0

    this.fillScenarios(wasm.scenarios());
    this.fillGains(wasm.defaultGains());
    const d = wasm.paperDisturbance();
    document.querySelectorAll(DIST_INPUTS).forEach((el, i) => { el.value = d[i]; });
    this.sim = new wasm.Sim({ scenario: $('scenario').value, gains: this.readGains() });
    // A browser may restore the form on reload or Back: run what it shows.
    this.applyDisturbance();
    this.guard(() => this.sim.setSaturation($('saturate').checked));
    this.wire();
    this.newRun();
    clearMessage('wasm'); // the load-timeout notice, if the module was slow
    setState('ready');
    this.status('Ready.');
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
    $('scenario').addEventListener('change', () => this.setScenario($('scenario').value));
    document.querySelectorAll(GAIN_INPUTS).forEach((el) => el.addEventListener('change', () => this.applyGains()));
    $('gains-default').addEventListener('click', () => { this.fillGains(this.wasm.defaultGains()); this.applyGains(); });
    $('gains-printed').addEventListener('click', () => { this.fillGains(this.wasm.printedGains()); this.applyGains(); });
    $('dist-on').addEventListener('change', () => this.applyDisturbance());
    document.querySelectorAll(DIST_INPUTS).forEach((el) => el.addEventListener('change', () => this.applyDisturbance()));
    $('saturate').addEventListener('change', () => this.guard(() => this.sim.setSaturation($('saturate').checked)));
    $('download').addEventListener('click', () => this.download());
    $('fit').addEventListener('click', () => { this.view.fit(); this.requestDraw(); });
    $('message-close').addEventListener('click', () => clearMessage());
    for (const id of ['play', 'step', 'reset', 'download']) $(id).disabled = false;
  }

  /** The scenario menu: the module's list (the core's presets), in order. */
  fillScenarios(list) {
    const select = $('scenario');
    this.descriptions = {};
    for (const { name, description } of list) {
      const option = document.createElement('option');
      option.value = name;
      option.textContent = name.replaceAll('_', ' ');
      option.title = description;
      select.append(option);
      this.descriptions[name] = description;
    }
    this.describeScenario();
  }

  describeScenario() {
    $('scenario-description').textContent = this.descriptions[$('scenario').value] ?? '';
  }

  /** Gain inputs from an object keyed by the public names {C1, ..., K2}. */
  fillGains(g) {
    for (const el of document.querySelectorAll(GAIN_INPUTS)) el.value = g[el.dataset.param];
  }

  readGains() {
    const g = {};
    for (const el of document.querySelectorAll(GAIN_INPUTS)) g[el.dataset.param] = el.valueAsNumber;
    return g;
  }

  /**
   * Runs a parameter change; a refused value is reported and marked. On
   * success only the marks of `fields` (the inputs the change read) are
   * cleared, and the message once no field is marked.
   */
  guard(change, fields = []) {
    try {
      change();
    } catch (e) {
      this.invalid(e);
      return false;
    }
    for (const id of fields) $(id).removeAttribute('aria-invalid');
    if (!document.querySelector('[aria-invalid]')) clearMessage('input');
    // A run stopped at the margin may go on with the new values.
    if (document.body.dataset.state === 'stopped' && !this.sim.errorKind) {
      clearMessage('margin', 'stopped');
      setState('paused');
      this.status(`Paused at t = ${this.sim.time.toFixed(2)} s.`);
    }
    this.current = this.sim.current();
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
    this.guard(() => this.sim.setGains(this.readGains()), ids);
  }

  applyDisturbance() {
    const inputs = [...document.querySelectorAll(DIST_INPUTS)];
    const on = $('dist-on').checked;
    const d = on ? inputs.map((el) => el.valueAsNumber) : [0, 0, 0];
    this.guard(() => this.sim.setDisturbance(d[0], d[1], d[2]), on ? inputs.map((el) => el.id) : []);
  }

  setScenario(name) {
    this.pause();
    this.describeScenario();
    if (this.guard(() => this.sim.setScenario(name))) {
      clearMessage('margin', 'stopped');
      this.newRun();
      setState('ready');
      this.status('Ready.');
    }
  }

  // ---- running --------------------------------------------------------------

  newRun() {
    this.history.clear();
    this.view.setPath(this.sim.referencePath(PATH_DT));
    for (const p of this.plots) p.duration = this.sim.duration;
    this.runStart = null;
    this.pull();
    this.refresh();
  }

  play() {
    if (this.sim.finished) {
      this.status(`Finished at t = ${this.sim.time.toFixed(2)} s; press Reset to run again.`);
      return;
    }
    this.running = true;
    this.carry = 0;
    this.lastWall = performance.now();
    this.runStart = this.sim.time === 0 ? this.lastWall : null;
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
    this.status(`Paused at t = ${this.sim.time.toFixed(2)} s.`);
  }

  reset() {
    this.pause();
    this.sim.reset();
    clearMessage('margin', 'stopped');
    this.newRun();
    setState('ready');
    this.status('Ready.');
  }

  singleStep() {
    this.pause();
    this.stepSim(() => this.sim.step(this.sim.recordEvery));
    if (!this.sim.errorKind && document.body.dataset.state !== 'finished') {
      setState('paused');
      this.status(`Paused at t = ${this.sim.time.toFixed(2)} s.`);
    }
    this.refresh();
  }

  speedLabel() {
    return this.speed === 'max' ? 'as fast as possible' : this.speed === '1' ? 'real time' : `×${this.speed}`;
  }

  /** Calls `advance`, collects the frames and handles a stop or the end. */
  stepSim(advance) {
    try {
      advance();
    } catch (e) {
      this.pull();
      this.stopped(e);
      return;
    }
    this.pull();
    if (this.sim.finished) this.finished();
  }

  advance(now) {
    if (this.speed === 'max') {
      const t0 = performance.now();
      do {
        this.sim.step(MAX_SPEED_CHUNK);
      } while (!this.sim.finished && performance.now() - t0 < MAX_SPEED_BUDGET_MS);
      return;
    }
    // Real time times the speed; a long pause between frames (a hidden tab)
    // counts as at most 0.1 s.
    const wall = Math.min(0.1, Math.max(0, (now - this.lastWall) / 1000));
    this.lastWall = now;
    this.carry += Number(this.speed) * wall;
    const h = this.sim.stepSize;
    const n = Math.floor(this.carry / h + 1e-9);
    if (n > 0) {
      this.carry -= n * h;
      this.sim.step(n);
    }
  }

  pull() {
    const frames = this.sim.takeFrames();
    if (frames.length > 0) this.history.append(frames);
    this.current = this.sim.current();
  }

  finished() {
    const wallMs = this.runStart === null ? null : performance.now() - this.runStart;
    this.running = false;
    $('play').textContent = 'Play';
    setState('finished');
    if (wallMs !== null) document.body.dataset.runWallMs = wallMs.toFixed(1);
    const wall = wallMs === null ? '' : ` in ${(wallMs / 1000).toFixed(3)} s of wall time`;
    this.status(`Finished: ${this.sim.duration} s simulated${wall}.`);
  }

  stopped(e) {
    this.running = false;
    this.runStart = null;
    $('play').textContent = 'Play';
    const kind = e?.kind;
    if (kind === 'margin') {
      // The error's fields: the K2 in use and the K2 at which D_r vanishes.
      const advice = Number.isFinite(e.k2Bound)
        ? `K2 = ${e.k2} is too large at this speed: D_r vanishes at K2 = ${e.k2Bound.toFixed(3)} ` +
          '(docs/paper-notes.md section 3). Set K2 well below that and press Play, or Reset.'
        : 'Change a value and press Play, or Reset.';
      showMessage('margin', `The controller stopped at its margin: ${e.message}. ${advice}`);
    } else if (kind) {
      showMessage('stopped', `The run stopped: ${e.message}. Change a value and press Play, or Reset.`);
    } else {
      throw e; // not a refusal of the model: a bug, reported by the page
    }
    setState('stopped');
    this.status(`Stopped at t = ${this.sim.time.toFixed(2)} s.`);
  }

  tick(now) {
    this.raf = 0;
    if (this.running) this.stepSim(() => this.advance(now));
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

  // ---- output -----------------------------------------------------------------

  draw() {
    this.view.draw(this.history, this.current);
    for (const p of this.plots) p.draw(this.history);
    const index = this.history.index;
    for (const el of this.readouts) {
      const name = el.dataset.readout;
      el.textContent = formatValue(name, this.current[index[name]]);
    }
  }

  status(text) {
    $('status').textContent = text;
  }

  download() {
    const blob = new Blob([this.history.toCsv()], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `auv-${$('scenario').value}-t${this.sim.time.toFixed(1)}s.csv`;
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
