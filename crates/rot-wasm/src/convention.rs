//! Euler conventions by index: JS parses a sequence's text once ([`parse_convention`]) and
//! passes its index in [`Convention::ALL`] to every call after that.

use rot_core::{Convention, Error};
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};

/// The convention of index `index` in [`Convention::ALL`], or an `OutOfRange` refusal.
pub(crate) fn convention(index: u32) -> Result<Convention, Fail> {
    Convention::ALL
        .get(index as usize)
        .copied()
        .ok_or(Fail::new(Error::OutOfRange {
            what: "convention index must be below 24",
        }))
}

/// The index in [`Convention::ALL`] of the convention named `text` (scipy's form: `"ZYX"`
/// intrinsic, `"zyx"` extrinsic), or `-1` (refused: [`error_message`](crate::error_message)
/// says why).
#[wasm_bindgen]
pub fn parse_convention(text: &str) -> i32 {
    match Convention::parse(text) {
        Ok(c) => match Convention::ALL.iter().position(|&k| k == c) {
            Some(i) => i as i32,
            None => -1,
        },
        Err(e) => {
            refuse(Fail::new(e));
            -1
        }
    }
}
