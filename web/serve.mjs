// A static file server for the built page, on 127.0.0.1 only.
//
//   node web/serve.mjs DIR [--port N] [--seconds S]
//
// Serves DIR (normally dist/web) until Ctrl-C, or for S seconds. If the port
// is taken, another free one is used. The tests import `serve` and close
// the server themselves.

import { readFile, stat } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.csv': 'text/csv',
};

/**
 * Serves `dir` on 127.0.0.1:`port` (0: any free port).
 * @returns {Promise<{server: import('node:http').Server, url: string}>}
 */
export async function serve(dir, port = 0) {
  const root = resolve(dir);
  await stat(join(root, 'index.html')); // fail early when the page is not built
  const server = createServer(async (req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end();
      return;
    }
    let path;
    try {
      path = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    } catch {
      res.writeHead(400).end();
      return;
    }
    if (path.endsWith('/')) path += 'index.html';
    const file = resolve(root, `.${path}`);
    if (file !== root && !file.startsWith(root + sep)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        'Content-Length': body.length,
        'Cache-Control': 'no-store',
      });
      res.end(req.method === 'HEAD' ? undefined : body);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found\n');
    }
  });
  const listen = (p) =>
    new Promise((ok, fail) => {
      server.once('error', fail);
      server.listen(p, '127.0.0.1', () => {
        server.off('error', fail);
        ok();
      });
    });
  try {
    await listen(port);
  } catch (e) {
    if (e.code !== 'EADDRINUSE' || port === 0) throw e;
    await listen(0);
  }
  const { port: actual } = server.address();
  return { server, url: `http://127.0.0.1:${actual}/` };
}

async function cli(argv) {
  const args = { dir: null, port: 8000, seconds: 0 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--port') args.port = Number(argv[++i]);
    else if (a === '--seconds') args.seconds = Number(argv[++i]);
    else if (!a.startsWith('--') && args.dir === null) args.dir = a;
    else throw new Error(`unknown argument ${a}`);
  }
  if (args.dir === null || !Number.isInteger(args.port) || !(args.seconds >= 0)) {
    throw new Error('usage: node web/serve.mjs DIR [--port N] [--seconds S]');
  }
  const { server, url } = await serve(args.dir, args.port);
  if (args.seconds > 0) {
    console.log(`Open ${url} (serving ${args.dir} for ${args.seconds} s; make serve keeps it up until Ctrl-C)`);
    // setTimeout holds at most 2^31 - 1 ms (24.8 days).
    const ms = Math.min(args.seconds * 1000, 2 ** 31 - 1);
    setTimeout(() => {
      server.close();
      server.closeAllConnections();
    }, ms);
  } else {
    console.log(`Open ${url} (serving ${args.dir}; Ctrl-C stops)`);
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  cli(process.argv.slice(2)).catch((e) => {
    console.error(e.message);
    process.exit(1);
  });
}
