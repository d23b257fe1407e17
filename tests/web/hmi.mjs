// Drives twin-core's web page in the machine's headless Chromium (playwright-core, no
// downloaded browser): node hmi.mjs <url> <arm robot> <jackal> <fleet size> <screenshot.png>
// [<second arm>] [<operator token>] (a robot of another arm kind: its view, its 3D model and a
// plan; the token logs in on the page's login form first).
// node hmi.mjs meshes <url> <robot>[,<robot>...] <screenshot.png> [<operator token>]: the
// overview's 3D view of those robots drawn from their models' mesh files: waits until every
// mesh the view requested for each is drawn or failed, then reports the /meshes/ responses,
// the view's description of each robot (View3D.describe: mesh counts, per link its meshes,
// own materials, box in the link frame), the view's errors for meshes it could not draw
// (mesh_errors, not console_errors) and the canvas; then presses E-STOP for the first robot
// and reports its description again once the page shows the e-stop (estopped).
// Prints one JSON document with what it saw; exits non-zero, naming the step, when a step fails.
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const meshesMode = process.argv[2] === 'meshes';
const [url, arm, jackal, fleetSize, shot, secondArm, token] = meshesMode
  ? [process.argv[3], process.argv[4], '-', String((process.argv[4] || '').split(',').length), process.argv[5], undefined, process.argv[6]]
  : process.argv.slice(2);
if (!url || !arm || !jackal || !fleetSize || !shot) {
  console.error('usage: node hmi.mjs <url> <arm robot> <jackal> <fleet size> <screenshot.png> [<second arm>] [<token>]\n'
    + '       node hmi.mjs meshes <url> <robot> <screenshot.png> [<token>]');
  process.exit(2);
}
const out = { console_errors: [], expected_http_errors: [], steps: [] };
if (meshesMode) out.mesh_errors = [];
let current = 'start';
// Steps that provoke an error answer of the twin: the browser logs the 4xx response.
const PROVOKING = new Set(['a goal outside the limits shows the twin\'s error']);
// Before the login the API answers 401 (the page then shows its login form).
if (token) { PROVOKING.add('load the page'); PROVOKING.add('log in with the operator token'); }
let browser;

function fail(step, detail) {
  out.failed = step;
  out.detail = String(detail);
  console.log(JSON.stringify(out));
  process.exit(1);
}

async function step(name, fn) {
  current = name;
  try {
    const r = await fn();
    out.steps.push(name);
    return r;
  } catch (e) {
    if (browser) await browser.close().catch(() => {});
    fail(name, e && e.stack ? e.stack : e);
  }
}

browser = await step('launch chromium', () => chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
}));
const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
page.on('console', (m) => {
  if (m.type() !== 'error') return;
  if (meshesMode && /^3D view: mesh .* not drawn/.test(m.text())) { out.mesh_errors.push(m.text()); return; }
  if (PROVOKING.has(current) && /status of 4\d\d/.test(m.text())) out.expected_http_errors.push(`${current}: ${m.text()}`);
  else out.console_errors.push(`${current}: ${m.text()}`);
});
out.foreign_requests = [];
page.on('request', (r) => { if (new URL(r.url()).host !== new URL(url).host) out.foreign_requests.push(r.url()); });
page.on('pageerror', (e) => out.console_errors.push(`page error: ${e.message}`));
page.on('requestfailed', (r) => out.console_errors.push(`request failed: ${r.url()} ${r.failure() && r.failure().errorText}`));
// Every mesh file the page fetched: its path, status and media type.
out.mesh_responses = [];
page.on('response', (r) => {
  const u = new URL(r.url());
  if (u.host === new URL(url).host && u.pathname.startsWith('/meshes/')) {
    out.mesh_responses.push({ path: u.pathname, status: r.status(), content_type: r.headers()['content-type'] || '' });
  }
});

await step('load the page', () => page.goto(url, { waitUntil: 'load' }));
if (token) {
  await step('log in with the operator token', async () => {
    await page.waitForSelector('#login:not([hidden])', { timeout: 10000 });
    await page.fill('#login-token', 'not-the-token-0000');
    await page.click('#login-button');
    await page.waitForFunction(() => /unauthorized/.test(document.querySelector('#login-error').textContent), null, { timeout: 5000 });
    out.login_refused = await page.textContent('#login-error');
    await page.fill('#login-token', token);
    await Promise.all([page.waitForNavigation({ waitUntil: 'load' }), page.click('#login-button')]);
    await page.waitForFunction(() => document.querySelector('#login').hidden, null, { timeout: 10000 });
  });
}
await step('the fleet arrives over the WebSocket', () => page.waitForFunction(
  (n) => window.twinmesh && window.twinmesh.fleet.total >= n, Number(fleetSize), { timeout: 20000 }));
await step('the 3D view poses robots', () => page.waitForFunction(
  () => document.querySelector('#canvas-wrap canvas') && window.twinmesh && window.twinmesh.fleet.rows.length > 0, null, { timeout: 10000 }));
if (meshesMode) {
  // Each requested mesh either drawn or failed (parsing megabytes of COLLADA on a software
  // renderer's shared cores takes seconds: the limit only bounds a hang).
  out.mesh_counts = await step('the robots\' meshes are loaded', () => page.waitForFunction((list) => {
    const counts = {};
    for (const a of list) {
      const r = window.twinmesh.view3d.robots.get(a);
      if (!r) return false;
      const m = r.meshes, done = m.loaded.stl + m.loaded.obj + m.loaded.collada + m.failed.length;
      if (!(m.requested > 0 && done === m.requested)) return false;
      counts[a] = JSON.parse(JSON.stringify(m));
    }
    return counts;
  }, arm.split(','), { timeout: 180000, polling: 250 }).then(h => h.jsonValue()));
}
await page.waitForTimeout(1500);

// The canvas draws something other than its background. A WebGL canvas read between two
// frames can come back cleared, so it is read again (every 250 ms, for 5 s at most) until it
// shows the scene; the last reading is the one judged.
const measureCanvas = () => {
  const c = document.querySelector('#canvas-wrap canvas');
  const t = document.createElement('canvas');
  t.width = c.width; t.height = c.height;
  const g = t.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, t.width, t.height).data;
  const bg = [0x1b, 0x23, 0x30];
  let other = 0;
  const colors = new Set();
  for (let i = 0; i < d.length; i += 16) {
    const diff = Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]);
    if (diff > 24) other++;
    colors.add(d[i] << 16 | d[i + 1] << 8 | d[i + 2]);
  }
  return { width: t.width, height: t.height, non_background_fraction: other / (d.length / 16), colors: colors.size };
};
out.canvas = await step('read the canvas', async () => {
  let last;
  for (let i = 0; i < 20; i++) {
    last = await page.evaluate(measureCanvas);
    if (last.non_background_fraction > 0.01 && last.colors > 8) break;
    await page.waitForTimeout(250);
  }
  return last;
});
if (!(out.canvas.non_background_fraction > 0.01 && out.canvas.colors > 8)) fail('the canvas draws more than its background', JSON.stringify(out.canvas));

if (meshesMode) {
  out.drawn = await step('describe the drawn robots', () => page.evaluate(
    (list) => Object.fromEntries(list.map(a => [a, window.twinmesh.view3d.describe(a)])), arm.split(',')));
  await step('save a screenshot', () => page.screenshot({ path: shot }));
  const png = PNG.sync.read(await import('node:fs').then(fs => fs.readFileSync(shot)));
  out.screenshot = { path: shot, width: png.width, height: png.height };
  const first = arm.split(',')[0];
  await step('press E-STOP for the first robot', async () => {
    await page.selectOption('#robot-select', first);
    await page.waitForFunction((a) => window.twinmesh.detail && window.twinmesh.detail.robot === a, first, { timeout: 10000 });
    await page.click('#estop');
    await page.waitForFunction(() => /ENGAGED/.test((document.querySelector('dd[data-k="e-stop"]') || {}).textContent || ''), null, { timeout: 10000 });
  });
  // The next frames carry the e-stop: the view colours the robot (its own-material meshes too).
  out.estopped = await step('the 3D view shows the e-stop', () => page.waitForFunction((a) => {
    const d = window.twinmesh.view3d.describe(a);
    if (!d) return false;
    const m = d.meshes, done = m.loaded.stl + m.loaded.obj + m.loaded.collada + m.failed.length;
    return done === m.requested && d.links.some(l => l.state_coloured > 0)
      && d.links.every(l => l.state_coloured === l.own_materials) && d;
  }, first, { timeout: 10000, polling: 250 }).then(h => h.jsonValue()));
  await browser.close();
  console.log(JSON.stringify(out));
  process.exit(out.console_errors.length ? 3 : 0);
}

// The fleet view lists every robot and filters them.
await step('open the fleet view', () => page.click('button[data-view="fleet"]'));
out.fleet_rows = await step('fleet rows', () => page.waitForFunction(
  () => document.querySelectorAll('#fleet-table tbody tr').length, null, { timeout: 5000 }).then(h => h.jsonValue()));
await step('filter the fleet', () => page.fill('#filter', 'jetcobot'));
out.filtered_rows = await step('the filter applies', () => page.waitForFunction(
  () => { const r = [...document.querySelectorAll('#fleet-table tbody tr')]; return r.length > 0 && r.every(x => x.dataset.robot.includes('jetcobot')) && r.length; }, null, { timeout: 5000 }).then(h => h.jsonValue()));
out.fleet_count = await page.textContent('#fleet-count');
// Responsiveness with the whole fleet listed: animation frames in 2 s (reported, not judged).
await page.fill('#filter', '');
out.fps_fleet_view = await page.evaluate(() => new Promise((res) => {
  let n = 0; const t0 = performance.now();
  const f = () => { n++; if (performance.now() - t0 < 2000) requestAnimationFrame(f); else res(n / 2); };
  requestAnimationFrame(f);
}));

// The arm's own view: values update while it moves.
await step('open the arm from the fleet table', async () => {
  await page.fill('#filter', arm);
  await page.waitForSelector(`#fleet-table tbody tr[data-robot="${arm}"]`, { timeout: 5000 });
  await page.click(`#fleet-table tbody tr[data-robot="${arm}"]`);
  await page.waitForFunction((a) => window.twinmesh.view === 'robot' && window.twinmesh.detail && window.twinmesh.detail.robot === a && window.twinmesh.charts, arm, { timeout: 10000 });
});
// The charts are filled with the recorder's last minute (twin-core records in this test).
out.history_span_s = await step('the charts hold the recorder\'s history', () => page.waitForFunction(() => {
  const d = window.twinmesh.charts.joints.data[0];
  return d.length > 1 && d[d.length - 1] - d[0] > 5 && d[d.length - 1] - d[0];
}, null, { timeout: 15000 }).then(h => h.jsonValue()));
// The wiring task the test rehearsed before opening the page, and the rail's motion.
out.wiring_task = await step('the status shows the wiring task and the rail', async () => {
  await page.waitForSelector('dd[data-k="wiring task"]', { timeout: 10000 });
  await page.waitForSelector('dd[data-k="rail"]', { timeout: 10000 });
  return page.textContent('dd[data-k="wiring task"]');
});
out.rail_status = await page.textContent('dd[data-k="rail"]');
await step('plan a motion from the page', async () => {
  await page.fill('#goal', '1.0, 10, 30, -60, 0, 30, 0');
  await page.click('#plan');
  await page.waitForFunction(() => /^plan: \d+ waypoints/.test(document.querySelector('#result').textContent), null, { timeout: 15000 });
});
out.plan_result = await page.textContent('#result');
// The README's picture: the wiring robot in its cell with the plan drawn (saved next to the
// final screenshot as <name>-plan.png).
out.plan_screenshot = await step('save the plan screenshot', async () => {
  const planShot = shot.replace(/\.png$/, '') + '-plan.png';
  await page.waitForTimeout(500);
  await page.screenshot({ path: planShot });
  return planShot;
});
await step('adaptive clamp from the deployed model, then grip', async () => {
  await page.fill('#cable-mm', '2.0');
  await page.click('#clamp');
  await page.waitForFunction(() => /^adaptive clamp for 2\.0 mm: open/.test(document.querySelector('#result').textContent), null, { timeout: 15000 });
  out.clamp = await page.textContent('#result');
  await page.click('#grip');
  await page.waitForFunction(() => /cable 2 mm/.test((document.querySelector('dd[data-k="gripper"]') || {}).textContent || ''), null, { timeout: 10000 });
  await page.waitForFunction(() => document.querySelector('dd[data-k="predicted"]'), null, { timeout: 10000 });
});
out.gripper_status = await page.textContent('dd[data-k="gripper"]');
out.gripper_prediction = await page.textContent('dd[data-k="predicted"]');
await step('a goal outside the limits shows the twin\'s error', async () => {
  await page.fill('#goal', '0, 0, 500, 0, 0, 0, 0');
  await page.click('#rehearse');
  await page.waitForFunction(() => document.querySelector('#result').classList.contains('error'), null, { timeout: 10000 });
});
out.service_error_shown = await page.textContent('#result');
await step('a malformed goal shows its error', async () => {
  await page.fill('#goal', '1, 2');
  await page.click('#rehearse');
  await page.waitForFunction(() => document.querySelector('#result').classList.contains('error'), null, { timeout: 5000 });
});
out.error_shown = await page.textContent('#result');
const tickBefore = await page.textContent('dd[data-k="tick"]');
await step('execute from the page', async () => {
  // A long rail travel (several seconds): from wherever the rail is to the far end.
  const rail = await page.evaluate(() => window.twinmesh.detail.joints.position[0]);
  await page.fill('#goal', `${rail > 2 ? 0.3 : 3.8}, 10, 30, -60, 0, 30, 0`);
  await page.click('#execute');
  await page.waitForFunction(() => /executing|accepted/.test((document.querySelector('dd[data-k="motion"]') || {}).textContent || ''), null, { timeout: 15000 });
});
const jointsA = await page.textContent('dd[data-k="joints"]');
// Sampled while the motion runs (waiting longer lets it finish before the e-stop below).
await page.waitForTimeout(300);
const jointsB = await page.textContent('dd[data-k="joints"]');
const tickAfter = await page.textContent('dd[data-k="tick"]');
out.values = { joints_before: jointsA, joints_after: jointsB, tick_before: tickBefore, tick_after: tickAfter };
if (jointsA === jointsB || tickBefore === tickAfter) fail('values update over time', JSON.stringify(out.values));
out.chart_samples = await page.evaluate(() => window.twinmesh.charts.joints.samples);

await step('press E-STOP', () => page.click('#estop'));
await step('the page shows the e-stop engaged', () => page.waitForFunction(
  () => /ENGAGED/.test((document.querySelector('dd[data-k="e-stop"]') || {}).textContent || ''), null, { timeout: 5000 }));
out.estop_status = await page.textContent('dd[data-k="e-stop"]');
await step('the e-stop alarm is listed', () => page.waitForFunction(
  () => /estop/i.test(document.querySelector('#alarms').textContent), null, { timeout: 5000 }));
// The reply comes after the twin re-estimates the servo model from the measured motion (a
// debug build on two shared cores took over 15 s once): wait up to 60 s.
out.execute_result = await step('the execute reports the abort', () => page.waitForFunction(
  () => /not completed|failed/.test(document.querySelector('#result').textContent), null, { timeout: 60000 }).then(() => page.textContent('#result')));

// Another arm kind: its own view, its URDF model drawn link by link, a plan from the page.
if (secondArm) {
  await step('open the second arm from the fleet table', async () => {
    await page.click('button[data-view="fleet"]');
    await page.fill('#filter', secondArm);
    await page.waitForSelector(`#fleet-table tbody tr[data-robot="${secondArm}"]`, { timeout: 5000 });
    await page.click(`#fleet-table tbody tr[data-robot="${secondArm}"]`);
    await page.waitForFunction((a) => window.twinmesh.view === 'robot' && window.twinmesh.detail && window.twinmesh.detail.robot === a, secondArm, { timeout: 10000 });
    await page.waitForFunction((a) => window.twinmesh.view3d.robots.has(a), secondArm, { timeout: 10000 });
  });
  out.second_arm = await page.evaluate(async (a) => {
    const d = window.twinmesh.detail;
    const model = await window.twinmesh.view3d.model(d.kind);
    return { robot: a, kind: d.kind, joints: d.joints.position.length, model_links: model.links.length, drawn_links: window.twinmesh.view3d.robots.get(a).links.length };
  }, secondArm);
  await step('plan for the second arm from the page', async () => {
    await page.fill('#goal', '30, -80, 20, -90, 10, 0');
    await page.click('#plan');
    await page.waitForFunction(() => /^plan: \d+ waypoints/.test(document.querySelector('#result').textContent), null, { timeout: 15000 });
  });
  out.second_arm.plan = await page.textContent('#result');
}

// Teleoperation of the jackal: hold the forward button.
await step('select the jackal', async () => {
  await page.click('button[data-view="robot"]');
  await page.selectOption('#robot-select', jackal).catch(async () => {
    await page.click('button[data-view="fleet"]');
    await page.fill('#filter', jackal);
    await page.click(`#fleet-table tbody tr[data-robot="${jackal}"]`);
  });
  await page.waitForFunction((j) => window.twinmesh.detail && window.twinmesh.detail.robot === j && !document.querySelector('#teleop').hidden, jackal, { timeout: 10000 });
});
const poseBefore = await page.textContent('dd[data-k="pose"]');
await step('drive forward from the pad', async () => {
  const b = await page.$('.pad button[data-twist="1,0"]');
  const box = await b.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.waitForTimeout(1500);
  await page.mouse.up();
  await page.waitForTimeout(300);
});
const poseAfter = await page.textContent('dd[data-k="pose"]');
out.teleop = { pose_before: poseBefore, pose_after: poseAfter };
if (poseBefore === poseAfter) fail('teleoperation moves the jackal', JSON.stringify(out.teleop));

await page.click('button[data-view="overview"]');
await page.waitForTimeout(1000);
await step('save a screenshot', () => page.screenshot({ path: shot }));
const png = PNG.sync.read(await import('node:fs').then(fs => fs.readFileSync(shot)));
out.screenshot = { path: shot, width: png.width, height: png.height };
await browser.close();
console.log(JSON.stringify(out));
if (out.console_errors.length) process.exit(3);
if (out.foreign_requests.length) process.exit(4);
