// homebot viewer: replays a trace (map, robot, laser, plan, timeline, camera) and
// lists a bench's episodes. Everything drawn comes from the server's replay
// document (homebot.viz.replay); the page only interpolates between samples.
"use strict";

const V = (window.viewer = {
  kind: "", doc: null, t: 0, playing: false, speed: 10, live: false, done: true,
  stats: { frames: 0, dropped: 0, long: 0, maxGap: 0, renders: 0, maxRenderMs: 0, renderMsTotal: 0 },
  benchRows: [], sortKey: "scenario", sortDir: 1,
});

const $ = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);

async function getJSON(url) {
  const r = await fetch(url);
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}

// ---------------------------------------------------------------- routing
async function start() {
  const info = await getJSON("/api/info");
  V.kind = info.kind;
  if (info.pace) { V.speed = info.pace; setSpeedOption(info.pace); }
  window.addEventListener("hashchange", route);
  bindControls();
  await route();
  if (V.kind === "live") startLive();
}

async function route() {
  const m = location.hash.match(/^#\/run\/(.+)$/);
  if (V.kind === "bench" && !m) return openBench();
  const url = m ? "/api/replay/" + m[1] : "/api/replay";
  $("back").hidden = V.kind !== "bench";
  $("back").href = "#";
  return openRun(url);
}

// ---------------------------------------------------------------- bench
const COLS = ["scenario", "planner", "seed", "status", "reason", "plan_length", "replans", "actions", "sim_time", "planning_time", "wall_time"];
const NUMERIC = new Set(["seed", "plan_length", "replans", "actions", "sim_time", "planning_time", "wall_time"]);

async function openBench() {
  pause();
  $("run-view").hidden = true;
  $("bench-view").hidden = false;
  $("back").hidden = true;
  if (!V.benchRows.length) {
    const data = await getJSON("/api/bench");
    V.benchRows = data.rows;
    $("title").textContent = `bench: ${data.rows.length} episodes`;
    $("bench-table").querySelector("thead").innerHTML =
      "<tr>" + COLS.map((c) => `<th data-key="${c}">${c}</th>`).join("") + "</tr>";
    $("bench-table").querySelector("thead").addEventListener("click", (e) => {
      const key = e.target.dataset.key;
      if (!key) return;
      V.sortDir = V.sortKey === key ? -V.sortDir : 1;
      V.sortKey = key;
      renderBench();
    });
    $("f-status").addEventListener("change", renderBench);
    $("f-text").addEventListener("input", renderBench);
    $("bench-table").querySelector("tbody").addEventListener("click", (e) => {
      const tr = e.target.closest("tr");
      if (tr && tr.dataset.id && tr.classList.contains("has-trace")) location.hash = "#/run/" + encodeURIComponent(tr.dataset.id);
    });
    renderPlots(data.rows);
  }
  $("outcome").textContent = "";
  renderBench();
}

function filteredRows() {
  const st = $("f-status").value;
  const text = $("f-text").value.trim().toLowerCase();
  let rows = V.benchRows.filter((r) => {
    if (st === "failed" && r.status === "success") return false;
    if (st === "success" && r.status !== "success") return false;
    if (text && !`${r.scenario} ${r.planner} ${r.status} ${r.reason} ${r.world}`.toLowerCase().includes(text)) return false;
    return true;
  });
  const k = V.sortKey, d = V.sortDir;
  const num = NUMERIC.has(k);
  rows = rows.slice().sort((a, b) => {
    const x = num ? parseFloat(a[k]) : String(a[k]);
    const y = num ? parseFloat(b[k]) : String(b[k]);
    return (x < y ? -1 : x > y ? 1 : 0) * d;
  });
  return rows;
}

function renderBench() {
  const rows = filteredRows();
  $("bench-count").textContent = `${rows.length} of ${V.benchRows.length} shown`;
  const html = rows.map((r) => {
    const cls = r.has_trace ? "has-trace" : "";
    const cells = COLS.map((c) => {
      const v = r[c] ?? "";
      const sc = c === "status" ? (v === "success" ? "st-success" : "st-fail") : "";
      const shown = NUMERIC.has(c) && c.endsWith("time") ? Number(v).toFixed(3) : v;
      return `<td class="${sc}">${esc(shown)}</td>`;
    }).join("");
    return `<tr class="${cls}" data-id="${esc(r.id)}" title="${r.has_trace ? "open the replay" : "no trace kept"}">${cells}</tr>`;
  });
  $("bench-table").querySelector("tbody").innerHTML = html.join("");
}

function renderPlots(rows) {
  const counts = {};
  rows.forEach((r) => (counts[r.status] = (counts[r.status] || 0) + 1));
  const entries = Object.entries(counts).sort((a, b) => b[1] - a[1]);
  const max = Math.max(1, ...entries.map((e) => e[1]));
  const bars = entries.map(([k, n], i) => {
    const w = (n / max) * 220;
    return `<text x="0" y="${14 + i * 18}">${esc(k)}</text><rect x="120" y="${4 + i * 18}" width="${w}" height="13" fill="${k === "success" ? "#66bb6a" : "#ef5350"}"/><text x="${124 + w}" y="${14 + i * 18}">${n}</text>`;
  }).join("");
  const times = rows.map((r) => parseFloat(r.sim_time)).filter((v) => isFinite(v));
  const hi = Math.max(1, ...times);
  const bins = new Array(20).fill(0);
  times.forEach((v) => bins[Math.min(19, Math.floor((v / hi) * 20))]++);
  const bmax = Math.max(1, ...bins);
  const hist = bins.map((n, i) => `<rect x="${i * 14}" y="${90 - (n / bmax) * 80}" width="12" height="${(n / bmax) * 80}" fill="#42a5f5"/>`).join("");
  $("bench-plots").innerHTML =
    `<svg width="400" height="${20 + entries.length * 18}" aria-label="episodes by status">${bars}</svg>` +
    `<svg width="300" height="110" aria-label="sim time histogram">${hist}<text x="0" y="105">0 s</text><text x="220" y="105">${hi.toFixed(0)} s sim time</text></svg>`;
}

// ---------------------------------------------------------------- run
async function openRun(url) {
  $("bench-view").hidden = true;
  $("run-view").hidden = false;
  const doc = await getJSON(url);
  setDoc(doc, true);
}

function setDoc(doc, reset) {
  V.doc = doc;
  V.live = !!doc.live;
  V.done = !doc.live;
  prepare(doc);
  $("title").textContent = doc.command;
  const st = doc.outcome.status;
  $("outcome").textContent = st ? `${st}${doc.outcome.reason ? ": " + doc.outcome.reason : ""}` : "running…";
  $("outcome").className = "outcome " + (st === "success" ? "success" : st ? "failed" : "");
  $("live-badge").hidden = !V.live;
  $("slider").max = String(doc.duration || 0);
  buildTimeline(doc);
  buildMarks(doc);
  if (reset) V.t = 0;
  V.t = Math.min(V.t, doc.duration || 0);
  V.lastIdx = -2; V.lastStep = -2; V.lastLook = -2; V.lastAssume = -2; V.robotBuilt = false;
  render();
}

function prepare(doc) {
  const P = doc.poses;
  V.pt = P.map((p) => p[0]);
  // full truth state after each record
  V.states = [];
  let cur = { objects: {}, people: {}, doors: {}, robot: {} };
  for (const rec of doc.truth) {
    const next = { t: rec.t, objects: { ...cur.objects }, people: { ...cur.people }, doors: { ...cur.doors }, robot: { ...cur.robot } };
    for (const key of ["objects", "people", "doors"]) {
      for (const [k, v] of Object.entries(rec[key] || {})) {
        if (v === null) delete next[key][k]; else next[key][k] = v;
      }
    }
    if (rec.robot) Object.assign(next.robot, rec.robot);
    V.states.push(next);
    cur = next;
  }
  V.stateT = V.states.map((s) => s.t);
  V.scanT = doc.scans.map((s) => s.t);
  V.evT = doc.timeline.map((e) => e.t);
  const sc = doc.scene;
  const [x1, y1, x2, y2] = sc.bounds;
  const cv = $("map");
  const pad = 10;
  V.scale = Math.min((cv.width - 2 * pad) / (x2 - x1 || 1), (cv.height - 2 * pad) / (y2 - y1 || 1));
  V.ox = pad - x1 * V.scale + (cv.width - 2 * pad - (x2 - x1) * V.scale) / 2;
  V.oy = pad + y2 * V.scale + (cv.height - 2 * pad - (y2 - y1) * V.scale) / 2;
  V.gridImg = null;
  V.staticReady = false; V.trail = null;
  if (sc.grid) { const im = new Image(); im.onload = () => { V.staticReady = false; render(); }; im.src = sc.grid.png; V.gridImg = im; }
}

const X = (x) => V.ox + x * V.scale;
const Y = (y) => V.oy - y * V.scale;

function bsearch(arr, t) { // index of the last element <= t, or -1
  let lo = 0, hi = arr.length - 1, ans = -1;
  while (lo <= hi) { const mid = (lo + hi) >> 1; if (arr[mid] <= t + 1e-9) { ans = mid; lo = mid + 1; } else hi = mid - 1; }
  return ans;
}

function poseAt(t) {
  const P = V.doc.poses;
  if (!P.length) return null;
  const i = bsearch(V.pt, t);
  if (i < 0) return P[0].slice(1);
  if (i >= P.length - 1) return P[P.length - 1].slice(1);
  const a = P[i], b = P[i + 1];
  const dt = b[0] - a[0];
  const f = dt > 1e-9 ? (t - a[0]) / dt : 1;
  let dyaw = b[3] - a[3];
  while (dyaw > Math.PI) dyaw -= 2 * Math.PI;
  while (dyaw < -Math.PI) dyaw += 2 * Math.PI;
  return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[3] + f * dyaw];
}

function stateAt(t) {
  const i = bsearch(V.stateT, t);
  return i >= 0 ? V.states[i] : { objects: {}, people: {}, doors: {}, robot: {} };
}

function stepAt(t) { // the earliest step running at t, else the last one ended before t
  const steps = V.doc.steps;
  let last = -1;
  for (let i = 0; i < steps.length; i++) {
    const s = steps[i];
    if (s.t0 <= t + 1e-9 && t <= s.t1 + 1e-9) return i;
    if (s.t1 <= t) last = i;
  }
  return last;
}

function roomAt(x, y) {
  for (const r of V.doc.scene.rooms) {
    const p = r.outline;
    let inside = false;
    for (let i = 0, j = p.length - 1; i < p.length; j = i++) {
      if ((p[i][1] > y) !== (p[j][1] > y) && x < ((p[j][0] - p[i][0]) * (y - p[i][1])) / (p[j][1] - p[i][1]) + p[i][0]) inside = !inside;
    }
    if (inside) return r.name;
  }
  return "";
}

function nearest(x, y) {
  let best = "", bd = Infinity;
  for (const f of V.doc.scene.furniture) {
    const [a, b, c, d] = f.rect;
    const dx = Math.max(a - x, 0, x - c), dy = Math.max(b - y, 0, y - d);
    const dist = Math.hypot(dx, dy);
    if (dist < bd) { bd = dist; best = f.name; }
  }
  return bd <= 1.0 ? best : "";
}

// ---------------------------------------------------------------- drawing
const DOOR = { open: "#43a047", closed: "#e53935", locked: "#7f0000" };

function drawStatic() {
  // The map, rooms and furniture never change during a run: drawn once into an
  // offscreen canvas (again when the grid image arrives), then blitted per frame.
  const cv = $("map");
  const st = V.staticCanvas || (V.staticCanvas = document.createElement("canvas"));
  st.width = cv.width; st.height = cv.height;
  const g = st.getContext("2d");
  const sc = V.doc.scene;
  g.clearRect(0, 0, st.width, st.height);
  if (V.gridImg && V.gridImg.complete && V.gridImg.naturalWidth && sc.grid) {
    const [a, b, c, d] = sc.grid.bounds;
    g.drawImage(V.gridImg, X(a), Y(d), (c - a) * V.scale, (d - b) * V.scale);
  }
  g.lineWidth = 1.5; g.strokeStyle = "#455a64"; g.font = "11px sans-serif"; g.fillStyle = "#37474f";
  for (const r of sc.rooms) {
    g.beginPath();
    r.outline.forEach((p, i) => (i ? g.lineTo(X(p[0]), Y(p[1])) : g.moveTo(X(p[0]), Y(p[1]))));
    g.closePath(); g.stroke();
    const top = r.outline.reduce((m, p) => (p[1] > m[1] || (p[1] === m[1] && p[0] < m[0]) ? p : m), r.outline[0]);
    g.fillText(r.name, X(top[0]) + 4, Y(top[1]) + 13);
  }
  g.strokeStyle = "#8d6e63"; g.font = "10px sans-serif";
  for (const f of sc.furniture) {
    const [a, b, c, e] = f.rect;
    g.fillStyle = "#d7b98e";
    g.fillRect(X(a), Y(e), (c - a) * V.scale, (e - b) * V.scale);
    g.strokeRect(X(a), Y(e), (c - a) * V.scale, (e - b) * V.scale);
    g.fillStyle = "#5d4037";
    g.fillText(f.name, X(a) + 1, Y(b) - 2);
  }
  V.staticReady = true;
}

function trailPath(n) {
  // The trail up to pose n as one Path2D, extended as playback moves forward
  // (a seek backwards starts it again), so a frame never re-walks the whole run.
  const P = V.doc.poses;
  if (!V.trail || V.trailN > n) { V.trail = new Path2D(); V.trail.moveTo(X(P[0][1]), Y(P[0][2])); V.trailN = 0; }
  for (let i = V.trailN + 1; i <= n; i++) V.trail.lineTo(X(P[i][1]), Y(P[i][2]));
  V.trailN = n;
  return V.trail;
}

function draw(t, pose, state) {
  const cv = $("map"), g = cv.getContext("2d");
  const sc = V.doc.scene;
  if (!V.staticReady) drawStatic();
  g.clearRect(0, 0, cv.width, cv.height);
  g.drawImage(V.staticCanvas, 0, 0);
  g.font = "10px sans-serif";
  for (const d of sc.doors) {
    const st = state.doors[d.name] || d.state;
    const [a, b, c, e] = d.rect;
    g.fillStyle = DOOR[st] || "#999";
    g.fillRect(X(a), Y(e), Math.max(2, (c - a) * V.scale), Math.max(2, (e - b) * V.scale));
  }
  // trail
  const P = V.doc.poses;
  const n = bsearch(V.pt, t);
  if (n > 0) {
    g.strokeStyle = "rgba(30,136,229,0.55)"; g.lineWidth = 2;
    g.stroke(trailPath(n));
    if (pose) { g.beginPath(); g.moveTo(X(P[n][1]), Y(P[n][2])); g.lineTo(X(pose[0]), Y(pose[1])); g.stroke(); }
  }
  // laser: the last scan at or before t (within 2 s)
  const si = bsearch(V.scanT, t);
  if (si >= 0 && t - V.scanT[si] <= 2.0) {
    const s = V.doc.scans[si];
    g.fillStyle = s.recast ? "rgba(229,57,53,0.8)" : "rgba(216,27,96,0.95)";
    const [lx, ly, lyaw] = s.pose;
    for (let k = 0; k < s.ranges.length; k++) {
      const r = s.ranges[k];
      if (r >= s.range_max) continue;
      const a = s.angle_min + k * s.angle_increment + lyaw;
      g.fillRect(X(lx + r * Math.cos(a)) - 1.5, Y(ly + r * Math.sin(a)) - 1.5, 3, 3);
    }
  }
  // people
  for (const [name, p] of Object.entries(state.people)) {
    if (p[0] === null) continue;
    g.fillStyle = "#8e24aa"; g.beginPath(); g.arc(X(p[0]), Y(p[1]), 0.25 * V.scale, 0, 2 * Math.PI); g.fill();
    g.fillStyle = "#4a148c"; g.fillText(name, X(p[0]) + 0.3 * V.scale, Y(p[1]));
  }
  // objects where they truly are
  for (const [name, o] of Object.entries(state.objects)) {
    let x = o[1], y = o[2];
    const where = o[0];
    if (where === "held:robot" && pose) { x = pose[0] + 0.3 * Math.cos(pose[2]); y = pose[1] + 0.3 * Math.sin(pose[2]); }
    else if (where.startsWith("held:")) { const p = state.people[where.slice(5)]; if (p) { x = p[0] + 0.2; y = p[1]; } }
    if (x === null || y === null || x === undefined) continue;
    g.fillStyle = where.startsWith("held:") ? "#fb8c00" : "#1565c0";
    g.beginPath(); g.arc(X(x), Y(y), 3.5, 0, 2 * Math.PI); g.fill();
  }
  // robot
  if (pose) {
    const [x, y, yaw] = pose;
    g.fillStyle = "rgba(0,150,136,0.85)"; g.strokeStyle = "#004d40"; g.lineWidth = 2;
    g.beginPath(); g.arc(X(x), Y(y), 0.25 * V.scale, 0, 2 * Math.PI); g.fill(); g.stroke();
    g.beginPath(); g.moveTo(X(x), Y(y)); g.lineTo(X(x + 0.35 * Math.cos(yaw)), Y(y + 0.35 * Math.sin(yaw))); g.stroke();
  }
}

// ---------------------------------------------------------------- panels
function buildTimeline(doc) {
  $("timeline").innerHTML = doc.timeline.map((e, i) =>
    `<div class="future k-${esc(e.kind)}" data-i="${i}">${e.t.toFixed(1).padStart(7)} s  ${esc(e.kind.padEnd(12))} ${esc(e.text)}</div>`).join("");
  V.rows = Array.from($("timeline").children);
}

function buildMarks(doc) {
  const total = doc.duration || 1;
  const marks = [];
  doc.timeline.forEach((e) => { if (e.kind === "replan") marks.push(`<span title="${esc(e.text)}" style="left:${(e.t / total) * 100}%"></span>`); });
  doc.steps.forEach((s) => { if (s.status && s.status !== "success") marks.push(`<span class="fail" title="${esc(s.action + " " + s.status)}" style="left:${(s.t1 / total) * 100}%"></span>`); });
  $("marks").innerHTML = marks.join("");
}

function updateTimeline(t) {
  const idx = bsearch(V.evT, t);
  if (idx === V.lastIdx) return;
  V.lastIdx = idx;
  const nowT = idx >= 0 ? V.evT[idx] : -1;
  for (let i = 0; i < V.rows.length; i++) {
    const cls = i > idx ? "future" : Math.abs(V.evT[i] - nowT) < 1e-6 ? "now" : "past";
    const row = V.rows[i];
    if (!row.classList.contains(cls)) { row.classList.remove("future", "now", "past"); row.classList.add(cls); }
  }
  const now = V.rows.find((r) => r.classList.contains("now"));
  if (now) { // keep the moment in view inside the timeline box (not the whole page)
    const box = $("timeline");
    const top = now.offsetTop; // the box is the offset parent (position: relative)
    if (top < box.scrollTop || top > box.scrollTop + box.clientHeight - now.offsetHeight) box.scrollTop = top - box.clientHeight / 2;
  }
}

function updatePlan(t) {
  const si = stepAt(t);
  if (si === V.lastStep) return;
  V.lastStep = si;
  const steps = V.doc.steps;
  const cur = si >= 0 ? steps[si] : null;
  const planIdx = cur ? cur.plan : 0;
  const plan = V.doc.plans[planIdx];
  $("plan-label").textContent = plan ? `${planIdx} (made at ${plan.t.toFixed(1)} s${plan.cause ? "; " + plan.cause : ""})` : "";
  if (!plan) { $("plan").innerHTML = ""; return; }
  const status = {};
  steps.forEach((s) => { if (s.plan === planIdx && s.step >= 0 && s.t1 <= t + 1e-9) status[s.step] = s.status; });
  $("plan").innerHTML = plan.actions.map((a, j) => {
    const cls = [];
    if (cur && cur.plan === planIdx && cur.step === j) cls.push("current");
    else if (status[j] !== undefined) cls.push("done");
    if (status[j] && status[j] !== "success") cls.push("failed");
    const tag = status[j] && status[j] !== "success" ? ` — ${status[j]}` : "";
    return `<li class="${cls.join(" ")}">${esc(a)}${esc(tag)}</li>`;
  }).join("");
}

function updateCamera(t) {
  const looks = V.doc.looks;
  const li = looks.filter((l) => l.t <= t + 1e-9).length;
  if (li === V.lastLook) return;
  V.lastLook = li;
  $("camera").innerHTML = looks.slice(0, li).map((l) =>
    `<li class="past">${l.t.toFixed(1)} s ${esc(l.action)}: ${l.seen.length ? "saw " + esc(l.seen.join(", ")) : "saw nothing"}${l.status !== "success" ? " (" + esc(l.status) + ")" : ""}</li>`).join("") || "<li>no look yet</li>";
}

function updateAssumptions(t) {
  const idx = bsearch(V.evT, t);
  if (idx === V.lastAssume) return;
  V.lastAssume = idx;
  const held = new Map();
  for (let i = 0; i <= idx; i++) {
    const e = V.doc.timeline[i];
    if (e.kind !== "assumption") continue;
    if (e.change === "made") held.set(e.atom, e.t); else held.delete(e.atom);
  }
  $("assumptions").innerHTML = [...held].map(([a, at]) => `<li>${esc(a)} <small>(since ${at.toFixed(1)} s)</small></li>`).join("") || "<li>none</li>";
}

function updateRobot(t, pose, state) {
  const box = $("robot-info");
  if (!pose) { box.textContent = "no poses in this trace"; V.robotBuilt = false; return; }
  if (!V.robotBuilt) { // the structure once; each frame only changes the texts that moved
    box.innerHTML = 'at (<span id="rx"></span>, <span id="ry"></span>) heading <span id="rh"></span>°' +
      ' in <span id="room"></span><span id="near-at">, near </span><span id="near"></span><span id="held"></span>';
    V.robotBuilt = true;
  }
  const [x, y, yaw] = pose;
  const held = Object.entries(state.objects).filter(([, o]) => o[0] === "held:robot").map(([k]) => k);
  const near = nearest(x, y);
  const set = (id, text) => { const el = $(id); if (el.textContent !== text) el.textContent = text; };
  set("rx", x.toFixed(2));
  set("ry", y.toFixed(2));
  set("rh", (yaw * 180 / Math.PI).toFixed(0));
  set("room", roomAt(x, y));
  set("near", near);
  $("near-at").hidden = !near;
  set("held", held.length ? `, holding ${held.join(", ")}` : "");
}

function render() {
  if (!V.doc) return;
  const t0 = performance.now();
  const t = V.t;
  const pose = poseAt(t);
  const state = stateAt(t);
  draw(t, pose, state);
  updateRobot(t, pose, state);
  updatePlan(t);
  updateTimeline(t);
  updateCamera(t);
  updateAssumptions(t);
  $("clock").textContent = `${t.toFixed(1)} / ${(V.doc.duration || 0).toFixed(1)} s`;
  $("slider").value = String(t);
  V.stats.renders++;
  // the page's own cost of a frame (load-independent, unlike the gap between frames)
  const ms = performance.now() - t0;
  V.stats.maxRenderMs = Math.max(V.stats.maxRenderMs, ms);
  V.stats.renderMsTotal += ms;
}

// ---------------------------------------------------------------- controls
function setSpeedOption(v) {
  const sel = $("speed");
  if (![...sel.options].some((o) => Number(o.value) === Number(v))) {
    const o = document.createElement("option"); o.value = String(v); o.textContent = `${v}×`; sel.appendChild(o);
  }
  sel.value = String(v);
}

function bindControls() {
  $("play").addEventListener("click", () => (V.playing ? pause() : play()));
  $("speed").addEventListener("change", (e) => (V.speed = Number(e.target.value)));
  $("slider").addEventListener("input", (e) => { V.t = Number(e.target.value); render(); });
}

function play() {
  if (!V.doc) return;
  if (V.t >= (V.doc.duration || 0) && !V.live) V.t = 0;
  V.playing = true; V.lastNow = null;
  $("play").textContent = "❚❚ pause";
  requestAnimationFrame(frame);
}

function pause() {
  V.playing = false;
  $("play").textContent = "▶ play";
}

function frame(now) {
  if (!V.playing) return;
  if (V.lastNow !== null) {
    const dt = (now - V.lastNow) / 1000;
    V.stats.frames++;
    if (dt > 0.025) V.stats.dropped++; // at 60 Hz: at least one refresh missed
    if (dt > 0.05) V.stats.long++; // three or more missed
    V.stats.maxGap = Math.max(V.stats.maxGap, dt);
    V.t = Math.min(V.t + dt * V.speed, V.doc.duration || 0);
    V.lastNow = now;
    render();
  } else {
    V.lastNow = now; // the first frame only starts the clock: the moment is drawn already
  }
  if (V.t >= (V.doc.duration || 0) && V.done) { pause(); return; }
  requestAnimationFrame(frame);
}

// a test or a script can drive the page: viewer.seek(t)
V.seek = (t) => { V.t = Math.max(0, Math.min(t, V.doc ? V.doc.duration : 0)); render(); };
V.play = play;
V.pause = pause;

// ---------------------------------------------------------------- live
function startLive() {
  const es = new EventSource("/api/live");
  es.onmessage = async (msg) => {
    const info = JSON.parse(msg.data);
    const doc = await getJSON("/api/replay");
    const wasPlaying = V.playing;
    setDoc(doc, false);
    if (info.done) { V.done = true; $("live-badge").hidden = true; es.close(); }
    if (!wasPlaying && !V.userPaused) play();
  };
  $("play").addEventListener("click", () => (V.userPaused = !V.playing));
}

start().catch((e) => { document.body.insertAdjacentHTML("beforeend", `<pre id="error">${esc(e.message)}</pre>`); });
