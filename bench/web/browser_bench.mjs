// The browser half of the web benchmark (bench/web/run.sh): serves SITE (bench/web/page/ with
// st/ and mt/ builds of bench_module.cpp and files/bunny.obj) on 127.0.0.1 at a free port, opens
// it in headless Chromium with puppeteer-core, and prints one JSON line per run with
// window.benchResult: first image time, frames per second while --kd changes every frame, and
// the worker's render time.
//
//   node bench/web/browser_bench.mjs SITE [--runs N] [--seconds S] [--chromium PATH]
//
// puppeteer-core is looked up from PUPPETEER_DIR (a folder holding node_modules/), else from
// apps/web/ (web-ci's lock file).
import { createRequire } from 'node:module';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? args[at + 1] : fallback;
};
const site = path.resolve(args[0] || '');
const runs = Number(option('--runs', 3));
const seconds = Number(option('--seconds', 4));
const chromium = option('--chromium', '/usr/lib/chromium/chromium');
const puppeteerDir = process.env.PUPPETEER_DIR || path.join(here, '..', '..', 'apps', 'web');
const puppeteer = createRequire(path.join(puppeteerDir, 'package.json'))('puppeteer-core');

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
                '.wasm': 'application/wasm', '.obj': 'text/plain' };

// isolated: the two headers that make the page cross-origin isolated (SharedArrayBuffer, so the
// threaded build); plain: none, as on an ordinary static host.
function serve(isolated) {
  const server = http.createServer((request, response) => {
    const url = new URL(request.url, 'http://127.0.0.1');
    const file = path.join(site, decodeURIComponent(url.pathname === '/' ? '/index.html' : url.pathname));
    if (!file.startsWith(site) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      response.writeHead(404);
      response.end();
      return;
    }
    const headers = { 'Content-Type': types[path.extname(file)] || 'application/octet-stream',
                      'Cache-Control': 'no-store' };
    if (isolated) {
      headers['Cross-Origin-Opener-Policy'] = 'same-origin';
      headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
    }
    response.writeHead(200, headers);
    fs.createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

async function once(browser, port, threaded) {
  // A new context each run: nothing cached from the run before (the compiled module included).
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  await page.goto(`http://127.0.0.1:${port}/?threaded=${threaded ? 1 : 0}&seconds=${seconds}`);
  await page.waitForFunction('window.benchResult !== undefined', { timeout: 120000 });
  const result = await page.evaluate('window.benchResult');
  await context.close();
  return result;
}

const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
                                          args: ['--no-sandbox'] });
try {
  for (const [isolated, threaded] of [[false, false], [true, false], [true, true]]) {
    const server = await serve(isolated);
    const port = server.address().port;
    for (let r = 0; r < runs; ++r) {
      const result = await once(browser, port, threaded);
      console.log(JSON.stringify({ isolated, asked: threaded ? 'threaded' : 'single', run: r, ...result }));
    }
    server.close();
  }
} finally {
  await browser.close();
}
