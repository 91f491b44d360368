// The page in Debian's chromium (headless, playwright-core), served on
// 127.0.0.1 by the test itself. Readouts are compared with the native run
// of the same configuration (web/examples/native_run.rs).

import assert from 'node:assert/strict';
import { mkdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { serve } from '../serve.mjs';
import { DIST, launchBrowser, loadWasm, nativeRun, ROOT } from './helpers.mjs';

const READOUTS = ['t', 'pos_error', 'psi_e', 'tau_u', 'tau_r', 'n_p', 'n_s', 'D_r'];
const SHOTS = join(ROOT, 'target', 'web-test');
const RUN_TIMEOUT = 60_000; // ms; a 500 s run takes well under a second

let server;
let url;
let browser;

before(async () => {
  ({ server, url } = await serve(DIST));
  browser = await launchBrowser();
  await mkdir(SHOTS, { recursive: true });
});

after(async () => {
  await browser?.close();
  server?.close();
  server?.closeAllConnections();
});

/** A fresh page, loaded and ready; console errors are collected. */
async function openPage() {
  const page = await browser.context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state !== 'loading');
  assert.equal(await state(page), 'ready', await page.textContent('#message-text'));
  return { page, errors };
}

const state = (page) => page.evaluate(() => document.body.dataset.state);

async function readouts(page) {
  const out = {};
  for (const name of READOUTS) {
    const text = await page.textContent(`[data-readout="${name}"]`);
    out[name] = Number(text);
    assert.ok(Number.isFinite(out[name]), `readout ${name} = ${JSON.stringify(text)}`);
  }
  return out;
}

async function runToEnd(page, wanted = 'finished') {
  await page.selectOption('#speed', 'max');
  await page.click('#play');
  await page.waitForFunction((s) => document.body.dataset.state === s, wanted, { timeout: RUN_TIMEOUT });
}

/** Readouts show 6 significant digits: equal to the native value to 1e-5. */
function assertMatchesNative(shown, native) {
  for (const name of READOUTS) {
    const want = native.current[name];
    const tol = 1e-5 * Math.abs(want) + 1e-9;
    assert.ok(Math.abs(shown[name] - want) <= tol, `${name}: page ${shown[name]}, native ${want}`);
  }
}

async function message(page) {
  const box = page.locator('#message');
  if (!(await box.isVisible())) return null;
  return { kind: await box.getAttribute('data-kind'), text: await page.textContent('#message-text') };
}

/** Pixel statistics of a PNG, decoded by the browser itself. */
async function pixelStats(page, png, colors) {
  return page.evaluate(
    async ({ b64, colors }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, img.width, img.height).data;
      const out = { width: img.width, height: img.height, nonWhite: 0 };
      for (const [name] of Object.entries(colors)) out[name] = { count: 0, x0: Infinity, x1: -1, y0: Infinity, y1: -1 };
      for (let i = 0; i < d.length; i += 4) {
        const [r, gr, b] = [d[i], d[i + 1], d[i + 2]];
        if (r + gr + b < 735) out.nonWhite++;
        for (const [name, [R, G, B]] of Object.entries(colors)) {
          if (Math.abs(r - R) + Math.abs(gr - G) + Math.abs(b - B) < 60) {
            const p = i / 4;
            const [x, y] = [p % img.width, Math.floor(p / img.width)];
            const s = out[name];
            s.count++;
            s.x0 = Math.min(s.x0, x);
            s.x1 = Math.max(s.x1, x);
            s.y0 = Math.min(s.y0, y);
            s.y1 = Math.max(s.y1, y);
          }
        }
      }
      return out;
    },
    { b64: png.toString('base64'), colors },
  );
}

const PATH_RGB = [0x1f, 0x6f, 0xd1];
const TRAIL_RGB = [0xe8, 0x59, 0x0c];
// The second run's trail and curves in the compare view (--trail-2).
const TRAIL2_RGB = [0x9c, 0x36, 0xb5];
const PLOTS = ['#plot-pos', '#plot-psi', '#plot-rpm'];

// The current's arrow on the track (--current).
const CURRENT_RGB = [0x0c, 0x85, 0x99];

/** Types `value` into the input `selector` and sends the change the page listens to. */
async function setInput(page, selector, value) {
  await page.fill(selector, value);
  await page.dispatchEvent(selector, 'change');
}

/** The public names (data-param) of the inputs marked as refused. */
const marked = (page) => page.$$eval('[aria-invalid]', (els) => els.map((el) => el.dataset.param));

/** The readout `name` of run `run` (0: the first column, 1: the second). */
async function readout(page, name, run) {
  const text = await page.textContent(`[data-readout="${name}"][data-run="${run}"]`);
  return Number(text);
}

/** Each run's law, state and time, as the page reports them. */
async function runStates(page) {
  const text = await page.evaluate(() => document.body.dataset.runs);
  return text.split(' ').map((r) => {
    const [law, state, t] = r.split(':');
    return { law, state, t: Number(t) };
  });
}

test('the page loads with no console error and shows t = 0', async () => {
  const { page, errors } = await openPage();
  const r = await readouts(page);
  assert.equal(r.t, 0);
  assert.equal(r.pos_error, 0); // the transformed point starts on the reference
  assert.equal(await page.locator('#message').isVisible(), false);
  // The scenario menu is the module's list (the core's presets: name and
  // description); index.html writes none of it. The gain inputs carry the
  // public names of the gains and start at the core's defaults.
  const wasm = await loadWasm();
  const options = await page.$$eval('#scenario option', (os) =>
    os.map((o) => ({ name: o.value, description: o.title })),
  );
  // After them, the user's own waypoint mission.
  assert.deepEqual(options.slice(0, -1), wasm.scenarios());
  assert.equal(options.at(-1).name, 'waypoints');
  assert.doesNotMatch(await readFile(join(ROOT, 'web', 'index.html'), 'utf8'), /<option value="circle/);
  assert.equal(await page.textContent('#scenario-description'), wasm.scenarios()[0].description);
  const gains = wasm.defaultGains();
  assert.deepEqual(Object.keys(gains), ['C1', 'C2', 'C3', 'K1', 'K2']);
  for (const [k, v] of Object.entries(gains)) {
    assert.equal(Number(await page.inputValue(`input[data-param="${k}"]`)), v, k);
  }
  await page.selectOption('#scenario', 'circle_as_printed');
  assert.equal(await state(page), 'ready');
  assert.match(await page.textContent('#scenario-description'), /as printed/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a screenshot shows the reference path drawn on the canvas', async () => {
  const { page, errors } = await openPage();
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'track-ready.png') });
  const s = await pixelStats(page, png, { path: PATH_RGB, trail: TRAIL_RGB });
  // The default circle, R = 25 m, with its 25 m straight start, fitted to
  // the canvas: the path spans most of it, and nothing has moved yet.
  assert.ok(s.path.count > 1000, `path pixels ${s.path.count}`);
  assert.ok(s.path.x1 - s.path.x0 > 0.5 * s.width, `path width ${s.path.x1 - s.path.x0} of ${s.width}`);
  assert.ok(s.path.y1 - s.path.y0 > 0.7 * s.height, `path height ${s.path.y1 - s.path.y0} of ${s.height}`);
  assert.ok(s.trail.count < 20, `trail pixels before running: ${s.trail.count}`);
  assert.ok(s.nonWhite > 0.01 * s.width * s.height, `non-white pixels ${s.nonWhite}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('circle at maximum speed: position error below 1e-3 m after t >= 300 s, as natively', async () => {
  const native = nativeRun({});
  const { page, errors } = await openPage();
  await runToEnd(page);
  const r = await readouts(page);
  assert.ok(r.t >= 300, `t = ${r.t}`);
  assert.equal(r.t, 500);
  assert.ok(r.pos_error < 1e-3, `pos_error = ${r.pos_error}`);
  assertMatchesNative(r, native);
  const status = await page.textContent('#status');
  assert.match(status, /^Finished: 500 s simulated in \d+\.\d{3} s of wall time\.$/);
  // The vehicle has gone round: the trail is drawn over the path.
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'track-circle.png') });
  const s = await pixelStats(page, png, { trail: TRAIL_RGB });
  assert.ok(s.trail.x1 - s.trail.x0 > 0.5 * s.width, `trail width ${s.trail.x1 - s.trail.x0}`);
  // Download: one row per 0.1 s with the frame fields as header.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
  const csv = (await readFile(await download.path(), 'utf8')).trim().split('\n');
  const header = csv[0].split(',');
  assert.deepEqual(header, (await loadWasm()).frameFields());
  assert.deepEqual(header.slice(0, 4), ['t', 'x', 'y', 'psi']);
  assert.equal(csv.length, 1 + 5001);
  const last = Object.fromEntries(
    csv
      .at(-1)
      .split(',')
      .map((v, i) => [header[i], Number(v)]),
  );
  assert.equal(last.t, 500);
  assert.equal(last.pos_error, native.current.pos_error);
  assert.equal(last.x, native.state[0]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('sinusoid with the disturbance: readouts change as the model predicts', async () => {
  const plain = nativeRun({ scenario: 'sinusoid' });
  const native = nativeRun({ scenario: 'sinusoid', disturbance: [5, 5, 2] });
  const { page, errors } = await openPage();
  await page.selectOption('#scenario', 'sinusoid');
  assert.equal(await state(page), 'ready');
  await page.check('#dist-on');
  assert.deepEqual(await Promise.all(['#dist-x', '#dist-y', '#dist-n'].map((id) => page.inputValue(id))), [
    '5',
    '5',
    '2',
  ]);
  await runToEnd(page);
  const r = await readouts(page);
  assertMatchesNative(r, native);
  // docs/paper-notes.md section 5: without integral action the error stays
  // bounded near 1.1 m instead of converging (without: about 1e-12 m), and
  // the +5 N surge push lowers the thrust the law asks for by about 5 N.
  assert.ok(r.pos_error > 0.5 && r.pos_error < 1.2, `pos_error = ${r.pos_error}`);
  assert.ok(plain.current.pos_error < 1e-9, `undisturbed ${plain.current.pos_error}`);
  const dTau = plain.current.tau_u - r.tau_u;
  assert.ok(dTau > 4 && dTau < 6, `tau_u drop ${dTau} N`);
  assert.ok(Math.abs(r.psi_e) > 0.03, `psi_e = ${r.psi_e}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the printed gain set stops at the margin with a message; a lower K2 goes on', async () => {
  const native = nativeRun({ gains: { K2: 2 } });
  const { page, errors } = await openPage();
  await page.click('#gains-printed');
  assert.equal(await page.inputValue('input[data-param="K2"]'), '2');
  await runToEnd(page, 'stopped');
  const m = await message(page);
  assert.equal(m?.kind, 'margin');
  // Where it stops: on the straight start the errors are zero and the
  // reference speed rises as u_d = 0.02 t m/s, so D_r = 1 - K2 / bound falls
  // with the bound beta / (alpha u_d - gamma), below 0.1 once the bound is
  // under K2 / 0.9 = 2.22 (docs/paper-notes.md section 3: u_d = 0.68 m/s,
  // t = 34.0 s). The law is evaluated at each RK4 stage: the last state the
  // run reaches is t = 34.03 s, and the failing evaluation is the midpoint
  // stage of the next step, 34.03 s + h/2 = 34.035 s, the time the message
  // names. Both numbers, and D_r, are those of the native run.
  const h = await page.evaluate(() => window.auvApp.sim.stepSize);
  assert.equal(h, 0.01);
  assert.equal(native.t, 34.03);
  assert.ok(Math.abs(native.error.t - (native.t + h / 2)) < 1e-9, `stop at t = ${native.error.t}`);
  const stop = `D_r = ${native.error.value.toFixed(4)} fell below ${native.error.threshold} at t = ${native.error.t.toFixed(3)} s`;
  assert.equal(stop, 'D_r = 0.1000 fell below 0.1 at t = 34.035 s');
  assert.ok(m.text.includes(`controller stopped at its margin: controller margin ${stop}`), m.text);
  assert.match(m.text, /lower K2/);
  // The advice is read from the error's fields k2 and k2Bound, the native values.
  assert.equal(native.error.k2, 2);
  assert.ok(
    m.text.includes(`K2 = 2 is too large at this speed: D_r vanishes at K2 = ${native.error.k2Bound.toFixed(3)} `),
    m.text,
  );
  const r = await readouts(page);
  assertMatchesNative(r, native);
  assert.equal(r.t, 34.03);
  // Pressing Play again does not run past the margin.
  await page.click('#play');
  await page.waitForFunction(() => document.body.dataset.state === 'stopped');
  assert.equal((await readouts(page)).t, 34.03);
  // The default K2 clears the stop; the run goes on to the end and converges.
  await page.click('#gains-default');
  assert.equal(await message(page), null);
  assert.equal(await state(page), 'paused');
  await runToEnd(page);
  const end = await readouts(page);
  assert.equal(end.t, 500);
  assert.ok(end.pos_error < 1e-3, `pos_error = ${end.pos_error}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an invalid input is named on the page and leaves the run as it was', async () => {
  const { page, errors } = await openPage();
  const K2 = 'input[data-param="K2"]';
  await page.fill(K2, '-1');
  await page.dispatchEvent(K2, 'change');
  let m = await message(page);
  assert.equal(m?.kind, 'input');
  assert.match(m.text, /invalid K2 = -1: gain must be positive/);
  assert.deepEqual(await page.$$eval('[aria-invalid]', (els) => els.map((el) => el.dataset.param)), ['K2']);
  // The thrown Error names the gain in its `param` field, which is what
  // the page marks by, not its text.
  assert.deepEqual(
    await page.evaluate(() => {
      try {
        window.auvApp.sim.setGains({ K2: -1 });
      } catch (e) {
        return { kind: e.kind, param: e.param, value: e.value, reason: e.reason };
      }
      return null;
    }),
    { kind: 'param', param: 'K2', value: -1, reason: 'gain must be positive' },
  );
  await page.evaluate(() =>
    window.auvApp.invalid(Object.assign(new Error('no name in this text'), { kind: 'param', param: 'C3' })),
  );
  assert.equal(await page.getAttribute('input[data-param="C3"]', 'aria-invalid'), 'true');
  await page.evaluate(() => document.querySelector('input[data-param="C3"]').removeAttribute('aria-invalid'));
  // Still runs, with the previous K2 = 0.5: one step of 0.1 s.
  await page.click('#step');
  assert.equal((await readouts(page)).t, 0.1);
  await page.fill(K2, '0.5');
  await page.dispatchEvent(K2, 'change');
  assert.equal(await message(page), null);
  assert.equal(await page.getAttribute(K2, 'aria-invalid'), null);
  // An empty disturbance field is not a number.
  await page.check('#dist-on');
  await page.fill('#dist-x', '');
  await page.dispatchEvent('#dist-x', 'change');
  m = await message(page);
  assert.equal(m?.kind, 'input');
  assert.match(m.text, /invalid tau_dis_u = NaN: must be a finite number/);
  assert.deepEqual(await page.$$eval('[aria-invalid]', (els) => els.map((el) => el.id)), ['dist-x']);
  assert.equal(await page.getAttribute('#dist-x', 'data-param'), 'tau_dis_u');
  assert.deepEqual(errors, []);
  await page.close();
});

test('single step, reset and the x100 speed advance the clock as set', async () => {
  const { page, errors } = await openPage();
  await page.click('#step');
  await page.click('#step');
  assert.equal((await readouts(page)).t, 0.2);
  await page.click('#reset');
  assert.equal((await readouts(page)).t, 0);
  await page.selectOption('#speed', '100');
  const wall0 = Date.now();
  await page.click('#play');
  assert.equal(await page.textContent('#status'), 'Running (×100).');
  await page.waitForTimeout(1000);
  await page.click('#play'); // pause
  const wall = (Date.now() - wall0) / 1000;
  assert.equal(await state(page), 'paused');
  const t = (await readouts(page)).t;
  // 100 s of simulated time per second of wall time; less when frames are
  // late (each frame counts at most 0.1 s of wall time), never more.
  assert.ok(t > 50 * wall && t <= 100 * wall + 0.1, `t = ${t} after ${wall} s at x100`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a page whose WebAssembly fails to load says so', async () => {
  const page = await browser.context.newPage();
  await page.route('**/*.wasm', (route) => route.abort());
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state === 'failed');
  const m = await message(page);
  assert.equal(m?.kind, 'wasm');
  assert.match(m.text, /^WebAssembly failed to load/);
  assert.equal(await page.isDisabled('#play'), true);
  await page.close();
});

test('the hull is drawn to scale along the heading, bow forward', async () => {
  const { page, errors } = await openPage();
  // Draw the vehicle alone on a fresh canvas at known poses, then find the
  // hull's pixels: their principal axis is the heading, their extent the
  // hull length, and the pointed bow has fewer pixels near its end than the
  // blunt stern (the world frame has y up, the screen y down).
  const results = await page.evaluate(async () => {
    const { TrackView } = await import('./js/view.js');
    const { HULL_LENGTH } = await import('./js/constants.js');
    const canvas = document.createElement('canvas');
    canvas.width = 400;
    canvas.height = 400;
    const view = new TrackView(canvas);
    view.autoFit = false;
    view.scale = 150; // px per m
    view.colors.hull = '#000000';
    const names = ['x', 'y', 'psi', 'x_d', 'y_d'];
    const history = { column: (n) => names.indexOf(n) };
    const out = [];
    for (const psi of [0.3, 2.0, -2.6]) {
      const ctx = canvas.getContext('2d');
      ctx.clearRect(0, 0, 400, 400);
      view.cx = 1.0;
      view.cy = -2.0;
      view.drawVehicle(history, [1.0, -2.0, psi, 1e6, 1e6]);
      const px = ctx.getImageData(0, 0, 400, 400).data;
      const pts = [];
      for (let i = 0; i < 400 * 400; i++) {
        if (px[4 * i + 3] > 128) pts.push([(i % 400) - 200, 200 - Math.floor(i / 400)]);
      }
      // Principal axis from second moments about the drawn origin's centroid.
      const n = pts.length;
      const mx = pts.reduce((s, p) => s + p[0], 0) / n;
      const my = pts.reduce((s, p) => s + p[1], 0) / n;
      let sxx = 0,
        syy = 0,
        sxy = 0;
      for (const [x, y] of pts) {
        sxx += (x - mx) ** 2;
        syy += (y - my) ** 2;
        sxy += (x - mx) * (y - my);
      }
      const axis = 0.5 * Math.atan2(2 * sxy, sxx - syy);
      // Extent along the heading, and pixels in the last 10 % at each end.
      const half = (HULL_LENGTH / 2) * view.scale;
      const along = pts.map(([x, y]) => x * Math.cos(psi) + y * Math.sin(psi));
      const length = Math.max(...along) - Math.min(...along);
      const bow = along.filter((a) => a > 0.8 * half).length;
      const stern = along.filter((a) => a < -0.8 * half).length;
      out.push({ psi, axis, length, expected: 2 * half, bow, stern, n });
    }
    return out;
  });
  for (const r of results) {
    const d = Math.abs(((((r.axis - r.psi) % Math.PI) + 1.5 * Math.PI) % Math.PI) - 0.5 * Math.PI);
    assert.ok(d < 0.02, `axis ${r.axis} for psi ${r.psi}`);
    assert.ok(Math.abs(r.length - r.expected) < 4, `length ${r.length} px, expected ${r.expected}`);
    assert.ok(r.stern > 1.5 * r.bow, `bow ${r.bow} px, stern ${r.stern} px at psi ${r.psi}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('the compensated law, chosen on the page, removes the steady error of the paper disturbance', async () => {
  const paper = nativeRun({ disturbance: [5, 5, 2] });
  const native = nativeRun({ controller: 'compensated', disturbance: [5, 5, 2] });
  const { page, errors } = await openPage();
  // The controller menu is the module's list (the core's closed-loop
  // modes), which also says which law runs the observer.
  const wasm = await loadWasm();
  const options = await page.$$eval('#controller option', (os) =>
    os.map((o) => ({ name: o.value, description: o.title })),
  );
  assert.deepEqual(
    options,
    wasm.controllers().map(({ name, description }) => ({ name, description })),
  );
  assert.deepEqual(
    options.map((o) => o.name),
    ['backstepping', 'compensated'],
  );
  assert.deepEqual(
    wasm.controllers().map((c) => c.observer),
    [false, true],
  );
  assert.equal(await page.inputValue('#controller'), 'backstepping');
  // The observer's rows appear only with the compensated law.
  assert.equal(await page.locator('[data-readout="tau_dis_u_hat"][data-run="0"]').isVisible(), false);
  await page.check('#dist-on');
  // The paper's law first: bounded near 1.1 m.
  await runToEnd(page);
  const before = await readouts(page);
  assert.equal(before.t, 500);
  assertMatchesNative(before, paper);
  assert.ok(Math.abs(before.pos_error - 1.1) < 0.1, `paper's law: pos_error = ${before.pos_error}`);
  await page.selectOption('#controller', 'compensated');
  assert.equal(await state(page), 'ready');
  assert.equal((await readouts(page)).t, 0);
  assert.match(await page.textContent('#controller-description'), /disturbance observer/);
  assert.equal(await page.evaluate(() => window.auvApp.sim.controller), 'compensated');
  await runToEnd(page);
  const r = await readouts(page);
  assert.equal(r.t, 500);
  assertMatchesNative(r, native);
  assert.ok(r.pos_error < 0.01, `compensated: pos_error = ${r.pos_error}`);
  // The observer's estimates are shown: the disturbance, found to 5 %
  // (with the default K_int and K_cur the estimate of the current, a few
  // mm/s in still water, takes a little of the body force, 0.2 N of sway),
  // and the estimated current beside them, near zero.
  for (const [name, want, tol] of [
    ['tau_dis_u_hat', 5, 0.25],
    ['tau_dis_v_hat', 5, 0.25],
    ['tau_dis_r_hat', 2, 0.1],
    ['current_x_hat', 0, 0.01],
    ['current_y_hat', 0, 0.01],
  ]) {
    assert.equal(await page.locator(`[data-readout="${name}"][data-run="0"]`).isVisible(), true, name);
    const shown = await readout(page, name, 0);
    assert.ok(Math.abs(shown - native.current[name]) <= 1e-5 * Math.abs(native.current[name]), `${name}: ${shown}`);
    assert.ok(Math.abs(shown - want) < tol, `${name}: ${shown}`);
  }
  // The observer's tuning is an input like the gains; a bad value is named.
  await page.fill('input[data-param="L_obs"]', '0');
  await page.dispatchEvent('input[data-param="L_obs"]', 'change');
  const m = await message(page);
  assert.equal(m?.kind, 'input');
  assert.match(m.text, /invalid L_obs = 0: must be positive/);
  assert.deepEqual(await page.$$eval('[aria-invalid]', (els) => els.map((el) => el.dataset.param)), ['L_obs']);
  await page.fill('input[data-param="L_obs"]', '1');
  await page.dispatchEvent('input[data-param="L_obs"]', 'change');
  assert.equal(await message(page), null);
  assert.equal(await page.evaluate(() => window.auvApp.sim.config.observer.L_obs), 1);
  // So are the rates of its integral part and of its current estimate,
  // beside L_obs, from the module's defaults; 0 turns one off, below is refused.
  const observer = wasm.defaultObserver();
  for (const name of ['K_int', 'K_cur']) {
    assert.equal(Number(await page.inputValue(`input[data-param="${name}"]`)), observer[name], name);
  }
  assert.deepEqual([observer.K_int, observer.K_cur], [0.02, 0.05]);
  await setInput(page, 'input[data-param="K_cur"]', '-0.1');
  assert.match((await message(page))?.text, /invalid K_cur = -0\.1: must be at least 0/);
  assert.deepEqual(await marked(page), ['K_cur']);
  await setInput(page, 'input[data-param="K_cur"]', '0');
  assert.equal(await message(page), null);
  assert.equal(await page.evaluate(() => window.auvApp.sim.config.observer.K_cur), 0);
  assert.deepEqual(errors, []);
  await page.close();
});

/**
 * Where the current's arrow was drawn ({tail, tip, box}, CSS px), the track
 * canvas's size, the path and trail points (of every run) that lie under the
 * arrow's badge, and the colour at points along the arrow.
 */
async function arrowOnTrack(page) {
  return page.evaluate(
    ({ rgb }) => {
      const view = window.auvApp.view;
      const { arrow } = view;
      if (!arrow) return null;
      const [x0, y0, x1, y1] = arrow.box;
      const under = (x, y) => {
        const [px, py] = view.toScreen(x, y);
        return px >= x0 && px <= x1 && py >= y0 && py <= y1;
      };
      let points = 0;
      let hidden = 0;
      for (let i = 0; i < view.path.length; i += 2) {
        points++;
        if (under(view.path[i], view.path[i + 1])) hidden++;
      }
      for (const { history } of window.auvApp.loop.runs) {
        for (let i = 0; i < history.length; i++) {
          points++;
          if (under(history.get(i, 'x'), history.get(i, 'y'))) hidden++;
        }
      }
      // The arrow's colour near a point (CSS px) of the backing store.
      const ratio = view.canvas.width / view.width;
      const ctx = view.canvas.getContext('2d');
      const colored = ([x, y]) => {
        const d = ctx.getImageData(Math.round(x * ratio) - 1, Math.round(y * ratio) - 1, 3, 3).data;
        for (let i = 0; i < d.length; i += 4) {
          if (Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 60) return true;
        }
        return false;
      };
      const along = (f) => [
        arrow.tail[0] + f * (arrow.tip[0] - arrow.tail[0]),
        arrow.tail[1] + f * (arrow.tip[1] - arrow.tail[1]),
      ];
      return {
        ...arrow,
        width: view.width,
        height: view.height,
        points,
        hidden,
        shaft: [0.1, 0.3, 0.5].map((f) => colored(along(f))),
        head: colored(along(0.9)),
        beside: colored([arrow.tail[0] + 12, arrow.tail[1]]),
      };
    },
    { rgb: CURRENT_RGB },
  );
}

test('a beam current: its arrow in the corner off the track, the crab angle as natively, 3 m/s refused by name', async () => {
  const wasm = await loadWasm();
  const { page, errors } = await openPage();
  // Still water from the module's default, and no arrow; the largest speed
  // is the module's (the core's MAX_CURRENT_SPEED), not the page's.
  assert.deepEqual(wasm.defaultCurrent(), { current_speed: 0, current_direction: 0 });
  assert.deepEqual(await Promise.all(['#current-speed', '#current-direction'].map((id) => page.inputValue(id))), [
    '0',
    '0',
  ]);
  assert.equal(await page.getAttribute('#track', 'data-current'), '');
  assert.equal(await arrowOnTrack(page), null);
  assert.equal(wasm.maxCurrentSpeed(), 2);
  assert.equal(await page.getAttribute('#current-speed', 'max'), String(wasm.maxCurrentSpeed()));
  assert.equal(await page.textContent('#current-max'), '2');
  assert.equal(await readout(page, 'crab_angle', 0), 0);
  // 0.2 m/s towards +y (90 deg, typed in degrees, taken in rad), across
  // the straight line along x.
  await page.selectOption('#scenario', 'straight');
  await setInput(page, '#current-speed', '0.2');
  await setInput(page, '#current-direction', '90');
  assert.equal(await message(page), null);
  const direction = await page.evaluate(() => window.auvApp.sim.currentDirection);
  assert.equal(direction, Math.PI / 2);
  assert.equal(await page.evaluate(() => window.auvApp.sim.currentSpeed), 0.2);
  assert.equal(await page.getAttribute('#track', 'data-current'), `0.2 ${Math.PI / 2}`);
  const check = async (when) => {
    const a = await arrowOnTrack(page);
    // Up the screen (+y), 40 px long, in the top right corner, drawn in its
    // colour along the shaft and at the head and not beside it, and no
    // point of the path or trail under its badge.
    assert.ok(Math.abs(a.tip[0] - a.tail[0]) < 1e-9 && Math.abs(a.tail[1] - a.tip[1] - 40) < 1e-9, when);
    assert.ok(a.box[0] > 0.75 * a.width && a.box[3] < 0.25 * a.height, `${when}: box ${a.box} of ${a.width}`);
    assert.deepEqual([...a.shaft, a.head, a.beside], [true, true, true, true, false], when);
    assert.ok(a.points > 1000, `${when}: ${a.points} points`);
    assert.equal(a.hidden, 0, `${when}: points under the arrow`);
    return a;
  };
  const a = await check('ready');
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'track-current.png') });
  const s = await pixelStats(page, png, { current: CURRENT_RGB });
  // The shot has the canvas's 1 px border: the arrow's pixels in its badge.
  assert.ok(s.current.count > 60, `arrow pixels ${s.current.count}`);
  assert.ok(s.current.x0 >= a.box[0] && s.current.x1 <= a.box[2] + 2, JSON.stringify(s.current));
  assert.ok(s.current.y0 >= a.box[1] && s.current.y1 <= a.box[3] + 2, JSON.stringify(s.current));
  // Upright: about its 40 px long (the antialiased tip is out of the colour
  // match), as wide as its 10 px head.
  assert.ok(s.current.y1 - s.current.y0 >= 34 && s.current.x1 - s.current.x0 <= 12, JSON.stringify(s.current));
  // At 1 m/s along x through water moving at 0.2 m/s along y, the bow
  // points along (1, -0.2) into the current: the course leads the heading
  // by atan(0.2) = 11.31 deg, shown in degrees, as the native run has it.
  const native = nativeRun({ scenario: 'straight', current: { current_speed: 0.2, current_direction: direction } });
  await runToEnd(page);
  const r = await readouts(page);
  assertMatchesNative(r, native);
  const crab = await readout(page, 'crab_angle', 0);
  const want = (native.current.crab_angle * 180) / Math.PI;
  assert.ok(Math.abs(crab - want) <= 1e-5 * want, `crab angle: page ${crab}, native ${want} deg`);
  assert.ok(Math.abs(crab - (Math.atan(0.2) * 180) / Math.PI) < 1e-4, `crab angle ${crab} deg`);
  // The paper's law holds the line 2.1 m down-current.
  assert.ok(Math.abs(r.pos_error - 2.1) < 0.01, `pos_error ${r.pos_error}`);
  await check('finished');
  // 3 m/s is faster than the vehicle: refused by the module, named, its
  // input marked; the 0.2 m/s stays in effect and on the track.
  await setInput(page, '#current-speed', '3');
  const m = await message(page);
  assert.equal(m?.kind, 'input');
  assert.match(m.text, /invalid current_speed = 3: must be at most 2 m\/s, the vehicle's rated speed/);
  assert.deepEqual(await marked(page), ['current_speed']);
  assert.equal(await page.evaluate(() => window.auvApp.sim.currentSpeed), 0.2);
  assert.equal(await page.getAttribute('#track', 'data-current'), `0.2 ${Math.PI / 2}`);
  assert.deepEqual(
    await page.evaluate(() => {
      try {
        window.auvApp.sim.setCurrent({ current_speed: 3 });
      } catch (e) {
        return { ...e };
      }
      return null;
    }),
    { kind: 'param', param: 'current_speed', value: 3, reason: "must be at most 2 m/s, the vehicle's rated speed" },
  );
  // A speed within the limit clears the refusal and turns the arrow's label.
  await setInput(page, '#current-speed', '0.3');
  assert.equal(await message(page), null);
  assert.deepEqual(await marked(page), []);
  assert.equal(await page.getAttribute('#track', 'data-current'), `0.3 ${Math.PI / 2}`);
  // An empty direction is no number; still water clears the arrow.
  await setInput(page, '#current-direction', '');
  assert.match((await message(page))?.text, /invalid current_direction = NaN: must be a finite number/);
  assert.deepEqual(await marked(page), ['current_direction']);
  await setInput(page, '#current-direction', '90');
  await setInput(page, '#current-speed', '0');
  assert.equal(await message(page), null);
  assert.deepEqual(await marked(page), []);
  assert.equal(await page.getAttribute('#track', 'data-current'), '');
  assert.equal(await arrowOnTrack(page), null);
  assert.deepEqual(errors, []);
  await page.close();
});

test('compare view under a current: the crab angle of each law, and the estimate of the current beside the observer', async () => {
  const current = { current_speed: 0.2, current_direction: Math.PI / 2 };
  const paper = nativeRun({ current });
  const comp = nativeRun({ controller: 'compensated', current });
  const { page, errors } = await openPage();
  await setInput(page, '#current-speed', '0.2');
  await setInput(page, '#current-direction', '90');
  assert.equal(await message(page), null);
  // The current set in the one-run view goes with the configuration to the
  // two new runs: both laws are in the same water; the arrow is drawn once.
  await page.selectOption('#view', 'compare');
  assert.deepEqual(
    await page.evaluate(() => window.auvApp.loop.runs.map((r) => [r.law, r.sim.currentSpeed, r.sim.currentDirection])),
    [
      ['backstepping', 0.2, Math.PI / 2],
      ['compensated', 0.2, Math.PI / 2],
    ],
  );
  assert.equal(await page.getAttribute('#track', 'data-current'), `0.2 ${Math.PI / 2}`);
  await runToEnd(page);
  for (const [run, native] of [
    [0, paper],
    [1, comp],
  ]) {
    const crab = await readout(page, 'crab_angle', run);
    const want = (native.current.crab_angle * 180) / Math.PI;
    assert.ok(Math.abs(crab - want) <= 1e-5 * Math.abs(want), `run ${run}: crab angle ${crab}, native ${want} deg`);
    assert.ok(crab > 5, `run ${run}: crab angle ${crab} deg`);
  }
  // The paper's law is carried off the circle; the compensated law finds
  // the current (0.2 m/s towards +y; the heading turns, which tells it from
  // a body force) and stays on it.
  assert.ok((await readout(page, 'pos_error', 0)) > 1, 'the paper law keeps an error');
  assert.ok((await readout(page, 'pos_error', 1)) < 1e-3, 'the compensated law removes it');
  for (const name of ['current_x_hat', 'current_y_hat']) {
    assert.equal(await page.textContent(`[data-readout="${name}"][data-run="0"]`), '—');
    assert.equal(await page.locator(`[data-readout="${name}"][data-run="1"]`).isVisible(), true, name);
    assert.equal(await readout(page, name, 1), Number(comp.current[name].toPrecision(6)), name);
  }
  assert.ok(Math.abs(await readout(page, 'current_x_hat', 1)) < 0.005);
  assert.ok(Math.abs((await readout(page, 'current_y_hat', 1)) - 0.2) < 0.005);
  assert.equal((await arrowOnTrack(page)).hidden, 0);
  assert.deepEqual(errors, []);
  await page.close();
});

test('compare view: both laws on the same scenario, two trails and two curves per plot, both to t = 500 s', async () => {
  const paper = nativeRun({ disturbance: [5, 5, 2] });
  const comp = nativeRun({ controller: 'compensated', disturbance: [5, 5, 2] });
  const { page, errors } = await openPage();
  await page.check('#dist-on');
  await page.selectOption('#view', 'compare');
  assert.equal(await state(page), 'ready');
  assert.equal(await page.locator('#controller').isVisible(), false);
  assert.deepEqual(
    (await runStates(page)).map((r) => r.law),
    ['backstepping', 'compensated'],
  );
  assert.equal(await page.textContent('#legend-run-0'), 'backstepping');
  assert.equal(await page.textContent('#legend-run-1'), 'compensated');
  await runToEnd(page);
  assert.deepEqual(await runStates(page), [
    { law: 'backstepping', state: 'finished', t: 500 },
    { law: 'compensated', state: 'finished', t: 500 },
  ]);
  // Readouts side by side: each the native run of its law.
  for (const [run, native] of [
    [0, paper],
    [1, comp],
  ]) {
    for (const name of READOUTS) {
      const shown = await readout(page, name, run);
      const want = native.current[name];
      assert.ok(
        Math.abs(shown - want) <= 1e-5 * Math.abs(want) + 1e-9,
        `run ${run} ${name}: page ${shown}, native ${want}`,
      );
    }
  }
  assert.ok((await readout(page, 'pos_error', 0)) > 1, 'the paper law keeps its error');
  assert.ok((await readout(page, 'pos_error', 1)) < 0.01, 'the compensated law removes it');
  assert.equal(await page.textContent('[data-readout="tau_dis_u_hat"][data-run="0"]'), '—');
  assert.equal(await readout(page, 'tau_dis_u_hat', 1), Number(comp.current.tau_dis_u_hat.toPrecision(6)));
  // Two trails in their colours, both gone round the circle.
  assert.equal(await page.getAttribute('#track', 'data-trails'), '2');
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'track-compare.png') });
  const t = await pixelStats(page, png, { a: TRAIL_RGB, b: TRAIL2_RGB });
  for (const k of ['a', 'b']) {
    assert.ok(t[k].x1 - t[k].x0 > 0.5 * t.width, `trail ${k} width ${t[k].x1 - t[k].x0} of ${t.width}`);
  }
  // Two curves of each quantity in each plot: named by the plot, and drawn
  // in both colours.
  const wanted = {
    '#plot-pos': ['x_e', 'y_e'],
    '#plot-psi': ['psi_e'],
    '#plot-rpm': ['n_p', 'n_s'],
  };
  for (const id of PLOTS) {
    const curves = (await page.getAttribute(id, 'data-curves')).split(',');
    assert.deepEqual(
      curves,
      ['backstepping', 'compensated'].flatMap((law) => wanted[id].map((f) => `${law}:${f}`)),
      id,
    );
    const shot = await page.locator(id).screenshot({ path: join(SHOTS, `compare-${id.slice(1)}.png`) });
    const p = await pixelStats(page, shot, { a: TRAIL_RGB, b: TRAIL2_RGB });
    // Both colours are drawn (a converged curve may lie on a pixel
    // boundary and be antialiased out of the colour match over part of the
    // run, so only its presence is checked here; data-curves names it).
    for (const k of ['a', 'b']) {
      assert.ok(
        p[k].count > 50 && p[k].x1 - p[k].x0 > 0.1 * (p.width - 68),
        `${id} curve ${k}: ${JSON.stringify(p[k])}`,
      );
    }
  }
  // Download: one file, a `law` column before the frame fields.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
  assert.match(download.suggestedFilename(), /^auv-circle-compare-t500\.0s\.csv$/);
  const csv = (await readFile(await download.path(), 'utf8')).trim().split('\n');
  const header = csv[0].split(',');
  assert.deepEqual(header, ['law', ...(await loadWasm()).frameFields()]);
  assert.equal(csv.length, 1 + 2 * 5001);
  const rows = csv.slice(1).map((line) => line.split(','));
  assert.deepEqual([...new Set(rows.map((r) => r[0]))], ['backstepping', 'compensated']);
  const last = (law) =>
    Object.fromEntries(
      rows
        .filter((r) => r[0] === law)
        .at(-1)
        .map((v, i) => [header[i], v]),
    );
  assert.equal(Number(last('backstepping').pos_error), paper.current.pos_error);
  assert.equal(Number(last('compensated').pos_error), comp.current.pos_error);
  // Back to one run: the chosen controller alone, the single CSV.
  await page.selectOption('#view', 'single');
  assert.deepEqual(
    (await runStates(page)).map((r) => r.law),
    ['backstepping'],
  );
  assert.equal(await page.getAttribute('#plot-pos', 'data-curves'), '');
  assert.deepEqual(errors, []);
  await page.close();
});

test('compare view: a stop of one law at its margin is reported for it, the other runs on', async () => {
  // With K2 = 2 and the paper disturbance, the compensated law stops at its
  // margin on the circle and the paper's law does not.
  const config = { gains: { K2: 2 }, disturbance: [5, 5, 2] };
  const paper = nativeRun(config);
  const comp = nativeRun({ ...config, controller: 'compensated' });
  assert.equal(paper.error, null);
  assert.equal(comp.error?.kind, 'margin');
  const { page, errors } = await openPage();
  await page.check('#dist-on');
  await page.click('#gains-printed');
  await page.selectOption('#view', 'compare');
  await runToEnd(page);
  const runs = await runStates(page);
  assert.deepEqual(
    runs.map((r) => [r.law, r.state]),
    [
      ['backstepping', 'finished'],
      ['compensated', 'stopped'],
    ],
  );
  assert.equal(runs[0].t, 500);
  assert.equal(runs[1].t, Number(comp.t.toFixed(2)));
  const m = await message(page);
  assert.equal(m?.kind, 'margin');
  assert.ok(m.text.startsWith('compensated: The controller stopped at its margin'), m.text);
  assert.ok(
    m.text.includes(`K2 = 2 is too large at this speed: D_r vanishes at K2 = ${comp.error.k2Bound.toFixed(3)}`),
    m.text,
  );
  assert.match(await page.textContent('#status'), /The compensated run stopped at t = \d+\.\d\d s\./);
  assert.equal(await readout(page, 't', 0), 500);
  assert.equal(await readout(page, 't', 1), comp.current.t);
  assert.ok(Math.abs((await readout(page, 'pos_error', 0)) - paper.current.pos_error) < 1e-5);
  // The stopped run's trail is kept up to its stop.
  assert.equal(await page.getAttribute('#track', 'data-trails'), '2');
  // A lower K2 lets the stopped run go on to the end.
  await page.click('#gains-default');
  assert.equal(await message(page), null);
  assert.equal(await state(page), 'paused');
  await runToEnd(page);
  assert.deepEqual(
    (await runStates(page)).map((r) => [r.state, r.t]),
    [
      ['finished', 500],
      ['finished', 500],
    ],
  );
  assert.deepEqual(errors, []);
  await page.close();
});

test('at a device pixel ratio of 2 the canvases have twice their CSS size in pixels, lines where expected', async () => {
  // The CSS size at a ratio of 1, in the test's own browser.
  const { page: page1 } = await openPage();
  const size1 = await page1.evaluate(() =>
    [...document.querySelectorAll('canvas')].map((c) => [c.id, c.clientWidth, c.clientHeight, c.width, c.height]),
  );
  await page1.close();
  for (const [id, w, h, bw, bh] of size1) assert.deepEqual([bw, bh], [w, h], `${id} at ratio 1`);

  const hidpi = await launchBrowser({ deviceScaleFactor: 2 });
  try {
    const page = await hidpi.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // Keep the media queries the page makes: headless chromium sends no
    // change event when the ratio is overridden below, so the test sends it.
    await page.addInitScript(() => {
      const matchMedia = window.matchMedia.bind(window);
      window.testQueries = [];
      window.matchMedia = (q) => {
        const list = matchMedia(q);
        window.testQueries.push(list);
        return list;
      };
    });
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.state === 'ready');
    assert.equal(await page.evaluate(() => window.devicePixelRatio), 2);
    const size2 = await page.evaluate(() =>
      [...document.querySelectorAll('canvas')].map((c) => [c.id, c.clientWidth, c.clientHeight, c.width, c.height]),
    );
    assert.equal(size2.length, 4);
    for (const [i, [id, w, h, bw, bh]] of size2.entries()) {
      assert.deepEqual([w, h], size1[i].slice(1, 3), `${id}: the same CSS size`);
      assert.deepEqual([bw, bh], [2 * w, 2 * h], `${id}: backing store twice the CSS size`);
    }
    // Where the page says it drew, before the trail covers the path: the
    // reference path at the view's own screen points (CSS px) times 2, and
    // each plot's frame at its left edge, read from the backing store.
    const found = await page.evaluate(async () => {
      const { PAD } = await import('./js/plot.js');
      const app = window.auvApp;
      const near = (canvas, x, y, rgb, r = 1) => {
        const d = canvas.getContext('2d').getImageData(Math.round(x) - r, Math.round(y) - r, 2 * r + 1, 2 * r + 1).data;
        for (let i = 0; i < d.length; i += 4) {
          if (
            d[i + 3] > 200 &&
            Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 60
          )
            return true;
        }
        return false;
      };
      const view = app.view;
      const track = view.canvas;
      const path = view.path;
      let onPath = 0;
      let samples = 0;
      let offPath = 0;
      const blue = [0x1f, 0x6f, 0xd1];
      // From the second sample on: the hull covers the path at the start.
      for (let i = 2 * 97; i + 3 < path.length; i += 2 * 97) {
        const [x, y] = view.toScreen(path[i], path[i + 1]);
        const [x2, y2] = view.toScreen(path[i + 2], path[i + 3]);
        samples++;
        if (near(track, 2 * x, 2 * y, blue)) onPath++;
        // 4 CSS px to either side of the path: no path colour (a 2 px line
        // drawn at the ratio is 4 device px wide, 2 either side).
        const len = Math.hypot(x2 - x, y2 - y) || 1;
        const [nx, ny] = [-(y2 - y) / len, (x2 - x) / len];
        if (
          near(track, 2 * (x + 4 * nx), 2 * (y + 4 * ny), blue, 0) ||
          near(track, 2 * (x - 4 * nx), 2 * (y - 4 * ny), blue, 0)
        )
          offPath++;
      }
      const frames = [...document.querySelectorAll('#plots canvas')].map((c) => {
        const rows = [0.3, 0.5, 0.7].map((f) => 2 * (PAD.top + f * (c.clientHeight - PAD.top - PAD.bottom)));
        return rows.every((y) => near(c, 2 * PAD.left - 0.5, y, [0x9a, 0xa3, 0xad], 1));
      });
      return { onPath, samples, offPath, frames };
    });
    assert.ok(
      found.samples > 10 && found.onPath === found.samples,
      `path at ${found.onPath} of ${found.samples} points`,
    );
    assert.equal(found.offPath, 0);
    assert.deepEqual(found.frames, [true, true, true]);
    // The trail is drawn too, at full resolution.
    await runToEnd(page);
    const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'track-dpr2.png') });
    const s = await pixelStats(page, png, { trail: TRAIL_RGB });
    // The screenshot is at the ratio too: the backing store and its 1 CSS px border.
    assert.equal(s.width, size2[0][3] + 4);
    assert.ok(s.trail.x1 - s.trail.x0 > 0.5 * s.width, `trail width ${s.trail.x1 - s.trail.x0} of ${s.width}`);
    // A change of the ratio (another screen) redraws at the new one.
    const cdp = await hidpi.context.newCDPSession(page);
    await cdp.send('Emulation.setDeviceMetricsOverride', {
      width: 1400,
      height: 1000,
      deviceScaleFactor: 1,
      mobile: false,
    });
    assert.equal(await page.evaluate(() => window.devicePixelRatio), 1);
    assert.deepEqual(await page.evaluate(() => window.testQueries.map((q) => [q.media, q.matches])), [
      ['(resolution: 2dppx)', false],
    ]);
    await page.evaluate(() => window.testQueries[0].dispatchEvent(new Event('change')));
    await page.waitForFunction(() => [...document.querySelectorAll('canvas')].every((c) => c.width === c.clientWidth));
    // And it watches the new ratio.
    assert.deepEqual(await page.evaluate(() => window.testQueries.map((q) => q.media)), [
      '(resolution: 2dppx)',
      '(resolution: 1dppx)',
    ]);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await hidpi.close();
  }
});

// ---- the waypoint mission ----------------------------------------------------

const WAYPOINT_RGB = [0x2b, 0x8a, 0x3e];
const BAD_RGB = [0xb4, 0x23, 0x18];

/** The canvas point (page CSS px) of the world point (m), in the view as it is now. */
async function screenOf(page, x, y) {
  return page.evaluate(
    ([x, y]) => {
      const view = window.auvApp.view;
      const [px, py] = view.toScreen(x, y);
      const r = view.canvas.getBoundingClientRect();
      return [r.left + view.canvas.clientLeft + px, r.top + view.canvas.clientTop + py];
    },
    [x, y],
  );
}

/** Two animation frames: what an edit changed is drawn, the view fitted anew. */
const drawn = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** Clicks the track at the world point (m), then lets the page draw. */
async function clickTrack(page, x, y) {
  const [px, py] = await screenOf(page, x, y);
  await page.mouse.click(px, py);
  await drawn(page);
}

const waypoints = (page) => page.evaluate(() => window.auvApp.editor.points);
const track = (page) => page.evaluate(() => ({ ...document.querySelector('#track').dataset }));

/** Each waypoint within 0.3 m (a click snaps to 0.1 m of where it lands) of the one wanted. */
function assertNear(got, want) {
  assert.equal(got.length, want.length, JSON.stringify(got));
  got.forEach(([x, y], i) => {
    assert.ok(Math.hypot(x - want[i][0], y - want[i][1]) < 0.3, `waypoint ${i}: ${x}, ${y}`);
  });
}

test('a mission made by clicking, dragging and removing: planned path drawn, tracked well under 1 mm, as natively', async () => {
  const { page, errors } = await openPage();
  await page.selectOption('#scenario', 'waypoints');
  await drawn(page);
  assert.equal(await page.evaluate(() => document.body.dataset.mission), 'on');
  assert.equal(await page.isDisabled('#play'), true, 'no mission to run yet');
  assert.match(await page.textContent('#status'), /add waypoints/);
  // Four clicks on the track: 100 m east, 60 m north, 60 m west.
  const want = [
    [0, 0],
    [100, 0],
    [100, 60],
    [40, 60],
  ];
  for (const [x, y] of want) await clickTrack(page, x, y);
  // A fifth, selected as it is added; "Remove selected" removes it.
  await clickTrack(page, 40, 110);
  assert.equal((await waypoints(page)).length, 5);
  assert.equal((await track(page)).selected, '4');
  await page.click('#wp-remove');
  await drawn(page);
  assertNear(await waypoints(page), want);
  // Drag the third from (100, 60) to (100, 80).
  const [ax, ay] = await screenOf(page, 100, 60);
  const [bx, by] = await screenOf(page, 100, 80);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(ax + ((bx - ax) * i) / 5, ay + ((by - ay) * i) / 5);
  await page.mouse.up();
  await drawn(page);
  want[2] = [100, 80];
  const points = await waypoints(page);
  assertNear(points.slice(0, 2), want.slice(0, 2));
  assert.ok(Math.abs(points[2][0] - 100) < 0.3 && Math.abs(points[2][1] - 80) < 0.5, `dragged to ${points[2]}`);
  assert.equal(await page.textContent('#wp-count'), '4');
  assert.equal(await message(page), null);
  // The run follows the mission; its planned path is drawn before it runs.
  const config = await page.evaluate(() => window.auvApp.sim.config);
  assert.deepEqual(config.waypoints.points, points);
  const plan = await page.evaluate((m) => window.auvApp.wasm.plannedPath(m, 0.2).arrivalTime, config.waypoints);
  assert.equal(config.duration, Math.ceil(plan) + 30);
  assert.ok(Number((await track(page)).pathPoints) > 1000, JSON.stringify(await track(page)));
  assert.equal((await track(page)).waypoints, '4');
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'mission-ready.png') });
  const s = await pixelStats(page, png, { path: PATH_RGB, waypoint: WAYPOINT_RGB, bad: BAD_RGB });
  assert.ok(s.path.count > 500, `path pixels ${s.path.count}`);
  assert.ok(s.waypoint.count > 4 * 20, `waypoint pixels ${s.waypoint.count}`);
  assert.ok(s.bad.count < 5, `refusal pixels ${s.bad.count}`);
  // The mission is in the URL, as it is.
  const hash = await page.evaluate(() => location.hash);
  assert.equal(hash, `#wp=${points.map((p) => p.join(',')).join(';')}&v=1`);
  // Run it: the paper's law keeps the error under 1e-4 m all along.
  const native = nativeRun({ waypoints: config.waypoints, duration: config.duration });
  await runToEnd(page);
  const worst = await page.evaluate(() => {
    const h = window.auvApp.loop.runs[0].history;
    let w = 0;
    for (let i = 0; i < h.length; i++) w = Math.max(w, h.get(i, 'pos_error'));
    return { w, n: h.length };
  });
  assert.ok(worst.n > 2000 && worst.w < 1e-4, `largest position error ${worst.w} m over ${worst.n} frames`);
  const r = await readouts(page);
  assert.equal(r.t, config.duration);
  assertMatchesNative(r, native);
  // Past the last waypoint the last leg goes on: leg 3, the module's.
  assert.equal(await page.textContent('#wp-leg'), '3');
  // The trail is drawn with the path under it.
  const after = await pixelStats(page, await page.locator('#track').screenshot(), { trail: TRAIL_RGB });
  assert.ok(after.trail.count > 500, `trail pixels ${after.trail.count}`);
  // Clear all empties the mission: nothing to run, the URL says so.
  await page.click('#wp-clear');
  assert.deepEqual(await waypoints(page), []);
  assert.equal(await page.evaluate(() => location.hash), '#wp=&v=1');
  // Back to a preset: the circle again, for 500 s, the URL without a mission.
  await page.selectOption('#scenario', 'circle');
  assert.equal(await page.evaluate(() => window.auvApp.sim.duration), 500);
  assert.equal(await page.evaluate(() => window.auvApp.sim.config.waypoints), undefined);
  assert.equal(await page.evaluate(() => location.hash), '');
  assert.equal((await track(page)).waypoints, '');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a five-point mission clicked at generic angles runs to its end with either law (it stopped at 1.01 s)', async () => {
  const { page, errors } = await openPage();
  await page.selectOption('#scenario', 'waypoints');
  await drawn(page);
  // No leg along an axis or a diagonal.
  for (const [x, y] of [
    [3, 7],
    [97, 21],
    [128, 83],
    [61, 118],
    [12, 70],
  ])
    await clickTrack(page, x, y);
  assert.equal((await waypoints(page)).length, 5);
  for (const law of ['backstepping', 'compensated']) {
    await page.selectOption('#controller', law);
    await page.click('#reset');
    const duration = await page.evaluate(() => window.auvApp.sim.duration);
    await runToEnd(page);
    assert.equal(await message(page), null, law);
    const r = await readouts(page);
    assert.equal(r.t, duration, law);
    assert.ok(r.pos_error < 1e-4, `${law}: position error ${r.pos_error} m at the end`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a link with a mission restores it; survey and zigzag start from the core; a refused mission is marked at its waypoint', async () => {
  const page = await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${url}#wp=0,0;100,0;100,60&v=0.8&R=8`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.equal(await page.inputValue('#scenario'), 'waypoints');
  const config = await page.evaluate(() => window.auvApp.sim.config);
  assert.deepEqual(config.waypoints, {
    points: [
      [0, 0],
      [100, 0],
      [100, 60],
    ],
    cruise_speed: 0.8,
    turn_radius: 8,
  });
  assert.equal(await page.inputValue('#wp-speed'), '0.8');
  assert.equal(await page.inputValue('#wp-radius'), '8');
  assert.equal(await page.isDisabled('#play'), false);
  assert.ok(Number((await track(page)).pathPoints) > 1000);
  assert.equal(await page.evaluate(() => location.hash), '#wp=0,0;100,0;100,60&v=0.8&R=8');
  // Two waypoints too close (a link pasted in): refused at the fourth,
  // marked on the track and named in the message; the run keeps the last
  // accepted mission.
  await page.evaluate(() => {
    location.hash = '#wp=0,0;100,0;100,60;100,61&v=0.8&R=8';
  });
  await page.waitForFunction(() => document.querySelector('#track').dataset.invalidWaypoint === '3');
  const m = await message(page);
  assert.equal(m.kind, 'input');
  assert.match(m.text, /^Mission refused at waypoint 4 \(marked on the track\): invalid waypoints\[3\] = 1: /);
  assert.deepEqual((await page.evaluate(() => window.auvApp.sim.config)).waypoints.points, config.waypoints.points);
  assert.equal((await waypoints(page)).length, 4);
  const png = await page.locator('#track').screenshot({ path: join(SHOTS, 'mission-refused.png') });
  const s = await pixelStats(page, png, { bad: BAD_RGB });
  assert.ok(s.bad.count > 20, `refusal pixels ${s.bad.count}`);
  // A turn sharper than 150 deg is refused at its corner, and 65
  // waypoints as a whole (no waypoint marked).
  await page.evaluate(() => {
    location.hash = '#wp=0,0;100,0;0,20&v=1';
  });
  await page.waitForFunction(() => document.querySelector('#track').dataset.invalidWaypoint === '1');
  assert.match((await message(page)).text, /^Mission refused at waypoint 2 .*invalid waypoints\[1\] = 168\.\d+/);
  const many = Array.from({ length: 65 }, (_, i) => `${100 * i},0`).join(';');
  await page.evaluate((many) => {
    location.hash = `#wp=${many}&v=1`;
  }, many);
  await page.waitForFunction(() => document.querySelector('#track').dataset.waypoints === '65');
  assert.equal((await track(page)).invalidWaypoint, '');
  assert.match((await message(page)).text, /^Mission refused: invalid waypoints = 65: /);
  assert.deepEqual((await page.evaluate(() => window.auvApp.sim.config)).waypoints.points, config.waypoints.points);
  await page.evaluate(() => {
    location.hash = '#wp=0,0;100,0;100,60;100,61&v=0.8&R=8';
  });
  await page.waitForFunction(() => document.querySelector('#track').dataset.invalidWaypoint === '3');
  // Select the marked waypoint on the track and remove it: accepted again.
  await clickTrack(page, 100, 61);
  assert.equal((await track(page)).selected, '3');
  await page.click('#wp-remove');
  assert.equal(await message(page), null);
  assert.equal((await track(page)).invalidWaypoint, '');
  // A speed the core refuses marks its input, by its public name.
  await page.fill('#wp-speed', '3');
  await page.dispatchEvent('#wp-speed', 'change');
  assert.equal(await page.getAttribute('#wp-speed', 'aria-invalid'), 'true');
  assert.match((await message(page)).text, /invalid cruise_speed = 3/);
  await page.fill('#wp-speed', '1');
  await page.dispatchEvent('#wp-speed', 'change');
  assert.equal(await page.getAttribute('#wp-speed', 'aria-invalid'), null);
  assert.equal(await message(page), null);
  // The core's missions as starting points.
  const wasm = await loadWasm();
  for (const preset of wasm.missionPresets()) {
    await page.click(`#wp-preset-${preset.name}`);
    assert.deepEqual(await waypoints(page), preset.points);
    assert.equal(await page.textContent('#wp-count'), String(preset.points.length));
    const c = await page.evaluate(() => window.auvApp.sim.config);
    assert.deepEqual(c.waypoints.points, preset.points);
    assert.match(await page.textContent('#status'), new RegExp(`^Mission of ${preset.points.length} waypoints`));
  }
  // Its link opens the same mission in a new page.
  const link = await page.evaluate(() => location.href);
  const other = await browser.context.newPage();
  await other.goto(link);
  await other.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.deepEqual(await waypoints(other), wasm.missionPresets().at(-1).points);
  await other.close();
  assert.deepEqual(errors, []);
  await page.close();
});
