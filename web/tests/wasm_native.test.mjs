// The wasm module (dist/web/pkg, run in node) against the native build of
// the same Runner: fixed scenarios must give the same frames and state.
//
// Tolerance: |wasm - native| <= 1e-12 * max(1, |native|) for every value.
// Both builds do IEEE-754 double arithmetic in the same order, without
// fused multiply-add, and take every elementary function from libm, so
// they are expected to agree bit for bit; the tolerance leaves room only
// for a last-bit difference in a platform square root.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadWasm, nativeRun } from './helpers.mjs';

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
      error = { kind: sim.errorKind, message: e.message };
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
  return { native, got };
}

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

test('printed gains: both stop at the same step with the same message', () => {
  const { native, got } = check({ gains: wasm.printedGains() });
  assert.equal(got.error.kind, 'margin');
  assert.equal(got.error.message, native.error.message);
  // docs/paper-notes.md section 3: the printed K2 = 2 stops at t = 34.0 s.
  assert.ok(Math.abs(got.t - 34.03) < 1e-9, `t = ${got.t}`);
});

test('bad configuration is refused with an Error naming the value', () => {
  const refuse = (f, pattern) => {
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  };
  refuse(() => new wasm.Sim({ gains: { k2: -1 } }), /^invalid K2 = -1: gain must be positive$/);
  refuse(() => new wasm.Sim({ gains: { K2: 1 } }), /unknown field `gains\.K2`, expected one of c1, c2, c3, k1, k2/);
  refuse(() => new wasm.Sim({ recordevery: 5 }), /unknown field `recordevery`/);
  refuse(() => new wasm.Sim({ gains: [1, 2, 3] }), /gains must be an object/);
  refuse(() => new wasm.Sim({ scenario: 'ellipse' }), /unknown variant `ellipse`/);
  refuse(() => new wasm.Sim({ disturbance: [5, 'five', 2] }), /invalid type: string "five", expected f64/);
  refuse(() => new wasm.Sim({ step: 0 }), /^invalid step = 0/);
  refuse(() => new wasm.Sim({ recordEvery: 0 }), /^invalid recordEvery = 0/);
  const sim = new wasm.Sim();
  refuse(() => sim.setScenario('ellipse'), /^invalid scenario = "ellipse": expected one of circle, sinusoid/);
  refuse(() => sim.setDisturbance(Number.NaN, 0, 0), /^invalid tau_dis_u = NaN/);
  refuse(() => sim.setGains({ c1: 0 }), /^invalid C1 = 0/);
  refuse(() => sim.referencePath(0), /^invalid dt = 0/);
  // Nothing was changed by the refusals.
  assert.deepEqual(sim.config.gains, wasm.defaultGains());
  assert.deepEqual(Array.from(sim.config.disturbance), [0, 0, 0]);
  assert.equal(sim.step(7), 7);
  assert.ok(Math.abs(sim.time - 0.07) < 1e-12);
  sim.free();
});
