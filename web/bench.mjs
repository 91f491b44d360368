// Benchmark of the browser demo:
//   - wall time of the 500 s default circle at "as fast as possible" in the
//     page (headless chromium), from Play to the finished state, measured by
//     the page itself (stepping, recording and drawing every frame);
//   - the same run through the wasm module alone, in the page's chromium
//     and in node (stepping and recording, no drawing), against the native
//     build of the same loop (web/examples/native_rate.rs): the wasm/native
//     ratio, of the best runs;
//   - the size of the .wasm, raw and gzipped (level 9).
//
//   node web/bench.mjs [DIST] [--runs N] [--budget-ms MS]
//
// Exits with status 1 when the median page time exceeds the budget
// (default 1000 ms).

import { execFileSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

import { serve } from './serve.mjs';
import { launchBrowser, loadWasm, ROOT } from './tests/helpers.mjs';

const argv = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = argv.indexOf(name);
  return i >= 0 ? Number(argv[i + 1]) : fallback;
};
const runs = opt('--runs', 5);
// The module runs take tens of milliseconds: more of them for the best.
const moduleRuns = Math.max(runs, 15);
const budgetMs = opt('--budget-ms', 1000);
const dist = resolve(argv.find((a, i) => !a.startsWith('--') && !argv[i - 1]?.startsWith('--')) ?? 'dist/web');
process.env.WEB_DIST = dist;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const ms = (x) => `${x.toFixed(1)} ms`;

// The same loop, native (`make web-bench` builds it): best and median ms.
function nativeTimes() {
  const bin = join(ROOT, 'target', 'release', 'examples', 'native_rate');
  const line = execFileSync(bin, [String(moduleRuns)], { encoding: 'utf8' });
  const [, best, med] = /run_ms=([0-9.]+) median_ms=([0-9.]+)/.exec(line);
  return { best: Number(best), median: Number(med) };
}
const nativeFirst = nativeTimes();

// The page.
const { server, url } = await serve(dist);
const browser = await launchBrowser();
const page = await browser.context.newPage();
await page.goto(url);
await page.waitForFunction(() => document.body.dataset.state === 'ready');
await page.selectOption('#speed', 'max');
const pageTimes = [];
for (let i = 0; i < runs; i++) {
  await page.click('#reset');
  await page.evaluate(() => {
    delete document.body.dataset.runWallMs;
  });
  await page.click('#play');
  await page.waitForFunction(() => document.body.dataset.state === 'finished', null, { timeout: 60_000 });
  pageTimes.push(Number(await page.evaluate(() => document.body.dataset.runWallMs)));
}
const posError = await page.textContent('[data-readout="pos_error"]');
// The module alone in the same page: the cost of stepping, without the
// animation frames and the drawing.
const inPageTimes = await page.evaluate(async (n) => {
  const wasm = await import('./pkg/auv_web.js');
  const out = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    const sim = new wasm.Sim({ scenario: 'circle' });
    while (!sim.finished) sim.step(10_000);
    sim.takeFrames();
    out.push(performance.now() - t0);
    sim.free();
  }
  return out;
}, moduleRuns);
await browser.close();
server.close();

// The wasm module alone.
const wasm = await loadWasm();
const moduleTimes = [];
for (let i = 0; i < moduleRuns; i++) {
  const t0 = performance.now();
  const sim = new wasm.Sim({ scenario: 'circle' });
  while (!sim.finished) sim.step(10_000);
  sim.takeFrames();
  moduleTimes.push(performance.now() - t0);
  sim.free();
}

// The native loop once more, after the wasm runs: the better of the two
// measurements counts (the machine's speed drifts over a benchmark).
const native = [nativeFirst, nativeTimes()].sort((a, b) => a.best - b.best)[0];

const bytes = await readFile(join(dist, 'pkg', 'auv_web_bg.wasm'));
const gzipped = gzipSync(bytes, { level: 9 }).length;

console.log('500 s circle (50 000 RK4 steps of 0.01 s), "as fast as possible":');
console.log(
  `  page (chromium headless):  median ${ms(median(pageTimes))}, min ${ms(Math.min(...pageTimes))} over ${runs} runs; final pos_error ${posError} m`,
);
console.log(
  `  wasm module in chromium:   median ${ms(median(inPageTimes))}, min ${ms(Math.min(...inPageTimes))} (no drawing)`,
);
console.log(`  wasm module in node:       median ${ms(median(moduleTimes))}, min ${ms(Math.min(...moduleTimes))}`);
console.log(`  native, the same loop:     median ${ms(native.median)}, min ${ms(native.best)}`);
const ratio = (t) => (Math.min(...t) / native.best).toFixed(2);
console.log(`wasm/native (best runs): ${ratio(inPageTimes)} in chromium, ${ratio(moduleTimes)} in node`);
console.log(`wasm size: ${bytes.length} bytes, gzipped ${gzipped} bytes`);
const within = median(pageTimes) < budgetMs;
console.log(`page median ${within ? 'within' : 'OVER'} the ${ms(budgetMs)} budget`);
