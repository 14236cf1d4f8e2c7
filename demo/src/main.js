// The demo page: UI state, the rot-wasm calls, and what to draw. See ../README.md.
import { Rotation, SquadSpline, spherical, about } from './rot.js';
import { createScene } from './scene.js';
import { num, vec, deg } from './format.js';
import { FRAMES, PRESETS, frameAxes, axisLetters, reexpressAttitude } from './frames.js';
import { CURVES, INTEGRATORS, randomKeys, rateCurves, coningMotion, gyroRun } from './time.js';
import { FILTERS, estimationRun, fromWorld } from './estimation.js';
import { drawPlot } from './plot.js';

const $ = (id) => document.getElementById(id);

// ------------------------------------------------------------------------------ conventions
const TAIT_BRYAN = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const PROPER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const isExtrinsic = (seq) => seq === seq.toLowerCase();
const isProper = (seq) => seq[0].toLowerCase() === seq[2].toLowerCase();
const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const GREEK = ['α', 'β', 'γ'];
const NEAR_DEG = 8; // "approaching gimbal lock" warning, degrees from the singular middle angle

/** Ring layout, outer → inner: for each ring the axis letter and the index of its angle. */
function ringLayout(seq) {
  const axes = seq.toLowerCase().split('');
  // intrinsic "ABC": R = R_A(α)·R_B(β)·R_C(γ): outer ring A carries the rest.
  // extrinsic "abc": R = R_c(γ)·R_b(β)·R_a(α): the last (world) rotation is the outer ring.
  const order = isExtrinsic(seq) ? [2, 1, 0] : [0, 1, 2];
  return order.map((i) => ({ axis: axes[i], angle: i }));
}

/** Middle angle range in degrees and its singular values. */
function middleRange(seq) {
  return isProper(seq) ? { min: 0, max: 180, singular: [0, 180] } : { min: -90, max: 90, singular: [-90, 90] };
}

function distanceToLock(seq, beta) {
  return Math.min(...middleRange(seq).singular.map((s) => Math.abs(beta - s)));
}

// ------------------------------------------------------------------------------------ state
const state = {
  mode: 'euler',
  seq: 'ZYX',
  angles: [-55, 25, 15],
  keys: [],
  sel: 0,
  t: 0,
  playing: false,
  follow: 'slerp',
  methods: { slerp: true, nlerp: true, squad: true, euler: true },
  sph: { r: 2, theta: 50, phi: 120 },
  anim: null, // the gimbal-lock demonstration, when running
};

const METHODS = {
  // slerp first and wide, nlerp on top and thin: they share one path, both stay visible
  slerp: { name: 'slerp', color: 0x5ad1ff, css: '#5ad1ff', width: 6, desc: 'great arc, constant speed' },
  nlerp: { name: 'nlerp', color: 0xffc34d, css: '#ffc34d', width: 2.2, desc: 'lerp the quaternion, normalise' },
  squad: { name: 'squad spline', color: 0xc08bff, css: '#c08bff', width: 3.2, desc: 'smooth (C¹) through all keys' },
  euler: { name: 'Euler-angle lerp', color: 0xff6b6b, css: '#ff6b6b', width: 3.2, desc: 'lerp each angle (current convention)' },
};

const EXAMPLE_KEYS = [
  [0, 0, 0],
  [100, 35, 20],
  [170, -25, 120],
  [-100, 40, -60],
];

// -------------------------------------------------------------------------------- the scene
const sphToCart = (r, theta, phi) => spherical.toCartesian(r, theta, phi);
const view = createScene($('view'), $('labels'), sphToCart);
if (!view.webgl) {
  // No 3D view: say why; the panel's controls and read-outs work as before.
  $('no-webgl').hidden = false;
  $('view').hidden = true;
  $('labels').hidden = true;
  $('legend').hidden = true;
  document.body.dataset.webgl = 'false';
}

// ------------------------------------------------------------------------------- Euler panel
function buildSeqSelect() {
  const groups = $('seq').querySelectorAll('optgroup');
  const lists = [TAIT_BRYAN, PROPER, TAIT_BRYAN.map((s) => s.toLowerCase()), PROPER.map((s) => s.toLowerCase())];
  lists.forEach((list, g) => {
    for (const s of list) {
      const o = document.createElement('option');
      o.value = s;
      o.textContent = s === 'ZYX' ? 'ZYX — yaw, pitch, roll' : s;
      groups[g].appendChild(o);
    }
  });
  $('seq').value = state.seq;
}

function buildAngleRows() {
  const root = $('angles');
  root.innerHTML = '';
  for (let i = 0; i < 3; i++) {
    const row = document.createElement('div');
    row.className = 'angle';
    row.innerHTML = `<span class="name"></span><input type="range" step="0.1" id="angle-${i}">
      <input type="number" step="0.1" id="angle-${i}-num" aria-label="angle ${i + 1} in degrees">
      <span class="range"><span class="lo"></span><span class="hi"></span></span>`;
    root.appendChild(row);
    const slider = row.querySelector('input[type=range]');
    const box = row.querySelector('input[type=number]');
    const onSlider = () => {
      stopLockDemo();
      state.angles[i] = Number(slider.value);
      box.value = slider.value;
      updateEuler();
    };
    slider.addEventListener('input', onSlider);
    slider.addEventListener('change', onSlider);
    box.addEventListener('change', () => {
      const v = Number(box.value);
      if (!Number.isFinite(v)) return;
      stopLockDemo();
      const lo = Number(slider.min);
      const hi = Number(slider.max);
      state.angles[i] = Math.min(hi, Math.max(lo, v));
      syncAngleInputs();
      updateEuler();
    });
  }
}

function configureAngleRows() {
  const seq = state.seq;
  const mid = middleRange(seq);
  const ypr = seq === 'ZYX' ? ['yaw', 'pitch', 'roll'] : null;
  for (let i = 0; i < 3; i++) {
    const row = $('angles').children[i];
    const axis = seq[i].toLowerCase();
    const ax = isExtrinsic(seq) ? axis : axis.toUpperCase();
    row.querySelector('.name').innerHTML = `${GREEK[i]} <span class="ax ${axis}">${ax}</span>${ypr ? ` <span class="sub">${ypr[i]}</span>` : ''}`;
    const slider = row.querySelector('input[type=range]');
    const [lo, hi] = i === 1 ? [mid.min, mid.max] : [-180, 180];
    for (const el of row.querySelectorAll('input')) { el.min = lo; el.max = hi; }
    row.querySelector('.lo').textContent = `${lo}°`;
    row.querySelector('.hi').textContent = `${hi}°`;
    slider.title = i === 1 ? `singular at ${mid.singular.join('° and ')}°` : '';
  }
  const axes = seq.toLowerCase().split('');
  const frame = isExtrinsic(seq) ? 'fixed world axes' : 'the turning body axes';
  const product = isExtrinsic(seq)
    ? `R = R<sub>${axes[2]}</sub>(γ)·R<sub>${axes[1]}</sub>(β)·R<sub>${axes[0]}</sub>(α)`
    : `R = R<sub>${axes[0]}</sub>(α)·R<sub>${axes[1]}</sub>(β)·R<sub>${axes[2]}</sub>(γ)`;
  $('seq-explain').innerHTML = `<b>${seq}</b> ${isExtrinsic(seq) ? 'extrinsic' : 'intrinsic'}, ${isProper(seq) ? 'proper Euler' : 'Tait-Bryan'}:
    turn α about ${axes[0]}, then β about ${axes[1]}, then γ about ${axes[2]}, each about ${frame}. ${product}.
    Singular middle angle: ${mid.singular.map((s) => `${s}°`).join(' or ')}.`;
  const layout = ringLayout(seq);
  view.layoutRings(layout.map((l) => l.axis), layout.map((l) => `${GREEK[l.angle]} (${isExtrinsic(seq) ? l.axis : l.axis.toUpperCase()})`));
}

function syncAngleInputs() {
  for (let i = 0; i < 3; i++) {
    const v = Math.round(state.angles[i] * 1000) / 1000;
    $(`angle-${i}`).value = v;
    $(`angle-${i}-num`).value = v;
  }
}

/** The rotation the Euler sliders describe. */
const eulerRotation = () => Rotation.fromEuler(state.seq, state.angles, { degrees: true });

function updateEuler() {
  const r = eulerRotation();
  if (state.mode === 'euler') {
    view.setPlane(r.asQuat());
    showReadouts(r, `from ${state.seq} [${state.angles.map((a) => deg(a, 1)).join(', ')}]`);
  }

  // gimbal rings: each ring turns about its own axis, carried by the rings outside it
  const layout = ringLayout(state.seq);
  let carried = Rotation.identity();
  const ringQuats = [];
  for (const l of layout) {
    carried = carried.mul(Rotation.fromAxisAngle(UNIT[l.axis], state.angles[l.angle], { degrees: true }));
    ringQuats.push(carried.asQuat());
  }
  view.setRings(ringQuats);
  $('out-rings').textContent = `Δ = ${carried.angleTo(r).toExponential(1)} rad  (inner ring vs fromEuler)`;

  // gimbal lock: the package's flag, plus a warning while approaching it
  const checked = r.asEulerChecked(state.seq, { degrees: true });
  const dist = distanceToLock(state.seq, state.angles[1]);
  const ind = $('gimbal-indicator');
  const mid = `β (${isExtrinsic(state.seq) ? state.seq[1] : state.seq[1].toUpperCase()})`;
  const letter = (a) => (isExtrinsic(state.seq) ? a : a.toUpperCase());
  const outer = `${GREEK[layout[0].angle]} ${letter(layout[0].axis)}`;
  const inner = `${GREEK[layout[2].angle]} ${letter(layout[2].axis)}`;
  let level;
  if (checked.gimbalLock) {
    level = 'locked';
    ind.querySelector('.text').textContent =
      `GIMBAL LOCK — ${mid} = ${deg(state.angles[1], 1)}: outer ring (${outer}) and inner ring (${inner}) aligned, they turn about one axis`;
  } else if (dist < NEAR_DEG) {
    level = 'near';
    ind.querySelector('.text').textContent = `near gimbal lock — ${mid} is ${deg(dist, 1)} from the singularity`;
  } else {
    level = 'ok';
    ind.querySelector('.text').textContent = `no gimbal lock — ${mid} is ${deg(dist, 1)} from the singularity`;
  }
  ind.className = level;
  ind.dataset.state = level;
  view.highlightRings(level === 'ok' ? [] : [0, 2], level);
  for (let i = 0; i < 3; i++) $('angles').children[i].classList.toggle('singular', i === 1 && level === 'locked');

  const back = $('out-euler');
  back.textContent = `${state.seq} ${vec(checked.angles, 3)}°${checked.gimbalLock ? '\ngimbal lock: third angle set to 0' : ''}`;
  back.classList.toggle('locked', checked.gimbalLock);
  back.dataset.gimbalLock = String(checked.gimbalLock);
}

/** Live read-outs of a rotation. */
function showReadouts(r, source) {
  $('readout-src').textContent = source;
  const xyzw = Array.from(r.asQuat());
  const wxyz = Array.from(r.asQuat({ scalarFirst: true }));
  const m = Array.from(r.asMatrix());
  const aa = r.asAxisAngle({ degrees: true });
  const rv = Array.from(r.asRotvec());
  const set = (id, text, exact) => {
    const el = $(id);
    el.textContent = text;
    el.dataset.exact = JSON.stringify(exact);
  };
  set('out-quat-xyzw', vec(xyzw), xyzw);
  set('out-quat-wxyz', vec(wxyz), wxyz);
  set('out-matrix', [0, 3, 6].map((i) => vec(m.slice(i, i + 3))).join('\n'), m);
  set('out-axis-angle', `${vec(aa.axis, 4)}  ${deg(aa.angle, 3)}`, aa);
  set('out-rotvec', vec(rv), rv);
}

function setSeq(seq) {
  // keep the orientation: the package converts it to the new convention's canonical angles
  stopLockDemo();
  const r = eulerRotation();
  state.seq = seq;
  state.angles = Array.from(r.asEulerChecked(seq, { degrees: true }).angles);
  configureAngleRows();
  syncAngleInputs();
  updateEuler();
  updateInterp(true);
}

// ---------------------------------------------------- the gimbal-lock demonstration (button)
const ease = (u) => (u < 0.5 ? 2 * u * u : 1 - 2 * (1 - u) * (1 - u));

function startLockDemo() {
  if (state.anim) { stopLockDemo(); return; }
  setMode('euler');
  const seq = state.seq;
  const mid = middleRange(seq);
  const b0 = state.angles[1];
  const target = mid.singular.reduce((best, s) => (Math.abs(s - b0) < Math.abs(best - b0) ? s : best));
  const a0 = state.angles[0];
  const g0 = state.angles[2];
  const layout = ringLayout(seq);
  const outer = GREEK[layout[0].angle];
  const inner = GREEK[layout[2].angle];
  const steps = [
    { dur: 1.8, text: `Turning the middle angle β toward ${target}°…`, f: (u) => { state.angles[1] = b0 + (target - b0) * ease(u); } },
    { dur: 1.6, text: `β = ${target}°: the outer and inner rings now lie in one plane — gimbal lock.`, f: () => {} },
    { dur: 2.4, text: `Turn ${outer} (outer ring)…`, f: (u) => { state.angles[layout[0].angle] = (layout[0].angle === 0 ? a0 : g0) + 50 * Math.sin(Math.PI * u); } },
    { dur: 2.4, text: `…now turn ${inner} (inner ring): the aircraft makes the very same motion. One degree of freedom is gone.`,
      f: (u) => { state.angles[layout[2].angle] = (layout[2].angle === 0 ? a0 : g0) + 50 * Math.sin(Math.PI * u); } },
    { dur: 3.5, text: 'No setting of α and γ can turn the aircraft about the third direction now; only β leaves the lock. Quaternions have no such point.', f: () => {} },
  ];
  state.anim = { steps, i: 0, t0: performance.now() };
  $('btn-lock-demo').textContent = 'Stop';
  $('caption').hidden = false;
  $('caption').textContent = steps[0].text;
}

function stepLockDemo(now) {
  const a = state.anim;
  if (!a) return;
  let step = a.steps[a.i];
  let u = (now - a.t0) / 1000 / step.dur;
  if (u >= 1) {
    step.f(1);
    state.angles = state.angles.map((x) => Math.round(x * 10) / 10);
    a.i += 1;
    a.t0 = now;
    if (a.i >= a.steps.length) { stopLockDemo(); updateAfterAnim(); return; }
    step = a.steps[a.i];
    u = 0;
    $('caption').textContent = step.text;
  }
  step.f(Math.min(1, u));
  state.angles = state.angles.map((x) => Math.round(x * 10) / 10); // on the sliders' 0.1° grid
  updateAfterAnim();
}

function updateAfterAnim() {
  syncAngleInputs();
  updateEuler();
}

function stopLockDemo() {
  if (!state.anim) return;
  state.anim = null;
  $('btn-lock-demo').textContent = 'Show gimbal lock';
  $('caption').hidden = true;
}

// ------------------------------------------------------------------------ interpolation panel
function keyFromEuler(seq, angles) {
  return { seq, angles: angles.slice(), rot: Rotation.fromEuler(seq, angles, { degrees: true }) };
}

function resetKeys() {
  state.keys = EXAMPLE_KEYS.map((a) => keyFromEuler('ZYX', a));
  state.sel = 0;
}

function renderKeyList() {
  const ol = $('keys');
  ol.innerHTML = '';
  state.keys.forEach((k, i) => {
    const li = document.createElement('li');
    li.classList.toggle('sel', i === state.sel);
    li.innerHTML = `<span class="ang">${k.seq} ${k.angles.map((a) => `${Number(a.toFixed(1))}°`).join(', ')}</span><span class="mono">q ${vec(k.rot.asQuat(), 2)}</span>`;
    li.addEventListener('click', () => { state.sel = i; updateInterp(true); });
    ol.appendChild(li);
  });
  $('btn-key-del').disabled = state.keys.length <= 2;
  $('btn-key-add').disabled = state.keys.length >= 8;
}

function buildMethodControls() {
  const fs = $('methods');
  for (const [id, m] of Object.entries(METHODS)) {
    const show = document.createElement('label');
    show.innerHTML = `<input type="checkbox" data-method="${id}" ${state.methods[id] ? 'checked' : ''}>
      <span class="sw" style="background:${m.css}"></span><span>${m.name}<br><span class="desc">${m.desc}</span></span>`;
    const follow = document.createElement('label');
    follow.innerHTML = `<input type="radio" name="follow" value="${id}" ${state.follow === id ? 'checked' : ''}> fly`;
    fs.append(show, follow);
    show.querySelector('input').addEventListener('change', (e) => { state.methods[id] = e.target.checked; updateInterp(true); });
    follow.querySelector('input').addEventListener('change', () => { state.follow = id; updateInterp(false); });
  }
}

let spline = null;

/** The orientation each method gives at global time t ∈ [0, n−1] (keyframe i at t = i). */
function interpAt(method, t) {
  const ks = state.keys;
  const n = ks.length;
  const tt = Math.min(Math.max(t, 0), n - 1);
  const i = Math.min(Math.floor(tt), n - 2);
  const u = tt - i;
  switch (method) {
    case 'euler': {
      // the naive way: interpolate the numbers, in the convention chosen on the Euler tab
      const a = ks[i].rot.asEuler(state.seq, { degrees: true });
      const b = ks[i + 1].rot.asEuler(state.seq, { degrees: true });
      return Rotation.fromEuler(state.seq, [0, 1, 2].map((j) => a[j] + (b[j] - a[j]) * u), { degrees: true });
    }
    case 'nlerp': return Rotation.nlerp(ks[i].rot, ks[i + 1].rot, u);
    case 'slerp': return Rotation.slerp(ks[i].rot, ks[i + 1].rot, u);
    case 'squad': return spline.at(tt);
    default: throw new Error(`unknown method ${method}`);
  }
}

const SAMPLES = 60; // trail points per segment
const TICKS = 10; // tick marks per segment, at equal steps of t: they show the speed
const NOSE = [1, 0, 0];

function nosePoint(r) {
  return Array.from(r.apply(NOSE), (c) => c * view.INTERP_R);
}

function updateInterp(rebuild) {
  if (rebuild) {
    renderKeyList();
    const times = state.keys.map((_, i) => i);
    spline = new SquadSpline(times, state.keys.map((k) => k.rot));
    const spec = {};
    for (const id of Object.keys(METHODS)) {
      const pts = [];
      const ticks = [];
      const n = state.keys.length - 1;
      for (let s = 0; s <= SAMPLES * n; s++) {
        const p = nosePoint(interpAt(id, s / SAMPLES));
        pts.push(...p);
        if (s % (SAMPLES / TICKS) === 0) ticks.push(...p);
      }
      spec[id] = { color: METHODS[id].color, width: METHODS[id].width, points: pts, ticks, visible: state.methods[id] };
    }
    view.setTrails(spec);
    view.setKeys(state.keys.map((k) => nosePoint(k.rot)), state.sel);
    $('t').max = String(state.keys.length - 1);
    $('interp-note').innerHTML = `Keyframes sit at t = 0, 1, …, ${state.keys.length - 1}; dots on the trails mark equal steps
      of t (0.1), so their spacing shows the speed. nlerp takes slerp's path at uneven speed; squad bends the path to pass
      the keys smoothly; Euler lerp runs in <b>${state.seq}</b> (change it on the Euler tab), the only path that depends on the convention.`;
  }
  state.t = Math.min(state.t, state.keys.length - 1);
  for (const id of Object.keys(METHODS)) view.setHead(id, nosePoint(interpAt(id, state.t)));
  if (state.mode === 'interp') {
    const r = interpAt(state.follow, state.t);
    view.setPlane(r.asQuat());
    view.setNoseRay(nosePoint(r));
    showReadouts(r, `${METHODS[state.follow].name} at t = ${state.t.toFixed(3)}`);
  }
  $('t').value = String(state.t);
  $('t-out').textContent = state.t.toFixed(3);
}

function setPlaying(on) {
  state.playing = on;
  $('btn-play').textContent = on ? 'Pause' : 'Play';
  lastFrame = performance.now();
}

// --------------------------------------------------------------------------- spherical panel
function updateSpherical() {
  const { r, theta, phi } = state.sph;
  const DEGREES = { degrees: true };
  // The slider values are degrees: the package converts them (no trigonometry on the page).
  const p = spherical.toCartesian(r, theta, phi, DEGREES);
  const back = spherical.fromCartesian(p);
  const backDeg = spherical.fromCartesian(p, DEGREES);
  const foot = [p[0], p[1], 0];
  const arc = (n, f) => { const out = []; for (let k = 0; k <= n; k++) out.push(...f(k / n)); return out; };
  const rt = Math.min(0.55, r * 0.45);
  const thetaArc = arc(48, (u) => spherical.toCartesian(rt, u * theta, phi, DEGREES));
  const phiArc = arc(48, (u) => spherical.toCartesian(rt * 1.25, 90, u * phi, DEGREES));
  view.setSpherical({
    r, p, foot, thetaArc, phiArc,
    phiRay: foot,
    thetaLabel: spherical.toCartesian(rt + 0.18, 0.5 * theta, phi, DEGREES),
    phiLabel: spherical.toCartesian(rt * 1.25 + 0.18, 90, 0.5 * phi, DEGREES),
  });
  const set = (id, text, exact) => { $(id).textContent = text; $(id).dataset.exact = JSON.stringify(exact); };
  const flag = back.singularity !== 'none' ? `  ${back.singularity}` : '';
  set('out-sph', `(${num(backDeg.r, 4).trim()}, ${deg(backDeg.theta, 2)}, ${deg(backDeg.phi, 2)})${flag}`, { ...back, degrees: backDeg });
  set('out-cart', vec(p, 4), p);
  $('out-sph-rad').textContent = `(${num(back.r, 4).trim()}, ${num(back.theta, 4).trim()}, ${num(back.phi, 4).trim()}) rad`;
  $('sph-r-out').textContent = r.toFixed(2);
  $('sph-theta-out').textContent = deg(theta, 1);
  $('sph-phi-out').textContent = deg(phi, 1);
  $('sph-r').value = r;
  $('sph-theta').value = theta;
  $('sph-phi').value = phi;
}

function bindSpherical() {
  for (const [id, key] of [['sph-r', 'r'], ['sph-theta', 'theta'], ['sph-phi', 'phi']]) {
    $(id).addEventListener('input', () => { state.sph[key] = Number($(id).value); updateSpherical(); });
  }
  $('sph-note').textContent = 'Both directions are computed by rot-wasm (sphericalToCartesian, sphericalFromCartesian: θ = atan2(ρ, z), φ = atan2(y, x); at a pole φ = 0).';

  // dragging on the sphere
  const canvas = $('view');
  const THREE = view.THREE;
  const ray = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  let dragging = false;
  const hit = (ev) => {
    const rect = canvas.getBoundingClientRect();
    ndc.set(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    ray.setFromCamera(ndc, view.camera);
    return ray.intersectObject(view.sphereShell, false)[0];
  };
  const moveTo = (h) => {
    const s = spherical.fromCartesian([h.point.x, h.point.y, h.point.z], { degrees: true });
    state.sph.theta = Math.round(s.theta * 10) / 10;
    state.sph.phi = Math.round(s.phi * 10) / 10;
    updateSpherical();
  };
  canvas.addEventListener('pointerdown', (ev) => {
    if (state.mode !== 'sphere') return;
    const h = hit(ev);
    if (!h) return;
    dragging = true;
    view.controls.enabled = false;
    canvas.setPointerCapture(ev.pointerId);
    moveTo(h);
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (!dragging) return;
    const h = hit(ev);
    if (h) moveTo(h);
  });
  const end = () => { dragging = false; view.controls.enabled = true; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

// ------------------------------------------------------------------------------ frames panel
function buildFrameSelects() {
  for (const [id, value] of [['frame-a', 'NED/FRD'], ['frame-b', 'ENU/FLU']]) {
    const sel = $(id);
    for (const [pair, what] of Object.entries(PRESETS)) {
      const o = document.createElement('option');
      o.value = pair;
      o.textContent = `${pair} — ${what}`;
      sel.appendChild(o);
    }
    sel.value = value;
    sel.addEventListener('change', updateFrames);
  }
}

/** The Euler tab's attitude re-expressed for one world/body pair, its read-outs, its drawing. */
function frameSide(r, key, pair) {
  const [world, body] = pair.split('/');
  // rot's reference is NWU world, FLU body (the scene's axes): re-express the matrix exactly,
  // then the package makes the rotation of it.
  const r2 = Rotation.fromMatrix(reexpressAttitude(Array.from(r.asMatrix()), world, body));
  const q = Array.from(r2.asQuat());
  const e = r2.asEulerChecked('ZYX', { degrees: true });
  const m = Array.from(r2.asMatrix());
  const set = (id, text, exact) => { $(id).textContent = text; $(id).dataset.exact = JSON.stringify(exact); };
  $(`${key}-name`).textContent = pair;
  set(`out-${key}-quat`, vec(q), q);
  set(`out-${key}-ypr`, `${vec(e.angles, 3)}°${e.gimbalLock ? '\ngimbal lock' : ''}`, { angles: Array.from(e.angles), gimbalLock: e.gimbalLock });
  set(`out-${key}-matrix`, [0, 3, 6].map((i) => vec(m.slice(i, i + 3))).join('\n'), m);
  const names = (f) => axisLetters(f).map((l, i) => `${'xyz'[i]} ${l}`);
  return { worldDirs: frameAxes(world), worldNames: names(world), bodyDirs: frameAxes(body), bodyNames: names(body), title: pair };
}

function updateFrames() {
  const r = eulerRotation();
  const specs = [frameSide(r, 'fa', $('frame-a').value), frameSide(r, 'fb', $('frame-b').value)];
  if (state.mode === 'frames') {
    view.setFrames(Array.from(r.asQuat()), specs);
    showReadouts(r, `in the drawing's axes (NWU world, FLU body), from ${state.seq} [${state.angles.map((a) => deg(a, 1)).join(', ')}]`);
  }
  const left = FRAMES[$('frame-a').value.split('/')[0]].note;
  const right = FRAMES[$('frame-b').value.split('/')[0]].note;
  $('frames-note').textContent = `World frames: ${left} (left), ${right} (right). Set the attitude on the Euler tab. Both sides are the same rotation in space; only the axes it is written in differ.`;
}

// -------------------------------------------------------------------------------- time panel
const RAD = Math.PI / 180;
const GYRO_SECONDS = 120; // the run stops here
const time = {
  seed: 1,
  times: [],
  keys: [],
  curves: null,
  run: null,
  playing: true,
  history: null, // { t: [], firstOrder: [], ... } every `every` steps
  every: 1,
  worst: null,
  debt: 0, // simulated seconds owed to the run
};

function setTimeKeys(times, keys) {
  time.times = times;
  time.keys = keys;
  renderTimeKeys();
  updateRates();
}

function renderTimeKeys() {
  const ol = $('time-keys');
  ol.innerHTML = '';
  time.times.forEach((t, i) => {
    const li = document.createElement('li');
    li.innerHTML = `<label>t <input type="number" step="0.05" aria-label="time of key ${i + 1} in seconds"></label> s<span class="mono">q ${vec(time.keys[i].asQuat(), 2)}</span>`;
    const box = li.querySelector('input');
    box.value = String(t);
    box.addEventListener('change', () => {
      const times = time.times.slice();
      times[i] = Number(box.value);
      time.times = times;
      updateRates();
    });
    ol.appendChild(li);
  });
}

/** |ω(t)| of the three interpolants: recomputed, drawn, and the jumps listed. */
function updateRates() {
  const err = $('time-keys-error');
  try {
    time.curves = rateCurves(time.times, time.keys);
    err.hidden = true;
  } catch (e) {
    // the package refuses times that are not finite and strictly increasing (a RangeError)
    if (!(e instanceof RangeError)) throw e;
    time.curves = null;
    err.hidden = false;
    err.textContent = `${e.name}: ${e.message}`;
  }
  const table = $('rate-readout');
  for (const row of table.querySelectorAll('tr.method')) row.remove();
  const exact = { times: time.times, keys: time.keys.map((k) => Array.from(k.asQuat())), curves: time.curves };
  $('rate-plot').dataset.exact = JSON.stringify(exact);
  if (!time.curves) { drawRates(); return; }
  for (const [id, m] of Object.entries(CURVES)) {
    const c = time.curves[id];
    const tr = document.createElement('tr');
    tr.className = 'method';
    tr.dataset.method = id;
    const max = (a) => (a.length ? Math.max(...a) : 0);
    tr.innerHTML = `<th title="${m.desc}"><span class="sw" style="background:${m.css}"></span>${m.name}</th>`
      + `<td>${max(c.jumps).toExponential(2)}</td><td>${max(c.kinks).toExponential(2)}</td>`;
    table.appendChild(tr);
  }
  $('rate-note').textContent = `Jumps and kinks are measured the same way for every curve, from one-sided differences of the package's rotations on each side of the ${time.times.length - 2} inner keys. Between keys the curves are the package's RotationSpline.angularRate (C²), Rotation.angularVelocity of each segment (slerp) and central differences of SquadSpline.at (squad).`;
  drawRates();
}

function drawRates() {
  if (state.mode !== 'time') return;
  const c = time.curves;
  const series = c ? Object.entries(CURVES).map(([id, m]) => ({ x: c[id].t, y: c[id].w, css: m.css, width: 2, label: m.name })) : [];
  drawPlot($('rate-plot'), series, { title: '|ω(t)|  rad/s, body rate of each interpolant (dashed: key times)', xLabel: 't  s', markers: time.times });
}

function gyroParams() {
  return {
    beta: Number($('gyro-beta').value) * RAD,
    cone: 2 * Math.PI * Number($('gyro-cone').value),
    spin: 2 * Math.PI * Number($('gyro-spin').value),
    hz: Number($('gyro-hz').value),
  };
}

function resetGyro() {
  const p = gyroParams();
  time.every = Math.max(1, Math.round(p.hz / 100));
  time.run = gyroRun(coningMotion(p), p.hz, time.every);
  time.history = { t: [] };
  time.worst = {};
  for (const id of Object.keys(INTEGRATORS)) { time.history[id] = []; time.worst[id] = 0; }
  time.debt = 0;
  $('gyro-beta-out').textContent = `${$('gyro-beta').value}°`;
  $('gyro-cone-out').textContent = `${$('gyro-cone').value} Hz`;
  $('gyro-spin-out').textContent = `${$('gyro-spin').value} rev/s`;
  $('gyro-speed-out').textContent = `${$('gyro-speed').value}×`;
  record([{ time: 0, errors: time.run.errors() }]);
  showGyro(time.run.errors());
}

/** Adds samples `[{ time, errors }]` to the plot's history and the worst errors. */
function record(samples) {
  for (const { time: t, errors } of samples) {
    time.history.t.push(t);
    for (const id of Object.keys(INTEGRATORS)) {
      time.history[id].push(errors[id]);
      time.worst[id] = Math.max(time.worst[id], errors[id]);
    }
  }
}

function showGyro(e) {
  const table = $('drift-readout');
  for (const [id, m] of Object.entries(INTEGRATORS)) {
    let tr = table.querySelector(`tr[data-method="${id}"]`);
    if (!tr) {
      tr = document.createElement('tr');
      tr.dataset.method = id;
      tr.innerHTML = `<th title="${m.desc}"><span class="sw" style="background:${m.css}"></span>${m.name}</th><td class="now"></td><td class="worst"></td>`;
      table.appendChild(tr);
    }
    tr.querySelector('.now').textContent = e[id].toExponential(2);
    tr.querySelector('.worst').textContent = time.worst[id].toExponential(2);
  }
  const p = gyroParams();
  table.dataset.exact = JSON.stringify({
    steps: time.run.steps, time: time.run.time, hz: p.hz, beta: p.beta, cone: p.cone, spin: p.spin, errors: e, worst: time.worst,
  });
  $('gyro-time').textContent = `t = ${time.run.time.toFixed(2)} s`;
  $('btn-gyro-play').textContent = time.playing ? 'Pause' : 'Play';
}

/** Advances the run by `seconds` of simulated time (whole samples), then redraws. */
function advanceGyro(seconds) {
  const run = time.run;
  time.debt += seconds;
  const left = Math.round(GYRO_SECONDS / run.dt) - run.steps;
  const m = Math.min(Math.floor(time.debt / run.dt), 4000, left);
  if (m > 0) {
    time.debt -= m * run.dt;
    record(run.advance(m));
  }
  if (m === left) { time.playing = false; time.debt = 0; }
  showGyro(run.errors());
  drawDrift();
}

function drawDrift() {
  if (state.mode !== 'time') return;
  const h = time.history;
  const series = Object.entries(INTEGRATORS).map(([id, m]) => ({ x: h.t, y: h[id], css: m.css, width: id === 'firstOrder' ? 2.4 : 1.6, label: m.name }));
  drawPlot($('drift-plot'), series, {
    title: 'attitude error (rad, log scale) against the exact coning attitude',
    xLabel: 't  s', logY: true, xRange: [0, Math.max(10, Math.ceil(time.run.time / 10) * 10)],
  });
}

function bindTime() {
  $('btn-time-random').addEventListener('click', () => {
    time.seed += 1;
    const { times, keys } = randomKeys(5, time.seed);
    setTimeKeys(times, keys);
  });
  $('btn-time-from-interp').addEventListener('click', () => {
    // the Interpolation tab's keys, at uneven times 0, 1.3, 2.0, 3.6, 4.5, … (the gaps repeat)
    const gaps = [1.3, 0.7, 1.6, 0.9];
    const times = [0];
    for (let i = 1; i < state.keys.length; i++) times.push(Math.round((times[i - 1] + gaps[(i - 1) % gaps.length]) * 1000) / 1000);
    setTimeKeys(times, state.keys.map((k) => k.rot));
  });
  for (const id of ['gyro-beta', 'gyro-cone', 'gyro-spin', 'gyro-hz']) {
    $(id).addEventListener(id === 'gyro-hz' ? 'change' : 'input', () => { resetGyro(); drawDrift(); });
  }
  $('gyro-speed').addEventListener('input', () => { $('gyro-speed-out').textContent = `${$('gyro-speed').value}×`; });
  $('btn-gyro-play').addEventListener('click', () => {
    if (!time.playing && time.run.time >= GYRO_SECONDS - 1e-9) resetGyro();
    time.playing = !time.playing;
    showGyro(time.run.errors());
  });
  $('btn-gyro-reset').addEventListener('click', () => { resetGyro(); drawDrift(); });
  window.addEventListener('resize', () => { drawRates(); drawDrift(); });
}

// -------------------------------------------------------------------------- estimation panel
const est = {
  seed: 1,
  result: null, // estimationRun(...) of the current settings
  t: 0, // replay time, s
  playing: true,
  stale: true, // settings changed: recompute before the next drawing
};

/** The settings of the panel: the recording's and the filters' options of estimationRun. */
function estParams() {
  const v = (id) => Number($(id).value);
  return {
    recording: {
      seed: est.seed,
      hz: v('est-hz'),
      gyroNoise: v('est-gyro-noise') * RAD,
      gyroBias: v('est-gyro-bias') * RAD,
      accNoise: v('est-acc-noise') / 100,
      magNoise: v('est-mag-noise') / 100,
    },
    filters: {
      gain: v('est-gain'),
      kp: v('est-kp'),
      ki: v('est-ki'),
      marg: $('est-sensors').value === 'marg',
      step: $('est-step').value,
      start: $('est-start').value,
    },
  };
}

function showEstSettings() {
  const put = (id, text) => { $(`${id}-out`).textContent = text; };
  put('est-gain', $('est-gain').value);
  put('est-kp', $('est-kp').value);
  put('est-ki', $('est-ki').value);
  put('est-gyro-noise', `${$('est-gyro-noise').value}°/s`);
  put('est-gyro-bias', `${$('est-gyro-bias').value}°/s`);
  put('est-acc-noise', `${$('est-acc-noise').value}% g`);
  put('est-mag-noise', `${$('est-mag-noise').value}% B`);
  put('est-speed', `${$('est-speed').value}×`);
}

/** Recomputes the recording and both filters for the panel's settings (the replay time is kept). */
function computeEst() {
  const p = estParams();
  est.result = estimationRun(p.recording, p.filters);
  est.stale = false;
  const { rec, stats, biasEstimate } = est.result;
  $('est-t').max = String(rec.seconds);
  const deg3 = (v) => vec(v.map((c) => c / RAD), 3);
  $('est-bias-true').textContent = deg3(rec.bias);
  $('est-bias-est').textContent = deg3(biasEstimate);
  const worlds = Object.fromEntries(Object.entries(est.result.runs).map(([id, f]) => [id, f.world]));
  $('est-note').textContent = `${rec.n} samples at ${rec.hz} Hz through Madgwick.run and ${rec.n} Mahony.update calls. `
    + `With a magnetometer, Madgwick's world is NWU (its earth field [b_x, 0, b_z], north along x) and Mahony's is ENU `
    + `(its field [0, b_y, b_z], north along y), as the ahrs package defines them; each error is measured in the filter's `
    + `own world, and the 3D view draws every attitude in NWU. Now: Madgwick ${worlds.madgwick}, Mahony ${worlds.mahony}.`;
  $('est-readout').dataset.stats = JSON.stringify({ params: p, stats, biasEstimate, bias: rec.bias, n: rec.n, worlds });
}

/** The sample shown at the replay time: the last one taken at or before it (the first at t = 0). */
function estSample() {
  const { rec } = est.result;
  return Math.min(rec.n - 1, Math.max(0, Math.floor(est.t * rec.hz + 1e-9) - 1));
}

function showEst() {
  const { rec, runs, stats } = est.result;
  const k = estSample();
  const table = $('est-readout');
  const now = {};
  for (const [id, m] of Object.entries(FILTERS)) {
    let tr = table.querySelector(`tr[data-filter="${id}"]`);
    if (!tr) {
      tr = document.createElement('tr');
      tr.dataset.filter = id;
      tr.innerHTML = `<th title="${m.desc}"><span class="sw" style="background:${m.css}"></span>${m.name}</th><td class="now"></td><td class="tilt"></td><td class="settle"></td><td class="rms"></td>`;
      table.appendChild(tr);
    }
    const s = stats[id].error;
    now[id] = { error: runs[id].error[k], tilt: runs[id].tilt[k] };
    tr.querySelector('.now').textContent = (now[id].error / RAD).toFixed(2);
    tr.querySelector('.tilt').textContent = (now[id].tilt / RAD).toFixed(2);
    tr.querySelector('.settle').textContent = s.settle === null ? 'never' : s.settle.toFixed(2);
    tr.querySelector('.rms').textContent = (s.rms / RAD).toFixed(2);
  }
  // what the 3D view draws: every attitude in the recording's world (NWU)
  const drawn = { truth: Array.from(rec.truth.subarray(4 * k, 4 * k + 4)) };
  for (const [id, f] of Object.entries(runs)) {
    drawn[id] = Array.from(fromWorld(Rotation.fromQuat(f.q.subarray(4 * k, 4 * k + 4)), f.world).asQuat());
  }
  table.dataset.exact = JSON.stringify({ k, time: rec.t[k], replay: est.t, now, drawn });
  $('est-time').textContent = `t = ${est.t.toFixed(2)} s`;
  $('btn-est-play').textContent = est.playing ? 'Pause' : 'Play';
  $('est-t').value = String(est.t);
  if (state.mode === 'estimation') view.setEstimation(drawn);
}

/** Every `stride`-th sample of `a` (and the last), for a plot of at most ~1500 points. */
function thin(a, stride) {
  const out = [];
  for (let k = 0; k < a.length; k += stride) out.push(a[k]);
  if ((a.length - 1) % stride) out.push(a[a.length - 1]);
  return out;
}

function drawEst() {
  if (state.mode !== 'estimation' || !est.result) return;
  const { rec, runs } = est.result;
  const stride = Math.max(1, Math.ceil(rec.n / 1500));
  const t = thin(rec.t, stride);
  const deg = (a) => thin(a, stride).map((e) => e / RAD);
  const series = [];
  for (const [id, m] of Object.entries(FILTERS)) {
    series.push({ x: t, y: deg(runs[id].error), css: m.css, width: 1.8, label: `${m.name}` });
    series.push({ x: t, y: deg(runs[id].tilt), css: m.css, width: 0.8, label: `${m.name} tilt` });
  }
  drawPlot($('est-error-plot'), series, {
    title: 'attitude error against the truth, deg (log scale; thin: tilt only)',
    xLabel: 't  s', logY: true, yRange: [0.01, 180], xRange: [0, rec.seconds], markers: [est.t],
  });
  const bias = runs.mahony.bias;
  const AXES = [['x', '#ff5a5a'], ['y', '#5ad16a'], ['z', '#4f8dff']];
  const bseries = [];
  AXES.forEach(([a, css], i) => {
    const y = [];
    for (let k = 0; k < rec.n; k += stride) y.push(bias[3 * k + i] / RAD);
    if ((rec.n - 1) % stride) y.push(bias[3 * (rec.n - 1) + i] / RAD);
    bseries.push({ x: t, y, css, width: 1.6, label: `b${a}` });
    bseries.push({ x: [0, rec.seconds], y: [rec.bias[i] / RAD, rec.bias[i] / RAD], css, width: 0.8 });
  });
  const lim = Math.max(1, ...rec.bias.map((c) => Math.abs(c) / RAD)) * 2.5;
  drawPlot($('est-bias-plot'), bseries, {
    title: "Mahony's gyro-bias estimate (deg/s; thin: the true bias)",
    xLabel: 't  s', xRange: [0, rec.seconds], yRange: [-lim, lim], markers: [est.t],
  });
}

function setEstLayout() {
  const spec = Object.fromEntries(Object.entries(FILTERS).map(([id, m]) => [id, { color: m.color, title: m.name }]));
  view.setEstimationLayout(spec, $('est-layout').value);
}

/** Advances the replay by `seconds` of recording time; stops at the end. */
function advanceEst(seconds) {
  if (est.stale) computeEst();
  const end = est.result.rec.seconds;
  est.t = Math.min(end, est.t + seconds);
  if (est.t >= end) est.playing = false;
  showEst();
  drawEst();
}

function bindEstimation() {
  const settings = ['est-gain', 'est-kp', 'est-ki', 'est-gyro-noise', 'est-gyro-bias', 'est-acc-noise', 'est-mag-noise'];
  for (const id of settings) {
    $(id).addEventListener('input', () => { showEstSettings(); est.stale = true; if (!est.playing) refreshEst(); });
  }
  for (const id of ['est-sensors', 'est-step', 'est-start', 'est-hz']) {
    $(id).addEventListener('change', () => { est.stale = true; if (!est.playing) refreshEst(); });
  }
  $('est-layout').addEventListener('change', setEstLayout);
  $('est-speed').addEventListener('input', showEstSettings);
  $('btn-est-play').addEventListener('click', () => {
    if (!est.playing && est.t >= est.result.rec.seconds) est.t = 0;
    est.playing = !est.playing;
    showEst();
  });
  $('btn-est-restart').addEventListener('click', () => { est.t = 0; refreshEst(); });
  $('btn-est-seed').addEventListener('click', () => { est.seed += 1; est.stale = true; refreshEst(); });
  $('est-t').addEventListener('input', () => { est.playing = false; est.t = Number($('est-t').value); refreshEst(); });
  window.addEventListener('resize', drawEst);
}

/** Recomputes if the settings changed, then shows and draws the replay time. */
function refreshEst() {
  if (est.stale) computeEst();
  showEst();
  drawEst();
}

// --------------------------------------------------------------------------------- the tabs
function setMode(mode) {
  state.mode = mode;
  for (const b of document.querySelectorAll('#tabs button')) b.setAttribute('aria-selected', String(b.dataset.mode === mode));
  for (const p of document.querySelectorAll('.mode-panel')) p.hidden = p.dataset.mode !== mode;
  $('readouts').hidden = mode === 'sphere' || mode === 'time' || mode === 'estimation';
  // the Time tab draws 2D plots in place of the 3D view (they need no WebGL); the Estimation tab
  // draws its plots below the 3D view, or in its place without WebGL
  $('stage').dataset.mode = mode;
  $('time-plots').hidden = mode !== 'time';
  $('est-plots').hidden = mode !== 'estimation';
  $('view').hidden = mode === 'time' || !view.webgl;
  $('labels').hidden = mode === 'time' || !view.webgl;
  $('no-webgl').hidden = mode === 'time' || mode === 'estimation' || view.webgl;
  $('gimbal-indicator').hidden = mode !== 'euler';
  if (mode !== 'euler') stopLockDemo();
  view.setMode(mode);
  const legend = $('legend');
  legend.innerHTML = '';
  legend.hidden = !view.webgl || mode === 'time';
  if (mode === 'interp') {
    for (const m of Object.values(METHODS)) legend.insertAdjacentHTML('beforeend', `<span><span class="sw" style="background:${m.css}"></span>${m.name}</span>`);
  } else if (mode === 'euler') {
    legend.innerHTML = '<span>rings nest like the factors of R (outer = leftmost) · drag to orbit, wheel to zoom</span>';
  } else if (mode === 'frames') {
    legend.innerHTML = '<span>long arrows: world axes · short arrows: body axes · x red, y green, z blue</span>';
  } else if (mode === 'estimation') {
    legend.innerHTML = '<span><span class="sw" style="background:#e8ecf1"></span>truth (with its body axes)</span>'
      + Object.values(FILTERS).map((m) => `<span><span class="sw" style="background:${m.css}"></span>${m.name}'s estimate</span>`).join('')
      + '<span>world axes NWU: X north, Y west, Z up</span>';
  } else {
    legend.innerHTML = '<span><span class="sw" style="background:#ff8bd0"></span>θ polar</span><span><span class="sw" style="background:#7fe3ff"></span>φ azimuth</span>';
  }
  if (mode === 'euler') updateEuler();
  if (mode === 'interp') updateInterp(false);
  if (mode === 'sphere') updateSpherical();
  if (mode === 'frames') updateFrames();
  if (mode === 'time') { drawRates(); drawDrift(); }
  if (mode === 'estimation') refreshEst();
}

// ------------------------------------------------------------------------------------ wiring
function bind() {
  $('seq').addEventListener('change', (e) => setSeq(e.target.value));
  for (const b of document.querySelectorAll('#tabs button')) b.addEventListener('click', () => setMode(b.dataset.mode));
  $('btn-lock-demo').addEventListener('click', startLockDemo);
  $('btn-zero').addEventListener('click', () => {
    stopLockDemo();
    state.angles = [0, isProper(state.seq) ? 45 : 0, 0];
    syncAngleInputs();
    updateEuler();
  });
  $('btn-random').addEventListener('click', () => {
    stopLockDemo();
    state.angles = Array.from(Rotation.random().asEulerChecked(state.seq, { degrees: true }).angles, (a) => Math.round(a * 10) / 10);
    syncAngleInputs();
    updateEuler();
  });
  $('btn-to-key').addEventListener('click', () => {
    if (state.keys.length >= 8) state.keys.shift();
    state.keys.push(keyFromEuler(state.seq, state.angles));
    state.sel = state.keys.length - 1;
    updateInterp(true);
    $('btn-to-key').textContent = `+ Keyframe (K${state.keys.length} added)`;
    setTimeout(() => { $('btn-to-key').textContent = '+ Keyframe'; }, 1500);
  });
  $('btn-key-add').addEventListener('click', () => {
    state.keys.push(keyFromEuler(state.seq, state.angles));
    state.sel = state.keys.length - 1;
    updateInterp(true);
  });
  $('btn-key-set').addEventListener('click', () => {
    state.keys[state.sel] = keyFromEuler(state.seq, state.angles);
    updateInterp(true);
  });
  $('btn-key-del').addEventListener('click', () => {
    if (state.keys.length <= 2) return;
    state.keys.splice(state.sel, 1);
    state.sel = Math.min(state.sel, state.keys.length - 1);
    updateInterp(true);
  });
  $('btn-key-reset').addEventListener('click', () => { resetKeys(); updateInterp(true); });
  $('btn-play').addEventListener('click', () => setPlaying(!state.playing));
  $('t').addEventListener('input', () => { setPlaying(false); state.t = Number($('t').value); updateInterp(false); });
}

let lastFrame = performance.now();
function frame(now) {
  if (state.anim) stepLockDemo(now);
  if (state.playing) {
    const n = state.keys.length - 1;
    state.t += ((now - lastFrame) / 1000) * 0.45;
    if (state.t > n) state.t = 0;
    updateInterp(false);
  }
  if (state.mode === 'time' && time.playing) advanceGyro(Math.min((now - lastFrame) / 1000, 0.1) * Number($('gyro-speed').value));
  if (state.mode === 'estimation' && est.playing) advanceEst(Math.min((now - lastFrame) / 1000, 0.1) * Number($('est-speed').value));
  lastFrame = now;
  if (state.mode !== 'time') view.render();
  requestAnimationFrame(frame);
}

buildSeqSelect();
buildAngleRows();
buildMethodControls();
buildFrameSelects();
configureAngleRows();
syncAngleInputs();
resetKeys();
bind();
bindSpherical();
bindTime();
bindEstimation();
updateInterp(true);
{ const first = randomKeys(5, time.seed); setTimeKeys(first.times, first.keys); }
resetGyro();
showEstSettings();
setEstLayout();
$('est-no-webgl').hidden = view.webgl;
setMode('euler');
$('status').textContent = `rot-wasm ${about.version}${about.simd ? ' (SIMD)' : ''} ready${view.webgl ? '' : ' (no WebGL: no 3D view)'}`;
$('status').className = 'ready';
document.body.dataset.ready = 'true';
requestAnimationFrame(frame);
