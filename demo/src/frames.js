// Named frames for the Frames tab, and the re-expression of an attitude between them. Pure
// functions on 9-number row-major matrices (no package, no DOM), so the test imports this file
// in Node too. The rotations themselves go through the package: the page reads a rotation's
// matrix with `asMatrix()` and makes the re-expressed rotation with `Rotation.fromMatrix`.
//
// Each frame is where its x, y, z point in rot's common reference (rot-core's `Axes` table,
// crates/rot-core/src/frames/axes.rs): Forward (north) = +x, Left (west) = +y, Up = +z, right-
// handed. The scene draws in that reference, and the aircraft's body axes there are FLU (nose
// +x, left wing +y, fin +z), so the Euler tab's rotation is an attitude of FLU body axes in the
// reference's world axes (NWU).

/** Reference directions: forward/north, back/south, left/west, right/east, up, down. */
export const DIRECTIONS = {
  F: [1, 0, 0], B: [-1, 0, 0], L: [0, 1, 0], R: [0, -1, 0], U: [0, 0, 1], D: [0, 0, -1],
};
const COMPASS = { F: 'N', B: 'S', L: 'W', R: 'E', U: 'U', D: 'D' };

/** The named frames: where x, y, z point (world frames name them by the compass). */
export const FRAMES = {
  ENU: { axes: ['R', 'F', 'U'], world: true, note: 'ROS world (REP 103)' },
  NED: { axes: ['F', 'R', 'D'], world: true, note: 'aerospace world (PX4, ArduPilot)' },
  NWU: { axes: ['F', 'L', 'U'], world: true, note: 'north, west, up' },
  FLU: { axes: ['F', 'L', 'U'], note: 'ROS body (REP 103)' },
  FRD: { axes: ['F', 'R', 'D'], note: 'aerospace body' },
  RDF: { axes: ['R', 'D', 'F'], note: 'OpenCV camera' },
  RUB: { axes: ['R', 'U', 'B'], note: 'OpenGL camera' },
  Unity: { axes: ['R', 'U', 'F'], note: 'left-handed, y up' },
  Unreal: { axes: ['F', 'R', 'U'], note: 'left-handed, z up' },
  glTF: { axes: ['L', 'U', 'F'], note: 'glTF 2.0, three.js: y up, front +z' },
  Blender: { axes: ['L', 'B', 'U'], note: 'z up, front −y' },
};

/** Attitude presets: a world frame and a body frame of the same handedness. */
export const PRESETS = {
  'NED/FRD': 'PX4, aerospace',
  'ENU/FLU': 'ROS',
  'NWU/FLU': 'rot\'s reference',
  'Unity/Unity': 'Unity object in Unity world',
  'Unreal/Unreal': 'Unreal actor in Unreal world',
  'glTF/glTF': 'glTF node, three.js',
  'Blender/Blender': 'Blender object',
  'ENU/RDF': 'ROS optical camera',
};

/** A frame's x, y, z as reference vectors (the columns of its matrix). */
export function frameAxes(name) {
  const f = FRAMES[name];
  if (!f) throw new Error(`unknown frame ${name}`);
  return f.axes.map((d) => DIRECTIONS[d]);
}

/** The labels of a frame's axes: ['E', 'N', 'U'] for ENU, ['F', 'R', 'D'] for FRD. */
export function axisLetters(name) {
  const f = FRAMES[name];
  return f.axes.map((d) => (f.world ? COMPASS[d] : d));
}

/** det of a frame's matrix: +1 right-handed, −1 left-handed. */
export function handedness(name) {
  const [a, b, c] = frameAxes(name);
  const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return cross[0] * c[0] + cross[1] * c[1] + cross[2] * c[2];
}

/**
 * An attitude matrix (row-major, 9 numbers) of FLU body axes in the reference's world axes,
 * re-expressed for `world` and `body` frames: `R′ = M_wᵀ R M_b`, where `M_f`'s columns are the
 * frame's axes in the reference (so `M_wᵀ` is the world change `C_w` from the reference and
 * `M_b` is `C_bᵀ`, rot's `R′ = C_w R C_bᵀ`). Both matrices are signed permutations: the result
 * is the input's entries moved and sign-flipped, exactly, with no arithmetic.
 */
export function reexpressAttitude(m, world, body) {
  if (handedness(world) !== handedness(body)) {
    throw new Error(`${world}/${body}: the world and body frames differ in handedness`);
  }
  const w = frameAxes(world);
  const b = frameAxes(body);
  // (M_wᵀ R M_b)[i][j] = w_iᵀ R b_j; w_i and b_j are ± unit vectors: pick one entry of R.
  const pick = (u) => { const k = u.findIndex((c) => c !== 0); return [k, u[k]]; };
  const out = new Array(9);
  for (let i = 0; i < 3; i++) {
    const [ri, si] = pick(w[i]);
    for (let j = 0; j < 3; j++) {
      const [cj, sj] = pick(b[j]);
      const x = m[ri * 3 + cj];
      out[i * 3 + j] = si * sj > 0 ? x : -x;
    }
  }
  return out;
}
