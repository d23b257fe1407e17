// Renders a recording's Foxglove 3D scene to a PNG in the machine's headless Chromium
// (playwright-core): node scene.mjs <scene.json> <out.png> [label]. scene.json is
// tests/python/foxglove_scene.py's output; scene/ draws it with three.js (the vendored copy
// twin-core's web page uses). Prints one JSON document: what was drawn and the picture's
// non-background fraction and colour count; exits non-zero when a step fails.
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';

const [sceneJson, shot, label] = process.argv.slice(2);
if (!sceneJson || !shot) {
  console.error('usage: node scene.mjs <scene.json> <out.png> [label]');
  process.exit(2);
}
const here = dirname(fileURLToPath(import.meta.url));
const vendor = join(here, '../../twin-core/web/vendor');
const files = { '/': join(here, 'scene/index.html'), '/scene.js': join(here, 'scene/scene.js'), '/scene.json': sceneJson };
const server = createServer((req, res) => {
  const path = new URL(req.url, 'http://x').pathname;
  if (path === '/favicon.ico') { res.writeHead(204).end(); return; }
  let file = files[path];
  if (!file && path.startsWith('/vendor/')) file = join(vendor, normalize(path.slice('/vendor/'.length)).replace(/^(\.\.[/\\])+/, ''));
  try {
    const body = readFileSync(file);
    const type = path.endsWith('.js') ? 'text/javascript' : path.endsWith('.json') ? 'application/json' : 'text/html';
    res.writeHead(200, { 'content-type': type }).end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const url = `http://127.0.0.1:${server.address().port}/?label=${encodeURIComponent(label || '')}`;
const out = { console_errors: [] };
let browser;
try {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('console', (m) => { if (m.type() === 'error') out.console_errors.push(m.text()); });
  page.on('pageerror', (e) => out.console_errors.push(String(e)));
  await page.goto(url);
  out.drawn = await (await page.waitForFunction(() => window.sceneDrawn, null, { timeout: 60000 })).jsonValue();
  await page.screenshot({ path: shot });
  const png = PNG.sync.read(readFileSync(shot));
  const bg = [0x16, 0x16, 0x1c];
  let other = 0;
  const colours = new Set();
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 24) other += 1;
    colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3));
  }
  out.picture = { width: png.width, height: png.height, non_background_fraction: other / (png.data.length / 4), colours: colours.size };
  console.log(JSON.stringify(out));
} catch (e) {
  out.failed = String(e && e.stack ? e.stack : e);
  console.log(JSON.stringify(out));
  process.exitCode = 1;
} finally {
  if (browser) await browser.close().catch(() => {});
  server.close();
}
