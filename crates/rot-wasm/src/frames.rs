//! Named frames ([`Axes`]) and the re-expression of rotations between them (`f64`): JS parses a
//! frame's text once ([`parse_axes`]) into a code, three directions in base 6, and passes codes
//! to [`reexpress`] after that.

use rot_core::{Attitude, Axes, Direction, Error};
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};
use crate::scratch::{js_rotation, put_rot};

/// The directions in the order of their codes (0 to 5).
const DIRECTIONS: [Direction; 6] = [
    Direction::Forward,
    Direction::Back,
    Direction::Left,
    Direction::Right,
    Direction::Up,
    Direction::Down,
];

/// The code of a direction (its index in [`DIRECTIONS`]).
fn direction_code(d: Direction) -> u32 {
    match d {
        Direction::Forward => 0,
        Direction::Back => 1,
        Direction::Left => 2,
        Direction::Right => 3,
        Direction::Up => 4,
        Direction::Down => 5,
    }
}

/// The frame of a code of [`parse_axes`], or an `OutOfRange` refusal (a code JS did not get
/// from `parse_axes`), or `InvalidAxes` (two axes on one line).
// One copy for every export that takes frame codes.
#[inline(never)]
pub(crate) fn axes(code: u32) -> Result<Axes, Fail> {
    let d = |k: u32| DIRECTIONS.get(((code / k) % 6) as usize).copied();
    match (code < 216, d(36), d(6), d(1)) {
        (true, Some(x), Some(y), Some(z)) => Ok(Axes::new(x, y, z)?),
        _ => Err(Fail::new(Error::OutOfRange {
            what: "frame code must be below 216",
        })),
    }
}

/// The code of the frame named `text` (`"ENU"`, `"Unity"`, three direction letters, ... as
/// rot-core's `Axes::from_str` reads them): `36·x + 6·y + z` of its directions' codes
/// (forward, back, left, right, up, down = 0..5), or `-1` (refused: `InvalidAxes`).
#[wasm_bindgen]
pub fn parse_axes(text: &str) -> i32 {
    match text.parse::<Axes>() {
        Ok(a) => {
            let [x, y, z] = a.directions();
            (36 * direction_code(x) + 6 * direction_code(y) + direction_code(z)) as i32
        }
        Err(e) => {
            refuse(Fail::new(e));
            -1
        }
    }
}

/// The attitude `x, y, z, w` (body axes `from_body` to world axes `from_world`) re-expressed
/// with body axes `to_body` in world axes `to_world` (frame codes of [`parse_axes`]):
/// rot-core's `Rotation::reexpress`. With `from_world == from_body` and `to_world == to_body`
/// this is the operator form `C R Cᵀ`. Refused (`InvalidAxes`) if the world and body changes
/// differ in handedness.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn reexpress(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    from_world: u32,
    from_body: u32,
    to_world: u32,
    to_body: u32,
) -> u32 {
    let attitude = (|| {
        let (fw, fb) = (axes(from_world)?, axes(from_body)?);
        let (tw, tb) = (axes(to_world)?, axes(to_body)?);
        Ok::<_, Fail>(Attitude::new(fw, fb, tw, tb)?)
    })();
    match attitude {
        Ok(a) => {
            put_rot(js_rotation(x, y, z, w).reexpress(a));
            0
        }
        Err(f) => refuse(f),
    }
}
