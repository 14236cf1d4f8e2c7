//! The subcommands' work on one row: `convert` and `slerp`.

use std::io::Write;

use rot_core::Error;

use crate::precision::{Precision, Real};
use crate::repr::{self, Options, Repr};
use crate::run::{Job, Output, RowFail};

/// `rot convert`: one rotation in, the same rotation in another representation out.
pub struct Convert {
    /// Input representation.
    pub from: Repr,
    /// Output representation.
    pub to: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
}

impl<P: Precision> Job<P> for Convert {
    fn arity(&self) -> usize {
        self.from.arity()
    }

    fn describe(&self) -> String {
        format!(
            "{} numbers ({}: {})",
            self.from.arity(),
            self.from,
            self.from.fields()
        )
    }

    #[inline]
    fn row<W: Write>(&mut self, v: &[P::Real], out: &mut Output<W>) -> Result<bool, RowFail> {
        let r = repr::decode::<P>(self.from, v, self.options).map_err(|e| RowFail::Bad {
            field: 0,
            message: repr::describe_error(self.from, e),
        })?;
        let mut buf = [P::Real::default(); 9];
        let (n, lock) = repr::encode::<P>(self.to, r, self.options, &mut buf);
        out.row(&buf[..n])?;
        Ok(lock)
    }
}

/// The order of a quaternion's four numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum QuatOrder {
    /// Scalar last: x, y, z, w.
    Xyzw,
    /// Scalar first: w, x, y, z.
    Wxyz,
}

/// `rot slerp`: two quaternions in, one interpolated quaternion out per `t`.
pub struct Slerp<F> {
    /// The interpolation parameters, each in `[0, 1]`.
    pub ts: Vec<F>,
    /// The order of both input quaternions and of the output.
    pub order: QuatOrder,
}

/// Parses the `--t` list: finite numbers in `[0, 1]`.
pub fn parse_ts<F: Real>(texts: &[String]) -> Result<Vec<F>, String> {
    texts
        .iter()
        .map(|s| {
            let t: F = s
                .trim()
                .parse()
                .map_err(|_| format!("--t: \"{s}\" is not a number"))?;
            if t.is_finite() && t >= F::from_f64(0.0) && t <= F::from_f64(1.0) {
                Ok(t)
            } else {
                Err(format!("--t: {s} is outside [0, 1]"))
            }
        })
        .collect()
}

impl<P: Precision> Job<P> for Slerp<P::Real> {
    fn arity(&self) -> usize {
        8
    }

    fn describe(&self) -> String {
        let q = match self.order {
            QuatOrder::Xyzw => "x, y, z, w",
            QuatOrder::Wxyz => "w, x, y, z",
        };
        format!("8 numbers (two quaternions {q})")
    }

    #[inline]
    fn row<W: Write>(&mut self, v: &[P::Real], out: &mut Output<W>) -> Result<bool, RowFail> {
        let quat = |k: usize| {
            let q = &v[4 * k..4 * k + 4];
            let xyzw = match self.order {
                QuatOrder::Xyzw => [q[0], q[1], q[2], q[3]],
                QuatOrder::Wxyz => [q[1], q[2], q[3], q[0]],
            };
            P::from_xyzw(xyzw).map_err(|e| RowFail::Bad {
                field: 4 * k,
                message: match e {
                    Error::ZeroNorm => format!(
                        "{} quaternion is zero, it has no rotation",
                        ["first", "second"][k]
                    ),
                    e => e.to_string(),
                },
            })
        };
        let a = quat(0)?;
        let b = quat(1)?;
        for &t in &self.ts {
            let [x, y, z, w] = P::to_xyzw(P::slerp(a, b, t));
            match self.order {
                QuatOrder::Xyzw => out.row(&[x, y, z, w])?,
                QuatOrder::Wxyz => out.row(&[w, x, y, z])?,
            }
        }
        Ok(false)
    }
}
