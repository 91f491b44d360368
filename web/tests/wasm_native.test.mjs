// The wasm module (dist/web/pkg, run in node) against the native build of
// the same Runner: fixed scenarios must give the same frames and state.
//
// Tolerance: |wasm - native| <= 1e-12 * max(1, |native|) for every value.
// Both builds do IEEE-754 double arithmetic in the same order, without
// fused multiply-add, take every elementary function from libm and the
// square root from the processor's or wasm's instruction (correctly
// rounded, so the same bits), so they are expected to agree bit for bit;
// the tests of the compensated law and of the current assert that. The
// tolerance of the others is a bound to report against, not room that is
// needed.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { gzipSync } from 'node:zlib';

import { DIST, loadWasm, nativeRun } from './helpers.mjs';

const TOL = 1e-12;
const wasm = await loadWasm();
const FIELDS = wasm.frameFields();

function runWasm(config) {
  const sim = new wasm.Sim(config);
  const chunks = [];
  let error = null;
  while (!sim.finished) {
    try {
      sim.step(10_000);
    } catch (e) {
      // The fields the module sets on the Error (own enumerable properties),
      // and its message; the run remembers the kind.
      error = { ...e, message: e.message, errorKind: sim.errorKind };
      break;
    } finally {
      chunks.push(sim.takeFrames());
    }
  }
  const frames = [];
  for (const flat of chunks) {
    for (let i = 0; i < flat.length; i += FIELDS.length) frames.push(Array.from(flat.subarray(i, i + FIELDS.length)));
  }
  const result = { t: sim.time, state: Array.from(sim.state()), frames, error };
  sim.free();
  return result;
}

/** Largest scaled difference between two arrays; NaN/null pairs count as equal. */
function compare(wasmValues, nativeValues, what) {
  assert.equal(wasmValues.length, nativeValues.length, `${what}: length`);
  let worst = 0;
  let identical = 0;
  wasmValues.forEach((w, i) => {
    const n = nativeValues[i];
    if (n === null) {
      assert.ok(Number.isNaN(w), `${what}[${i}]: native is not finite, wasm ${w}`);
      identical++;
      return;
    }
    const d = Math.abs(w - n) / Math.max(1, Math.abs(n));
    assert.ok(d <= TOL, `${what}[${i}]: wasm ${w} native ${n} (scaled difference ${d})`);
    if (w === n) identical++;
    worst = Math.max(worst, d);
  });
  return { worst, identical, count: wasmValues.length };
}

function check(config) {
  const native = nativeRun(config, { frames: true });
  const got = runWasm(config);
  assert.equal(got.t, native.t, 'final time');
  const s = compare(got.state, native.state, 'state');
  const f = compare(got.frames.flat(), native.frames.flat(), 'frames');
  console.log(
    `${JSON.stringify(config)}: t = ${got.t} s, ${got.frames.length} frames; ` +
      `largest scaled difference ${Math.max(s.worst, f.worst)}; ` +
      `${s.identical + f.identical} of ${s.count + f.count} values bit-identical`,
  );
  return { native, got, identical: s.identical + f.identical, count: s.count + f.count };
}

/** The error `f` throws; fails the test if it throws nothing. */
const thrown = (f) => {
  try {
    f();
  } catch (e) {
    return e;
  }
  assert.fail('did not throw');
};

/** The fields a refusal carries besides its message. */
const fields = (e) => ({ ...e });

test('circle, 100 s at the default 0.01 s step: wasm and native agree', () => {
  const { native, got } = check({ duration: 100 });
  assert.equal(got.frames.length, 1001);
  assert.equal(got.error, null);
  // On the circle by then: radius 25 m about (25, -25), position error small.
  const [x, y] = native.state;
  assert.ok(Math.abs(Math.hypot(x - 25, y + 25) - 25) < 0.05, `radius ${Math.hypot(x - 25, y + 25)}`);
  assert.ok(native.current.pos_error < 1e-4, `pos_error ${native.current.pos_error}`);
});

test('sinusoid with the paper disturbance and saturation: wasm and native agree', () => {
  const config = { scenario: 'sinusoid', disturbance: [5, 5, 2], saturate: true, duration: 100 };
  const { got } = check(config);
  // The turn at s = 50 s needs more than the rating: the clipping branch ran.
  const sat = FIELDS.indexOf('saturated');
  const clipped = got.frames.filter((f) => f[sat] === 1).length;
  assert.ok(clipped > 0 && clipped < 100, `saturated frames: ${clipped}`);
});

test('the compensated law with the paper disturbance and saturation: wasm and native agree bit for bit', () => {
  const config = {
    controller: 'compensated',
    scenario: 'sinusoid',
    disturbance: [5, 5, 2],
    saturate: true,
    duration: 100,
  };
  const { native, got, identical, count } = check(config);
  assert.equal(got.error, null);
  assert.equal(identical, count, 'every value bit-identical');
  // The observer is part of the state, with its integral part b and its
  // estimate of the current: the core's 15 states. On the sinusoid the
  // heading hardly turns, so in 100 s the estimate has not told the body
  // force from a current (of 6 cm/s, say) that would push the same way; the
  // sum is what the law cancels, and the vehicle is on the path.
  assert.equal(got.state.length, 15);
  assert.ok(native.current.pos_error < 0.01, JSON.stringify(native.current));
  const sat = FIELDS.indexOf('saturated');
  assert.ok(
    got.frames.some((f) => f[sat] === 1),
    'the clipping branch ran',
  );
  // The same run through the paper's law keeps a large error.
  const paper = nativeRun({ ...config, controller: 'backstepping' });
  assert.ok(
    paper.current.pos_error > 10 * native.current.pos_error,
    `${paper.current.pos_error} vs ${native.current.pos_error}`,
  );
});

test('the compensated law with a tuned observer on the circle: bit for bit to t = 500 s', () => {
  const config = { controller: 'compensated', disturbance: [5, 5, 2], observer: { L_obs: 1, dis_max_force: 10 } };
  const { native, identical, count } = check(config);
  assert.equal(identical, count, 'every value bit-identical');
  assert.equal(native.t, 500);
  assert.ok(native.current.pos_error < 0.01, `pos_error ${native.current.pos_error}`);
});

test('under a current, both laws on the circle: bit for bit, and the compensated law finds the current', () => {
  // 0.2 m/s towards +y with the paper disturbance beside it, 500 s: the
  // heading turns once every 157 s, which is what lets the compensated law
  // tell the earth-fixed current from the body force (at 200 s its estimate
  // is still 0.05 m/s off in x, at 500 s within 1 mm/s).
  const current = { current_speed: 0.2, current_direction: Math.PI / 2 };
  for (const controller of ['backstepping', 'compensated']) {
    const { native, got, identical, count } = check({ controller, current, disturbance: [5, 5, 2], duration: 500 });
    assert.equal(got.error, null);
    assert.equal(identical, count, `${controller}: every value bit-identical`);
    // The vehicle crabs into the current on either law.
    const crab = FIELDS.indexOf('crab_angle');
    assert.ok(got.frames.at(-1)[crab] > 0.1, `${controller}: crab angle ${got.frames.at(-1)[crab]} rad`);
    if (controller === 'compensated') {
      const [cx, cy] = [native.current.current_x_hat, native.current.current_y_hat];
      assert.ok(Math.abs(cx) < 0.01 && Math.abs(cy - 0.2) < 0.01, `estimated current (${cx}, ${cy})`);
      // The estimate is the last two states.
      assert.deepEqual(got.state.slice(13), [cx, cy]);
    }
  }
});

test('a current set during a run: wasm and native agree bit for bit with a run that had it from the start', () => {
  // setCurrent keeps the state: a run in still water whose current is set
  // at t = 0 is the run configured with it, and after 30 s the same state
  // through wasm as natively.
  const current = { current_speed: 0.5, current_direction: 2.5 };
  const config = { scenario: 'sinusoid', controller: 'compensated', saturate: true, duration: 100 };
  const native = nativeRun({ ...config, current }, { frames: true });
  const sim = new wasm.Sim(config);
  sim.setCurrent(current);
  assert.deepEqual(sim.config.current, current);
  assert.equal(sim.currentSpeed, 0.5);
  assert.equal(sim.currentDirection, 2.5);
  while (!sim.finished) sim.step(10_000);
  const s = compare(Array.from(sim.state()), native.state, 'state');
  assert.equal(s.identical, s.count, 'every state bit-identical');
  // A change part way keeps the time and the state, and moves u_r by the
  // current in the body frame (K1): still water again, u_r = u.
  const u = FIELDS.indexOf('u');
  const uR = FIELDS.indexOf('u_r');
  sim.reset();
  sim.step(3000);
  const before = Array.from(sim.state());
  assert.notEqual(sim.current()[uR], sim.current()[u]);
  sim.setCurrent(wasm.defaultCurrent());
  assert.deepEqual(Array.from(sim.state()), before);
  assert.ok(Math.abs(sim.time - 30) < 1e-12);
  assert.equal(sim.current()[uR], sim.current()[u]);
  sim.free();
});

/**
 * The error fields of a wasm stop are the native ones: the same keys, the
 * same texts, numbers within the tolerance of the frames (null: NaN).
 */
function assertSameFields(got, native) {
  const { errorKind, ...fields } = got;
  assert.equal(errorKind, native.kind);
  assert.deepEqual(Object.keys(fields).sort(), Object.keys(native).sort());
  for (const [k, v] of Object.entries(native)) {
    if (typeof v === 'number' || v === null) compare([fields[k]], [v], `error.${k}`);
    else assert.equal(fields[k], v, k);
  }
}

test('printed gains: both stop at the same step with the same message and fields', () => {
  const { native, got } = check({ gains: wasm.printedGains() });
  assert.equal(got.error.kind, 'margin');
  assert.equal(got.error.message, native.error.message);
  assertSameFields(got.error, native.error);
  // docs/paper-notes.md section 3: the printed K2 = 2 stops at t = 34.0 s.
  assert.ok(Math.abs(got.t - 34.03) < 1e-9, `t = ${got.t}`);
  assert.equal(got.error.t, native.error.t);
  // The fields the page advises from: the K2 in use, and the bound on K2
  // at which D_r = 1 - K2 / bound vanishes (here D_r just below 0.1).
  assert.equal(got.error.k2, 2);
  assert.ok(Number.isFinite(got.error.k2Bound) && got.error.k2Bound > 2, `k2Bound ${got.error.k2Bound}`);
  assert.ok(Math.abs(1 - got.error.k2 / got.error.k2Bound - got.error.value) < 1e-9);
  assert.ok(got.error.value < got.error.threshold && got.error.threshold === 0.1);
  // The text shows the same bound, to 4 decimals.
  assert.ok(got.error.message.includes(`= ${got.error.k2Bound.toFixed(4)}, a bound`), got.error.message);
});

test('the compensated law at the printed K2 with the disturbance: both stop at the same step with the same fields', () => {
  const { native, got, identical, count } = check({
    controller: 'compensated',
    gains: { K2: 2 },
    disturbance: [5, 5, 2],
  });
  assert.equal(identical, count, 'every value bit-identical');
  assert.equal(got.error.kind, 'margin');
  assertSameFields(got.error, native.error);
  assert.ok(got.t > 30 && got.t < 50, `t = ${got.t}`);
});

test('the controllers are the core closed-loop modes, each accepted by name', () => {
  const list = wasm.controllers();
  assert.deepEqual(
    list.map((c) => c.name),
    ['backstepping', 'compensated'],
  );
  const sim = new wasm.Sim();
  assert.equal(sim.controller, 'backstepping');
  for (const { name, description } of list) {
    assert.ok(typeof description === 'string' && description.length > 10, `${name}: ${description}`);
    const s = new wasm.Sim({ controller: name });
    assert.equal(s.config.controller, name);
    s.free();
    sim.step(5);
    sim.setController(name);
    assert.equal(sim.controller, name);
    assert.equal(sim.time, 0); // a change of law starts again
  }
  assert.deepEqual(sim.config.observer, wasm.defaultObserver());
  assert.deepEqual(Object.keys(wasm.defaultObserver()).sort(), [
    'K_cur',
    'K_int',
    'L_obs',
    'dis_max_force',
    'dis_max_moment',
  ]);
  sim.free();
});

test('the scenarios are the core presets, each accepted by name', () => {
  const list = wasm.scenarios();
  // The paper's five first; the core may add its missions after them.
  assert.deepEqual(
    list.slice(0, 5).map((s) => s.name),
    ['circle', 'sinusoid', 'circle_as_printed', 'sinusoid_as_printed', 'straight'],
  );
  for (const { name, description } of list) {
    assert.ok(typeof description === 'string' && description.length > 10, `${name}: ${description}`);
    const sim = new wasm.Sim({ scenario: name });
    assert.equal(sim.config.scenario, name);
    sim.setScenario(name);
    sim.free();
  }
});

// A mission the page's editor makes: 100 m east, 60 m north, 60 m west
// (two 90 deg corners on the default radius at 1 m/s).
const MISSION = {
  points: [
    [0, 0],
    [100, 0],
    [100, 60],
    [40, 60],
  ],
};

test('a waypoint mission: wasm and native agree bit for bit, tracked within 1e-6 m, the planned path on the run', () => {
  const plan = wasm.plannedPath(MISSION, 0.2);
  // 34.8 m of start in 60 s, then 185.2 m at 1 m/s less what the corners
  // cut: the last waypoint is passed a little before 245 s.
  assert.ok(plan.arrivalTime > 230 && plan.arrivalTime < 245, `arrival ${plan.arrivalTime}`);
  assert.equal(plan.turnRadius, wasm.defaultTurnRadius(1));
  assert.ok(Math.abs(plan.turnRadius - 5.7408) < 1e-4, `radius ${plan.turnRadius}`);
  const n = plan.path.length;
  assert.deepEqual(plan.path.slice(0, 2), [0, 0]);
  assert.ok(Math.hypot(plan.path[n - 2] - 40, plan.path[n - 1] - 60) < 1e-9, plan.path.slice(n - 2).join());
  const duration = Math.ceil(plan.arrivalTime) + 30;
  const config = { waypoints: MISSION, duration };
  const { native, got, identical, count } = check(config);
  assert.equal(got.error, null);
  assert.equal(identical, count, 'every value bit-identical');
  assert.equal(native.t, duration);
  // Every initial error is zero; what error there is comes from the step.
  const pe = FIELDS.indexOf('pos_error');
  const worst = Math.max(...got.frames.map((f) => f[pe]));
  assert.ok(worst < 1e-6, `largest position error ${worst} m`);
  // The run's reference is the planned path, and it ends on the last leg
  // (leg 3, west), past the last waypoint.
  const sim = new wasm.Sim(config);
  const ref = sim.referencePath(0.2);
  assert.deepEqual(Array.from(ref.subarray(0, n - 2)), plan.path.slice(0, n - 2));
  assert.equal(sim.leg, 1);
  while (!sim.finished) sim.step(10_000);
  assert.equal(sim.leg, 3);
  const xd = FIELDS.indexOf('x_d');
  assert.ok(sim.current()[xd] < 40 - 25, `x_d = ${sim.current()[xd]}`);
  assert.deepEqual(sim.config.waypoints.points, MISSION.points);
  // Back to a preset ends the mission.
  sim.setScenario('circle');
  assert.equal(sim.leg, 0);
  assert.equal(sim.config.waypoints, undefined);
  sim.free();
});

test('a refused mission carries the waypoint index; the core missions and default radius are the module lists', () => {
  // Two waypoints 1 m apart: the first leg cannot hold the start from rest.
  let e = thrown(() =>
    wasm.plannedPath(
      {
        points: [
          [0, 0],
          [1, 0],
        ],
      },
      0.2,
    ),
  );
  assert.equal(e.kind, 'param');
  assert.deepEqual([e.param, e.index, e.value], ['waypoints', 1, 1]);
  assert.match(e.message, /^invalid waypoints\[1\] = 1: /);
  // The same refusal from a Sim, which is left as it was.
  const sim = new wasm.Sim({ waypoints: MISSION });
  sim.step(100);
  const before = Array.from(sim.state());
  const tooClose = { points: [...MISSION.points, [39.5, 60]] };
  e = thrown(() => sim.setWaypoints(tooClose));
  assert.deepEqual([e.param, e.index], ['waypoints', 4]);
  assert.deepEqual(Array.from(sim.state()), before);
  assert.deepEqual(sim.config.waypoints.points, MISSION.points);
  e = thrown(() => new wasm.Sim({ waypoints: tooClose }));
  assert.deepEqual([e.param, e.index], ['waypoints', 4]);
  // Speed and radius are named, without an index; a count too.
  e = thrown(() => wasm.plannedPath({ ...MISSION, cruise_speed: 3 }, 0.2));
  assert.deepEqual(fields(e).param, 'cruise_speed');
  assert.equal('index' in e, false);
  e = thrown(() => sim.setWaypoints({ ...MISSION, turn_radius: 0.5 }));
  assert.deepEqual([e.param, e.value], ['turn_radius', 0.5]);
  const many = Array.from({ length: 65 }, (_, i) => [100 * i, 0]);
  e = thrown(() => wasm.plannedPath({ points: many }, 0.2));
  assert.deepEqual([e.param, e.value, 'index' in e], ['waypoints', 65, false]);
  e = thrown(() => wasm.plannedPath(MISSION, 0));
  assert.deepEqual([e.param, e.value], ['dt', 0]);
  // A misspelt key is refused, in the configuration and in setWaypoints.
  for (const f of [
    () => new wasm.Sim({ waypoints: { ...MISSION, speed: 1 } }),
    () => sim.setWaypoints({ ...MISSION, radius: 5 }),
  ]) {
    const k = thrown(f);
    assert.deepEqual(fields(k), { kind: 'config' });
    assert.match(k.message, /unknown field `waypoints\.(speed|radius)`/);
  }
  // null goes back to the scenario's trajectory.
  sim.setWaypoints(null);
  assert.equal(sim.leg, 0);
  sim.free();
  // The core's missions, as the editor starts from them.
  const presets = wasm.missionPresets();
  assert.deepEqual(
    presets.map((m) => [m.name, m.points.length, m.cruise_speed]),
    [
      ['survey', 12, 1],
      ['zigzag', 7, 1],
    ],
  );
  // Both are accepted as they are, and last longer than the default run.
  for (const { name, points, cruise_speed, turn_radius } of presets) {
    assert.ok(wasm.plannedPath({ points, cruise_speed, turn_radius }, 1).arrivalTime > 500, name);
  }
  // The survey starts 34.8 m before its first line, to reach 1 m/s at x = 0.
  const [x0, y0] = presets[0].points[0];
  assert.ok(Math.abs(x0 + 34.8) < 1e-9 && y0 === 0, `${x0}, ${y0}`);
  assert.equal(wasm.defaultTurnRadius(1), presets[0].turn_radius);
  e = thrown(() => wasm.defaultTurnRadius(5));
  assert.deepEqual([e.kind, e.param], ['param', 'cruise_speed']);
});

test('the as-printed sinusoid: both stop at its 3.35 m/s jump with the same fields', () => {
  const { native, got } = check({ scenario: 'sinusoid_as_printed', duration: 80 });
  assert.equal(got.error.kind, 'margin');
  assertSameFields(got.error, native.error);
  assert.ok(Math.abs(got.error.t - 50) < 0.02, `t = ${got.error.t}`);
  assert.ok(got.error.k2Bound < got.error.k2, `k2Bound ${got.error.k2Bound}`);
});

test('bad configuration is refused with an Error naming the value', () => {
  const refuse = (f, pattern) => {
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  };
  refuse(() => new wasm.Sim({ gains: { K2: -1 } }), /^invalid K2 = -1: gain must be positive$/);
  refuse(() => new wasm.Sim({ gains: { k2: 1 } }), /unknown field `gains\.k2`, expected one of C1, C2, C3, K1, K2/);
  refuse(() => new wasm.Sim({ recordevery: 5 }), /unknown field `recordevery`/);
  refuse(() => new wasm.Sim({ gains: [1, 2, 3] }), /gains must be an object/);
  refuse(() => new wasm.Sim({ scenario: 'ellipse' }), /unknown variant `ellipse`/);
  refuse(
    () => new wasm.Sim({ scenario: 'circleAsPrinted' }),
    /unknown variant `circleAsPrinted`, expected one of `circle`/,
  );
  refuse(() => new wasm.Sim({ duration: -1 }), /^invalid duration = -1: must be positive$/);
  refuse(() => new wasm.Sim({ disturbance: [5, 'five', 2] }), /invalid type: string "five", expected f64/);
  refuse(() => new wasm.Sim({ step: 0 }), /^invalid step = 0/);
  refuse(() => new wasm.Sim({ recordEvery: 0 }), /^invalid recordEvery = 0/);
  refuse(
    () => new wasm.Sim({ controller: 'open_loop' }),
    /unknown variant `open_loop`, expected `backstepping` or `compensated`/,
  );
  refuse(() => new wasm.Sim({ controller: 3 }), /expected a controller name/);
  refuse(
    () => new wasm.Sim({ observer: { l: 1 } }),
    /unknown field `observer\.l`, expected one of L_obs, dis_max_force, dis_max_moment/,
  );
  refuse(() => new wasm.Sim({ observer: [1] }), /observer must be an object/);
  refuse(() => new wasm.Sim({ observer: { L_obs: 0 } }), /^invalid L_obs = 0: must be positive$/);
  refuse(() => new wasm.Sim({ observer: { K_int: -1 } }), /^invalid K_int = -1: must be at least 0$/);
  refuse(
    () => new wasm.Sim({ current: { speed: 1 } }),
    /unknown field `current\.speed`, expected one of current_speed, current_direction/,
  );
  refuse(() => new wasm.Sim({ current: [0.2, 1] }), /current must be an object/);
  refuse(
    () => new wasm.Sim({ current: { current_speed: 3 } }),
    /^invalid current_speed = 3: must be at most 2 m\/s, the vehicle's rated speed$/,
  );
  refuse(
    () => new wasm.Sim({ current: { current_speed: 0.2, current_direction: 'north' } }),
    /invalid type: string "north", expected f64/,
  );
  const sim = new wasm.Sim();
  // Every preset is listed, the paper's five first.
  refuse(
    () => sim.setScenario('ellipse'),
    new RegExp(
      '^invalid scenario = "ellipse": expected one of circle, sinusoid, circle_as_printed, sinusoid_as_printed, straight' +
        `${wasm
          .scenarios()
          .slice(5)
          .map((p) => `, ${p.name}`)
          .join('')}$`,
    ),
  );
  refuse(() => sim.setDisturbance(Number.NaN, 0, 0), /^invalid tau_dis_u = NaN/);
  refuse(() => sim.setGains({ C1: 0 }), /^invalid C1 = 0/);
  refuse(() => sim.referencePath(0), /^invalid dt = 0/);
  refuse(() => sim.setController('pid'), /^invalid controller = "pid": expected one of backstepping, compensated$/);
  refuse(() => sim.setController('open_loop'), /^invalid controller = "open_loop"/);
  refuse(
    () => sim.setObserver({ dis_max_moment: Number.NaN }),
    /^invalid dis_max_moment = NaN: must be a finite number$/,
  );
  refuse(() => sim.setObserver({ L_OBS: 1 }), /unknown field `observer\.L_OBS`/);
  sim.setCurrent({ current_speed: 0.3, current_direction: 1 });
  refuse(() => sim.setCurrent({ current_speed: -0.1 }), /^invalid current_speed = -0\.1: must be at least 0/);
  refuse(
    () => sim.setCurrent({ current_speed: 0.1, current_direction: Number.NaN }),
    /^invalid current_direction = NaN: must be a finite number$/,
  );
  refuse(() => sim.setCurrent({ current_speed: 0.1, direction: 1 }), /unknown field `current\.direction`/);
  // Nothing was changed by the refusals.
  assert.equal(sim.controller, 'backstepping');
  assert.deepEqual(sim.config.observer, wasm.defaultObserver());
  assert.deepEqual(sim.config.gains, wasm.defaultGains());
  assert.deepEqual(Array.from(sim.config.disturbance), [0, 0, 0]);
  assert.deepEqual(sim.config.current, { current_speed: 0.3, current_direction: 1 });
  assert.deepEqual([sim.currentSpeed, sim.currentDirection], [0.3, 1]);
  assert.equal(sim.step(7), 7);
  assert.ok(Math.abs(sim.time - 0.07) < 1e-12);
  sim.free();
});

test('a refusal carries its fields: kind, and for a number its public name, value and reason', () => {
  let e = thrown(() => new wasm.Sim({ gains: { K2: -1 } }));
  assert.ok(e instanceof Error);
  assert.equal(e.name, 'Error'); // the public name is `param`: `name` stays the Error's
  assert.deepEqual(fields(e), { kind: 'param', param: 'K2', value: -1, reason: 'gain must be positive' });
  const sim = new wasm.Sim();
  e = thrown(() => sim.setDisturbance(0, Number.POSITIVE_INFINITY, 0));
  assert.deepEqual(fields(e), {
    kind: 'param',
    param: 'tau_dis_v',
    value: Infinity,
    reason: 'must be a finite number',
  });
  e = thrown(() => sim.setGains({ C3: 0 }));
  assert.equal(e.param, 'C3');
  e = thrown(() => sim.referencePath(0));
  assert.deepEqual([e.kind, e.param, e.value], ['param', 'dt', 0]);
  e = thrown(() => new wasm.Sim({ controller: 'compensated', observer: { dis_max_force: -2 } }));
  assert.deepEqual(fields(e), { kind: 'param', param: 'dis_max_force', value: -2, reason: 'must be positive' });
  e = thrown(() => sim.setObserver({ L_obs: 0 }));
  assert.deepEqual(fields(e), { kind: 'param', param: 'L_obs', value: 0, reason: 'must be positive' });
  // The largest current speed is the module's, the core's MAX_CURRENT_SPEED.
  assert.equal(wasm.maxCurrentSpeed(), 2);
  e = thrown(() => sim.setCurrent({ current_speed: 2 * wasm.maxCurrentSpeed() }));
  assert.deepEqual(fields(e), {
    kind: 'param',
    param: 'current_speed',
    value: 4,
    reason: "must be at most 2 m/s, the vehicle's rated speed",
  });
  sim.setCurrent({ current_speed: wasm.maxCurrentSpeed() });
  assert.equal(sim.currentSpeed, 2);
  e = thrown(() => new wasm.Sim({ current: { current_direction: Number.POSITIVE_INFINITY } }));
  assert.deepEqual([e.kind, e.param, e.value], ['param', 'current_direction', Infinity]);
  for (const f of [
    () => new wasm.Sim({ controller: 'pid' }),
    () => sim.setController('pid'),
    () => sim.setObserver({ x: 1 }),
    () => sim.setCurrent({ x: 1 }),
  ]) {
    assert.deepEqual(fields(thrown(f)), { kind: 'config' });
  }
  e = thrown(() => new wasm.Sim({ duration: Number.NaN }));
  assert.deepEqual([e.kind, e.param], ['param', 'duration']);
  assert.ok(Number.isNaN(e.value));
  for (const f of [() => new wasm.Sim({ recordevery: 5 }), () => sim.setScenario('ellipse'), () => sim.setGains([1])]) {
    assert.deepEqual(fields(thrown(f)), { kind: 'config' });
  }
  // A stop throws the same fields each time it is retried.
  sim.setGains(wasm.printedGains());
  const stops = [];
  for (let i = 0; i < 2; i++) {
    stops.push(
      thrown(() => {
        while (!sim.finished) sim.step(10_000);
      }),
    );
  }
  assert.equal(stops[0].kind, 'margin');
  assert.deepEqual(fields(stops[1]), fields(stops[0]));
  assert.equal(sim.errorKind, 'margin');
  sim.free();
});

test('the page module is within 100 kB gzipped', () => {
  // wasm-opt -Oz (make web) took it from 112 466 to 98 345 bytes.
  const bytes = readFileSync(join(DIST, 'pkg', 'auv_web_bg.wasm'));
  const gzipped = gzipSync(bytes, { level: 9 }).length;
  assert.ok(gzipped <= 100_000, `auv_web_bg.wasm: ${bytes.length} bytes, ${gzipped} gzipped`);
});
