//! Prints the message templates of the JS layer as JSON: rot-core's `Display` text of each
//! error kind (the numbering of `rot_wasm::error_kind`), with its fields replaced by
//! placeholders: `{e0}` (a float, written as Rust's `{:e}`), `{0}` and `{1}` (integers),
//! `{detail}` (a text field). The package build (`js/build.mjs`) runs this on the host, so the
//! .wasm needs no float formatting and the text still has one source.
//!
//!   cargo run -q -p rot-wasm --example messages

use rot_core::Error;
use rot_wasm::{kind_of, Failure};

fn main() {
    const FLOAT: f64 = 1.25e-300;
    const A: usize = 1_234_567_891;
    const B: usize = 1_987_654_321;
    const DETAIL: &str = "\u{1}detail\u{1}";
    let all = [
        Failure::Core(Error::NonFinite),
        Failure::Core(Error::ZeroNorm),
        Failure::Core(Error::NotOrthonormal { deviation: FLOAT }),
        Failure::Core(Error::Reflection),
        Failure::Core(Error::Singular),
        Failure::Core(Error::NotRotationMat4),
        Failure::Core(Error::InvalidSequence { reason: DETAIL }),
        Failure::Core(Error::LengthMismatch {
            expected: A,
            found: B,
        }),
        Failure::Core(Error::OutOfRange { what: DETAIL }),
        Failure::OutOfMemory { bytes: A },
        Failure::Core(Error::InvalidAxes { reason: DETAIL }),
        Failure::Core(Error::NotHomogeneous { deviation: FLOAT }),
        Failure::Core(Error::NotUnitScale { deviation: FLOAT }),
        Failure::Core(Error::StorageTooSmall {
            needed: A,
            found: B,
        }),
        Failure::Core(Error::NotConverged { residual: FLOAT }),
        Failure::Core(Error::Degenerate { reason: DETAIL }),
    ];
    let mut out = String::from("{\n");
    for (i, f) in all.iter().enumerate() {
        let text = f
            .to_string()
            .replace(&format!("{FLOAT:e}"), "{e0}")
            .replace(&A.to_string(), "{0}")
            .replace(&B.to_string(), "{1}")
            .replace(DETAIL, "{detail}");
        let json = text.replace('\\', "\\\\").replace('"', "\\\"");
        let comma = if i + 1 < all.len() { "," } else { "" };
        out.push_str(&format!("  \"{}\": \"{json}\"{comma}\n", kind_of(*f).0));
    }
    out.push('}');
    println!("{out}");
}
