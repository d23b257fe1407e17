// Twinmesh's web HMI: the views, the live stream from twin-core and the controls. Every
// control is a call of twin-core's JSON API, which uses the twin's own services.
import { View3D } from './view3d.js';
import { Chart } from './charts.js';

const $ = (sel) => document.querySelector(sel);
const OVERVIEW_MAX = 24;
const DEG = Math.PI / 180;

const ui = {
  view: 'overview',
  selected: null,
  filter: '',
  fleet: { total: 0, online: 0, matched: 0, rows: [] },
  info: null,
  ws: null,
  detail: null,
  charts: null,
  lastVelocity: null,
};
window.twinmesh = ui; // for the browser test and the curious operator

const view3d = new View3D($('#canvas-wrap'));
ui.view3d = view3d; // the browser test reads which robots it draws

// ---------- helpers ----------
const fmt = (v, d = 3) => (v == null || !isFinite(v) ? '–' : Number(v).toFixed(d));
const esc = (s) => String(s).replace(/[&<>"]/g, c => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

async function api(method, path, body) {
  const r = await fetch(path, {
    method,
    headers: body === undefined ? {} : { 'content-type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await r.text();
  let doc = null;
  try { doc = text ? JSON.parse(text) : null; } catch { doc = { code: 'bad_reply', message: text }; }
  if (!r.ok) {
    const e = new Error(doc && doc.message ? `${doc.code}: ${doc.message}` : `HTTP ${r.status}`);
    e.doc = doc;
    e.status = r.status;
    if (r.status === 401 && path !== '/api/login') showLogin();
    throw e;
  }
  return doc;
}

// ---------- login (when twin-core runs with operators: --http-users, TWINMESH_HTTP_TOKEN) ----------
function showLogin(message = '') {
  $('#login').hidden = false;
  $('#login-error').textContent = message;
  $('#login-token').focus();
}
$('#login-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  try {
    await api('POST', '/api/login', { token: $('#login-token').value });
    location.reload(); // the session cookie is set: start again with it
  } catch (err) {
    $('#login-error').textContent = err.message;
  }
});

function show(text, error = false) {
  const el = $('#result');
  el.textContent = text;
  el.classList.toggle('error', error);
}

// The robots of the overview: the fleet rows taken kind by kind in turn (every kind shows).
function overviewRows() {
  const byKind = new Map();
  for (const r of ui.fleet.rows) {
    if (!byKind.has(r.kind)) byKind.set(r.kind, []);
    byKind.get(r.kind).push(r);
  }
  const queues = [...byKind.values()];
  const out = [];
  for (let i = 0; out.length < OVERVIEW_MAX && queues.some(q => i < q.length); i++) {
    for (const q of queues) if (i < q.length && out.length < OVERVIEW_MAX) out.push(q[i]);
  }
  return out;
}

// ---------- live stream ----------
function subscribe() {
  if (!ui.ws || ui.ws.readyState !== WebSocket.OPEN) return;
  let watch = [];
  if (ui.view === 'robot' && ui.selected) watch = [ui.selected];
  else if (ui.view === 'overview') watch = overviewRows().map(r => r.robot);
  ui.ws.send(JSON.stringify({ watch, detail: ui.selected, filter: ui.filter }));
}

function layout() {
  let list = [];
  if (ui.view === 'robot' && ui.selected) {
    const row = ui.fleet.rows.find(r => r.robot === ui.selected) || (ui.detail && ui.detail.robot === ui.selected ? ui.detail : null);
    if (row) list = [{ robot: row.robot, kind: row.kind }];
  } else if (ui.view === 'overview') {
    list = overviewRows().map(r => ({ robot: r.robot, kind: r.kind }));
  }
  view3d.show(list).catch(e => console.warn(`3D view: ${e.message}`));
  const label = ui.view === 'overview'
    ? `overview: ${list.length} of ${ui.fleet.total} robots` + (ui.filter ? ` (filter “${ui.filter}”)` : '')
    : (list.length ? `robot ${list[0].robot} (${list[0].kind})` : 'no robot selected');
  $('#view-label').textContent = label + ' · drag to orbit, right-drag to pan, wheel to zoom';
}

function connect() {
  const ws = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`);
  ui.ws = ws;
  ws.onopen = () => {
    $('#link-status').textContent = 'live';
    $('#link-status').className = 'pill ok';
    subscribe();
  };
  ws.onclose = () => {
    $('#link-status').textContent = 'disconnected: retrying';
    $('#link-status').className = 'pill bad';
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    const m = JSON.parse(ev.data);
    if (m.type === 'frame') view3d.update(m.robots);
    else if (m.type === 'detail') onDetail(m);
    else if (m.type === 'fleet') onFleet(m);
    else if (m.type === 'alarms') onAlarms(m.alarms);
    else if (m.type === 'error') console.warn(`twin-core: ${m.message}`);
  };
}

// ---------- fleet ----------
function onFleet(m) {
  const before = overviewRows().map(r => r.robot).join(',');
  ui.fleet = m;
  if (!ui.selected && m.rows.length) select(m.rows[0].robot);
  const sel = $('#robot-select');
  const ids = m.rows.map(r => r.robot);
  if (ui.selected && !ids.includes(ui.selected)) ids.unshift(ui.selected);
  if (sel.dataset.ids !== ids.join(',')) {
    sel.innerHTML = ids.map(id => `<option value="${esc(id)}">${esc(id)}</option>`).join('');
    sel.dataset.ids = ids.join(',');
  }
  sel.value = ui.selected || '';
  $('#fleet-count').textContent = `${m.total} robots, ${m.online} online, ${m.matched} matching` +
    (m.matched > m.rows.length ? ` (first ${m.rows.length} shown)` : '');
  if (ui.view === 'fleet') renderFleet();
  const after = overviewRows().map(r => r.robot).join(',');
  if (before !== after) { layout(); subscribe(); }
}

function renderFleet() {
  const rows = ui.fleet.rows.map(r => {
    const motion = r.phase ? `${r.phase} ${fmt((r.progress || 0) * 100, 0)} %` : '';
    const diag = r.fault ? `<span class="${r.fault === 'F0' ? 'on' : 'bad'}">${esc(r.fault)}</span>` : (r.faults.length ? `<span class="warn">${esc(r.faults.join(' '))}</span>` : '');
    return `<tr data-robot="${esc(r.robot)}"><td>${esc(r.robot)}</td><td>${esc(r.kind)}</td>` +
      `<td class="${r.online ? 'on' : 'off'}">${r.replayed ? 'replay' : (r.online ? 'online' : 'offline')}</td>` +
      `<td>${esc(r.mode || '')}</td><td class="${r.estop ? 'bad' : ''}">${r.estop ? 'ENGAGED' : ''}</td>` +
      `<td>${motion}</td><td>${diag}</td><td>${fmt(r.latency_ms, 2)}</td><td>${fmt(r.age_s, 1)}</td></tr>`;
  });
  $('#fleet-table tbody').innerHTML = rows.join('');
}

$('#fleet-table').addEventListener('click', (e) => {
  const tr = e.target.closest('tr[data-robot]');
  if (tr) { select(tr.dataset.robot); setView('robot'); }
});

let filterTimer = null;
$('#filter').addEventListener('input', (e) => {
  clearTimeout(filterTimer);
  filterTimer = setTimeout(() => { ui.filter = e.target.value.trim(); subscribe(); }, 200);
});

// ---------- alarms ----------
function onAlarms(list) {
  $('#alarm-count').textContent = list.length ? `(${list.length})` : '';
  $('#alarms').innerHTML = list.map(a => {
    const t = new Date(a.stamp_ns / 1e6).toLocaleTimeString();
    return `<li><time>${t}</time><b>${esc(a.robot)}</b> <span class="sev-${a.severity}">${esc(a.severity)}</span> ` +
      `<code>${esc(a.code)}</code> ${esc(a.message)} <span class="off">(${a.source})</span></li>`;
  }).join('');
}

// ---------- selected robot: status and charts ----------
function select(robot) {
  if (ui.selected === robot) return;
  ui.selected = robot;
  ui.detail = null;
  ui.lastVelocity = null;
  if (ui.charts) { ui.charts.all.forEach(c => c.destroy()); ui.charts = null; }
  $('#status-robot').textContent = robot || '';
  $('#status').innerHTML = '';
  $('#goal').value = '';
  show('');
  layout();
  subscribe();
}

async function makeCharts(state) {
  const model = await view3d.model(state.kind);
  const parent = $('#charts');
  const c = { all: [], kind: state.kind, model };
  const add = (key, title, series, unit) => { c[key] = new Chart(parent, title, series, unit); c.all.push(c[key]); };
  const revolute = model.joints.map((j, i) => ({ j, i })).filter(x => !x.j.prismatic && !model.mobile);
  c.revolute = revolute.map(x => x.i);
  c.rail = model.joints.findIndex(j => j.prismatic);
  if (revolute.length) add('joints', 'Joint angles', revolute.map(x => ({ label: x.j.name })), 'deg');
  if (c.rail >= 0) add('railChart', 'Rail position / velocity / acceleration', [{ label: 'position m' }, { label: 'velocity m/s' }, { label: 'acceleration m/s²' }], '');
  if (state.gripper) add('gripper', 'Gripper current and the model’s prediction', [{ label: 'measured' }, { label: 'predicted', dash: [6, 4] }, { label: 'damage level', color: '#e5484d', dash: [2, 4] }], 'mA');
  if (state.motors) {
    const names = state.motors.map(m => m.name);
    add('wheels', 'Wheel speeds', names.map(n => ({ label: n })), 'rad/s');
    add('currents', 'Motor currents', names.map(n => ({ label: n })), 'A');
    add('diagnosis', 'Fault diagnosis probabilities', ['F0', 'F1', 'F2', 'F3', 'F4', 'F5'].map(n => ({ label: n })), '');
  }
  add('latency', 'Telemetry latency (emission to mirror)', [{ label: 'latency' }], 'ms');
  return c;
}

// Fills the charts with the recorder's history of the last minute (when twin-core records).
async function fillHistory(robot, c) {
  if (!ui.info || !ui.info.recording) return;
  const get = (stream) => api('GET', `/api/robots/${encodeURIComponent(robot)}/history/${stream}?since_s=60`).catch(e => { console.info(`history ${stream}: ${e.message}`); return []; });
  if (c.joints || c.railChart) {
    const joints = [], rail = [];
    let prev = null;
    for (const d of await get('joints')) {
      const t = d.header.stamp_ns / 1e9;
      if (c.joints) joints.push([t, c.revolute.map(i => d.position[i] / DEG)]);
      if (c.railChart) {
        const v = d.velocity[c.rail];
        const a = prev && t > prev.t ? (v - prev.v) / (t - prev.t) : null;
        prev = { t, v };
        rail.push([t, [d.position[c.rail], v, a]]);
      }
    }
    if (c.joints) c.joints.prepend(joints);
    if (c.railChart) c.railChart.prepend(rail);
  }
  if (c.gripper) c.gripper.prepend((await get('gripper')).map(d => [d.header.stamp_ns / 1e9, [d.current_ma, null, c.model.damage_current_ma]]));
  if (c.wheels) {
    const drive = await get('drive');
    c.wheels.prepend(drive.map(d => [d.header.stamp_ns / 1e9, d.motors.map(m => m.wheel_speed_rad_s)]));
    c.currents.prepend(drive.map(d => [d.header.stamp_ns / 1e9, d.motors.map(m => m.current_a)]));
  }
}

let chartsPending = false;
async function onDetail(m) {
  const st = m.state;
  if (st.robot !== ui.selected) return;
  ui.detail = { ...st, received: performance.now() };
  renderStatus(st, m);
  if (!ui.charts && !chartsPending) {
    chartsPending = true;
    try {
      const c = await makeCharts(st);
      if (ui.selected === st.robot) { ui.charts = c; fillHistory(st.robot, c); } else c.all.forEach(x => x.destroy());
    } finally { chartsPending = false; }
    if (ui.view === 'robot') layout();
  }
  const c = ui.charts;
  if (!c || c.kind !== st.kind) return;
  const t = st.last_stamp_ns / 1e9;
  const q = st.joints.position, v = st.joints.velocity;
  if (c.joints && q.length) c.joints.push(t, c.revolute.map(i => q[i] / DEG));
  if (c.railChart && q.length) {
    const p = ui.lastVelocity;
    const vel = v[c.rail];
    const acc = p && t > p.t ? (vel - p.v) / (t - p.t) : null;
    if (!p || t > p.t) ui.lastVelocity = { t, v: vel };
    c.railChart.push(t, [q[c.rail], vel, acc]);
  }
  if (c.gripper && st.gripper) c.gripper.push(t, [st.gripper.current_ma, m.prediction_ma, c.model.damage_current_ma]);
  if (c.wheels && st.motors) {
    c.wheels.push(t, st.motors.map(x => x.wheel_speed_rad_s));
    c.currents.push(t, st.motors.map(x => x.current_a));
  }
  if (c.diagnosis && m.diagnosis) c.diagnosis.push(m.diagnosis.stamp_ns / 1e9, m.diagnosis.probabilities);
  c.latency.push(t, [st.latency_ms]);
}

function renderStatus(st, m) {
  const s = st.status || {};
  const tr = s.trajectory;
  const rows = [
    ['kind', st.kind],
    ['online', st.replayed ? 'replay of a recording' : (st.online ? 'online' : 'offline'), st.online ? 'on' : 'off'],
    ['mode', s.mode || '–'],
    ['e-stop', s.estop ? `ENGAGED${s.estop_reason ? ': ' + s.estop_reason : ''}` : 'released', s.estop ? 'bad' : ''],
    ['motion', tr ? `${tr.phase} ${fmt(tr.progress * 100, 0)} % (${tr.id})${tr.abort_reason ? ': ' + tr.abort_reason : ''}` : 'idle'],
    ['faults', (s.faults || []).join(', ') || 'none', (s.faults || []).length ? 'warn' : ''],
    ['latency', `${fmt(st.latency_ms, 2)} ms`],
    ['tick', s.tick ?? '–'],
    ['control rate', s.control_rate_hz ? `${fmt(s.control_rate_hz, 0)} Hz` : '–'],
    ['received', `${st.counters.received} (lost ${st.counters.lost}, rejected ${st.counters.rejected})`],
  ];
  if (st.joints.position.length && ui.charts && ui.charts.model) {
    const js = ui.charts.model.joints;
    rows.push(['joints', st.joints.position.map((x, i) => js[i] && js[i].prismatic ? `${fmt(x, 3)} m` : `${fmt(x / DEG, 1)}°`).join(' ')]);
  }
  if (st.gripper) {
    const g = st.gripper;
    rows.push(['gripper', `${fmt(g.opening_pct, 1)} % open, ${fmt(g.current_ma, 1)} mA${g.cable_diameter_mm ? `, cable ${g.cable_diameter_mm} mm` : ''}${g.gripping ? ', gripping' : ''}`]);
    if (m.prediction_ma != null) rows.push(['predicted', `${fmt(m.prediction_ma, 1)} mA (gripper-current v${m.model_version})`]);
  }
  if (st.task) {
    const k = st.task;
    rows.push(['wiring task', `${k.blueprint} ${k.state}: segment ${k.segment} (${k.segment_index + 1}/${k.segments})${k.phase ? ', ' + k.phase : ''}${k.pillar ? ', pillar ' + k.pillar : ''} (${k.pillars_done}/${k.pillars} wrapped), ${fmt(k.percent, 0)} %, ${fmt(k.elapsed_s, 1)} s`, k.state === 'failed' ? 'bad' : '']);
  }
  if (st.rail) rows.push(['rail', `${fmt(st.rail.position_m, 3)} m, ${fmt(st.rail.velocity_m_s, 3)} m/s, ${fmt(st.rail.acceleration_m_s2, 2)} m/s²`]);
  if (st.pose) rows.push(['pose', `x ${fmt(st.pose.x, 2)} m, y ${fmt(st.pose.y, 2)} m, ${fmt(st.pose.heading / DEG, 1)}°`]);
  if (st.twist) rows.push(['twist', `${fmt(st.twist.linear, 2)} m/s, ${fmt(st.twist.angular, 2)} rad/s`]);
  if (st.command_latency && st.command_latency.count) rows.push(['command latency', `mean ${fmt(st.command_latency.mean_ms, 1)} ms, max ${fmt(st.command_latency.max_ms, 1)} ms`]);
  if (m.diagnosis) {
    const d = m.diagnosis;
    rows.push(['diagnosis', `${d.fault} (window ${d.window_class}, p ${fmt(Math.max(...d.probabilities), 2)}, ${d.model} v${d.model_version})`, d.fault === 'F0' ? 'on' : 'bad']);
  }
  $('#status').innerHTML = rows.map(([k, v, cls]) => `<dt>${k}</dt><dd data-k="${k}" class="${cls || ''}">${esc(v)}</dd>`).join('');
  $('#progress-bar').style.width = tr ? `${Math.round(tr.progress * 100)}%` : '0';
  $('#gripper-controls').hidden = !st.gripper;
  const mobile = !!st.pose;
  $('#teleop').hidden = !mobile;
  $('#goal').disabled = mobile;
  for (const id of ['#plan', '#rehearse', '#execute', '#fill-current']) $(id).hidden = mobile;
}

setInterval(() => { if (ui.charts) ui.charts.all.forEach(c => c.redraw()); }, 300);

// ---------- views ----------
function setView(v) {
  ui.view = v;
  document.querySelectorAll('.tab').forEach(b => b.classList.toggle('active', b.dataset.view === v));
  $('#canvas-wrap').hidden = v === 'fleet';
  $('#fleet').hidden = v !== 'fleet';
  $('#charts').hidden = v === 'fleet';
  if (v === 'fleet') renderFleet();
  layout();
  subscribe();
  view3d.resize();
}
document.querySelectorAll('.tab').forEach(b => b.addEventListener('click', () => setView(b.dataset.view)));
$('#robot-select').addEventListener('change', (e) => select(e.target.value));

// ---------- controls ----------
function goal() {
  const text = $('#goal').value.trim();
  const nums = text.split(/[\s,]+/).filter(Boolean).map(Number);
  if (!nums.length || nums.some(x => !isFinite(x))) throw new Error(`the goal “${text}” is not a list of numbers`);
  const kindPose = document.querySelector('input[name="goal-kind"]:checked').value === 'pose';
  if (kindPose) {
    if (nums.length !== 6) throw new Error('a pose goal is x,y,z (m), roll,pitch,yaw (degrees): 6 numbers');
    const [x, y, z, r, p, w] = nums;
    const [cr, sr, cp, sp, cy, sy] = [Math.cos(r * DEG), Math.sin(r * DEG), Math.cos(p * DEG), Math.sin(p * DEG), Math.cos(w * DEG), Math.sin(w * DEG)];
    const rotation = [
      [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
      [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
      [-sp, cp * sr, cp * cr],
    ];
    return { pose: { position_m: [x, y, z], rotation } };
  }
  const js = ui.charts && ui.charts.model ? ui.charts.model.joints : null;
  if (js && nums.length !== js.length) throw new Error(`${ui.selected} has ${js.length} joints (${js.map(j => j.name).join(', ')}); the goal has ${nums.length} numbers`);
  return { joints: nums.map((x, i) => (js && js[i].prismatic ? x : x * DEG)) };
}

async function run(button, label, fn) {
  if (!ui.selected) { show('select a robot first', true); return; }
  button.disabled = true;
  show(`${label}…`);
  try {
    show(await fn());
  } catch (e) {
    show(`${label} failed: ${e.message}`, true);
  } finally {
    button.disabled = false;
  }
}

const robotPath = (op) => `/api/robots/${encodeURIComponent(ui.selected)}/${op}`;
const planText = (p) => p ? `plan: ${p.waypoints} waypoints (raw ${p.waypoints_raw}), ${fmt(p.duration_s, 2)} s, planned in ${fmt(p.planning_time_ms, 2)} ms + ${fmt(p.post_time_ms, 2)} ms post-processing` : '';
const rehearsalText = (r) => r.passed
  ? `rehearsal passed: ${r.steps} steps at ${fmt(r.control_rate_hz, 0)} Hz, settled after ${fmt(r.simulated_s, 2)} s${r.min_clearance_m != null ? `, min clearance ${fmt(r.min_clearance_m * 1000, 0)} mm` : ''}`
  : `rehearsal FAILED: ${r.violation ? r.violation.message : 'violation'}`;

$('#plan').addEventListener('click', (e) => run(e.target, 'plan', async () => {
  const r = await api('POST', robotPath('plan'), { goal: goal() });
  return planText(r.stats);
}));
$('#rehearse').addEventListener('click', (e) => run(e.target, 'rehearse', async () => {
  const r = await api('POST', robotPath('rehearse'), { goal: goal() });
  return [planText(r.plan), rehearsalText(r.rehearsal)].filter(Boolean).join('\n');
}));
$('#execute').addEventListener('click', (e) => run(e.target, 'execute', async () => {
  const r = await api('POST', robotPath('execute'), { goal: goal() });
  return [
    planText(r.plan), rehearsalText(r.rehearsal),
    r.completed ? `executed: ${r.trajectory_id}, final error ${fmt(r.final_error_rad / DEG, 3)}°, sync error ${fmt(r.sync_error_deg, 2)}° (uncompensated ${fmt(r.sync_error_uncompensated_deg, 2)}°)` : `not completed: ${r.aborted || 'aborted'}`,
  ].filter(Boolean).join('\n');
}));
$('#fill-current').addEventListener('click', () => {
  const st = ui.detail;
  if (!st || !ui.charts) return;
  const js = ui.charts.model.joints;
  document.querySelector('input[name="goal-kind"][value="joints"]').checked = true;
  $('#goal').value = st.joints.position.map((x, i) => js[i].prismatic ? x.toFixed(3) : (x / DEG).toFixed(1)).join(', ');
});
$('#mode-auto').addEventListener('click', (e) => run(e.target, 'mode auto', async () => { await api('POST', robotPath('mode'), { mode: 'auto' }); return 'mode auto sent'; }));
$('#mode-manual').addEventListener('click', (e) => run(e.target, 'mode manual', async () => { await api('POST', robotPath('mode'), { mode: 'manual' }); return 'mode manual sent'; }));
$('#estop-release').addEventListener('click', (e) => run(e.target, 'release', async () => { await api('POST', robotPath('estop'), { engage: false, reason: 'released from the web HMI' }); return 'e-stop release sent'; }));

$('#clamp').addEventListener('click', (e) => run(e.target, 'adaptive clamp', async () => {
  const r = await api('POST', robotPath('clamp'), { cable_diameter_mm: Number($('#cable-mm').value) });
  $('#opening-pct').value = r.opening_pct.toFixed(0);
  return `adaptive clamp for ${$('#cable-mm').value} mm: open ${fmt(r.opening_pct, 1)} %, predicted ${fmt(r.predicted_current_ma, 1)} mA (damage ${fmt(r.damage_current_ma, 0)} mA, margin ${fmt(r.margin_ma, 0)} mA, gripper-current v${r.model_version})`;
}));
$('#grip').addEventListener('click', (e) => run(e.target, 'gripper', async () => {
  await api('POST', robotPath('gripper'), { opening_pct: Number($('#opening-pct').value), cable_diameter_mm: Number($('#cable-mm').value) });
  return `gripper: ${$('#opening-pct').value} % on a ${$('#cable-mm').value} mm cable sent`;
}));

async function estop() {
  if (!ui.selected) return estopAll();
  try {
    await api('POST', robotPath('estop'), { engage: true, reason: 'operator e-stop (web HMI)' });
    show(`E-STOP sent to ${ui.selected}`);
  } catch (e) { show(`E-STOP failed: ${e.message}`, true); }
}
async function estopAll() {
  try {
    const r = await api('POST', '/api/estop-all');
    show(`E-STOP ALL: sent to ${r.sent.length} robots` + (r.failed.length ? `; failed: ${r.failed.map(f => `${f.robot}: ${f.message}`).join('; ')}` : ''), r.failed.length > 0);
  } catch (e) { show(`E-STOP ALL failed: ${e.message}`, true); }
}
$('#estop').addEventListener('click', estop);
$('#estop-all').addEventListener('click', estopAll);
document.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && !['INPUT', 'SELECT', 'TEXTAREA'].includes(document.activeElement.tagName)) { e.preventDefault(); estop(); }
});

// Teleoperation: twists every 150 ms while held; each holds 0.4 s on the robot (dead man).
let teleop = null;
function drive(lin, ang) {
  const speed = Number($('#teleop-speed').value);
  const send = () => api('POST', robotPath('twist'), { linear: lin * speed, angular: ang * speed * 2 }).catch(e => { show(`teleop: ${e.message}`, true); stopDrive(); });
  stopDrive(false);
  send();
  if (lin || ang) teleop = setInterval(send, 150);
}
function stopDrive(sendStop = true) {
  if (teleop) { clearInterval(teleop); teleop = null; if (sendStop) api('POST', robotPath('twist'), { linear: 0, angular: 0 }).catch(() => {}); }
}
document.querySelectorAll('.pad button').forEach(b => {
  const [l, a] = b.dataset.twist.split(',').map(Number);
  // Pointer capture: the button keeps the pointer while held, even if the layout moves it.
  b.addEventListener('pointerdown', (e) => { b.setPointerCapture(e.pointerId); drive(l, a); });
  b.addEventListener('pointerup', () => stopDrive());
  b.addEventListener('lostpointercapture', () => stopDrive());
});
const keys = new Set();
const KEYMAP = { ArrowUp: [1, 0], ArrowDown: [-1, 0], ArrowLeft: [0, 1], ArrowRight: [0, -1] };
function keyDrive() {
  let l = 0, a = 0;
  for (const k of keys) { l += KEYMAP[k][0]; a += KEYMAP[k][1]; }
  if (l || a) drive(Math.sign(l), Math.sign(a)); else stopDrive();
}
view3d.element.addEventListener('keydown', (e) => { if (KEYMAP[e.key] && ui.detail && ui.detail.pose && !keys.has(e.key)) { e.preventDefault(); keys.add(e.key); keyDrive(); } });
view3d.element.addEventListener('keyup', (e) => { if (keys.delete(e.key)) keyDrive(); });
view3d.element.addEventListener('blur', () => { if (keys.size) { keys.clear(); stopDrive(); } });

// ---------- start ----------
setView('overview');
// The live stream starts once the API answers (not before a login it needs).
api('GET', '/api/info').then(info => { ui.info = info; connect(); }).catch(e => {
  if (e.status === 401) return;
  console.warn(`info: ${e.message}`);
  connect();
});
