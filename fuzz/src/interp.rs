//! Target `interp`: `slerp`, `slerp_fast`, `slerp_long`, `nlerp`, `rotate_towards`, `squad`,
//! `squad_intermediate`, `squad_intermediate_timed`, `lerp`, `lerp_monotone`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-3: the
//! end quaternion is 0 `b` as given, 1 `a` plus `2^-k` times a perturbation (nearby), 2 `−a`
//! plus the perturbation (near-antipodal quaternions), 3 exactly `−a`, 4 exactly `a`, 5 `a`
//! turned by a half turn (quaternions at 90°) plus the perturbation), a byte `k`, then the
//! numbers `a[4]`, `b[4]`, `c[4]`, `d[4]` (quaternions `[x, y, z, w]`; `c`, `d` are the squad
//! helpers), `t`, `max_angle`, `dt[2]`, `u[3]`, `w[3]` (vectors for lerp).

use crate::{angle, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    a: [T; 4],
    b: [T; 4],
    c: [T; 4],
    d: [T; 4],
    t: T,
    max_angle: T,
    dt: [T; 2],
    u: [T; 3],
    w: [T; 3],
}

/// What one precision computed, for the comparison.
pub struct Out {
    /// The four rotations used.
    q: [[f64; 4]; 4],
    slerp: [f64; 4],
    nlerp: [f64; 4],
    towards: [f64; 4],
    squad: [f64; 4],
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        k: b.u8(),
        a: crate::reals(b),
        b: crate::reals(b),
        c: crate::reals(b),
        d: crate::reals(b),
        t: T::read(b),
        max_angle: T::read(b),
        dt: crate::reals(b),
        u: crate::reals(b),
        w: crate::reals(b),
    }
}

fn dot(a: [f64; 4], b: [f64; 4]) -> f64 {
    a.iter().zip(&b).map(|(x, y)| x * y).sum()
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{dot, In, Out};
            use crate::{circular, within, Num};
            use rot_core::$p::{lerp, lerp_monotone, Quat, Real, Rotation, Vec3};

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            fn rot(q: [Real; 4]) -> Rotation {
                Rotation::from_quat(Quat::from_array(q)).unwrap_or(Rotation::IDENTITY)
            }

            /// The four rotations of the mode (see the module documentation).
            pub fn rotations(x: &In<Real>) -> [Rotation; 4] {
                let a = rot(x.a);
                let scale = 2f64.powi(-i32::from(x.k % 64));
                let near = |q: Rotation| {
                    let v = q.to_xyzw();
                    let p: [Real; 4] =
                        std::array::from_fn(|i| v[i] + (x.b[i].bits_unit() * scale) as Real);
                    rot(p)
                };
                let half_turn = Rotation::from_axis_angle(
                    Vec3::new(x.c[0], x.c[1], x.c[2]),
                    core::$p::consts::PI,
                )
                .unwrap_or(Rotation::from_rotation_x(core::$p::consts::PI));
                let b = match x.mode >> 1 & 7 {
                    1 => near(a),
                    2 => near(-a),
                    3 => -a,
                    4 => a,
                    5 => near(a * half_turn),
                    _ => rot(x.b),
                };
                [a, b, rot(x.c), rot(x.d)]
            }

            /// The rotation angle of a turn by `a` rad, folded onto `[0, π]`.
            fn fold(a: f64) -> f64 {
                circular(a, 0.0)
            }

            pub fn run(x: &In<Real>) -> Out {
                let [a, b, c, d] = rotations(x);
                let t = x.t;
                let tf = f64::from(t);
                let ab = dot(arr(a), arr(b));
                // b on a's hemisphere, as slerp takes it.
                let bb = if ab < 0.0 { -b } else { b };
                let slerp_unit =
                    crate::slerp_unit(&T, crate::unit_err(&arr(a)).max(crate::unit_err(&arr(b))));
                let theta = f64::from(a.angle_to(b));
                // Within rounding of a half turn both ways are equally short.
                let ambiguous = ab.abs() <= 8.0 * T.eps;

                let s = a.slerp(b, t);
                assert_eq!(a.slerp(b, 0.0), a, "a.slerp(b, 0.0), a");
                if !ambiguous {
                    assert_eq!(a.slerp(b, 1.0), bb, "a.slerp(b, 1.0), bb");
                }
                if !t.is_finite() {
                    assert_eq!(s, a, "s, a");
                } else {
                    within!(
                        concat!("interp/", $pn, "/slerp unit"),
                        crate::unit_err(&arr(s)),
                        slerp_unit,
                        a,
                        b,
                        tf
                    );
                    if (0.0..=1.0).contains(&t) {
                        assert_eq!(a.slerp_fast(b, t), s, "a.slerp_fast(b, t), s");
                        // On the great arc at constant speed: tθ from a, (1 − t)θ from b.
                        within!(
                            concat!("interp/", $pn, "/slerp angle from start"),
                            (f64::from(a.angle_to(s)) - tf * theta).abs(),
                            T.angle,
                            a,
                            b,
                            tf
                        );
                        within!(
                            concat!("interp/", $pn, "/slerp angle to end"),
                            (f64::from(s.angle_to(b)) - (1.0 - tf) * theta).abs(),
                            T.angle,
                            a,
                            b,
                            tf
                        );
                        if ab >= 0.0 && !ambiguous {
                            assert_eq!(a.slerp_long(b, t), s, "a.slerp_long(b, t), s");
                        }
                    } else if tf.abs() <= 2.0 {
                        within!(
                            concat!("interp/", $pn, "/slerp extrapolated angle, /max(1, |t|)"),
                            (f64::from(a.angle_to(s)) - fold(tf * theta)).abs() / tf.abs().max(1.0),
                            T.angle,
                            a,
                            b,
                            tf
                        );
                    }
                }
                // slerp_fast clamps t.
                let sf = a.slerp_fast(b, t);
                within!(
                    concat!("interp/", $pn, "/slerp_fast unit"),
                    crate::unit_err(&arr(sf)),
                    slerp_unit,
                    a,
                    b,
                    tf
                );
                if !(t >= 0.0) {
                    assert_eq!(sf, a.slerp_fast(b, 0.0), "sf, a.slerp_fast(b, 0.0)");
                } else if t > 1.0 {
                    assert_eq!(sf, a.slerp_fast(b, 1.0), "sf, a.slerp_fast(b, 1.0)");
                }
                // slerp_long: the arc through b as given.
                let sl = a.slerp_long(b, t);
                if t.is_finite() {
                    within!(
                        concat!("interp/", $pn, "/slerp_long unit"),
                        crate::unit_err(&arr(sl)),
                        slerp_unit,
                        a,
                        b,
                        tf
                    );
                    assert_eq!(a.slerp_long(b, 0.0), a, "a.slerp_long(b, 0.0), a");
                    if ab > -1.0 + 64.0 * T.eps {
                        assert_eq!(a.slerp_long(b, 1.0), b, "a.slerp_long(b, 1.0), b");
                    }
                } else {
                    assert_eq!(sl, a, "sl, a");
                }
                // nlerp: the same arc, not at constant speed.
                let n = a.nlerp(b, t);
                within!(
                    concat!("interp/", $pn, "/nlerp unit"),
                    crate::unit_err(&arr(n)),
                    T.unit,
                    a,
                    b,
                    tf
                );
                if (0.0..=1.0).contains(&t) && !ambiguous {
                    within!(
                        concat!("interp/", $pn, "/nlerp on the arc"),
                        (f64::from(a.angle_to(n)) + f64::from(n.angle_to(b)) - theta).abs(),
                        2.0 * T.angle,
                        a,
                        b,
                        tf
                    );
                }
                // rotate_towards never overshoots.
                let m = x.max_angle;
                let rt = a.rotate_towards(b, m);
                let mf = f64::from(m);
                if !(m > 0.0) {
                    assert_eq!(rt, a, "rt, a");
                } else if m >= a.angle_to(b) {
                    assert_eq!(rt, b, "rt, b");
                } else {
                    within!(
                        concat!("interp/", $pn, "/rotate_towards unit"),
                        crate::unit_err(&arr(rt)),
                        slerp_unit,
                        a,
                        b,
                        mf
                    );
                    within!(
                        concat!("interp/", $pn, "/rotate_towards step"),
                        (f64::from(a.angle_to(rt)) - mf).abs(),
                        T.angle,
                        a,
                        b,
                        mf
                    );
                    if !ambiguous {
                        within!(
                            concat!("interp/", $pn, "/rotate_towards on the arc"),
                            (f64::from(rt.angle_to(b)) - (theta - mf)).abs(),
                            2.0 * T.angle,
                            a,
                            b,
                            mf
                        );
                    }
                }
                // squad: exact ends, unit everywhere; with the ends as helpers it is slerp.
                let sq = a.squad(c, d, b, t);
                if t.is_finite() {
                    within!(
                        concat!("interp/", $pn, "/squad unit"),
                        crate::unit_err(&arr(sq)),
                        T.unit,
                        a,
                        b,
                        c,
                        d,
                        tf
                    );
                } else {
                    assert_eq!(sq, a, "sq, a");
                }
                assert_eq!(a.squad(c, d, b, 0.0), a, "a.squad(c, d, b, 0.0), a");
                let end = a.squad(c, d, b, 1.0);
                assert!(end == b || end == -b, "squad(1) = {end:?}, end {b:?}");
                if (0.0..=1.0).contains(&t) && !ambiguous {
                    within!(
                        concat!("interp/", $pn, "/squad with the ends as helpers = slerp"),
                        a.squad(a, b, b, t).angle_to(s) as f64,
                        T.angle,
                        a,
                        b,
                        tf
                    );
                }
                // Helpers: unit for any spacing (a product of two rotations, q·exp(s), not
                // renormalised: as for composition, twice the unit bound).
                let h = Rotation::squad_intermediate(a, b, c);
                assert_eq!(
                    h,
                    Rotation::squad_intermediate_timed(a, b, c, 1.0, 1.0),
                    "h, Rotation::squad_intermediate_timed(a, b, c, 1.0, 1.0)"
                );
                within!(
                    concat!("interp/", $pn, "/squad_intermediate unit"),
                    crate::unit_err(&arr(h)),
                    2.0 * T.unit,
                    a,
                    b,
                    c
                );
                let ht = Rotation::squad_intermediate_timed(a, b, c, x.dt[0], x.dt[1]);
                within!(
                    concat!("interp/", $pn, "/squad_intermediate_timed unit"),
                    crate::unit_err(&arr(ht)),
                    2.0 * T.unit,
                    a,
                    b,
                    c,
                    x.dt
                );
                // Signs do not matter to the helper (unless a neighbour is a half turn away,
                // where either hemisphere is as near).
                let clear = |p: Rotation| dot(arr(p), arr(b)).abs() > 8.0 * T.eps;
                if clear(a) && clear(c) {
                    within!(
                        concat!("interp/", $pn, "/squad_intermediate of -q"),
                        Rotation::squad_intermediate(-a, b, -c).angle_to(h) as f64,
                        T.angle,
                        a,
                        b,
                        c
                    );
                }
                lerps(x.u, x.w, t);
                Out {
                    q: [a, b, c, d].map(arr),
                    slerp: arr(s),
                    nlerp: arr(n),
                    towards: arr(rt),
                    squad: arr(sq),
                }
            }

            fn lerps(u: [Real; 3], w: [Real; 3], t: Real) {
                let (u, w) = (Vec3::from_array(u), Vec3::from_array(w));
                let fin = u.is_finite() && w.is_finite();
                if !fin {
                    return;
                }
                assert_eq!(lerp(u, w, 0.0), u, "lerp(u, w, 0.0), u");
                assert_eq!(lerp(u, w, 1.0), w, "lerp(u, w, 1.0), w");
                assert_eq!(lerp_monotone(u, w, 0.0), u, "lerp_monotone(u, w, 0.0), u");
                if (0.0..=1.0).contains(&t) {
                    let l = lerp(u, w, t).to_array().map(f64::from);
                    let lm = lerp_monotone(u, w, t).to_array().map(f64::from);
                    assert!(
                        l.iter().chain(&lm).all(|c| !c.is_nan()),
                        "lerp({u:?}, {w:?}, {t}): {l:?} {lm:?}"
                    );
                    // Between the ends, componentwise.
                    let (uf, wf) = (u.to_array().map(f64::from), w.to_array().map(f64::from));
                    for i in 0..3 {
                        let (lo, hi) = (uf[i].min(wf[i]), uf[i].max(wf[i]));
                        let big = lo.abs().max(hi.abs());
                        let slack = 2.0 * T.eps * big + T.tiny;
                        for v in [l[i], lm[i]] {
                            let inside = v >= lo - slack && v <= hi + slack;
                            let overflowed = v.is_infinite() && big > T.max * (1.0 - 4.0 * T.eps);
                            assert!(
                                inside || overflowed,
                                "lerp({uf:?}, {wf:?}, {t}) = {l:?} / {lm:?}"
                            );
                        }
                    }
                }
            }
        }
    };
}

checks!(single, f32, "f32", crate::TOL32);
checks!(double, f64, "f64", crate::TOL64);

/// The fuzz target.
pub fn run(data: &[u8]) {
    let Some(mut b) = crate::f32_input(data, |b| double::run(&read::<f64>(b))) else {
        return;
    };
    let x = read::<f32>(&mut b);
    let o32 = single::run(&x);
    // The f64 path on the same four rotations (mode 0: the quaternions as given).
    let x64 = In {
        mode: 0,
        k: x.k,
        a: o32.q[0],
        b: o32.q[1],
        c: o32.q[2],
        d: o32.q[3],
        t: f64::from(x.t),
        max_angle: f64::from(x.max_angle),
        dt: crate::widen(x.dt),
        u: crate::widen(x.u),
        w: crate::widen(x.w),
    };
    let o64 = double::run(&x64);
    let [a, b, c, d] = o32.q;
    let t = f64::from(x.t);
    // Away from the ambiguity of quaternions at 90° (a half turn apart), the f32 path follows
    // the f64 path on the same rotations.
    let clear = |p: [f64; 4], q: [f64; 4]| dot(p, q).abs() > 1e-3;
    if clear(a, b) {
        if (-2.0..=3.0).contains(&t) {
            within!(
                "interp/slerp f32 vs f64, /max(1, |t|)",
                angle(o32.slerp, o64.slerp) / t.abs().max(1.0),
                VS_F64,
                a,
                b,
                t
            );
        }
        if (0.0..=1.0).contains(&t) {
            within!(
                "interp/nlerp f32 vs f64",
                angle(o32.nlerp, o64.nlerp),
                VS_F64,
                a,
                b,
                t
            );
        }
        within!(
            "interp/rotate_towards f32 vs f64",
            angle(o32.towards, o64.towards),
            VS_F64,
            a,
            b,
            x.max_angle
        );
        // q on p's hemisphere, as squad aligns its keys and helpers.
        let align = |p: [f64; 4], q: [f64; 4]| if dot(p, q) < 0.0 { q.map(|e| -e) } else { q };
        let bb = align(a, b);
        if clear(a, c) && clear(bb, d) && (0.0..=1.0).contains(&t) {
            // The inner slerps' hemispheres are clear too. Squad's last arc joins the points of
            // the key arc and the helper arc the literal way (no shortest-path flip): when they
            // are nearly opposite quaternions (4D angle θ near π, the same rotation the long
            // way round), the f32 rounding of its two ends reaches the result amplified by up
            // to 1/sin θ. Found by the smoke run: θ = 175°, 2.05e-6 from ends 1.2e-7 apart.
            let r64 = |q: [f64; 4]| {
                rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(q))
            };
            let (s0, s1) = (align(a, c), align(bb, d));
            let key = r64(a).slerp_long(r64(bb), t).to_quat().to_array();
            let helper = r64(s0).slerp_long(r64(s1), t).to_quat().to_array();
            let cos = dot(key, helper).clamp(-1.0, 1.0);
            let amplify = (1.0 / (1.0 - cos * cos).sqrt()).max(1.0);
            within!(
                "interp/squad f32 vs f64 (three slerps: twice the bound, times the last arc's \
                 conditioning 1/sin θ)",
                angle(o32.squad, o64.squad) / amplify,
                2.0 * VS_F64,
                a,
                b,
                c,
                d,
                t
            );
        }
    }
}
