//! Squad (Shoemake): spherical cubic interpolation between two keys with two helpers, and the
//! helpers that make consecutive segments join with a continuous angular velocity.

use super::slerp::arc;
use super::{align, exp_pure, ln_short, qmul, rel, rot, v4, Real, Rotation, Vec4};

/// The last arc of squad: from the point on the key arc (`inner`) toward the point on the
/// helper arc (`outer`) by `u = 2t(1 − t)`. Both are slerp results, unit only to the slerp
/// bound, and an arc between them would add its rounding to theirs: the result is
/// renormalised, except at `u = 0` (the keys themselves, which stay exact).
pub(super) fn squad_blend(inner: Vec4, outer: Vec4, u: Real) -> Rotation {
    let r = arc(inner, outer, u);
    rot(if u == 0.0 { r } else { r.normalize() })
}

impl Rotation {
    /// Shoemake's spherical quadrangle interpolation between `self` (at `t = 0`) and `end`
    /// (at `t = 1`) with the helper ("intermediate") rotations `helper_start`, `helper_end`:
    ///
    /// `squad = slerp(slerp(self, end, t), slerp(helper_start, helper_end, t), 2t(1 − t))`,
    /// renormalised (the outer slerp's inputs are only as unit as slerp makes them), so the
    /// result is unit to 3e-7 (f32); at `t = 0` and `t = 1` it is the key itself, as given.
    ///
    /// K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985, and the squad
    /// form of his 1987 SIGGRAPH course notes "Quaternion calculus and fast animation".
    /// Computing the helpers with [`Rotation::squad_intermediate`] from the neighbouring keys
    /// makes consecutive segments join with a continuous angular velocity (C1);
    /// [`Spline`](super::Spline) does that for keyframes.
    ///
    /// Signs do not matter: `end` is taken on `self`'s hemisphere, `helper_start` on
    /// `self`'s and `helper_end` on `end`'s, and the slerps inside follow the great arcs
    /// through those (no further flipping, so the curve is smooth in `t`). Exact at `t = 0`
    /// (`self`) and `t = 1` (`end` or `−end`). Cost: three slerps.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::from_rotation_x(0.1);
    /// let b = Rotation::from_rotation_x(0.9);
    /// // With the end points as helpers, squad is slerp.
    /// assert!(a.squad(a, b, b, 0.3).approx_eq(a.slerp(b, 0.3), 1e-6));
    /// ```
    #[must_use]
    pub fn squad(
        self,
        helper_start: Rotation,
        helper_end: Rotation,
        end: Rotation,
        t: Real,
    ) -> Rotation {
        let q0 = v4(self);
        let q1 = align(q0, v4(end));
        let s0 = align(q0, v4(helper_start));
        let s1 = align(q1, v4(helper_end));
        if !t.is_finite() {
            return self;
        }
        let inner = arc(q0, q1, t);
        let outer = arc(s0, s1, t);
        // 2t(1 − t) overflows to −inf for |t| beyond ~1e19 (f32): clamp (see `arc_trig`).
        let u = (2.0 * t * (1.0 - t)).max(-Real::MAX);
        squad_blend(inner, outer, u)
    }

    /// Shoemake's helper rotation for the key `cur` between `prev` and `next`, for keys at
    /// equally spaced times: `s = cur · exp(−(ln(cur⁻¹·next) + ln(cur⁻¹·prev)) / 4)`.
    ///
    /// `prev` and `next` are first taken on `cur`'s hemisphere, so the result does not depend
    /// on the signs of the inputs. For keys at uneven times use
    /// [`Rotation::squad_intermediate_timed`] (this is it with equal spacings).
    #[inline]
    #[must_use]
    pub fn squad_intermediate(prev: Rotation, cur: Rotation, next: Rotation) -> Rotation {
        Rotation::squad_intermediate_timed(prev, cur, next, 1.0, 1.0)
    }

    /// The helper rotation for the key `cur` that makes squad C1 **in time** when the key
    /// before is `dt_prev` earlier and the key after `dt_next` later:
    ///
    /// `s = cur · exp(−(dt_prev·ln(cur⁻¹·next) + dt_next·ln(cur⁻¹·prev)) / (2(dt_prev + dt_next)))`
    ///
    /// It equates the log-space angular velocity with which the segment before the key arrives
    /// and the one after it leaves, so the common velocity is the central difference
    /// `(ln(cur⁻¹·next) − ln(cur⁻¹·prev))/(dt_prev + dt_next)`. With equal spacings this is
    /// Shoemake's `−(…)/4`. Derivation: `docs/derivations.md#squad-helpers-for-uneven-key-times`.
    ///
    /// Spacings that are not both positive and finite are treated as equal.
    #[inline]
    #[must_use]
    pub fn squad_intermediate_timed(
        prev: Rotation,
        cur: Rotation,
        next: Rotation,
        dt_prev: Real,
        dt_next: Real,
    ) -> Rotation {
        let q = v4(cur);
        let p = align(q, v4(prev));
        let n = align(q, v4(next));
        rot(helper(p, q, n, dt_prev, dt_next))
    }
}

/// The timed squad helper for `q` with `p`, `n` already on `q`'s hemisphere.
pub(super) fn helper(p: Vec4, q: Vec4, n: Vec4, dt_prev: Real, dt_next: Real) -> Vec4 {
    let ok = |d: Real| d > 0.0 && d.is_finite();
    let (wp, wn) = if ok(dt_prev) && ok(dt_next) {
        // Scale so that wp + wn = 1 without overflow.
        let m = dt_prev.max(dt_next);
        let (a, b) = (dt_prev / m, dt_next / m);
        (a / (a + b), b / (a + b))
    } else {
        (0.5, 0.5)
    };
    let ln_next = ln_short(rel(q, n));
    let ln_prev = ln_short(rel(q, p));
    // −(dt_prev·L_next + dt_next·L_prev) / (2(dt_prev + dt_next))
    let s = (ln_next * wp + ln_prev * wn) * -0.5;
    qmul(q, Vec4::from(exp_pure(s)))
}
