// The form: the menus filled from the wasm module's lists (scenarios and
// controllers, with their descriptions), the parameter inputs named by the
// model's public names (data-param), the run buttons and the speed. It
// reads and marks inputs and reports what the user did through handlers;
// it runs nothing itself.

import { DEG_PER_RAD, INPUTS } from './constants.js';

/** The scenario menu's entry of the user's own waypoint mission (after the core's presets). */
export const MISSION = 'waypoints';

const $ = (id) => document.getElementById(id);

/** How many of the module's units one unit shown is: an angle shown in degrees (data-display="deg") is taken in rad. */
const shownPerModule = (el) => (el.dataset.display === 'deg' ? DEG_PER_RAD : 1);

/** Inputs of `selector` set from an object keyed by their public names. */
function fillInputs(selector, values) {
  for (const el of document.querySelectorAll(selector)) {
    const v = values[el.dataset.param];
    const k = shownPerModule(el);
    // A converted angle to 12 digits, so that 90 deg shows as 90.
    el.value = k === 1 ? v : Number((v * k).toPrecision(12));
  }
}

/** Inputs of `selector` as an object keyed by their public names, in the module's units. */
function readInputs(selector) {
  const values = {};
  for (const el of document.querySelectorAll(selector)) {
    values[el.dataset.param] = el.valueAsNumber / shownPerModule(el);
  }
  return values;
}

/** The ids of the inputs of `selector`. */
function inputIds(selector) {
  return [...document.querySelectorAll(selector)].map((el) => el.id);
}

export class Controls {
  /** Fills the menus and the inputs from the module: its lists and defaults. */
  constructor(wasm) {
    this.wasm = wasm;
    this.descriptions = {};
    this.controllers = wasm.controllers();
    this.missionPresets = wasm.missionPresets();
    this.fillMenu('scenario', [
      ...wasm.scenarios(),
      { name: MISSION, description: 'Your own mission: click the track to add waypoints, drag them to move them.' },
    ]);
    for (const { name, description } of this.missionPresets) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `wp-preset-${name}`;
      b.textContent = `Start from ${name}`;
      b.title = description;
      $('wp-presets').append(b);
    }
    this.fillMenu('controller', this.controllers);
    fillInputs(INPUTS.gains, wasm.defaultGains());
    fillInputs(INPUTS.observer, wasm.defaultObserver());
    fillInputs(INPUTS.current, wasm.defaultCurrent());
    // The largest current speed is the module's (the core's MAX_CURRENT_SPEED).
    const maxSpeed = wasm.maxCurrentSpeed();
    $('current-speed').max = maxSpeed;
    $('current-max').textContent = maxSpeed;
    const d = wasm.paperDisturbance();
    document.querySelectorAll(INPUTS.disturbance).forEach((el, i) => {
      el.value = d[i];
    });
    document.body.dataset.view = this.view;
  }

  /** The menu `what` from the module's list of `{name, description}`, in order. */
  fillMenu(what, list) {
    this.descriptions[what] = {};
    for (const { name, description } of list) {
      const option = document.createElement('option');
      option.value = name;
      option.textContent = name.replaceAll('_', ' ');
      option.title = description;
      $(what).append(option);
      this.descriptions[what][name] = description;
    }
    this.describe();
  }

  /** Shows the description of each menu's choice. */
  describe() {
    for (const what of Object.keys(this.descriptions)) {
      $(`${what}-description`).textContent = this.descriptions[what][$(what).value] ?? '';
    }
  }

  /** The chosen scenario's name: a core preset, or MISSION. */
  get scenario() {
    return $('scenario').value;
  }

  /** Whether the user's own mission is chosen. */
  get missionMode() {
    return this.scenario === MISSION;
  }

  /** Chooses the scenario `name` in the menu (without calling a handler) and shows whether a mission is edited. */
  chooseScenario(name) {
    $('scenario').value = name;
    this.describe();
    document.body.dataset.mission = this.missionMode ? 'on' : 'off';
  }

  /** The mission inputs: cruise speed (m/s) and turn radius (m; null when empty, the module's default). */
  missionParams() {
    const r = $('wp-radius');
    return { cruiseSpeed: $('wp-speed').valueAsNumber, turnRadius: r.value === '' ? null : r.valueAsNumber };
  }

  /**
   * Shows the mission's speed and radius, the default radius `defaultRadius`
   * (m) as the radius input's placeholder, the number of waypoints and the
   * arrival time (s, or null when the mission is not accepted).
   */
  showMission(editor, defaultRadius, arrival) {
    $('wp-speed').value = editor.cruiseSpeed;
    $('wp-radius').value = editor.turnRadius ?? '';
    $('wp-radius').placeholder = Number.isFinite(defaultRadius) ? defaultRadius.toFixed(2) : '';
    $('wp-count').textContent = String(editor.points.length);
    $('wp-arrival').textContent = arrival === null ? '–' : arrival.toFixed(1);
  }

  /** The points, speed and radius of the core's mission `name`. */
  missionPreset(name) {
    return this.missionPresets.find((m) => m.name === name);
  }

  /** `single` or `compare`. */
  get view() {
    return $('view').value;
  }

  /** The chosen speed: a factor of real time, or `max`. */
  get speed() {
    return $('speed').value;
  }

  /** The chosen speed as its menu shows it ("real time", "×10", ...). */
  get speedLabel() {
    return $('speed').selectedOptions[0].textContent;
  }

  /** The laws to run: the chosen one, or in the compare view every law the module offers, in its order. */
  laws() {
    if (this.view !== 'compare') return [$('controller').value];
    return this.controllers.map((c) => c.name);
  }

  /** Whether the law `name` runs the disturbance observer (the module says which). */
  hasObserver(name) {
    return this.controllers.some((c) => c.name === name && c.observer);
  }

  gains() {
    return readInputs(INPUTS.gains);
  }

  observer() {
    return readInputs(INPUTS.observer);
  }

  /** The ocean current `{current_speed, current_direction}` (m/s, rad), as `setCurrent` takes it. */
  current() {
    return readInputs(INPUTS.current);
  }

  /** The disturbance `[X, Y, N]` (N, N, N m) in effect: the inputs' when on, else zero. */
  disturbance() {
    if (!$('dist-on').checked) return [0, 0, 0];
    return [...document.querySelectorAll(INPUTS.disturbance)].map((el) => el.valueAsNumber);
  }

  /** The ids of the inputs that the values of `what` (`gains`, `observer`, `disturbance`, `current`) were read from. */
  inputsOf(what) {
    if (what === 'disturbance' && !$('dist-on').checked) return [];
    return inputIds(INPUTS[what]);
  }

  get saturate() {
    return $('saturate').checked;
  }

  /** Marks the input of the parameter `param` (its public name) as refused. */
  markInvalid(param) {
    document.querySelector(`input[data-param="${CSS.escape(param)}"]`)?.setAttribute('aria-invalid', 'true');
  }

  /** Clears the refusal marks of the inputs `ids`; returns whether any input is still marked. */
  clearMarks(ids) {
    for (const id of ids) $(id).removeAttribute('aria-invalid');
    return document.querySelector('[aria-invalid]') !== null;
  }

  /** Enables or disables the buttons that run (Play, Step). */
  setRunnable(on) {
    for (const id of ['play', 'step']) $(id).disabled = !on;
  }

  /** The Play button's label: Pause while running. */
  showRunning(running) {
    $('play').textContent = running ? 'Pause' : 'Play';
  }

  /**
   * Calls the handler of each user action: `playPause`, `step`, `reset`,
   * `speed`, `scenario`, `controller`, `view`, `gains`, `observer`,
   * `disturbance`, `current`, `saturate`, `download`, `fit`, `dismiss`,
   * `missionParams`, `missionRemove`, `missionClear`, `missionPreset(name)`; then enables
   * the run buttons.
   */
  wire(on) {
    const listen = (id, event, handler) => $(id).addEventListener(event, handler);
    listen('play', 'click', on.playPause);
    listen('step', 'click', on.step);
    listen('reset', 'click', on.reset);
    listen('speed', 'change', on.speed);
    listen('scenario', 'change', () => {
      document.body.dataset.mission = this.missionMode ? 'on' : 'off';
      on.scenario();
    });
    listen('controller', 'change', on.controller);
    listen('view', 'change', () => {
      document.body.dataset.view = this.view;
      on.view();
    });
    for (const what of ['gains', 'observer', 'disturbance', 'current']) {
      for (const el of document.querySelectorAll(INPUTS[what])) el.addEventListener('change', on[what]);
    }
    listen('gains-default', 'click', () => {
      fillInputs(INPUTS.gains, this.wasm.defaultGains());
      on.gains();
    });
    listen('gains-printed', 'click', () => {
      fillInputs(INPUTS.gains, this.wasm.printedGains());
      on.gains();
    });
    for (const el of document.querySelectorAll(INPUTS.mission)) el.addEventListener('change', on.missionParams);
    listen('wp-remove', 'click', on.missionRemove);
    listen('wp-clear', 'click', on.missionClear);
    for (const { name } of this.missionPresets) listen(`wp-preset-${name}`, 'click', () => on.missionPreset(name));
    listen('dist-on', 'change', on.disturbance);
    listen('saturate', 'change', on.saturate);
    listen('download', 'click', on.download);
    listen('fit', 'click', on.fit);
    listen('message-close', 'click', on.dismiss);
    for (const id of ['play', 'step', 'reset', 'download']) $(id).disabled = false;
  }
}
