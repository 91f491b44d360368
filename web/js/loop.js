// The run loop: one Sim per run (one, or one per law in the compare view),
// stepped together on animation frames at the chosen speed (a factor of
// real time, or as fast as possible within a budget per frame), their
// frames collected, and a draw requested after each advance. What is
// stepped, when, and when it is over; what is said about it is the
// caller's.

import { MAX_FRAME_WALL, MAX_SPEED_BUDGET_MS, MAX_SPEED_CHUNK } from './constants.js';
import { History } from './history.js';

/** One run: its Sim, its recorded frames and whether it stopped. */
export class Run {
  /**
   * @param {object} wasm the module
   * @param {string[]} fields the frame fields, in order
   * @param {object} config the Sim's configuration object
   * @param {boolean} observer whether its law runs the disturbance observer
   */
  constructor(wasm, fields, config, observer) {
    this.sim = new wasm.Sim(config);
    this.law = this.sim.controller;
    this.observer = observer;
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

  /** Collects the frames recorded since the last call and the current one. */
  pull() {
    const frames = this.sim.takeFrames();
    if (frames.length > 0) this.history.append(frames);
    this.current = this.sim.current();
  }

  /** Ready to run again: no frames, no stop. */
  clear() {
    this.history.clear();
    this.halted = false;
    this.stopText = '';
  }
}

export class Loop {
  /**
   * @param {object} on `draw()`, called on each animation frame;
   *   `stop(run, e)`, when a run stops on the error `e` (the run is halted);
   *   `done(wallMs)`, when no run is left active while running, with the
   *   wall time of a run played from t = 0 to its end (ms) or null
   * @param {string} speed a factor of real time, or `max`
   */
  constructor(on, speed) {
    this.on = on;
    this.runs = [];
    this.running = false;
    this.raf = 0;
    this.speed = speed;
    this.carry = 0; // simulated seconds owed to real time
    this.lastWall = 0;
    this.runStart = null; // wall clock when a run was started from t = 0
  }

  /** The first run's Sim: the single run's, or the paper's law when comparing. */
  get sim() {
    return this.runs[0].sim;
  }

  /** Latest time of the runs, s. */
  get time() {
    return Math.max(...this.runs.map((r) => r.sim.time));
  }

  get allFinished() {
    return this.runs.every((r) => r.sim.finished);
  }

  get anyActive() {
    return this.runs.some((r) => r.active);
  }

  /** Replaces the runs; the old ones' Sims are freed. */
  setRuns(runs) {
    for (const r of this.runs) r.sim.free();
    this.runs = runs;
  }

  /** Back to the first frame: histories and stops cleared, frames collected. */
  restart() {
    for (const r of this.runs) r.clear();
    this.runStart = null;
    for (const r of this.runs) r.pull();
  }

  setSpeed(speed) {
    this.speed = speed;
    this.carry = 0;
    this.runStart = null;
  }

  /** Starts stepping on animation frames; a stopped run tries again. */
  start() {
    for (const r of this.runs) r.halted = false;
    this.running = true;
    this.carry = 0;
    this.lastWall = performance.now();
    this.runStart = this.runs.every((r) => r.sim.time === 0) ? this.lastWall : null;
    this.requestDraw();
  }

  /** Stops stepping; returns whether it was running. */
  stop() {
    if (!this.running) return false;
    this.running = false;
    this.runStart = null;
    return true;
  }

  /**
   * Takes `n` internal steps in every active run and collects the frames;
   * a run that stops is halted and reported, the others go on.
   */
  stepRuns(n) {
    for (const run of this.runs) {
      if (!run.active) continue;
      try {
        run.sim.step(n);
      } catch (e) {
        run.pull();
        this.on.stop(run, e);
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
      } while (this.anyActive && performance.now() - t0 < MAX_SPEED_BUDGET_MS);
    } else {
      // Real time times the speed; a long pause between frames counts as
      // at most MAX_FRAME_WALL. The runs share the step size.
      const wall = Math.min(MAX_FRAME_WALL, Math.max(0, (now - this.lastWall) / 1000));
      this.lastWall = now;
      this.carry += Number(this.speed) * wall;
      const h = this.sim.stepSize;
      const n = Math.floor(this.carry / h + 1e-9);
      if (n > 0) {
        this.carry -= n * h;
        this.stepRuns(n);
      }
    }
    return this.anyActive;
  }

  /** Ends a Play: no run is left active. */
  finish() {
    const wallMs = this.runStart === null ? null : performance.now() - this.runStart;
    this.running = false;
    this.runStart = null;
    this.on.done(wallMs);
  }

  tick(now) {
    this.raf = 0;
    if (this.running && !this.advance(now)) this.finish();
    this.on.draw();
    if (this.running) this.requestDraw();
  }

  requestDraw() {
    if (!this.raf) this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  /** Shows a change at once when paused; the loop shows it when running. */
  refresh() {
    if (this.running) this.requestDraw();
    else this.on.draw();
  }
}
