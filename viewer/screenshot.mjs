// A screenshot of the viewer in headless Chromium (Debian's, through playwright-core):
// serves WWW and the solution on 127.0.0.1, opens the page without its panels at the
// given size and camera, waits for the first frame, writes the canvas as a PNG, and
// prints the values the page gives for the surface at the image's centre.
//
//   node screenshot.mjs WWW SOLUTION.glb OUT.png WIDTH HEIGHT [CAMERA] [MODE] [KEY=VALUE ...]
//       (run where node_modules holds playwright-core; CHROMIUM overrides /usr/bin/chromium;
//       KEY=VALUE: more of the page's URL parameters, such as absolute=1)
//
// WebGL runs on SwiftShader, Chromium's CPU rasteriser: no GPU is needed.

import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(path.join(process.cwd(), 'package.json'));
const { chromium } = require('playwright-core');

const [www, solution, out, width, height, camera, mode, ...more] = process.argv.slice(2);
const types = { '.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary' };
const server = createServer(async (req, res) => {
  const url = new URL(req.url, 'http://localhost');
  const file = url.pathname === '/solution.glb' ? solution : path.join(www, path.normalize(url.pathname === '/' ? '/index.html' : url.pathname));
  try {
    const body = await readFile(file);
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] ?? 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const { port } = server.address();

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox'],
});
let status = 0;
try {
  const page = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
  const messages = [];
  page.on('console', (m) => messages.push(`console ${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => messages.push(`page error: ${e.message}`));
  const query = new URLSearchParams({ solution: 'solution.glb', ui: '0', width, height });
  if (camera) query.set('camera', camera);
  if (mode) query.set('mode', mode);
  for (const kv of more) query.set(kv.slice(0, kv.indexOf('=')), kv.slice(kv.indexOf('=') + 1));
  await page.goto(`http://127.0.0.1:${port}/?${query}`);
  await page.waitForFunction(() => window.qmcradReady || window.qmcradError, null, { timeout: 120000 });
  const err = await page.evaluate(() => window.qmcradError);
  if (err) throw new Error(err);
  // Two more frames, so that the one captured is complete.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.locator('#view').screenshot({ path: out });
  console.log(`screenshot: ${out} (${width} x ${height})`);
  // The exposure and what the frame shows (window.qmcradShown).
  console.log(`shown: ${JSON.stringify(await page.evaluate(() => window.qmcradShown()))}`);
  // What the page says of the surface at the image's centre.
  const probe = await page.evaluate(([x, y]) => window.qmcradProbe(x, y), [Number(width) / 2, Number(height) / 2]);
  console.log(`probe at the centre: ${probe === null ? 'nothing' : probe.replaceAll('\n', '; ')}`);
  // The jump across T-junctions against that across ordinary edges (window.qmcradSeams).
  const seams = await page.evaluate(() => window.qmcradSeams());
  console.log(`seams: ${JSON.stringify(seams)}`);
  for (const m of messages) if (!m.startsWith('console log')) console.log(m);
} catch (e) {
  console.log(`screenshot: FAIL: ${e.message}`);
  status = 1;
} finally {
  await browser.close();
  server.close();
}
process.exit(status);
