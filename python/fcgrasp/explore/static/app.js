// fcgrasp explore: the part, the fingers and the verdicts, redrawn after every drag.
"use strict";
const NS = "http://www.w3.org/2000/svg";
const state = { part: null, fingers: [], mu: 0.3, analysis: null, inFlight: false, pending: null,
                latencies: [], solved: null };
window.fcgraspState = state;  // read by the browser test
const $ = (id) => document.getElementById(id);

function showError(message) {
  const box = $("error");
  box.textContent = message || "";
  box.hidden = !message;
}

async function post(path, body) {
  const response = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" },
                                       body: JSON.stringify(body) });
  const value = await response.json().catch(() => ({ error: `HTTP ${response.status}` }));
  if (!response.ok) throw new Error(`${response.status}: ${value.error}`);
  return value;
}

// Geometry: perimeter coordinate -> (edge, t), contact points, nearest boundary point.
function edgeOf(i) { const v = state.part.vertices; return [v[i], v[(i + 1) % v.length]]; }
function pointAt(f) { const [a, b] = edgeOf(f.edge); return [a[0] + f.t * (b[0] - a[0]), a[1] + f.t * (b[1] - a[1])]; }
function fingerAtS(s) {
  const v = state.part.vertices, n = v.length;
  const lengths = v.map((_, i) => { const [a, b] = edgeOf(i); return Math.hypot(b[0] - a[0], b[1] - a[1]); });
  let target = (((s % 1) + 1) % 1) * lengths.reduce((x, y) => x + y, 0);
  for (let i = 0; i < n; i++) {
    if (target <= lengths[i]) return { edge: i, t: clampT(target / lengths[i]) };
    target -= lengths[i];
  }
  return { edge: n - 1, t: 0.5 };
}
function clampT(t) { return Math.min(0.99, Math.max(0.01, t)); }  // a contact needs an edge normal
function nearest(p) {
  let best = null;
  state.part.vertices.forEach((_, i) => {
    const [a, b] = edgeOf(i), dx = b[0] - a[0], dy = b[1] - a[1];
    const t = clampT(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy));
    const q = [a[0] + t * dx, a[1] + t * dy], d = Math.hypot(q[0] - p[0], q[1] - p[1]);
    if (!best || d < best.d) best = { edge: i, t, d };
  });
  return { edge: best.edge, t: best.t };
}

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// The view: world coordinates (y up) in a group flipped by the viewBox transform.
let world = null, scale = 1;
function layout() {
  const svg = $("view"), v = state.part.vertices;
  const xs = v.map((p) => p[0]), ys = v.map((p) => p[1]);
  const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const pad = 0.25 * Math.max(x1 - x0, y1 - y0);
  svg.setAttribute("viewBox", `${x0 - pad} ${-(y1 + pad)} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`);
  svg.innerHTML = "";
  world = el("g", { transform: "scale(1,-1)" }, svg);
  scale = Math.max(x1 - x0, y1 - y0);
}
function toWorld(event) {
  const pt = $("view").createSVGPoint();
  pt.x = event.clientX; pt.y = event.clientY;
  const p = pt.matrixTransform(world.getScreenCTM().inverse());
  return [p.x, p.y];
}

function draw() {
  const a = state.analysis, part = state.part;
  world.innerHTML = "";
  const line = { "vector-effect": "non-scaling-stroke", fill: "none" };
  if (part.image) {
    const [w, h] = part.image_size;
    el("image", { href: part.image, x: 0, y: -h, width: w, height: h, transform: "scale(1,-1)", opacity: 0.6 }, world);
  }
  el("polygon", { points: part.vertices.map((p) => p.join(",")).join(" "), fill: part.image ? "#4fc3f7" : "#dfe7f2",
                  "fill-opacity": part.image ? 0.3 : 1, stroke: "#34495e", "stroke-width": 1.5,
                  "vector-effect": "non-scaling-stroke" }, world);
  const rho = a ? a.rho : scale;
  if (a && a.regions && a.regions.ends) {
    a.regions.ends.forEach(([lo, hi]) => {
      el("line", { ...line, x1: lo[0], y1: lo[1], x2: hi[0], y2: hi[1], stroke: "#27ae60", "stroke-width": 7,
                   "stroke-opacity": 0.55, class: "region" }, world);
    });
  }
  if (a) {
    const half = Math.atan(a.mu);
    a.contacts.forEach((p, k) => {
      const n = a.normals[k], arm = (sign) => {
        const c = Math.cos(sign * half), s = Math.sin(sign * half);
        return [p[0] + 0.25 * rho * (c * n[0] - s * n[1]), p[1] + 0.25 * rho * (s * n[0] + c * n[1])];
      };
      el("polyline", { ...line, points: [arm(1), p, arm(-1)].map((q) => q.join(",")).join(" "), stroke: "#e67e22",
                       "stroke-width": 1.3, class: "cone" }, world);
    });
    const forces = a.forces.every((f) => f && f.every((c) => c !== null)) ? a.forces : null;
    if (forces) {
      const big = Math.max(...forces.map((f) => Math.hypot(f[0], f[1])), 1e-300);
      forces.forEach((f, k) => {
        const p = a.contacts[k], q = [p[0] + 0.4 * rho * f[0] / big, p[1] + 0.4 * rho * f[1] / big];
        el("line", { ...line, x1: p[0], y1: p[1], x2: q[0], y2: q[1], stroke: "#c0392b", "stroke-width": 2.2,
                     class: "force" }, world);
        el("circle", { cx: q[0], cy: q[1], r: 0.012 * scale, fill: "#c0392b" }, world);
      });
    }
    const c = a.centroid, r = 0.03 * scale;
    el("path", { ...line, d: `M${c[0] - r},${c[1]}H${c[0] + r}M${c[0]},${c[1] - r}V${c[1] + r}`, stroke: "#27ae60",
                 "stroke-width": 2 }, world);
    if (a.focus) {
      const f = a.focus;
      el("path", { ...line, d: `M${f[0] - r},${f[1] - r}L${f[0] + r},${f[1] + r}M${f[0] - r},${f[1] + r}L${f[0] + r},${f[1] - r}`,
                   stroke: "#8e44ad", "stroke-width": 2, class: "focus" }, world);
    }
  }
  state.fingers.forEach((f, k) => {
    const p = pointAt(f);
    const g = el("g", { class: "finger", "data-index": k }, world);
    el("circle", { cx: p[0], cy: p[1], r: 0.035 * scale, fill: "#2c3e50", stroke: "white",
                   "stroke-width": 1.5, "vector-effect": "non-scaling-stroke" }, g);
    const label = el("text", { x: p[0], y: -p[1] + 0.012 * scale, transform: "scale(1,-1)", "font-size": 0.035 * scale,
                               "text-anchor": "middle", fill: "white" }, g);
    label.textContent = String(k);  // fingers are numbered from 0, as in the tables and plots
    g.addEventListener("pointerdown", (e) => startDrag(e, k));
  });
}

function verdicts() {
  const a = state.analysis;
  const yesNo = (id, v) => { $(id).textContent = v ? "yes" : "no"; $(id).className = v ? "yes" : "no"; };
  yesNo("fc", a.force_closure);
  yesNo("eq", a.equilibrium);
  const num = (v, d) => (v === null ? "inf" : Number(v).toPrecision(d));
  $("eps").textContent = num(a.epsilon, 4);
  $("mustar").textContent = num(a.required_friction, 4);
  $("focus").textContent = a.focus ? num(a.focus_offset, 3) : "none";
  $("fitness").textContent = num(a.paper_fitness, 4);
  $("radius").textContent = a.regions ? num(a.regions.radius, 4) : "–";
}

// One analysis request in flight; the latest finger positions wait for it.
function requestAnalysis(started) {
  const body = { vertices: state.part.vertices, contacts: state.fingers.map(pointAt), mu: state.mu };
  if (state.inFlight) { state.pending = { body, started }; return; }
  send(body, started);
}
async function send(body, started) {
  state.inFlight = true;
  try {
    state.analysis = await post("/api/analyze", body);
    showError("");
    draw();
    verdicts();
    const ms = performance.now() - started;
    state.latencies.push(ms);
    $("latency").textContent = `${ms.toFixed(1)} ms`;
  } catch (err) {
    showError(err.message);
  } finally {
    state.inFlight = false;
    document.body.dataset.busy = "";
    if (state.pending) { const p = state.pending; state.pending = null; send(p.body, p.started); }
  }
}

function startDrag(event, k) {
  event.preventDefault();
  const svg = $("view");
  svg.setPointerCapture(event.pointerId);
  const move = (e) => {
    state.fingers[k] = nearest(toWorld(e));
    draw();  // the finger follows at once; the measures follow the answer
    requestAnalysis(performance.now());
  };
  const up = () => { svg.removeEventListener("pointermove", move); svg.removeEventListener("pointerup", up); };
  svg.addEventListener("pointermove", move);
  svg.addEventListener("pointerup", up);
}

function spreadFingers(count) {
  state.fingers = Array.from({ length: count }, (_, k) => fingerAtS((k + 0.5) / count));
}

function setPart(part) {
  state.part = part;
  $("part-name").textContent = `${part.name}: ${part.vertices.length} vertices`;
  layout();
  spreadFingers(Number($("fingers").value));
  requestAnalysis(performance.now());
}

async function solve() {
  const body = { vertices: state.part.vertices, fingers: Number($("fingers").value), mu: state.mu,
                 objective: $("objective").value, seed: Number($("seed").value) };
  $("solve").disabled = true;
  try {
    const answer = await post("/api/solve", body);
    state.solved = answer.result;
    state.fingers = answer.result.edges.map((edge, k) => ({ edge, t: answer.result.t[k] }));
    $("convergence").innerHTML = answer.convergence_svg;
    showError("");
    requestAnalysis(performance.now());
  } catch (err) {
    showError(err.message);
  } finally {
    $("solve").disabled = false;
  }
}

function download() {
  const grasp = { part: state.part.name, vertices: state.part.vertices, mu: state.mu, analysis: state.analysis };
  const url = URL.createObjectURL(new Blob([JSON.stringify(grasp, null, 2)], { type: "application/json" }));
  const a = document.createElement("a");
  a.href = url; a.download = "grasp.json"; a.click();
  URL.revokeObjectURL(url);
}

function loadFile(file) {
  const reader = new FileReader();
  reader.onload = async () => {
    try {
      setPart(await post("/api/load", { filename: file.name, data: reader.result, invert: $("invert").checked }));
    } catch (err) { showError(err.message); }
  };
  reader.readAsDataURL(file);
}

async function start() {
  const part = await (await fetch("/api/part")).json();
  part.shapes.forEach((name) => el("option", {}, null) && $("gallery").add(new Option(name, name, false, name === part.name)));
  $("mu").addEventListener("change", () => { state.mu = Number($("mu").value); requestAnalysis(performance.now()); });
  $("fingers").addEventListener("change", () => { spreadFingers(Number($("fingers").value)); requestAnalysis(performance.now()); });
  $("solve").addEventListener("click", solve);
  $("download").addEventListener("click", download);
  $("file").addEventListener("change", (e) => e.target.files.length && loadFile(e.target.files[0]));
  $("gallery").addEventListener("change", async () => {
    try { setPart(await post("/api/load", { name: $("gallery").value })); } catch (err) { showError(err.message); }
  });
  setPart(part);
}
start();
