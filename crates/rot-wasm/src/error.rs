//! Refusals and how JS learns of them: a refused call records its [`Fail`] and returns the
//! status `1`; JS then reads the kind, numbers, text field and batch element of the last
//! refusal through [`error_kind`], [`error_number`], [`error_detail`] and [`error_index`], and
//! builds rot-core's message from templates (`examples/messages.rs`).

use core::cell::Cell;
use core::fmt;

use rot_core::Error;
use wasm_bindgen::prelude::*;

/// Why a call was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// rot-core refused the input.
    Core(Error),
    /// A batch buffer of this many bytes could not be allocated.
    OutOfMemory {
        /// The size asked for.
        bytes: usize,
    },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Core(e) => e.fmt(f),
            Failure::OutOfMemory { bytes } => {
                write!(
                    f,
                    "cannot allocate a buffer of {bytes} bytes in wasm memory"
                )
            }
        }
    }
}

/// A refusal and the batch element it concerns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Fail {
    pub(crate) why: Failure,
    pub(crate) index: Option<usize>,
}

impl Fail {
    /// rot-core's refusal `e`, of no one element.
    pub(crate) fn new(e: Error) -> Fail {
        Fail {
            why: Failure::Core(e),
            index: None,
        }
    }

    /// rot-core's refusal `e` of batch element `index`.
    pub(crate) fn at(e: Error, index: usize) -> Fail {
        Fail {
            why: Failure::Core(e),
            index: Some(index),
        }
    }

    /// A length mismatch: `expected` numbers, `found` given.
    pub(crate) fn length(expected: usize, found: usize) -> Fail {
        Fail::new(Error::LengthMismatch { expected, found })
    }

    /// A refusal of `bytes` that could not be allocated.
    pub(crate) fn out_of_memory(bytes: usize) -> Fail {
        Fail {
            why: Failure::OutOfMemory { bytes },
            index: None,
        }
    }
}

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        Fail::new(e)
    }
}

thread_local! {
    /// The last refusal (kept until the next one).
    static LAST: Cell<Option<Fail>> = const { Cell::new(None) };
}

/// Records `f` as the last error and returns the status `1`.
pub(crate) fn refuse(f: Fail) -> u32 {
    LAST.with(|l| l.set(Some(f)));
    1
}

/// `0` for `Ok`, else records the error and returns `1`.
pub(crate) fn status(r: Result<(), Fail>) -> u32 {
    match r {
        Ok(()) => 0,
        Err(f) => refuse(f),
    }
}

/// Why the last refused call was refused, as text (rot-core's `Display` of its [`Error`]).
///
/// Not exported: formatting a float (the deviation of a non-orthonormal matrix) would link
/// core's float formatting, 12 KB gzipped, into the package. JS builds the same text from
/// [`error_kind`], [`error_number`], [`error_detail`] and the message templates that
/// `examples/messages.rs` prints from rot-core's `Display` at build time (one source of text).
#[must_use]
pub fn error_message() -> String {
    LAST.with(|l| match l.get() {
        Some(f) => f.why.to_string(),
        None => String::from("no error"),
    })
}

/// The kind of the last refusal, the key of the message templates: 1 `NonFinite`, 2
/// `ZeroNorm`, 3 `NotOrthonormal`, 4 `Reflection`, 5 `Singular`, 6 `NotRotationMat4`, 7
/// `InvalidSequence`, 8 `LengthMismatch`, 9 `OutOfRange`, 10 out of memory, 12 `InvalidAxes`, 13
/// `NotHomogeneous`, 14 `NotUnitScale`, 15 `StorageTooSmall`, 16 `NotConverged`, 17
/// `Degenerate`; 0 for no error, 11 for an error kind this crate does not know yet.
#[wasm_bindgen]
#[must_use]
pub fn error_kind() -> u32 {
    LAST.with(|l| l.get().map_or(0, |f| kind_of(f.why).0))
}

/// Number `i` (0 or 1) of the last refusal: the deviation of a non-orthonormal matrix (of a
/// 4x4 matrix's last row, of a scale), the residual of a solver that did not converge, the
/// needed and found entries of too small storage, the
/// expected and found lengths of a mismatch, the bytes that could not be allocated.
#[wasm_bindgen]
#[must_use]
pub fn error_number(i: u32) -> f64 {
    LAST.with(|l| {
        l.get()
            .and_then(|f| kind_of(f.why).1.get(i as usize).copied())
            .unwrap_or(f64::NAN)
    })
}

/// The text field of the last refusal (the reason of an invalid sequence, of invalid axes or of
/// a degenerate input, what is out of range), or an empty string.
#[wasm_bindgen]
#[must_use]
pub fn error_detail() -> String {
    LAST.with(|l| match l.get().map(|f| f.why) {
        Some(Failure::Core(Error::InvalidSequence { reason })) => String::from(reason),
        Some(Failure::Core(Error::OutOfRange { what })) => String::from(what),
        Some(Failure::Core(Error::InvalidAxes { reason })) => String::from(reason),
        Some(Failure::Core(Error::Degenerate { reason })) => String::from(reason),
        _ => String::new(),
    })
}

/// The kind number (see [`error_kind`]) and the numbers of a refusal.
#[must_use]
pub fn kind_of(f: Failure) -> (u32, [f64; 2]) {
    match f {
        Failure::Core(e) => match e {
            Error::NonFinite => (1, [0.0; 2]),
            Error::ZeroNorm => (2, [0.0; 2]),
            Error::NotOrthonormal { deviation } => (3, [deviation, 0.0]),
            Error::Reflection => (4, [0.0; 2]),
            Error::Singular => (5, [0.0; 2]),
            Error::NotRotationMat4 => (6, [0.0; 2]),
            Error::InvalidSequence { .. } => (7, [0.0; 2]),
            Error::LengthMismatch { expected, found } => (8, [expected as f64, found as f64]),
            Error::OutOfRange { .. } => (9, [0.0; 2]),
            Error::InvalidAxes { .. } => (12, [0.0; 2]),
            Error::NotHomogeneous { deviation } => (13, [deviation, 0.0]),
            Error::NotUnitScale { deviation } => (14, [deviation, 0.0]),
            Error::StorageTooSmall { needed, found } => (15, [needed as f64, found as f64]),
            Error::NotConverged { residual } => (16, [residual, 0.0]),
            Error::Degenerate { .. } => (17, [0.0; 2]),
            _ => (11, [0.0; 2]),
        },
        Failure::OutOfMemory { bytes } => (10, [bytes as f64, 0.0]),
    }
}

/// The batch element the last refusal concerns, or `-1` if it concerns no one element.
#[wasm_bindgen]
#[must_use]
pub fn error_index() -> f64 {
    LAST.with(|l| match l.get().and_then(|f| f.index) {
        Some(i) => i as f64,
        None => -1.0,
    })
}
