// homebot map editor: rectangles of rooms, furniture, ways and doors over a 2D map.
// The list `ed.entities` is the working copy; the server validates and saves it.
"use strict";

const ed = {
  entities: [],
  selected: -1,
  tool: "select",
  grid: null,       // {rows, cols, resolution, origin, bounds}
  image: null,      // the grid as an <img>
  problems: [],
  view: { x1: -5, y1: -5, x2: 5, y2: 5, scale: 50, ox: 0, oy: 0 },
  drag: null,       // {mode: "draw"|"move"|"resize", ...}
  snap: 0.05,
  validations: 0,
};
window.editor = ed;

const canvas = document.getElementById("canvas");
const ctx = canvas.getContext("2d");
const $ = (id) => document.getElementById(id);
const COLORS = {
  room: ["rgba(52,152,219,0.18)", "#2471a3"],
  furniture: ["rgba(160,100,40,0.35)", "#7e5109"],
  way: ["rgba(39,174,96,0.15)", "#1e8449"],
  door: ["rgba(231,76,60,0.55)", "#b03a2e"],
};
const HIT_ORDER = { door: 0, furniture: 1, way: 2, room: 3 };

// ---- coordinates -------------------------------------------------------
function fit() {
  canvas.width = canvas.clientWidth;
  canvas.height = canvas.clientHeight;
  let b = ed.grid ? ed.grid.bounds : null;
  if (!b) {
    b = [-5, -5, 5, 5];
    for (const e of ed.entities) {
      b = [Math.min(b[0], e.rect[0]), Math.min(b[1], e.rect[1]),
           Math.max(b[2], e.rect[2]), Math.max(b[3], e.rect[3])];
    }
  }
  const [x1, y1, x2, y2] = b;
  const pad = 10;
  const scale = Math.min((canvas.width - 2 * pad) / (x2 - x1), (canvas.height - 2 * pad) / (y2 - y1));
  ed.view = { x1, y1, x2, y2, scale,
    ox: (canvas.width - scale * (x2 - x1)) / 2, oy: (canvas.height - scale * (y2 - y1)) / 2 };
}
ed.toScreen = (x, y) => [ed.view.ox + (x - ed.view.x1) * ed.view.scale,
                         ed.view.oy + (ed.view.y2 - y) * ed.view.scale];
ed.toWorld = (px, py) => [ed.view.x1 + (px - ed.view.ox) / ed.view.scale,
                          ed.view.y2 - (py - ed.view.oy) / ed.view.scale];
const round3 = (v) => Math.round(v * 1000) / 1000;
const snap = (v) => round3(Math.round(v / ed.snap) * ed.snap);
function normRect(x1, y1, x2, y2) {
  return [Math.min(x1, x2), Math.min(y1, y2), Math.max(x1, x2), Math.max(y1, y2)].map(round3);
}

// ---- drawing -----------------------------------------------------------
function draw() {
  ctx.fillStyle = "#999";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  if (ed.image && ed.grid) {
    const [gx1, gy1, gx2, gy2] = ed.grid.bounds;
    const [sx, sy] = ed.toScreen(gx1, gy2);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(ed.image, sx, sy, (gx2 - gx1) * ed.view.scale, (gy2 - gy1) * ed.view.scale);
  }
  const bad = new Set(ed.problems.map((p) => p.entity));
  const order = ed.entities.map((e, i) => i).sort(
    (a, b) => HIT_ORDER[ed.entities[b].type] - HIT_ORDER[ed.entities[a].type]);
  for (const i of order) {
    const e = ed.entities[i];
    const [px1, py1] = ed.toScreen(e.rect[0], e.rect[3]);
    const [px2, py2] = ed.toScreen(e.rect[2], e.rect[1]);
    const [fill, stroke] = COLORS[e.type];
    ctx.fillStyle = fill;
    ctx.fillRect(px1, py1, px2 - px1, py2 - py1);
    ctx.setLineDash(e.type === "way" ? [6, 4] : bad.has(i) ? [3, 3] : []);
    ctx.strokeStyle = bad.has(i) ? "#e74c3c" : stroke;
    ctx.lineWidth = i === ed.selected ? 3 : 1.5;
    ctx.strokeRect(px1, py1, px2 - px1, py2 - py1);
    ctx.setLineDash([]);
    ctx.fillStyle = "#111";
    ctx.font = e.type === "room" ? "bold 13px sans-serif" : "11px sans-serif";
    ctx.textAlign = "center";
    ctx.fillText(e.name || "(unnamed " + e.type + ")", (px1 + px2) / 2,
                 e.type === "room" ? py1 + 15 : (py1 + py2) / 2 + 4);
  }
  if (ed.selected >= 0) {
    for (const [hx, hy] of corners(ed.entities[ed.selected].rect)) {
      const [sx, sy] = ed.toScreen(hx, hy);
      ctx.fillStyle = "#fff";
      ctx.strokeStyle = "#000";
      ctx.fillRect(sx - 4, sy - 4, 8, 8);
      ctx.strokeRect(sx - 4, sy - 4, 8, 8);
    }
  }
}
function corners(r) {
  return [[r[0], r[1]], [r[2], r[1]], [r[2], r[3]], [r[0], r[3]]];
}

// ---- hit testing -------------------------------------------------------
function hitHandle(px, py) {
  if (ed.selected < 0) return -1;
  const cs = corners(ed.entities[ed.selected].rect);
  for (let k = 0; k < 4; k++) {
    const [sx, sy] = ed.toScreen(cs[k][0], cs[k][1]);
    if (Math.abs(sx - px) <= 6 && Math.abs(sy - py) <= 6) return k;
  }
  return -1;
}
function hitEntity(x, y) {
  let best = -1;
  for (let i = 0; i < ed.entities.length; i++) {
    const r = ed.entities[i].rect;
    if (x < r[0] || x > r[2] || y < r[1] || y > r[3]) continue;
    if (best < 0) { best = i; continue; }
    const a = ed.entities[i], b = ed.entities[best];
    const area = (q) => (q.rect[2] - q.rect[0]) * (q.rect[3] - q.rect[1]);
    if (HIT_ORDER[a.type] < HIT_ORDER[b.type] ||
        (HIT_ORDER[a.type] === HIT_ORDER[b.type] && area(a) < area(b))) best = i;
  }
  return best;
}
function touchingRooms(rect) {
  const out = [];
  for (const e of ed.entities) {
    if (e.type !== "room" || !e.name) continue;
    const ox = Math.min(rect[2], e.rect[2]) - Math.max(rect[0], e.rect[0]);
    const oy = Math.min(rect[3], e.rect[3]) - Math.max(rect[1], e.rect[1]);
    if (ox >= -0.02 && oy >= -0.02 && Math.max(ox, oy) > 0.02) out.push(e.name);
  }
  return out;
}

// ---- mouse -------------------------------------------------------------
canvas.addEventListener("mousedown", (ev) => {
  const [x, y] = ed.toWorld(ev.offsetX, ev.offsetY);
  if (ed.tool !== "select") {
    ed.drag = { mode: "draw", x0: snap(x), y0: snap(y), x: snap(x), y: snap(y) };
    const e = { type: ed.tool, name: "", rect: [ed.drag.x0, ed.drag.y0, ed.drag.x0, ed.drag.y0] };
    if (ed.tool === "door") { e.rooms = ["", ""]; e.side = ""; }
    if (ed.tool === "furniture") e.height = null;
    ed.entities.push(e);
    ed.selected = ed.entities.length - 1;
  } else {
    const handle = hitHandle(ev.offsetX, ev.offsetY);
    if (handle >= 0) {
      const opposite = corners(ed.entities[ed.selected].rect)[(handle + 2) % 4];
      ed.drag = { mode: "resize", fixed: opposite };
    } else {
      ed.selected = hitEntity(x, y);
      if (ed.selected >= 0) {
        ed.drag = { mode: "move", x0: x, y0: y, rect: ed.entities[ed.selected].rect.slice() };
      }
    }
  }
  showProps();
  draw();
});
canvas.addEventListener("mousemove", (ev) => {
  if (!ed.drag || ed.selected < 0) return;
  const [x, y] = ed.toWorld(ev.offsetX, ev.offsetY);
  const e = ed.entities[ed.selected];
  if (ed.drag.mode === "draw") {
    e.rect = normRect(ed.drag.x0, ed.drag.y0, snap(x), snap(y));
  } else if (ed.drag.mode === "move") {
    const dx = snap(x - ed.drag.x0), dy = snap(y - ed.drag.y0);
    const r = ed.drag.rect;
    e.rect = [r[0] + dx, r[1] + dy, r[2] + dx, r[3] + dy].map(round3);
  } else {
    e.rect = normRect(ed.drag.fixed[0], ed.drag.fixed[1], snap(x), snap(y));
  }
  showProps();
  draw();
});
window.addEventListener("mouseup", () => {
  if (!ed.drag) return;
  const e = ed.entities[ed.selected];
  if (ed.drag.mode === "draw" && e) {
    if (e.rect[2] - e.rect[0] < 0.01 || e.rect[3] - e.rect[1] < 0.01) {
      ed.entities.splice(ed.selected, 1);   // a click, not a drag: no entity
      ed.selected = -1;
    } else if (e.type === "door") {
      const rooms = touchingRooms(e.rect);
      e.rooms = [rooms[0] || "", rooms[1] || ""];
    }
  }
  ed.drag = null;
  changed();
});
window.addEventListener("keydown", (ev) => {
  if (ev.target.tagName === "INPUT" || ev.target.tagName === "SELECT") return;
  if ((ev.key === "Delete" || ev.key === "Backspace") && ed.selected >= 0) deleteSelected();
});

// ---- side panel --------------------------------------------------------
function setTool(tool) {
  ed.tool = tool;
  for (const b of document.querySelectorAll("#tools button")) {
    b.classList.toggle("on", b.dataset.tool === tool);
  }
}
for (const b of document.querySelectorAll("#tools button")) {
  b.addEventListener("click", () => setTool(b.dataset.tool));
}
function roomOptions(select, value) {
  const names = ed.entities.filter((e) => e.type === "room" && e.name).map((e) => e.name);
  select.innerHTML = "";
  for (const n of [""].concat(names)) {
    const o = document.createElement("option");
    o.value = n;
    o.textContent = n || "(none)";
    select.appendChild(o);
  }
  if (value && !names.includes(value)) {
    const o = document.createElement("option");
    o.value = value;
    o.textContent = value + " (missing)";
    select.appendChild(o);
  }
  select.value = value || "";
}
function showProps() {
  const e = ed.entities[ed.selected];
  $("props").disabled = !e;
  $("sel-type").textContent = e ? e.type : "none";
  $("door-props").style.display = e && e.type === "door" ? "" : "none";
  $("furniture-props").style.display = e && e.type === "furniture" ? "" : "none";
  if (!e) { $("prop-name").value = ""; $("prop-rect").value = ""; }
  else {
    if (document.activeElement !== $("prop-name")) $("prop-name").value = e.name;
    if (document.activeElement !== $("prop-rect")) $("prop-rect").value = e.rect.join(" ");
    if (e.type === "door") {
      roomOptions($("prop-room-a"), e.rooms[0]);
      roomOptions($("prop-room-b"), e.rooms[1]);
      $("prop-side").value = e.side || "";
    }
    if (e.type === "furniture") $("prop-height").value = e.height === null ? "" : e.height;
  }
  const list = $("list");
  list.innerHTML = "";
  ed.entities.forEach((x, i) => {
    const li = document.createElement("li");
    li.textContent = `${x.type}.${x.name || "?"}` + (x.type === "door" ? `:${x.rooms.join(",")}` : "");
    li.className = i === ed.selected ? "sel" : "";
    li.addEventListener("click", () => { ed.selected = i; showProps(); draw(); });
    list.appendChild(li);
  });
}
$("prop-name").addEventListener("input", (ev) => {
  const e = ed.entities[ed.selected];
  if (e) { e.name = ev.target.value.trim(); changed(); }
});
$("prop-rect").addEventListener("change", (ev) => {
  const e = ed.entities[ed.selected];
  const v = ev.target.value.trim().split(/[\s,]+/).map(Number);
  if (e && v.length === 4 && v.every(Number.isFinite)) { e.rect = normRect(...v); changed(); }
  else status("x1 y1 x2 y2: four numbers, please", true);
});
for (const [id, k] of [["prop-room-a", 0], ["prop-room-b", 1]]) {
  $(id).addEventListener("change", (ev) => {
    const e = ed.entities[ed.selected];
    if (e && e.type === "door") { e.rooms[k] = ev.target.value; changed(); }
  });
}
$("prop-side").addEventListener("change", (ev) => {
  const e = ed.entities[ed.selected];
  if (e && e.type === "door") { e.side = ev.target.value; changed(); }
});
$("prop-height").addEventListener("input", (ev) => {
  const e = ed.entities[ed.selected];
  if (!e || e.type !== "furniture") return;
  const v = ev.target.value === "" ? null : Number(ev.target.value);
  e.height = v === null || Number.isFinite(v) ? v : e.height;
  changed();
});
function deleteSelected() {
  if (ed.selected < 0) return;
  ed.entities.splice(ed.selected, 1);
  ed.selected = -1;
  changed();
}
$("delete").addEventListener("click", deleteSelected);

// ---- server ------------------------------------------------------------
function status(text, error) {
  $("status").textContent = text;
  $("status").className = error ? "error" : "";
}
// every write carries the session token the server put in the page
const TOKEN = document.querySelector('meta[name="homebot-token"]').content;
async function post(url, data) {
  const r = await fetch(url, { method: "POST",
                               headers: { "Content-Type": "application/json", "X-Homebot-Token": TOKEN },
                               body: JSON.stringify(data) });
  return [r.status, await r.json()];
}
let pending = null;
function changed() {
  showProps();
  draw();
  clearTimeout(pending);
  pending = setTimeout(ed.validateNow, 120);
}
ed.validateNow = async () => {
  const [code, body] = await post("/api/validate", { entities: ed.entities });
  ed.problems = code === 200 ? body.problems : [{ entity: -1, message: body.error, hint: "" }];
  const ul = $("problems");
  ul.innerHTML = "";
  for (const p of ed.problems) {
    const li = document.createElement("li");
    li.textContent = p.message + (p.hint ? ` (${p.hint})` : "");
    ul.appendChild(li);
  }
  if (!ed.problems.length) {
    const li = document.createElement("li");
    li.className = "ok";
    li.textContent = "no problems";
    ul.appendChild(li);
  }
  ed.validations += 1;
  document.body.dataset.validations = String(ed.validations);
  draw();
};
async function save(world) {
  const [code, body] = await post("/api/save", { entities: ed.entities, world });
  if (code === 200) status("saved " + body.saved.join(", "), false);
  else {
    status(body.error, true);
    if (body.problems && body.problems.length) {
      ed.problems = body.problems;
      draw();
    }
  }
  document.body.dataset.saved = String(code);
}
$("save").addEventListener("click", () => save(false));
$("save-world").addEventListener("click", () => save(true));
$("propose").addEventListener("click", async () => {
  const r = await fetch("/api/proposal");
  const body = await r.json();
  if (r.status !== 200) { status(body.error, true); return; }
  const keep = ed.entities.filter((e) => e.type === "furniture" || e.type === "way");
  ed.entities = body.entities.concat(keep);
  ed.selected = -1;
  status(`proposal: ${body.entities.filter((e) => e.type === "room").length} rooms`, false);
  changed();
});

async function start() {
  const state = await (await fetch("/api/state")).json();
  ed.grid = state.grid;
  ed.entities = state.entities;
  document.title = "homebot map editor — " + state.semantic_path;
  if (ed.grid) {
    ed.snap = Math.max(0.01, ed.grid.resolution);
    ed.image = new Image();
    await new Promise((ok) => { ed.image.onload = ok; ed.image.onerror = ok; ed.image.src = "/api/grid.png"; });
  }
  fit();
  showProps();
  await ed.validateNow();
  document.body.dataset.ready = "1";
}
window.addEventListener("resize", () => { fit(); draw(); });
start();
