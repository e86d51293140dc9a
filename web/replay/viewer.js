// The 3D replay page's viewer (kinocatch).  The evaluate stage writes figures/replay.html: this
// script, bundled with three.js into one classic script (npm run build), and the replay data
// as JSON in <script id="replay-data">.  The page opens from the file system with no network.
//
// Two views side by side (one per method) share one orbit camera; a time slider, play/pause,
// a speed choice and a throw picker drive both, and the force trace below carries a cursor at
// the slider's time.  window.replay exposes the state for tests and benchmarks.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const COLORS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"]; // per method, in params order
const PHASE_COLORS = { approach: "#c7c7c7", contact: "#ff7f0e", hold: "#2ca02c" };
const DATA = JSON.parse(document.getElementById("replay-data").textContent);

function f32(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

// ---------------------------------------------------------------------------------- the page
const css = `
  body { margin: 0; font: 13px system-ui, sans-serif; background: #fafafa; color: #222; }
  header { display: flex; flex-wrap: wrap; gap: 10px; align-items: center; padding: 8px 12px;
           background: #fff; border-bottom: 1px solid #ddd; }
  header h1 { font-size: 15px; margin: 0 12px 0 0; }
  #time { flex: 1 1 260px; }
  #clock { font-variant-numeric: tabular-nums; min-width: 110px; }
  #stage { position: relative; height: 62vh; min-height: 320px; }
  #view { width: 100%; height: 100%; display: block; }
  .label { position: absolute; top: 8px; padding: 4px 8px; background: rgba(255,255,255,.85);
           border-radius: 4px; pointer-events: none; }
  #tracebox { position: relative; height: 170px; background: #fff; border-top: 1px solid #ddd; }
  #trace { width: 100%; height: 100%; display: block; }
  #cursor { position: absolute; left: 0; width: 2px; background: #000; pointer-events: none;
            will-change: transform; }
  footer { padding: 6px 12px; color: #666; }`;
document.head.insertAdjacentHTML("beforeend", `<style>${css}</style>`);
document.body.insertAdjacentHTML(
  "afterbegin",
  `<header>
     <h1>kinocatch replay</h1>
     <label>throw <select id="throw"></select></label>
     <button id="play" type="button">play</button>
     <label>speed <select id="speed"></select></label>
     <input id="time" type="range" min="0" max="1000" step="1" value="0" aria-label="time">
     <span id="clock"></span>
   </header>
   <div id="stage"><canvas id="view"></canvas></div>
   <div id="tracebox"><canvas id="trace"></canvas><div id="cursor"></div></div>
   <footer>Drag to orbit, wheel to zoom, right-drag to pan.  Force: the peak hand-object
     force of each control period.  Strip under the trace: approach, contact (the env's
     contact buffer), hold.</footer>`,
);
const $ = (id) => document.getElementById(id);
const stageEl = $("stage");
DATA.throws.forEach((th, i) => {
  const speed = th.speed_m_s === undefined ? "" : `, ${th.speed_m_s.toFixed(1)} m/s`;
  $("throw").add(new Option(`${th.seed}: ${th.outcome}${speed}`, String(i)));
});
DATA.speeds.forEach((s) => $("speed").add(new Option(`${s}x`, String(s))));
const labels = DATA.methods.map((m, i) => {
  const el = document.createElement("div");
  el.className = "label";
  el.style.left = `calc(${(100 * i) / DATA.methods.length}% + 8px)`;
  el.style.borderLeft = `4px solid ${COLORS[i % COLORS.length]}`;
  stageEl.appendChild(el);
  return el;
});

// ------------------------------------------------------------------------------ the 3D scene
const renderer = new THREE.WebGLRenderer({ canvas: $("view"), antialias: false });
const DPR = Math.min(window.devicePixelRatio, 2);
renderer.setPixelRatio(DPR);
renderer.setScissorTest(true);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
camera.up.set(0, 0, 1); // MuJoCo is z-up
camera.position.set(1.1, -0.85, 0.8);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0.35, 0, 0.45);
controls.update();

function geometryOf(g) {
  const s = g.size;
  switch (g.type) {
    case "sphere":
      return new THREE.SphereGeometry(s[0], 24, 16);
    case "ellipsoid":
      return new THREE.SphereGeometry(1, 24, 16).scale(s[0], s[1], s[2]);
    case "capsule": // MuJoCo: radius, half-length along z; three: along y
      return new THREE.CapsuleGeometry(s[0], 2 * s[1], 6, 16).rotateX(Math.PI / 2);
    case "cylinder":
      return new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 24).rotateX(Math.PI / 2);
    case "box":
      return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
    case "plane":
      return new THREE.PlaneGeometry(2 * (s[0] || 3), 2 * (s[1] || 3));
    default:
      return null;
  }
}

function buildScene(run) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color("#eef1f5");
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);
  const groups = run.bodies.map(() => new THREE.Group());
  groups.forEach((grp) => scene.add(grp));
  for (const g of run.geoms) {
    const geo = geometryOf(g);
    if (!geo) continue;
    const [r, gr, b, a] = g.rgba;
    const mat = new THREE.MeshLambertMaterial({
      color: new THREE.Color(r, gr, b),
      transparent: a < 1,
      opacity: a,
    });
    const mesh = new THREE.Mesh(
      geo,
      g.type === "plane" ? new THREE.MeshBasicMaterial({ color: "#d9dde3" }) : mat,
    );
    mesh.position.fromArray(g.pos);
    mesh.quaternion.set(g.quat[1], g.quat[2], g.quat[3], g.quat[0]);
    (g.body >= 0 ? groups[g.body] : scene).add(mesh);
    if (g.type === "plane") {
      const grid = new THREE.GridHelper(2 * (g.size[0] || 3), 24, 0x9aa0a8, 0xbfc4cb);
      grid.rotateX(Math.PI / 2);
      grid.position.set(g.pos[0], g.pos[1], g.pos[2] + 0.001);
      scene.add(grid);
    }
  }
  return {
    scene,
    groups,
    run,
    pos: f32(run.pos),
    quat: f32(run.quat),
    nb: run.bodies.length,
  };
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();

// frame index and blend of time t in run (clamped to the run's span)
function locate(run, t) {
  const ts = run.t;
  if (t <= ts[0]) return [0, 0];
  const n = ts.length;
  if (t >= ts[n - 1]) return [n - 1, 0];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] <= t) lo = mid;
    else hi = mid;
  }
  return [lo, (t - ts[lo]) / (ts[lo + 1] - ts[lo])];
}

function pose(view, t) {
  const [k, w] = locate(view.run, t);
  const k2 = Math.min(k + 1, view.run.steps - 1);
  const { pos, quat, nb } = view;
  for (let b = 0; b < nb; b++) {
    const i = 3 * (k * nb + b);
    const j = 3 * (k2 * nb + b);
    view.groups[b].position.set(
      pos[i] + w * (pos[j] - pos[i]),
      pos[i + 1] + w * (pos[j + 1] - pos[i + 1]),
      pos[i + 2] + w * (pos[j + 2] - pos[i + 2]),
    );
    const p = 4 * (k * nb + b);
    const q = 4 * (k2 * nb + b);
    qa.set(quat[p + 1], quat[p + 2], quat[p + 3], quat[p]);
    qb.set(quat[q + 1], quat[q + 2], quat[q + 3], quat[q]);
    view.groups[b].quaternion.slerpQuaternions(qa, qb, w);
  }
  return k;
}

// ----------------------------------------------------------------------------------- state
const state = {
  throwIndex: 0,
  t: 0,
  t0: 0,
  t1: 1,
  playing: false,
  speed: DATA.speeds[0],
  frames: 0,
  fps: 0,
  cursorX: 0,
  drawn: 0,
  scale: 1, // rendering resolution over the page's, lowered while playing if frames are slow
};
// while playing, a slow renderer (software WebGL) trades resolution for frame rate: each second
// under FPS_LOW the resolution drops a step (never under SCALE_MIN), over FPS_HIGH it climbs back;
// a paused frame is always drawn at full resolution
const FPS_LOW = 30;
const FPS_HIGH = 55;
const SCALE_MIN = 0.5;
function setScale(s) {
  state.scale = Math.min(1, Math.max(SCALE_MIN, s));
  renderer.setPixelRatio(DPR * state.scale);
}
let views = [];

// where the object is at first contact (or, without contact, its last recorded place)
function catchPoint(runs) {
  const r = runs.find((x) => x.first_contact_s !== null) || runs[0];
  const b = r.bodies.indexOf("object");
  if (b < 0) return null;
  const t = r.first_contact_s === null ? r.t[r.t.length - 1] : r.first_contact_s;
  const [k] = locate(r, t);
  const p = f32(r.pos);
  const i = 3 * (k * r.bodies.length + b);
  return new THREE.Vector3(p[i], p[i + 1], p[i + 2]);
}

function selectThrow(i) {
  state.throwIndex = i;
  const th = DATA.throws[i];
  views = DATA.methods.map((m) => buildScene(th.runs[m]));
  const runs = DATA.methods.map((m) => th.runs[m]);
  const aim = catchPoint(runs);
  if (aim) {
    // keep the camera's offset from what it looks at, so an orbit survives a change of throw
    camera.position.add(aim.clone().sub(controls.target));
    controls.target.copy(aim);
    controls.update();
  }
  state.t0 = Math.min(...runs.map((r) => r.t[0]));
  state.t1 = Math.max(...runs.map((r) => r.t[r.t.length - 1]));
  DATA.methods.forEach((m, j) => {
    const r = th.runs[m];
    const verdict = r.success ? "caught" : "dropped";
    const contact =
      r.first_contact_s === null ? "no contact" : `peak ${r.peak_force_n.toFixed(1)} N`;
    labels[j].textContent = `${m}: ${verdict}, ${contact} (${r.variant})`;
  });
  $("throw").value = String(i);
  setTime(state.t0);
}

function setTime(t) {
  state.t = Math.min(Math.max(t, state.t0), state.t1);
  const u = (state.t - state.t0) / Math.max(state.t1 - state.t0, 1e-9);
  $("time").value = String(Math.round(1000 * u));
  draw();
}

// ------------------------------------------------------------------------------- the trace
const trace = $("trace");
const tctx = trace.getContext("2d");

// the trace is drawn once per throw and size; the cursor is an element moved over it
const cursorEl = $("cursor");
let traceKey = null;

function traceLayout(w, h, nRuns) {
  const strip = 7;
  const layout = { left: 48, right: w - 12, top: 10, strip, bottom: h - 24 - strip * nRuns };
  layout.x = (t) =>
    layout.left + ((t - state.t0) / Math.max(state.t1 - state.t0, 1e-9)) * (layout.right - layout.left);
  return layout;
}

function drawTraceBackground(ctx, w, h, runs, L) {
  const fmax = Math.max(1, ...runs.flatMap((r) => r.force_n)) * 1.1;
  const y = (f) => L.bottom - (f / fmax) * (L.bottom - L.top);
  ctx.clearRect(0, 0, w, h);
  ctx.strokeStyle = "#999";
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(L.left, L.top);
  ctx.lineTo(L.left, L.bottom);
  ctx.lineTo(L.right, L.bottom);
  ctx.stroke();
  ctx.fillStyle = "#555";
  ctx.font = "11px system-ui, sans-serif";
  ctx.fillText(`${fmax.toFixed(0)} N`, 4, L.top + 8);
  ctx.fillText("0", 30, L.bottom);
  ctx.fillText(`t = ${state.t0.toFixed(2)} s`, L.left, h - 4);
  ctx.fillText(`${state.t1.toFixed(2)} s`, L.right - 40, h - 4);
  runs.forEach((r, j) => {
    ctx.strokeStyle = COLORS[j % COLORS.length];
    ctx.lineWidth = 1.6;
    ctx.beginPath();
    r.t.forEach((t, k) => (k ? ctx.lineTo(L.x(t), y(r.force_n[k])) : ctx.moveTo(L.x(t), y(0))));
    ctx.stroke();
    const ys = L.bottom + 4 + j * L.strip;
    r.t.forEach((t, k) => {
      const t2 = k + 1 < r.t.length ? r.t[k + 1] : t + DATA.control_period_s;
      ctx.fillStyle = PHASE_COLORS[DATA.phases[r.phase[k]]];
      ctx.fillRect(L.x(t), ys, Math.max(1, L.x(t2) - L.x(t)), L.strip - 2);
    });
  });
}

function drawTrace() {
  const dpr = Math.min(window.devicePixelRatio, 2);
  const w = trace.clientWidth;
  const h = trace.clientHeight;
  const W = Math.round(w * dpr);
  const H = Math.round(h * dpr);
  const th = DATA.throws[state.throwIndex];
  const runs = DATA.methods.map((m) => th.runs[m]);
  const L = traceLayout(w, h, runs.length);
  const key = `${state.throwIndex}:${state.t0}:${state.t1}:${W}x${H}`;
  if (traceKey !== key) {
    trace.width = W;
    trace.height = H;
    tctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawTraceBackground(tctx, w, h, runs, L);
    cursorEl.style.top = `${L.top}px`;
    cursorEl.style.height = `${L.bottom + L.strip * runs.length + 4 - L.top}px`;
    traceKey = key;
  }
  state.cursorX = L.x(state.t);
  cursorEl.style.transform = `translateX(${(state.cursorX - 1).toFixed(1)}px)`;
}

// ------------------------------------------------------------------------------- drawing
function resize() {
  const w = stageEl.clientWidth;
  const h = stageEl.clientHeight;
  const c = renderer.domElement;
  if (c.width !== Math.round(w * renderer.getPixelRatio())) renderer.setSize(w, h, false);
  camera.aspect = w / views.length / h;
  camera.updateProjectionMatrix();
}

function draw() {
  resize();
  const w = stageEl.clientWidth;
  const h = stageEl.clientHeight;
  const n = views.length;
  views.forEach((v, j) => {
    pose(v, state.t);
    const x0 = Math.round((j * w) / n);
    const x1 = Math.round(((j + 1) * w) / n);
    renderer.setViewport(x0, 0, x1 - x0, h);
    renderer.setScissor(x0, 0, x1 - x0 - (j < n - 1 ? 2 : 0), h);
    renderer.render(v.scene, camera);
  });
  drawTrace();
  $("clock").textContent = `t = ${state.t.toFixed(3)} s`;
  state.drawn += 1;
}

let last = null;
let fpsFrom = null;
let fpsCount = 0;
function tick(now) {
  if (!state.playing) return;
  if (last !== null) {
    let t = state.t + ((now - last) / 1000) * state.speed;
    if (t >= state.t1) t = state.t0; // loop
    state.t = t;
    setTime(t);
  }
  last = now;
  fpsCount += 1;
  if (fpsFrom === null) fpsFrom = now;
  if (now - fpsFrom >= 1000) {
    state.fps = (1000 * fpsCount) / (now - fpsFrom);
    if (state.fps < FPS_LOW && state.scale > SCALE_MIN) setScale(state.scale * 0.8);
    else if (state.fps > FPS_HIGH && state.scale < 1) setScale(state.scale * 1.25);
    fpsFrom = now;
    fpsCount = 0;
  }
  state.frames += 1;
  requestAnimationFrame(tick);
}

function setPlaying(on) {
  state.playing = on;
  $("play").textContent = on ? "pause" : "play";
  last = null;
  fpsFrom = null;
  fpsCount = 0;
  if (on) requestAnimationFrame(tick);
  else if (state.scale < 1) {
    setScale(1);
    draw();
  }
}

$("play").addEventListener("click", () => setPlaying(!state.playing));
$("speed").addEventListener("change", (e) => {
  state.speed = Number(e.target.value);
});
$("throw").addEventListener("change", (e) => selectThrow(Number(e.target.value)));
$("time").addEventListener("input", (e) => {
  setTime(state.t0 + (Number(e.target.value) / 1000) * (state.t1 - state.t0));
});
controls.addEventListener("change", () => {
  if (!state.playing) draw();
});
window.addEventListener("resize", () => draw());

selectThrow(0);
window.replay = {
  ready: true,
  data: DATA,
  state: () => ({ ...state, throws: DATA.throws.length }),
  setPlaying,
  setTime,
  selectThrow,
};
