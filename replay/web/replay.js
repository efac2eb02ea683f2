// The replay viewer of `orchestrate evaluate --replay` (see replay/src/lib.rs for the
// data it reads). World frame as in the plant: x forward, y left, z up, metres.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const root = document.documentElement;
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

// ---------------------------------------------------------------- data
function bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}
const f32 = (s) => { const u = bytes(s); return new Float32Array(u.buffer, 0, u.length >> 2); };
const i16 = (s) => { const u = bytes(s); return new Int16Array(u.buffer, 0, u.length >> 1); };
const u32 = (s) => { const u = bytes(s); return new Uint32Array(u.buffer, 0, u.length >> 2); };

function decodeTrack(t) {
  const d = {
    ...t,
    times: f32(t.times), pos: f32(t.positions), quat: i16(t.quaternions),
    contacts: bytes(t.contacts), pitch: f32(t.pitch_deg), roll: f32(t.roll_deg),
    distance: f32(t.distance), valid: bytes(t.valid),
  };
  const n = t.frames, nb = t.bodies;
  const ok = n > 0 && d.times.length === n && d.pos.length === n * nb * 3 &&
    d.quat.length === n * nb * 4 && d.contacts.length === n && d.pitch.length === n &&
    d.roll.length === n && d.distance.length === n && d.valid.length === n;
  if (!ok) throw new Error(`track "${t.label}": its arrays do not hold ${n} frames of ${nb} bodies`);
  return d;
}

const data = JSON.parse(document.getElementById("replay-data").textContent);
const tracks = data.tracks.map(decodeTrack);
const longest = tracks.reduce((a, b) => (b.frames > a.frames ? b : a));
const tEnd = longest.times[longest.frames - 1];

/** Index of the last frame of `track` at or before time `t`. */
function frameAt(track, t) {
  const ts = track.times;
  if (!(t > ts[0])) return 0;
  let lo = 0, hi = track.frames - 1;
  if (t >= ts[hi] - 1e-4) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (ts[mid] <= t + 1e-4) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function parseHash() {
  const h = {};
  for (const part of location.hash.replace(/^#/, "").split("&")) {
    const [k, v] = part.split("=");
    if (k) h[decodeURIComponent(k)] = v === undefined ? "" : decodeURIComponent(v);
  }
  return h;
}

// ---------------------------------------------------------------- scene
const view = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.domElement.className = "scene";
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;
view.prepend(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xdfe8f1);
const camera = new THREE.PerspectiveCamera(45, 1, 0.02, 300);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f80, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
Object.assign(sun.shadow.camera, { left: -1.6, right: 1.6, top: 1.6, bottom: -1.6, near: 0.1, far: 10 });
scene.add(sun, sun.target);
const ground = [];

function terrainTexture(tex) {
  const n = tex.width * tex.height;
  const gray = bytes(tex.data);
  const rgba = new Uint8Array(4 * n);
  for (let i = 0; i < n; i++) {
    // The camera's albedo, lifted so that the ground reads as ground and the robot stands out.
    rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = 95 + 0.62 * gray[i];
    rgba[4 * i + 3] = 255;
  }
  const t = new THREE.DataTexture(rgba, tex.width, tex.height, THREE.RGBAFormat);
  t.colorSpace = THREE.SRGBColorSpace;
  t.magFilter = THREE.LinearFilter;
  t.minFilter = THREE.LinearMipmapLinearFilter;
  t.generateMipmaps = true;
  t.anisotropy = 4;
  t.needsUpdate = true;
  return t;
}

function buildTerrain(T) {
  const v = f32(T.vertices);
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.BufferAttribute(v, 3));
  const [x0, y0, x1, y1] = T.region;
  const uv = new Float32Array((v.length / 3) * 2);
  for (let i = 0; i < v.length / 3; i++) {
    uv[2 * i] = (v[3 * i] - x0) / (x1 - x0);
    uv[2 * i + 1] = (v[3 * i + 1] - y0) / (y1 - y0);
  }
  geo.setAttribute("uv", new THREE.BufferAttribute(uv, 2));
  geo.setIndex(new THREE.BufferAttribute(u32(T.indices), 1));
  geo.computeVertexNormals();
  const mat = new THREE.MeshLambertMaterial({ color: 0xd4dcc0, map: terrainTexture(T.texture) });
  const mesh = new THREE.Mesh(geo, mat);
  mesh.receiveShadow = true;
  scene.add(mesh);
  ground.push(mesh);
  if (T.plane_z !== null && T.plane_z !== undefined) {
    const plane = new THREE.Mesh(new THREE.PlaneGeometry(400, 400),
      new THREE.MeshLambertMaterial({ color: 0xaab49a }));
    plane.position.set((x0 + x1) / 2, (y0 + y1) / 2, T.plane_z);
    plane.receiveShadow = true;
    scene.add(plane);
    ground.push(plane);
  }
  if (T.finish) scene.add(finishLine(T.finish));
}

/** A 4 cm black-and-white chequered ribbon through the finish line's points. */
function finishLine(points) {
  const pos = [], col = [], idx = [];
  points.forEach(([x, y, z], i) => {
    pos.push(x - 0.02, y, z + 0.003, x + 0.02, y, z + 0.003);
    const c = Math.floor(i / 2) % 2 ? 0.08 : 0.95;
    col.push(c, c, c, c, c, c);
    if (i > 0) { const a = 2 * (i - 1); idx.push(a, a + 2, a + 1, a + 1, a + 2, a + 3); }
  });
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
  geo.setAttribute("color", new THREE.Float32BufferAttribute(col, 3));
  geo.setIndex(idx);
  return new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide }));
}

function primitiveMesh(p, material) {
  const v = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  let mesh;
  if (p.kind === "box") {
    mesh = new THREE.Mesh(new THREE.BoxGeometry(p.size[0], p.size[1], p.size[2]), material);
    mesh.position.copy(v(p.center));
  } else if (p.kind === "capsule") {
    const a = v(p.from), b = v(p.to), d = b.clone().sub(a);
    mesh = new THREE.Mesh(new THREE.CapsuleGeometry(p.radius, d.length(), 4, 10), material);
    mesh.position.copy(a.add(b).multiplyScalar(0.5));
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
  } else {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(p.radius, 16, 12), material);
    mesh.position.copy(v(p.center));
  }
  mesh.castShadow = true;
  return mesh;
}

const footMaterial = new THREE.MeshLambertMaterial({ color: 0x343a40 });
const contactMaterial = new THREE.MeshLambertMaterial({ color: 0x2fd14f, emissive: 0x0c5a1c });

function buildRobot(track, index) {
  const group = new THREE.Group();
  // Tracks after the first are pushed back in depth a little, so that where two robots
  // coincide (the same start, or the same controller) the first one is seen, not a flicker.
  const behind = index > 0 ? { polygonOffset: true, polygonOffsetFactor: 2 * index, polygonOffsetUnits: 4 * index } : {};
  const trunk = new THREE.MeshLambertMaterial({ color: new THREE.Color(track.color), ...behind });
  const segment = new THREE.MeshLambertMaterial({
    color: new THREE.Color(track.color).lerp(new THREE.Color(0x5c636a), 0.75), ...behind,
  });
  const bodies = [], feet = [];
  for (const shape of data.bodies) {
    const body = new THREE.Group();
    for (const p of shape.primitives) {
      const m = primitiveMesh(p, shape.part === "trunk" ? trunk : p.kind === "sphere" ? footMaterial : segment);
      if (p.kind === "sphere") feet[shape.leg] = m;
      body.add(m);
    }
    group.add(body);
    bodies.push(body);
  }
  scene.add(group);
  return { group, bodies, feet, frustum: buildFrustum(), marker: buildEndMarker(track) };
}

function buildFrustum() {
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.BufferAttribute(new Float32Array(16 * 3), 3));
  const lines = new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ color: 0xae3ec9 }));
  lines.frustumCulled = false;
  scene.add(lines);
  return lines;
}

function buildEndMarker(track) {
  const bad = track.end.kind === "fallen" || track.end.kind === "non_finite";
  if (!bad) return null;
  const g = new THREE.Group();
  const mat = new THREE.MeshBasicMaterial({ color: 0xe03131 });
  // Upright in the x-z plane, above where the trunk last was.
  for (const a of [Math.PI / 4, -Math.PI / 4]) {
    const bar = new THREE.Mesh(new THREE.BoxGeometry(0.24, 0.02, 0.03), mat);
    bar.rotation.y = a;
    g.add(bar);
  }
  const [x, y, z] = track.end.position;
  g.position.set(x, y, z + 0.32);
  g.visible = false;
  scene.add(g);
  return g;
}

buildTerrain(data.terrain);
const robots = tracks.map(buildRobot);

// ---------------------------------------------------------------- camera of the robot
const cam = data.camera;
const camCorners = (() => {
  const p = THREE.MathUtils.degToRad(cam.mount_pitch_deg);
  const th = Math.tan(THREE.MathUtils.degToRad(cam.hfov_deg) / 2);
  const tv = th * cam.height / cam.width;
  const axis = new THREE.Vector3(Math.cos(p), 0, -Math.sin(p));
  const left = new THREE.Vector3(0, 1, 0);
  const up = new THREE.Vector3(Math.sin(p), 0, Math.cos(p));
  return [[1, 1], [-1, 1], [-1, -1], [1, -1]].map(([l, u]) =>
    axis.clone().addScaledVector(left, l * th).addScaledVector(up, u * tv).normalize());
})();
const raycaster = new THREE.Raycaster();

function updateFrustum(lines, trunkPos, trunkQuat) {
  const c = new THREE.Vector3(...cam.mount_offset).applyQuaternion(trunkQuat).add(trunkPos);
  const ends = camCorners.map((d0) => {
    const d = d0.clone().applyQuaternion(trunkQuat);
    raycaster.set(c, d);
    raycaster.far = 3;
    const hit = raycaster.intersectObjects(ground, false)[0];
    return hit ? hit.point : c.clone().addScaledVector(d, 0.6);
  });
  const a = lines.geometry.attributes.position;
  let k = 0;
  const put = (p) => { a.setXYZ(k++, p.x, p.y, p.z); };
  for (let i = 0; i < 4; i++) { put(c); put(ends[i]); put(ends[i]); put(ends[(i + 1) % 4]); }
  a.needsUpdate = true;
}

// ---------------------------------------------------------------- state and drawing
const state = { time: 0, playing: false, speed: 1, view: "follow", fixed: false, bare: false };
const viewOffsets = {
  follow: new THREE.Vector3(-0.95, -1.05, 0.6),
  side: new THREE.Vector3(0.0, 1.45, 0.3),
  top: new THREE.Vector3(-0.25, 0.0, 2.1),
};
const tmpP = new THREE.Vector3(), tmpQ = new THREE.Quaternion();

function bodyPose(track, k, b) {
  const i = k * track.bodies + b;
  tmpP.set(track.pos[3 * i], track.pos[3 * i + 1], track.pos[3 * i + 2]);
  const q = track.quat;
  tmpQ.set(q[4 * i] / 32767, q[4 * i + 1] / 32767, q[4 * i + 2] / 32767, q[4 * i + 3] / 32767).normalize();
}

function placeRobot(track, robot, t) {
  const k = frameAt(track, t);
  for (let b = 0; b < track.bodies; b++) {
    bodyPose(track, k, b);
    robot.bodies[b].position.copy(tmpP);
    robot.bodies[b].quaternion.copy(tmpQ);
  }
  robot.feet.forEach((m, leg) => { m.material = track.contacts[k] & (1 << leg) ? contactMaterial : footMaterial; });
  bodyPose(track, k, 0);
  const trunk = tmpP.clone(), q = tmpQ.clone();
  robot.frustum.visible = robot.group.visible;
  if (robot.group.visible) updateFrustum(robot.frustum, trunk, q);
  const ended = t >= track.end.time - 1e-4 && track.end.kind !== "running";
  if (robot.marker) robot.marker.visible = ended && robot.group.visible;
  return { k, trunk, ended };
}

function followCamera(target) {
  if (state.fixed || state.view === "free") return;
  const offset = camera.position.clone().sub(controls.target);
  controls.target.copy(target);
  camera.position.copy(target).add(offset);
}

function render() {
  const placed = tracks.map((tr, i) => placeRobot(tr, robots[i], state.time));
  followCamera(placed[0].trunk);
  const target = placed[0].trunk;
  sun.target.position.copy(target);
  sun.position.copy(target).add(new THREE.Vector3(-1.2, 1.0, 3.0));
  controls.update();
  renderer.render(scene, camera);
  updateOverlay(placed);
  drawCursors();
  root.dataset.time = state.time.toFixed(4);
  root.dataset.frame = String(placed[0].k);
}

// ---------------------------------------------------------------- panel and controls
const $ = (id) => document.getElementById(id);
const slider = $("slider");
slider.max = String(longest.frames - 1);
$("title").textContent = data.title;
$("subtitle").textContent = data.subtitle;
document.title = data.title;

function endText(track) {
  const e = track.end;
  return e.message;
}

tracks.forEach((track, i) => {
  const div = document.createElement("div");
  div.className = "track";
  const s = track.summary;
  div.innerHTML = `<label><input type="checkbox" checked><span class="swatch"></span><span class="name"></span></label>
    <div class="end"></div><div class="figures"></div>`;
  div.querySelector(".swatch").style.background = track.color;
  div.querySelector(".name").textContent = track.label;
  const end = div.querySelector(".end");
  end.textContent = endText(track);
  if (track.end.kind === "fallen" || track.end.kind === "non_finite") end.classList.add("bad");
  div.querySelector(".figures").textContent =
    `${s.distance_m.toFixed(3)} m in ${s.duration_s.toFixed(2)} s; mean |pitch| ${s.mean_abs_pitch_deg.toFixed(2)} deg, |roll| ${s.mean_abs_roll_deg.toFixed(2)} deg`;
  div.querySelector("input").addEventListener("change", (ev) => {
    robots[i].group.visible = ev.target.checked;
    render();
  });
  div.dataset.end = track.end.kind;
  $("tracks").appendChild(div);
});
$("legend").innerHTML = "Feet turn <b style='color:#1f9e3a'>green</b> on the ground. " +
  "<b style='color:#ae3ec9'>Magenta</b>: the trunk camera's field of view down to the ground" +
  (cam.used ? "." : " (not an input of this controller).") +
  " <b style='color:#e03131'>Red X</b>: where an episode ended early." +
  (data.terrain.finish ? " Chequered line: the finish." : "");

function updateOverlay(placed) {
  const msgs = [];
  tracks.forEach((tr, i) => {
    if (placed[i].ended && robots[i].marker && robots[i].group.visible) msgs.push(`${tr.label}: ${endText(tr)}`);
  });
  const banner = $("banner");
  banner.hidden = msgs.length === 0;
  banner.textContent = msgs.join(" | ");
  $("time").textContent = `t = ${state.time.toFixed(3)} s`;
  $("caption").textContent = state.bare ? `${data.world}   t = ${state.time.toFixed(2)} s` : "";
}

function setFrame(k) {
  state.time = longest.times[Math.max(0, Math.min(longest.frames - 1, k))];
  render();
}

slider.addEventListener("input", () => setFrame(Number(slider.value)));
function syncSlider() { slider.value = String(frameAt(longest, state.time)); }

$("play").addEventListener("click", () => setPlaying(!state.playing));
$("speed").addEventListener("change", (e) => { state.speed = Number(e.target.value); });
$("viewmode").addEventListener("change", (e) => setView(e.target.value));
window.addEventListener("keydown", (e) => {
  if (e.key === " ") { setPlaying(!state.playing); e.preventDefault(); }
  if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
    setPlaying(false);
    slider.value = String(Number(slider.value) + (e.key === "ArrowRight" ? 1 : -1));
    slider.dispatchEvent(new Event("input"));
  }
});

function setPlaying(on) {
  state.playing = on;
  if (on && state.time >= tEnd - 1e-6) state.time = 0;
  $("play").innerHTML = on ? "&#10074;&#10074;" : "&#9654;";
  lastTick = null;
  if (on) requestAnimationFrame(tick);
}

let lastTick = null;
function tick(now) {
  if (!state.playing) return;
  if (lastTick !== null) state.time = Math.min(tEnd, state.time + ((now - lastTick) / 1000) * state.speed);
  lastTick = now;
  syncSlider();
  render();
  if (state.time >= tEnd) setPlaying(false);
  else requestAnimationFrame(tick);
}

function setView(mode) {
  state.view = mode;
  $("viewmode").value = mode;
  if (mode !== "free" && !state.fixed) {
    const k = frameAt(tracks[0], state.time);
    bodyPose(tracks[0], k, 0);
    controls.target.copy(tmpP);
    camera.position.copy(tmpP).add(viewOffsets[mode]);
  }
  render();
}

// ---------------------------------------------------------------- plots
const plots = [
  { canvas: $("plot-pitch"), key: "pitch" },
  { canvas: $("plot-roll"), key: "roll" },
  { canvas: $("plot-distance"), key: "distance" },
];
const PAD = { l: 34, r: 6, t: 6, b: 16 };

function drawPlot(p) {
  const c = p.canvas, g = c.getContext("2d"), w = c.width, h = c.height;
  let lo = Infinity, hi = -Infinity;
  for (const tr of tracks) for (let k = 0; k < tr.frames; k++) {
    if (!tr.valid[k]) continue;
    lo = Math.min(lo, tr[p.key][k]); hi = Math.max(hi, tr[p.key][k]);
  }
  if (!(hi > lo)) { lo = (isFinite(lo) ? lo : 0) - 1; hi = lo + 2; }
  const m = 0.06 * (hi - lo); lo -= m; hi += m;
  const X = (t) => PAD.l + (w - PAD.l - PAD.r) * (t / Math.max(tEnd, 1e-9));
  const Y = (v) => PAD.t + (h - PAD.t - PAD.b) * (1 - (v - lo) / (hi - lo));
  g.fillStyle = "#fff"; g.fillRect(0, 0, w, h);
  g.strokeStyle = "#ccc"; g.fillStyle = "#555"; g.font = "10px sans-serif"; g.lineWidth = 1;
  for (const v of [lo + m, (lo + hi) / 2, hi - m]) {
    g.beginPath(); g.moveTo(PAD.l, Y(v)); g.lineTo(w - PAD.r, Y(v)); g.stroke();
    g.fillText((Math.abs(v) < 5e-3 ? 0 : v).toFixed(Math.abs(hi - lo) < 5 ? 2 : 1), 1, Y(v) + 3);
  }
  const step = tEnd > 20 ? 5 : tEnd > 8 ? 2 : tEnd > 3 ? 1 : 0.5;
  for (let t = 0; t <= tEnd + 1e-9; t += step) g.fillText(t.toFixed(step < 1 ? 1 : 0), X(t) - 4, h - 3);
  tracks.forEach((tr) => {
    g.strokeStyle = tr.color; g.lineWidth = 1.3; g.beginPath();
    let pen = false;
    for (let k = 0; k < tr.frames; k++) {
      if (!tr.valid[k]) { pen = false; continue; }
      const x = X(tr.times[k]), y = Y(tr[p.key][k]);
      if (pen) g.lineTo(x, y); else g.moveTo(x, y);
      pen = true;
    }
    g.stroke();
  });
  p.image = g.getImageData(0, 0, w, h);
  p.X = X;
  c.addEventListener("click", (e) => {
    const r = c.getBoundingClientRect();
    const t = ((e.clientX - r.left) * (w / r.width) - PAD.l) / (w - PAD.l - PAD.r) * tEnd;
    setPlaying(false);
    state.time = Math.max(0, Math.min(tEnd, t));
    syncSlider();
    render();
  });
}

/** Feet on the ground over time: a row per leg and track (LF, RF, LH, RH). */
const gait = { canvas: $("plot-contacts") };
function drawGait() {
  const c = gait.canvas, rows = 4 * tracks.length, rowH = 7;
  c.height = rows * rowH + PAD.t + PAD.b;
  c.style.height = c.height + "px";
  const g = c.getContext("2d"), w = c.width;
  const X = (t) => PAD.l + (w - PAD.l - PAD.r) * (t / Math.max(tEnd, 1e-9));
  g.fillStyle = "#fff"; g.fillRect(0, 0, w, c.height);
  g.font = "9px sans-serif";
  tracks.forEach((tr, ti) => {
    ["LF", "RF", "LH", "RH"].forEach((name, leg) => {
      const y = PAD.t + (4 * ti + leg) * rowH;
      g.fillStyle = "#555";
      g.fillText(name, 2 + 14 * ti, y + rowH - 1);
      g.fillStyle = tr.color;
      for (let k = 0; k < tr.frames; k++) {
        if (tr.contacts[k] & (1 << leg)) {
          const x = X(tr.times[k]), x2 = X(tr.times[Math.min(k + 1, tr.frames - 1)]);
          g.fillRect(x, y + 1, Math.max(1, x2 - x + 0.5), rowH - 2);
        }
      }
    });
  });
  gait.image = g.getImageData(0, 0, w, c.height);
  gait.X = X;
}

function drawCursors() {
  if (state.bare) return;
  for (const p of [...plots, gait]) {
    if (!p.image) continue;
    const g = p.canvas.getContext("2d");
    g.putImageData(p.image, 0, 0);
    g.strokeStyle = "#111"; g.lineWidth = 1;
    g.beginPath(); g.moveTo(p.X(state.time), 0); g.lineTo(p.X(state.time), p.canvas.height); g.stroke();
  }
}

// ---------------------------------------------------------------- hash, size, start
function applyHash() {
  const h = parseHash();
  state.bare = h.ui === "0";
  document.body.classList.toggle("bare", state.bare);
  if (h.fov) camera.fov = Number(h.fov);
  if (h.speed) { state.speed = Number(h.speed); $("speed").value = h.speed; }
  if (h.cam) {
    const c = h.cam.split(",").map(Number);
    if (c.length !== 6 || c.some((x) => !isFinite(x))) throw new Error(`#cam needs 6 numbers, got "${h.cam}"`);
    state.fixed = true;
    controls.enabled = false;
    camera.position.set(c[0], c[1], c[2]);
    controls.target.set(c[3], c[4], c[5]);
  }
  resize();
  if (h.t !== undefined) {
    // Through the slider, as a user would move it.
    slider.value = String(frameAt(longest, Number(h.t)));
    slider.dispatchEvent(new Event("input"));
  }
  setView(h.view && viewOffsets[h.view] ? h.view : h.view === "free" ? "free" : state.view);
  if (h.play === "1") setPlaying(true);
}

function resize() {
  const w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
new ResizeObserver(() => { resize(); render(); }).observe(view);
window.addEventListener("hashchange", applyHash);

plots.forEach(drawPlot);
drawGait();
applyHash();
render();
// Wait for the GPU to finish drawing the first frame (read back one pixel), then stamp the
// time since navigation: what "first frame" means in data-first-frame-ms.
{
  const gl = renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}
root.dataset.firstFrameMs = performance.now().toFixed(0);
root.dataset.replay = "ready";
console.log(`REPLAY READY: first frame ${root.dataset.firstFrameMs} ms after navigation, ${tracks.length} track(s), ${longest.frames} frames`);
