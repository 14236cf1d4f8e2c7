// Named frames (ENU, NED, FLU, Unity, ...) by rot-core's names, and the `{ world, body }` /
// `{ frames }` objects that say how a rotation is re-expressed between them.
import * as raw from '#glue';
import { refused, show, typeName } from './errors.js';

/**
 * A frame: a name of rot-core's table (`'ENU'`, `'NED'`, `'NWU'`, `'FLU'`, `'FRD'`, `'RDF'`
 * (OpenCV camera), `'RUB'` (OpenGL camera), `'Unity'`, `'Unreal'`, `'glTF'` (also
 * `'three.js'`), `'Blender'`; the engine names in any case), or three direction letters, one
 * per axis (`x` first), from `F B L R U D` or the compass letters `N S E W U D` (`'ESD'`,
 * `'LBU'`). A world frame's forward is north.
 */
export type FrameName =
  | 'ENU' | 'NED' | 'NWU' | 'FLU' | 'FRD' | 'RDF' | 'RUB' | 'Unity' | 'Unreal' | 'glTF' | 'Blender'
  | (string & {});

/**
 * How a rotation is re-expressed in other frames: `[from, to]` pairs of {@link FrameName}s.
 *
 * - `{ world: [fromWorld, toWorld], body: [fromBody, toBody] }`: an **attitude** (a rotation
 *   that takes body coordinates to world coordinates), `R′ = C_w R C_bᵀ`; e.g. PX4 to ROS:
 *   `{ world: ['NED', 'ENU'], body: ['FRD', 'FLU'] }`. The world change and the body change
 *   must both keep or both change handedness.
 * - `{ frames: [from, to] }`: an **operator** acting within one space, `C R Cᵀ`; e.g. a glTF
 *   node's rotation in Unreal: `{ frames: ['glTF', 'Unreal'] }` (the same as `world` and `body`
 *   both `[from, to]`).
 *
 * The result is a proper rotation also when the handedness changes (rot-core's
 * `Rotation::reexpress`: a signed permutation of the quaternion's components, then for an
 * attitude one product with a multiple of 90°).
 */
export type Reexpression =
  | { world: readonly [FrameName, FrameName]; body: readonly [FrameName, FrameName]; frames?: undefined }
  | { frames: readonly [FrameName, FrameName]; world?: undefined; body?: undefined };

/** The `reexpress` option of the constructors and views of `Rotation`. */
export interface ReexpressOptions {
  /**
   * A constructor builds the rotation from its input, then re-expresses it
   * (`Rotation.fromQuat(q, { reexpress })` is `Rotation.fromQuat(q).reexpress(reexpress)`); a
   * view reads the re-expressed rotation (`r.asQuat({ reexpress })` is
   * `r.reexpress(reexpress).asQuat()`).
   */
  reexpress?: Reexpression;
}

/** Frame text → rot-core's code of its axes (parsed by rot-core, cached). */
const codes = new Map<string, number>();

/** The code of the frame `v`, checked by rot-core. */
export function frameCode(where: string, name: string, v: unknown): number {
  if (typeof v !== 'string') {
    throw new TypeError(`${where}: ${name} must be a frame name such as 'ENU' or three direction letters such as 'RDF', got ${typeName(v)}`);
  }
  const known = codes.get(v);
  if (known !== undefined) return known;
  const code = raw.parse_axes(v);
  if (code < 0) throw refused(where, `${name} = ${JSON.stringify(v)}`);
  if (codes.size >= 256) codes.clear();
  codes.set(v, code);
  return code;
}

/** The codes of a `[from, to]` pair. */
function pair(where: string, name: string, v: unknown): [number, number] {
  if (!Array.isArray(v)) throw new TypeError(`${where}: ${name} must be [from, to], two frame names, got ${typeName(v)}`);
  if (v.length !== 2) throw new RangeError(`${where}: ${name} must be [from, to], two frame names, got ${v.length}: ${show(v)}`);
  return [frameCode(where, `${name}[0]`, v[0]), frameCode(where, `${name}[1]`, v[1])];
}

/** A checked re-expression: the frame codes `[fromWorld, fromBody, toWorld, toBody]` and its text. */
export interface Frames {
  codes: [number, number, number, number];
  text: string;
}

/**
 * Checks a {@link Reexpression}: `name` is how messages call it (`'change'`, the argument of
 * `reexpress`, or `'reexpress'`, the option), and `prefix` what they put before its keys.
 */
export function reexpression(where: string, name: string, prefix: string, spec: unknown): Frames {
  const form = `{ world: [from, to], body: [from, to] } (an attitude) or { frames: [from, to] } (an operator)`;
  if (typeof spec !== 'object' || spec === null || Array.isArray(spec) || ArrayBuffer.isView(spec)) {
    throw new TypeError(`${where}: ${name} must be ${form}, got ${typeName(spec)}`);
  }
  const o = spec as Record<string, unknown>;
  for (const key in o) {
    if (key !== 'world' && key !== 'body' && key !== 'frames') {
      throw new TypeError(`${where}: ${name} has an unknown key ${JSON.stringify(key)} (known: world, body, frames)`);
    }
  }
  const { world, body, frames } = o;
  if (frames !== undefined) {
    if (world !== undefined || body !== undefined) throw new TypeError(`${where}: ${name} must be ${form}, not both`);
    const [f, t] = pair(where, `${prefix}frames`, frames);
    return { codes: [f, f, t, t], text: `frames ${show(frames)}` };
  }
  if (world === undefined || body === undefined) throw new TypeError(`${where}: ${name} must be ${form}, got ${world === undefined ? 'no world' : 'no body'}`);
  const [fw, tw] = pair(where, `${prefix}world`, world);
  const [fb, tb] = pair(where, `${prefix}body`, body);
  return { codes: [fw, fb, tw, tb], text: `world ${show(world)}, body ${show(body)}` };
}
