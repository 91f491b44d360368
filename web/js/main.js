// The page: loads the wasm module and joins its parts — the form
// (controls.js), the run loop (loop.js), the drawing (output.js) and what
// is said to the user (messages.js) — over one Sim (one run) or two (the
// compare view: the paper's law and the compensated law on the same
// scenario, advanced together). Every number shown comes from a Sim (the
// Rust core); the page only schedules, stores and draws.

import { MISSION_TAIL, PATH_DT } from './constants.js';
import { Controls, MISSION } from './controls.js';
import { Loop, Run } from './loop.js';
import {
  clearMessage,
  reportBug,
  reportLoadFailure,
  reportMissionRefusal,
  reportRefusal,
  reportStops,
  setState,
  status,
  stopText,
} from './messages.js';
import { MissionEditor } from './mission.js';
import { Output } from './output.js';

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
    this.output = new Output(this.fields);
    this.controls = new Controls(wasm);
    const c = this.controls;
    this.loop = new Loop(
      {
        draw: () => this.output.draw(this.loop.runs),
        stop: (run, e) => this.runStopped(run, e),
        done: (wallMs) => this.done(wallMs),
      },
      c.speed,
    );
    this.output.view.onchange = () => this.loop.requestDraw();
    // The user's mission: edited on the track, applied after each edit.
    this.editor = new MissionEditor();
    this.editor.onedit = () => this.applyMission();
    this.output.view.editor = this.editor;
    const preset = c.missionMode ? {} : { scenario: c.scenario };
    this.makeRuns({ ...preset, gains: c.gains(), observer: c.observer() });
    this.defaultDuration = this.sim.duration; // s, the module's, for the presets
    // A browser may restore the form on reload or Back: run what it shows.
    this.applyDisturbance();
    this.applyCurrent();
    this.guard((sim) => sim.setSaturation(c.saturate));
    c.wire({
      playPause: () => (this.loop.running ? this.pause() : this.play()),
      step: () => this.singleStep(),
      reset: () => this.reset(),
      speed: () => this.loop.setSpeed(c.speed),
      scenario: () => this.chooseScenario(),
      controller: () => this.rebuild({}),
      view: () => this.rebuild({}),
      gains: () => this.applyGains(),
      observer: () => this.applyObserver(),
      disturbance: () => this.applyDisturbance(),
      current: () => this.applyCurrent(),
      saturate: () => this.guard((sim) => sim.setSaturation(c.saturate)),
      download: () => this.output.download(this.loop.runs, c.scenario, this.loop.time),
      fit: () => {
        this.output.view.fit();
        this.loop.requestDraw();
      },
      dismiss: () => clearMessage(),
      missionParams: () => {
        const { cruiseSpeed, turnRadius } = c.missionParams();
        this.editor.cruiseSpeed = cruiseSpeed;
        this.editor.turnRadius = turnRadius;
        this.applyMission();
      },
      missionRemove: () => {
        if (!this.editor.removeSelected()) status('Select a waypoint on the track first: click it.');
      },
      missionClear: () => this.editor.clear(),
      missionPreset: (name) => {
        const m = c.missionPreset(name);
        this.editor.load(m.points, m.cruise_speed, null);
        this.view.fit();
        this.applyMission();
      },
    });
    this.newRun();
    // A link with a mission (#wp=...) opens it; so does a new one pasted in.
    window.addEventListener('hashchange', () => this.openHash());
    if (!this.openHash() && c.missionMode) this.enterMission();
    this.output.watchResize(() => {
      if (this.output.resize()) this.loop.refresh();
    });
    clearMessage('wasm'); // the load-timeout notice, if the module was slow
    this.ready();
  }

  /** The first run's Sim: the single run's, or the paper's law when comparing. */
  get sim() {
    return this.loop.sim;
  }

  /** The track view. */
  get view() {
    return this.output.view;
  }

  ready() {
    setState('ready');
    status('Ready.');
  }

  paused() {
    setState('paused');
    status(`Paused at t = ${this.loop.time.toFixed(2)} s.`);
  }

  /**
   * New runs from `base` (a configuration object without the controller),
   * one per law the controls ask for; the old ones are freed.
   */
  makeRuns(base) {
    const c = this.controls;
    const runs = c
      .laws()
      .map((law) => new Run(this.wasm, this.fields, { ...base, controller: law }, c.hasObserver(law)));
    this.loop.setRuns(runs);
    this.output.label(runs);
  }

  /**
   * Runs a parameter change on every run's Sim; a refused value is
   * reported and marked (the runs share their parameters, so the first
   * refuses what any would). On success only the marks of `ids` (the
   * inputs the change read) are cleared, and the message once no input is
   * marked.
   */
  guard(change, ids = []) {
    const runs = this.loop.runs;
    try {
      for (const run of runs) change(run.sim);
    } catch (e) {
      this.invalid(e);
      return false;
    }
    if (!this.controls.clearMarks(ids)) clearMessage('input');
    // A run stopped at the margin may go on with the new values.
    const stopped = runs.filter((r) => r.stopText);
    if (!this.loop.running && stopped.length > 0 && stopped.every((r) => !r.sim.errorKind)) {
      for (const r of stopped) {
        r.halted = false;
        r.stopText = '';
      }
      clearMessage('margin', 'stopped');
      if (!this.loop.allFinished) this.paused();
    }
    for (const r of runs) r.current = r.sim.current();
    this.loop.refresh();
    return true;
  }

  /**
   * Reports a refusal of the module and marks the input of the refused
   * parameter, found by the error's `param` field (its public name).
   */
  invalid(e) {
    if (!e?.kind) throw e; // not a refusal of the model: a bug, reported by the page
    reportRefusal(e);
    if (e.kind === 'param') this.controls.markInvalid(e.param);
  }

  applyGains() {
    const gains = this.controls.gains();
    this.guard((sim) => sim.setGains(gains), this.controls.inputsOf('gains'));
  }

  applyObserver() {
    const observer = this.controls.observer();
    this.guard((sim) => sim.setObserver(observer), this.controls.inputsOf('observer'));
  }

  applyDisturbance() {
    const d = this.controls.disturbance();
    this.guard((sim) => sim.setDisturbance(d[0], d[1], d[2]), this.controls.inputsOf('disturbance'));
  }

  /** The ocean current, from now on; the run goes on from its state. */
  applyCurrent() {
    const current = this.controls.current();
    this.guard((sim) => sim.setCurrent(current), this.controls.inputsOf('current'));
  }

  /**
   * New runs (another scenario, controller or view) with the parameters in
   * effect, `changes` applied; from t = 0.
   */
  rebuild(changes) {
    this.pause();
    this.controls.describe();
    try {
      this.makeRuns({ ...this.sim.config, ...changes });
    } catch (e) {
      this.invalid(e);
      return;
    }
    clearMessage('margin', 'stopped');
    this.newRun();
    this.ready();
  }

  /** The scenario menu's choice: the user's mission, or a preset (which ends a mission). */
  chooseScenario() {
    const c = this.controls;
    if (c.missionMode) {
      this.enterMission();
      return;
    }
    this.editor.active = false;
    this.editor.invalid = -1;
    c.clearMarks(c.inputsOf('mission'));
    clearMessage('input');
    history.replaceState(null, '', location.pathname + location.search);
    this.controls.setRunnable(true);
    this.rebuild({ scenario: c.scenario, waypoints: null, duration: this.defaultDuration });
  }

  /** Opens the mission of the URL's fragment, if it has one; returns whether it did. */
  openHash() {
    if (!this.editor.fromHash(location.hash)) return false;
    this.controls.chooseScenario(MISSION);
    this.view.fit();
    this.enterMission();
    return true;
  }

  /** The mission editor takes the track; the run follows the mission once the module accepts it. */
  enterMission() {
    this.editor.active = true;
    this.missionAccepted = false;
    this.applyMission();
  }

  /**
   * After an edit: the mission goes into the URL, and to the module. An
   * accepted one makes new runs (from t = 0, until MISSION_TAIL s after
   * the last waypoint) and draws its path; a refused one is reported, its
   * waypoint (the error's `index`) or input (`param`) marked, and the runs
   * keep the last accepted mission.
   */
  applyMission() {
    const { controls: c, editor, wasm } = this;
    this.pause();
    history.replaceState(null, '', `#${editor.toHash()}`);
    c.clearMarks(c.inputsOf('mission'));
    let defaultRadius = Number.NaN;
    try {
      defaultRadius = wasm.defaultTurnRadius(editor.cruiseSpeed);
    } catch {
      // A speed out of range: refused by name below.
    }
    const refused = (e) => {
      if (!e?.kind) throw e; // not a refusal of the model: a bug, reported by the page
      editor.invalid = e.index ?? -1;
      if (e.param !== 'waypoints') c.markInvalid(e.param);
      reportMissionRefusal(e);
      c.showMission(editor, defaultRadius, null);
      c.setRunnable(this.missionAccepted);
      this.loop.requestDraw();
    };
    if (editor.points.length < 2) {
      // Nothing to run or draw until there are two.
      editor.invalid = -1;
      this.missionAccepted = false;
      clearMessage('input');
      c.showMission(editor, defaultRadius, null);
      c.setRunnable(false);
      this.output.newRun(new Float64Array(0), this.sim.duration);
      status('Click the track to add waypoints: a mission has at least 2.');
      this.loop.requestDraw();
      return;
    }
    const mission = editor.mission();
    let plan;
    try {
      plan = wasm.plannedPath(mission, PATH_DT);
    } catch (e) {
      refused(e);
      return;
    }
    editor.invalid = -1;
    const duration = Math.ceil(plan.arrivalTime) + MISSION_TAIL;
    try {
      this.makeRuns({ ...this.sim.config, waypoints: mission, duration });
    } catch (e) {
      refused(e);
      return;
    }
    this.missionAccepted = true;
    c.setRunnable(true);
    clearMessage('input', 'margin', 'stopped');
    c.showMission(editor, plan.turnRadius, plan.arrivalTime);
    this.newRun();
    setState('ready');
    status(
      `Mission of ${editor.points.length} waypoints, the last passed at t = ${plan.arrivalTime.toFixed(1)} s. Ready.`,
    );
  }

  newRun() {
    this.output.newRun(this.sim.referencePath(PATH_DT), this.sim.duration);
    this.loop.restart();
    this.loop.refresh();
  }

  play() {
    if (this.loop.allFinished) {
      status(`Finished at t = ${this.loop.time.toFixed(2)} s; press Reset to run again.`);
      return;
    }
    this.loop.start();
    this.controls.showRunning(true);
    setState('running');
    status(`Running (${this.controls.speedLabel}).`);
  }

  pause() {
    if (!this.loop.stop()) return;
    this.controls.showRunning(false);
    this.paused();
  }

  reset() {
    this.pause();
    for (const r of this.loop.runs) r.sim.reset();
    clearMessage('margin', 'stopped');
    this.newRun();
    this.ready();
  }

  singleStep() {
    this.pause();
    for (const r of this.loop.runs) r.halted = false;
    this.loop.stepRuns(this.sim.recordEvery);
    if (this.loop.anyActive) this.paused();
    else this.loop.finish();
    this.loop.refresh();
  }

  /** Every run has finished or stopped; `wallMs` is the wall time of a whole run played from t = 0, or null. */
  done(wallMs) {
    this.controls.showRunning(false);
    const runs = this.loop.runs;
    const notes =
      runs.length > 1
        ? runs
            .filter((r) => r.stopText)
            .map((r) => ` The ${r.law} run stopped at t = ${r.sim.time.toFixed(2)} s.`)
            .join('')
        : '';
    if (runs.some((r) => r.sim.finished)) {
      setState('finished');
      if (wallMs !== null) document.body.dataset.runWallMs = wallMs.toFixed(1);
      const wall = wallMs === null ? '' : ` in ${(wallMs / 1000).toFixed(3)} s of wall time`;
      status(`Finished: ${this.sim.duration} s simulated${wall}.${notes}`);
    } else {
      setState('stopped');
      status(`Stopped at t = ${this.loop.time.toFixed(2)} s.`);
    }
  }

  /** Reports the stop of one run; with several, the message names its law. */
  runStopped(run, e) {
    if (!e?.kind) throw e; // not a refusal of the model: a bug, reported by the page
    run.halted = true;
    run.stopText = stopText(e);
    reportStops(this.loop.runs);
  }
}

window.addEventListener('error', (e) => reportBug(e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => reportBug(e.reason));

async function main() {
  let wasm;
  try {
    wasm = await loadWasm();
  } catch (e) {
    reportLoadFailure(e);
    return;
  }
  window.auvApp = new App(wasm);
}

main();
