// The three.js side of the demo: geometry, materials, lights, labels. Drawing only — every
// orientation and every point on a sphere is computed by rot-wasm in main.js and handed in here
// as plain numbers ([x, y, z, w] quaternions, [x, y, z] points).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer, CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';

export const AXIS_COLORS = { x: 0xff5a5a, y: 0x5ad16a, z: 0x4f8dff };
const LOCK_COLOUR = 0xffc933; // gold: distinct from the red x axis
const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

/** A text label that follows a 3D point. */
export function label(text, cls = '') {
  const el = document.createElement('div');
  el.className = `label3d ${cls}`;
  el.textContent = text;
  return new CSS2DObject(el);
}

/** An arrow from the origin along +x of its own frame: cylinder shaft + cone head. */
function arrow(length, radius, color, opacity = 1) {
  const g = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({ color, roughness: 0.5, metalness: 0.1, transparent: opacity < 1, opacity });
  const head = Math.min(0.22, length * 0.22);
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length - head, 12), mat);
  shaft.geometry.rotateZ(-Math.PI / 2);
  shaft.position.x = (length - head) / 2;
  const cone = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, head, 16), mat);
  cone.geometry.rotateZ(-Math.PI / 2);
  cone.position.x = length - head / 2;
  g.add(shaft, cone);
  return g;
}

/** Points the +x of `obj` along the unit axis named 'x' | 'y' | 'z' (a fixed drawing layout). */
function alongAxis(obj, axis) {
  if (axis === 'y') obj.rotation.set(0, 0, Math.PI / 2);
  if (axis === 'z') obj.rotation.set(0, -Math.PI / 2, 0);
  return obj;
}

/** Axis triad: three arrows with labels. */
function triad(length, radius, names, opacity = 1, labelCls = '') {
  const g = new THREE.Group();
  for (const a of ['x', 'y', 'z']) {
    const arr = alongAxis(arrow(length, radius, AXIS_COLORS[a], opacity), a);
    g.add(arr);
    const l = label(names[a], `${a} ${labelCls}`);
    l.position.set(...UNIT[a].map((c) => c * (length + 0.16)));
    g.add(l);
  }
  return g;
}

/** A flat polygon (points in the xy plane) extruded by `depth` along z, centred on z = 0. */
function plate(points, depth) {
  const shape = new THREE.Shape(points.map(([x, y]) => new THREE.Vector2(x, y)));
  const geo = new THREE.ExtrudeGeometry(shape, { depth, bevelEnabled: false });
  geo.translate(0, 0, -depth / 2);
  return geo;
}

/** A small aircraft: nose along body +x, left wing along +y, fin up along +z. */
function aircraft({ bodyTriad = true } = {}) {
  const g = new THREE.Group();
  const skin = new THREE.MeshStandardMaterial({ color: 0xe8ecf1, roughness: 0.45, metalness: 0.15 });
  const dark = new THREE.MeshStandardMaterial({ color: 0x9aa6b4, roughness: 0.5, metalness: 0.2 });
  const fin = new THREE.MeshStandardMaterial({ color: 0xff9b3d, roughness: 0.5 });
  const glass = new THREE.MeshStandardMaterial({ color: 0x1b3a5c, roughness: 0.15, metalness: 0.6 });

  const body = new THREE.Mesh(new THREE.CylinderGeometry(0.12, 0.07, 1.25, 20), skin);
  body.geometry.rotateZ(-Math.PI / 2);
  body.position.x = -0.05;
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.12, 0.38, 20), skin);
  nose.geometry.rotateZ(-Math.PI / 2);
  nose.position.x = 0.56 + 0.19;
  const canopy = new THREE.Mesh(new THREE.SphereGeometry(0.1, 20, 12), glass);
  canopy.scale.set(2.1, 0.8, 0.75);
  canopy.position.set(0.32, 0, 0.09);

  const half = [[0.22, 0], [-0.08, 0.86], [-0.26, 0.86], [-0.24, 0]];
  const wing = new THREE.Mesh(plate([...half, ...half.slice().reverse().map(([x, y]) => [x, -y])], 0.035), dark);
  wing.position.set(0.02, 0, -0.02);
  const tailHalf = [[-0.5, 0], [-0.64, 0.34], [-0.74, 0.34], [-0.72, 0]];
  const tail = new THREE.Mesh(plate([...tailHalf, ...tailHalf.slice().reverse().map(([x, y]) => [x, -y])], 0.025), dark);
  const finGeo = plate([[-0.42, 0], [-0.66, 0.4], [-0.76, 0.4], [-0.72, 0]], 0.03);
  finGeo.rotateX(Math.PI / 2); // the fin's outline from the xy plane to the xz plane (drawing layout)
  const finMesh = new THREE.Mesh(finGeo, fin);

  // navigation lights: red on the left tip (+y), green on the right (−y)
  const red = new THREE.Mesh(new THREE.SphereGeometry(0.035, 12, 8), new THREE.MeshBasicMaterial({ color: 0xff3030 }));
  red.position.set(-0.17, 0.87, -0.02);
  const green = new THREE.Mesh(new THREE.SphereGeometry(0.035, 12, 8), new THREE.MeshBasicMaterial({ color: 0x30ff60 }));
  green.position.set(-0.17, -0.87, -0.02);

  g.add(body, nose, canopy, wing, tail, finMesh, red, green);
  if (bodyTriad) g.add(triad(1.25, 0.014, { x: 'x_b', y: 'y_b', z: 'z_b' }, 1, 'small'));
  return g;
}

/** A ring in the plane perpendicular to its axis, with an axle and a notch that shows it turning. */
function ring(radius) {
  const g = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.35, metalness: 0.3, emissive: 0x000000 });
  const torus = new THREE.Mesh(new THREE.TorusGeometry(radius, 0.028, 12, 128), mat);
  const notch = new THREE.Mesh(new THREE.SphereGeometry(0.075, 16, 10), mat);
  const axleMat = new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.35 });
  const axle = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, radius * 2.3, 8), axleMat);
  const tag = label('', 'small');
  g.add(torus, notch, axle, tag);
  g.userData = { radius, mat, axleMat, torus, notch, axle, tag };
  return g;
}

/** Lays a ring out for rotation about the axis 'x' | 'y' | 'z' of its frame. */
function layoutRing(r, axis) {
  const { radius, mat, axleMat, torus, notch, axle, tag } = r.userData;
  torus.rotation.set(0, 0, 0);
  axle.rotation.set(0, 0, 0);
  // torus: default normal +z; axle: default along +y; notch on a direction perpendicular to the axis
  if (axis === 'x') { torus.rotation.y = Math.PI / 2; axle.rotation.z = Math.PI / 2; notch.position.set(0, radius, 0); }
  if (axis === 'y') { torus.rotation.x = Math.PI / 2; notch.position.set(0, 0, radius); }
  if (axis === 'z') { axle.rotation.x = Math.PI / 2; notch.position.set(radius, 0, 0); }
  tag.position.copy(notch.position).multiplyScalar(1.12);
  r.userData.axis = axis;
  mat.color.setHex(AXIS_COLORS[axis]);
  axleMat.color.setHex(AXIS_COLORS[axis]);
}

/**
 * A wire sphere: translucent shell plus meridians and parallels every 30°. `toCartesian(r, θ, φ)`
 * (radians) is the package's spherical conversion, passed in from main.js.
 */
function wireSphere(radius, opacity, toCartesian) {
  const g = new THREE.Group();
  const shell = new THREE.Mesh(
    new THREE.SphereGeometry(radius, 64, 32),
    new THREE.MeshStandardMaterial({ color: 0x6f8bb0, transparent: true, opacity, roughness: 0.9, depthWrite: false, side: THREE.DoubleSide }),
  );
  shell.renderOrder = -1;
  g.add(shell);
  const pts = [];
  const circle = (f) => {
    for (let i = 0; i < 96; i++) pts.push(...f((i / 96) * 2 * Math.PI), ...f(((i + 1) / 96) * 2 * Math.PI));
  };
  for (let k = 1; k < 6; k++) circle((a) => toCartesian(radius, (k * Math.PI) / 6, a - Math.PI));
  for (let k = 0; k < 6; k++) {
    // a full meridian circle: θ runs 0 → π at φ and back at φ + π
    circle((a) => (a <= Math.PI ? toCartesian(radius, a, (k * Math.PI) / 6) : toCartesian(radius, 2 * Math.PI - a, (k * Math.PI) / 6 - Math.PI)));
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
  g.add(new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ color: 0x8aa0bf, transparent: true, opacity: 0.22 })));
  return g;
}

function dot(radius, color) {
  return new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 10), new THREE.MeshBasicMaterial({ color }));
}

/** A thick polyline (Line2) whose points are replaced by setPoints([x,y,z, ...]). */
function fatLine(color, width, dashed = false) {
  const mat = new LineMaterial({ color, linewidth: width, dashed, dashSize: 0.08, gapSize: 0.06, transparent: true, opacity: 0.95 });
  const line = new Line2(new LineGeometry(), mat);
  line.userData.setPoints = (flat) => {
    if (flat.length < 6) { line.visible = false; return; }
    line.geometry.dispose();
    line.geometry = new LineGeometry();
    line.geometry.setPositions(flat);
    if (dashed) line.computeLineDistances();
    line.visible = true;
  };
  return line;
}

/**
 * A frame's axes: arrows along three reference directions (`dirs`, ± unit vectors: the frame's
 * x, y, z), coloured x red, y green, z blue, labelled with `names`. Rebuilt by `set`.
 */
function frameTriad(length, radius, labelCls = '') {
  const g = new THREE.Group();
  g.userData.set = (dirs, names) => {
    g.clear();
    ['x', 'y', 'z'].forEach((a, i) => {
      const arr = arrow(length, radius, AXIS_COLORS[a]);
      // drawing layout: the arrow's +x turned onto the direction (a ± unit vector)
      arr.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), new THREE.Vector3(...dirs[i]));
      g.add(arr);
      const l = label(names[i], `${a} ${labelCls}`);
      l.position.set(...dirs[i].map((c) => c * (length + 0.18)));
      g.add(l);
    });
  };
  return g;
}

/**
 * True if this browser gives a WebGL 2 context (what three.js draws with). Probed on a scratch
 * canvas, so that three.js is never asked for a context it cannot have (WebGL turned off, a
 * blocklisted GPU, a headless browser without it).
 */
export function hasWebGL() {
  try {
    return document.createElement('canvas').getContext('webgl2') !== null;
  } catch {
    return false;
  }
}

/** The renderer, or null where WebGL is missing (or three.js cannot start it). */
function createRenderer(canvas) {
  if (!hasWebGL()) return null;
  try {
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.setClearColor(0x0f1419);
    return renderer;
  } catch {
    return null;
  }
}

/**
 * Builds the whole scene. Returns handles main.js drives. Without WebGL (`webgl: false`) the
 * scene is still built and driven the same way, and nothing is drawn: main.js says so, and the
 * controls and read-outs, which never depend on the drawing, keep working.
 */
export function createScene(canvas, labelRoot, toCartesian) {
  const renderer = createRenderer(canvas);
  const labels = new CSS2DRenderer({ element: labelRoot });

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(38, 1, 0.05, 100);
  camera.up.set(0, 0, 1); // z up, as in the maths
  camera.position.set(7.6, 4.7, 4.1);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;
  controls.target.set(0, 0, 0.1);

  scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x20262e, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(4, -3, 7);
  scene.add(sun);
  const fill = new THREE.DirectionalLight(0x9fc0ff, 0.7);
  fill.position.set(-5, 4, -2);
  scene.add(fill);

  const grid = new THREE.GridHelper(8, 16, 0x3a4654, 0x252d37);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in xz; the world floor here is the xy plane
  grid.position.z = -0.001;
  scene.add(grid);
  const reference = triad(3.1, 0.012, { x: 'X', y: 'Y', z: 'Z' }, 0.55);
  scene.add(reference);

  const plane = aircraft();
  plane.scale.setScalar(1.3);
  scene.add(plane);

  const rings = [ring(2.35), ring(2.05), ring(1.75)];
  const ringGroup = new THREE.Group();
  ringGroup.add(...rings);
  scene.add(ringGroup);

  // interpolation: sphere of nose directions, trails, keyframe markers, moving dots
  const INTERP_R = 2.2;
  const interp = new THREE.Group();
  interp.add(wireSphere(INTERP_R, 0.07, toCartesian));
  const keyGroup = new THREE.Group();
  interp.add(keyGroup);
  const trails = {};
  const heads = {};
  const ticks = {};
  const noseRay = fatLine(0xffffff, 1.5, true);
  interp.add(noseRay);
  scene.add(interp);

  // spherical coordinates
  const sph = new THREE.Group();
  const sphShell = wireSphere(1, 0.12, toCartesian);
  sph.add(sphShell);
  const sphPoint = dot(0.075, 0xffd84a);
  const sphRadius = fatLine(0xffd84a, 3);
  const sphDrop = fatLine(0xbfc8d4, 2, true);
  const sphFoot = dot(0.035, 0xbfc8d4);
  const sphTheta = fatLine(0xff8bd0, 3);
  const sphPhi = fatLine(0x7fe3ff, 3);
  const sphPhiRay = fatLine(0x7fe3ff, 1.5, true);
  const lTheta = label('θ');
  const lPhi = label('φ');
  const lPoint = label('P', '');
  lTheta.element.style.color = '#ff8bd0';
  lPhi.element.style.color = '#7fe3ff';
  sph.add(sphPoint, sphRadius, sphDrop, sphFoot, sphTheta, sphPhi, sphPhiRay, lTheta, lPhi, lPoint);
  scene.add(sph);

  // frames: the same aircraft twice, side by side, each with the axes of one world/body pair
  const framesGroup = new THREE.Group();
  const RIGHT = new THREE.Vector3().crossVectors(
    new THREE.Vector3().subVectors(new THREE.Vector3(0, 0, 0.1), camera.position), camera.up,
  ).normalize();
  const sides = [-1, 1].map((sign) => {
    const g = new THREE.Group();
    g.position.copy(RIGHT).multiplyScalar(sign * 1.85);
    const craft = aircraft({ bodyTriad: false });
    craft.scale.setScalar(0.75);
    const body = frameTriad(0.95, 0.013, 'small');
    const holder = new THREE.Group(); // turns with the aircraft; the body axes live in it
    holder.add(craft, body);
    const world = frameTriad(1.45, 0.016);
    const title = label('', 'title');
    title.position.set(0, 0, 1.85);
    g.add(holder, world, title);
    framesGroup.add(g);
    return { holder, body, world, title };
  });
  framesGroup.visible = false;
  scene.add(framesGroup);

  // estimation: the true attitude (a solid aircraft) and the filters' estimates (ghosts: the same
  // aircraft in one translucent colour, a little larger so that a perfect estimate wraps the truth)
  const estGroup = new THREE.Group();
  const ghostOf = (color) => {
    const craft = aircraft({ bodyTriad: false });
    const mat = new THREE.MeshStandardMaterial({ color, roughness: 0.5, transparent: true, opacity: 0.38, depthWrite: false });
    craft.traverse((o) => { if (o.isMesh) o.material = mat; });
    craft.userData.mat = mat;
    return craft;
  };
  const estCrafts = {};
  const estHolders = {};
  const estTitles = {};
  const addEst = (id, craft, title) => {
    const holder = new THREE.Group();
    holder.add(craft);
    const tag = label(title, 'title');
    tag.position.set(0, 0, 1.55);
    tag.visible = false;
    estGroup.add(holder, tag);
    estCrafts[id] = craft;
    estHolders[id] = holder;
    estTitles[id] = tag;
  };
  {
    const truthCraft = aircraft({ bodyTriad: true });
    addEst('truth', truthCraft, 'truth');
  }
  estGroup.visible = false;
  scene.add(estGroup);

  const lineMats = () => {
    const out = [];
    scene.traverse((o) => { if (o.material instanceof LineMaterial) out.push(o.material); });
    return out;
  };

  let dirty = true;
  controls.addEventListener('change', () => { dirty = true; });

  function resize() {
    dirty = true;
    const w = canvas.clientWidth || 800;
    const h = canvas.clientHeight || 600;
    renderer?.setSize(w, h, false);
    labels.setSize(w, h);
    camera.aspect = w / h;
    // keep at least ~42° across on narrow views (camera set-up, not rotation maths)
    camera.fov = Math.max(38, (2 * Math.atan(Math.tan((21 * Math.PI) / 180) / camera.aspect) * 180) / Math.PI);
    camera.updateProjectionMatrix();
    for (const m of lineMats()) m.resolution.set(w, h);
  }
  new ResizeObserver(resize).observe(canvas);
  resize();

  const setQuat = (obj, q) => { obj.quaternion.set(q[0], q[1], q[2], q[3]); dirty = true; };

  return {
    renderer, scene, camera, controls, resize,
    THREE,
    /** False where WebGL is missing: nothing is drawn. */
    webgl: renderer !== null,
    /** Marks the picture out of date; the next animation frame draws it. */
    invalidate() { dirty = true; },
    /** Draws a frame if anything changed (or the camera is still gliding): idle pages stay idle. */
    render() {
      const moved = controls.update();
      if (!renderer || (!dirty && !moved)) return false;
      dirty = false;
      renderer.render(scene, camera);
      labels.render(scene, camera);
      return true;
    },
    setMode(mode) {
      dirty = true;
      plane.scale.setScalar(mode === 'interp' ? 0.85 : 1.3);
      ringGroup.visible = mode === 'euler';
      interp.visible = mode === 'interp';
      sph.visible = mode === 'sphere';
      framesGroup.visible = mode === 'frames';
      reference.visible = mode !== 'frames'; // each side draws its own world axes
      plane.visible = mode !== 'sphere' && mode !== 'frames' && mode !== 'estimation';
      estGroup.visible = mode === 'estimation';
    },
    /**
     * Estimation view: `spec` `{ id: { color, title } }` names the estimates (drawn as ghosts of
     * the aircraft) beside the truth; `layout` 'overlay' (all on one spot: each ghost around the
     * truth) or 'side' (side by side, each with its title).
     */
    setEstimationLayout(spec, layout) {
      dirty = true;
      for (const [id, { color, title }] of Object.entries(spec)) {
        if (!estCrafts[id]) addEst(id, ghostOf(color), title);
      }
      const ids = Object.keys(estCrafts);
      ids.forEach((id, i) => {
        const side = layout === 'side';
        const offset = side ? (i - (ids.length - 1) / 2) * 2.6 : 0;
        estHolders[id].position.copy(RIGHT).multiplyScalar(offset);
        estTitles[id].position.copy(RIGHT).multiplyScalar(offset).add(new THREE.Vector3(0, 0, 1.55));
        estTitles[id].visible = side;
        const ghost = estCrafts[id].userData.mat;
        if (ghost) ghost.opacity = side ? 0.8 : 0.38;
        estCrafts[id].scale.setScalar(side ? 0.85 : id === 'truth' ? 1.1 : 1.16);
      });
    },
    /** Estimation view: the attitudes `{ truth, id… }`, quaternions [x, y, z, w] in the drawing's axes. */
    setEstimation(quats) {
      for (const [id, q] of Object.entries(quats)) if (estHolders[id]) setQuat(estHolders[id], q);
    },
    /**
     * Frames view: the aircraft's orientation (quaternion [x, y, z, w], in the drawing's reference
     * axes) and, for each side, its world and body frames' axes (reference directions) and labels.
     */
    setFrames(q, specs) {
      dirty = true;
      sides.forEach((side, i) => {
        const s = specs[i];
        setQuat(side.holder, q);
        if (side.title.element.textContent === s.title) return; // same frames: axes as drawn
        side.world.userData.set(s.worldDirs, s.worldNames);
        side.body.userData.set(s.bodyDirs, s.bodyNames);
        side.title.element.textContent = s.title;
      });
    },
    /** Orientation of the aircraft, quaternion [x, y, z, w]. */
    setPlane(q) { setQuat(plane, q); },
    /** Rings: axes ['z', 'y', 'x'] (outer → inner), tags, world quaternions per ring. */
    layoutRings(axes, tags) {
      dirty = true;
      rings.forEach((r, i) => { layoutRing(r, axes[i]); r.userData.tag.element.textContent = tags[i]; });
    },
    setRings(quats) { rings.forEach((r, i) => setQuat(r, quats[i])); },
    /** Highlights two rings (indices) as aligned/locked, or clears it with []. */
    highlightRings(idx, level) {
      dirty = true;
      rings.forEach((r, i) => {
        const on = idx.includes(i);
        const { mat, axleMat, axis } = r.userData;
        const colour = on && level === 'locked' ? LOCK_COLOUR : AXIS_COLORS[axis];
        mat.color.setHex(colour);
        axleMat.color.setHex(colour);
        mat.emissive.setHex(on ? (level === 'locked' ? 0x5a4000 : 0x4a3000) : 0x000000);
        r.userData.tag.element.style.color = on && level === 'locked' ? '#ffc933' : '';
      });
    },
    INTERP_R,
    /** Trails: { name: { color, points: [x,y,z, ...], ticks: [x,y,z, ...], visible } } */
    setTrails(spec) {
      dirty = true;
      for (const [name, { color, width = 3.2, points, ticks: tickPoints, visible }] of Object.entries(spec)) {
        if (!trails[name]) {
          trails[name] = fatLine(color, width);
          heads[name] = dot(0.065, color);
          const light = new THREE.Color(color).lerp(new THREE.Color(0xffffff), 0.65);
          ticks[name] = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: light, size: 4.5, sizeAttenuation: false }));
          interp.add(trails[name], heads[name], ticks[name]);
          resize();
        }
        trails[name].userData.setPoints(points);
        trails[name].visible = visible && points.length >= 6;
        ticks[name].geometry.dispose();
        ticks[name].geometry = new THREE.BufferGeometry();
        ticks[name].geometry.setAttribute('position', new THREE.Float32BufferAttribute(tickPoints, 3));
        ticks[name].visible = visible;
        heads[name].visible = visible;
      }
    },
    /** The dashed ray from the centre to the nose of the aircraft (interpolation view). */
    setNoseRay(p) {
      dirty = true;
      noseRay.userData.setPoints([0, 0, 0, ...p]);
    },
    setHead(name, p) {
      dirty = true;
      if (heads[name]) heads[name].position.set(p[0], p[1], p[2]);
    },
    /** Keyframe markers at nose points. */
    setKeys(points, selected) {
      dirty = true;
      keyGroup.clear();
      points.forEach((p, i) => {
        const d = dot(i === selected ? 0.085 : 0.065, i === selected ? 0x4fa3ff : 0xffffff);
        d.position.set(p[0], p[1], p[2]);
        const l = label(`K${i + 1}`, 'small');
        l.position.set(p[0] * 1.1, p[1] * 1.1, p[2] * 1.1);
        keyGroup.add(d, l);
      });
    },
    /** Spherical view: radius, the point, its foot on the xy plane, θ and φ arcs (point lists). */
    setSpherical({ r, p, foot, thetaArc, phiArc, phiRay, thetaLabel, phiLabel }) {
      dirty = true;
      sphShell.scale.setScalar(r);
      sphPoint.position.set(...p);
      lPoint.position.set(p[0] * 1.08, p[1] * 1.08, p[2] * 1.08 + 0.12);
      sphRadius.userData.setPoints([0, 0, 0, ...p]);
      sphDrop.userData.setPoints([...p, ...foot]);
      sphFoot.position.set(...foot);
      sphTheta.userData.setPoints(thetaArc);
      sphPhi.userData.setPoints(phiArc);
      sphPhiRay.userData.setPoints([0, 0, 0, ...foot]);
      lTheta.position.set(...thetaLabel);
      lPhi.position.set(...phiLabel);
      lTheta.element.textContent = 'θ';
      lPhi.element.textContent = 'φ';
    },
    sphereShell: sphShell.children[0],
  };
}
