// Shared by the tests and the benchmark: where things are, Debian's
// chromium driven by playwright-core, the wasm module loaded in node, and
// the native run of the same configuration.

import { spawnSync } from 'node:child_process';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));
export const DIST = resolve(process.env.WEB_DIST ?? join(ROOT, 'dist', 'web'));
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--disable-quic',
  '--disable-sync',
];

/**
 * Starts chromium headless with a fresh, empty profile; `options` are
 * further playwright context options (for instance `deviceScaleFactor`).
 * @returns {Promise<{context: import('playwright-core').BrowserContext, close: () => Promise<void>}>}
 */
export async function launchBrowser(options = {}) {
  const { chromium } = await import('playwright-core');
  const profile = await mkdtemp(join(tmpdir(), 'auv-web-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1400, height: 1000 },
    acceptDownloads: true,
    ...options,
  });
  return {
    context,
    close: async () => {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** The wasm module of the built page (dist/web/pkg), instantiated in node. */
export async function loadWasm() {
  const wasm = await import(pathToFileURL(join(DIST, 'pkg', 'auv_web.js')).href);
  const bytes = await readFile(join(DIST, 'pkg', 'auv_web_bg.wasm'));
  await wasm.default({ module_or_path: bytes });
  return wasm;
}

/**
 * Runs `config` natively (web/examples/native_run.rs, the same Runner the
 * wasm module wraps) and returns its JSON: {t, state, current, error[, frames]}.
 */
export function nativeRun(config, { frames = false } = {}) {
  const args = ['run', '-q', '--release', '-p', 'auv-web', '--example', 'native_run', '--', JSON.stringify(config)];
  if (frames) args.push('--frames');
  const out = spawnSync('cargo', args, { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (out.status !== 0) {
    throw new Error(`native run of ${JSON.stringify(config)} failed:\n${out.stderr}`);
  }
  return JSON.parse(out.stdout);
}
