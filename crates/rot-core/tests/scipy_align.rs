//! `Rotation::align_vectors` against scipy's `Rotation.align_vectors` on the sets committed in
//! `tests/reference/` (`generate_align.py`, `README.md` there): the rotation, the rssd and the
//! sensitivity matrix in f64; the f32 path against the f64 path on the same (f32-exact)
//! inputs; and near degeneracy, both against the true rotation and scipy's answer as a rotation
//! distance, in units of the attainable error `ε·σ₁/(σ₂+σ₃)`.
//!
//! Each test prints its measured worst case:
//! `cargo test -p rot-core --test scipy_align -- --nocapture 2>&1 | grep worst`

mod common;

use common::{f, rel, rows, Worst};
use rot_core::glam::{DMat3, DQuat, DVec3, Mat3, Vec3};

const PAIRS: &str = include_str!("reference/align_pairs.csv");
const RESULTS: &str = include_str!("reference/align_results.csv");

/// One committed set: its pairs and scipy's answer.
struct Set {
    id: usize,
    kind: &'static str,
    f32_exact: bool,
    weighted: bool,
    a: Vec<DVec3>,
    b: Vec<DVec3>,
    w: Vec<f64>,
    q: DQuat,
    rssd: f64,
    sensitivity: Option<DMat3>,
    cond: f64,
    warned: bool,
    truth: Option<DQuat>,
}

fn sets() -> Vec<Set> {
    let mut out: Vec<Set> = rows(RESULTS)
        .iter()
        .map(|r| {
            let s: [f64; 9] = core::array::from_fn(|k| f(r, &format!("s{}{}", k / 3, k % 3)));
            let q = |p: &str| {
                DQuat::from_xyzw(
                    f(r, &format!("{p}qx")),
                    f(r, &format!("{p}qy")),
                    f(r, &format!("{p}qz")),
                    f(r, &format!("{p}qw")),
                )
            };
            let truth = q("true_");
            Set {
                id: r("set").parse().unwrap(),
                kind: r("kind"),
                f32_exact: true,
                weighted: r("weighted") == "1",
                a: Vec::new(),
                b: Vec::new(),
                w: Vec::new(),
                q: q(""),
                rssd: f(r, "rssd"),
                // Row-major in the file; glam is column-major.
                sensitivity: (r("sens") == "1").then(|| DMat3::from_cols_array(&s).transpose()),
                cond: f(r, "cond"),
                warned: r("warned") == "1",
                truth: (truth.length() > 0.5).then_some(truth),
            }
        })
        .collect();
    for r in rows(PAIRS) {
        let set = &mut out[r("set").parse::<usize>().unwrap()];
        let v = |p: &str| {
            DVec3::new(
                f(&r, &format!("{p}x")),
                f(&r, &format!("{p}y")),
                f(&r, &format!("{p}z")),
            )
        };
        set.a.push(v("a"));
        set.b.push(v("b"));
        set.w.push(f(&r, "w"));
        set.f32_exact = r("f32") == "1";
    }
    for (i, s) in out.iter().enumerate() {
        assert_eq!(s.id, i);
        assert!(!s.a.is_empty());
    }
    out
}

fn align64(s: &Set) -> Result<rot_core::f64::Alignment, rot_core::Error> {
    rot_core::f64::Rotation::align_vectors(&s.a, &s.b, s.weighted.then_some(&s.w[..]))
}

fn align32(s: &Set) -> Result<rot_core::Alignment, rot_core::Error> {
    let v = |u: &DVec3| Vec3::new(u.x as f32, u.y as f32, u.z as f32);
    let (a, b): (Vec<Vec3>, Vec<Vec3>) = (s.a.iter().map(v).collect(), s.b.iter().map(v).collect());
    let w: Vec<f32> = s.w.iter().map(|&x| x as f32).collect();
    rot_core::Rotation::align_vectors(&a, &b, s.weighted.then_some(&w[..]))
}

/// The angle between two rotations given as quaternions (either sign).
fn angle(p: DQuat, q: DQuat) -> f64 {
    let (p, q) = (p.normalize(), q.normalize());
    let d = p.conjugate() * q;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

fn q32(r: rot_core::Rotation) -> DQuat {
    let [x, y, z, w] = r.to_xyzw();
    DQuat::from_xyzw(x as f64, y as f64, z as f64, w as f64)
}

fn m32(m: Mat3) -> DMat3 {
    DMat3::from_cols_array(&m.to_cols_array().map(|x| x as f64))
}

/// `max |A − B| / max |B|`.
fn rel_matrix(a: DMat3, b: DMat3) -> f64 {
    let d = (a - b)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    d / b.to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// `2/|â + b̂|`, the conditioning of the smallest rotation between two directions (the
/// reciprocal of the cosine of half the angle).
fn arc_conditioning(a: DVec3, b: DVec3) -> f64 {
    2.0 / (a.normalize() + b.normalize()).length()
}

/// The conditioning of a set's rotation, in the units of the bound `ε·cond`: `σ₁/(σ₂+σ₃)` for
/// a finite set, the smallest rotation's for one pair, and with an infinite weight the larger
/// of the primary pair's and the lever's `Σ wᵢ|aᵢ||bᵢ| / hypot(S, C)` (`S`, `C` as in
/// `align_vectors`' documentation, evaluated at the rotation `r`: their length does not
/// depend on the turn about the primary axis).
fn conditioning(s: &Set, r: DQuat) -> f64 {
    if s.a.len() == 1 {
        return arc_conditioning(s.a[0], s.b[0]);
    }
    let Some(p) = s.w.iter().position(|w| w.is_infinite()) else {
        return s.cond.max(1.0);
    };
    let ah = s.a[p].normalize();
    let (mut sn, mut cs, mut lever) = (0.0, 0.0, 0.0);
    for i in (0..s.a.len()).filter(|&i| i != p) {
        let c = r * s.b[i];
        sn += s.w[i] * c.cross(s.a[i]).dot(ah);
        cs += s.w[i] * (c.dot(s.a[i]) - c.dot(ah) * s.a[i].dot(ah));
        lever += s.w[i] * c.length() * s.a[i].length();
    }
    arc_conditioning(s.a[p], s.b[p]).max(lever / sn.hypot(cs))
}

/// `sqrt(Σ wᵢ(|aᵢ|² + |bᵢ|²))` over the finite weights: the scale of the rssd's rounding.
fn data_scale(s: &Set) -> f64 {
    let w = |i: usize| {
        if s.weighted && s.w[i].is_finite() {
            s.w[i]
        } else if s.weighted {
            0.0
        } else {
            1.0
        }
    };
    (0..s.a.len())
        .map(|i| w(i) * (s.a[i].length_squared() + s.b[i].length_squared()))
        .sum::<f64>()
        .sqrt()
}

/// Sets on which the rotation is well-conditioned: every set but the near-degenerate kinds
/// with `σ₁/(σ₂+σ₃)` at most 1e3 (one pair and an infinite weight have no `cond`: `inf`).
fn well_conditioned(s: &Set) -> bool {
    matches!(s.kind, "random" | "inf" | "antiparallel") && (s.cond <= 1e3 || s.cond.is_infinite())
}

#[test]
fn f64_agrees_with_scipy_on_well_conditioned_sets() {
    let (mut rot, mut rssd, mut sens) = (Worst::default(), Worst::default(), Worst::default());
    let mut count = 0;
    for s in sets().iter().filter(|s| well_conditioned(s)) {
        count += 1;
        let fit = align64(s).unwrap_or_else(|e| panic!("set {}: {e}", s.id));
        rot.see(angle(fit.rotation.to_quat(), s.q), || s.id);
        // Relative to the rssd, except where it is at rounding level of the data (an exact
        // antiparallel pair: scipy's 1e-16 against 0).
        rssd.see(
            rel(fit.rssd - s.rssd, s.rssd.max(1e-3 * data_scale(s))),
            || s.id,
        );
        assert_eq!(
            fit.sensitivity.is_some(),
            s.sensitivity.is_some(),
            "set {}",
            s.id
        );
        if let (Some(got), Some(want)) = (fit.sensitivity, s.sensitivity) {
            sens.see(rel_matrix(got, want), || s.id);
        }
        assert!(!s.warned);
    }
    println!(
        "f64 vs scipy, {count} sets: worst rotation {:.2e} rad (set {}), rssd {:.2e} relative \
         (set {}), sensitivity {:.2e} relative (set {})",
        rot.value, rot.at, rssd.value, rssd.at, sens.value, sens.at
    );
    assert!(count >= 350, "{count}");
    assert!(rot.value <= 1e-12 && rssd.value <= 1e-10 && sens.value <= 1e-10);
}

#[test]
fn f32_against_the_f64_path_on_the_same_inputs() {
    // Rotation in units of ε_f32·cond (`conditioning`); rssd in units of ε_f32 times the data's
    // scale `sqrt(Σ wᵢ(|aᵢ|² + |bᵢ|²))` (the rounding of R bᵢ, absolute); sensitivity relative
    // to its largest entry, in units of ε_f32·cond (it inherits the conditioning).
    let eps = f32::EPSILON as f64;
    let (mut rot, mut rssd, mut sens) = (Worst::default(), Worst::default(), Worst::default());
    let (mut scipy, mut absolute) = (Worst::default(), Worst::default());
    for s in sets().iter().filter(|s| well_conditioned(s) && s.f32_exact) {
        let (fit, wide) = (align32(s).unwrap(), align64(s).unwrap());
        let c = conditioning(s, wide.rotation.to_quat());
        let e = angle(q32(fit.rotation), wide.rotation.to_quat());
        absolute.see(e, || s.id);
        rot.see(e / (eps * c), || s.id);
        scipy.see(angle(q32(fit.rotation), s.q) / (eps * c), || s.id);
        rssd.see(
            rel(fit.rssd as f64 - wide.rssd, data_scale(s)) / eps,
            || s.id,
        );
        if let (Some(got), Some(want)) = (fit.sensitivity, wide.sensitivity) {
            sens.see(rel_matrix(m32(got), want) / (eps * c), || s.id);
        }
    }
    println!(
        "f32 vs f64: worst rotation {:.2} ε·cond (set {}; against scipy {:.2}), rssd {:.2} ε·scale \
         (set {}), sensitivity {:.2} ε·cond (set {}); worst rotation {:.2e} rad (set {})",
        rot.value, rot.at, scipy.value, rssd.value, rssd.at, sens.value, sens.at, absolute.value,
        absolute.at
    );
    assert!(rot.value <= F32_ROTATION && scipy.value <= F32_ROTATION);
    assert!(rssd.value <= F32_RSSD && sens.value <= F32_SENSITIVITY);
}

#[test]
fn near_degenerate_sets_against_the_truth_and_scipy() {
    // Errors in units of the attainable error ε·σ₁/(σ₂+σ₃): ours against the true rotation
    // (asserted), scipy's against it and ours against scipy's (reported: scipy's answer there
    // depends on LAPACK's SVD). Refusals (Error::Degenerate) only where ε·σ₁/(σ₂+σ₃) > 1e-3.
    let eps = f64::EPSILON;
    let (mut ours, mut theirs, mut apart) = (Worst::default(), Worst::default(), Worst::default());
    let (mut ours32, mut refused, mut refused32, mut total) = (Worst::default(), 0, 0, 0);
    println!(
        "near-degenerate sets: kind, σ₁/(σ₂+σ₃), error/(ε·cond) ours, scipy, ours−scipy (rad)"
    );
    for s in sets()
        .iter()
        .filter(|s| matches!(s.kind, "triad" | "bunched"))
    {
        total += 1;
        let truth = s.truth.unwrap();
        let unit = eps * s.cond;
        match align64(s) {
            Ok(fit) => {
                let (e, e_scipy) = (angle(fit.rotation.to_quat(), truth), angle(s.q, truth));
                let d = angle(fit.rotation.to_quat(), s.q);
                if unit <= 1e-3 {
                    ours.see(e / unit, || s.id);
                    theirs.see(e_scipy / unit, || s.id);
                    apart.see(d, || s.id);
                }
                if s.id % 8 == 0 {
                    println!(
                        "  {:8} {:9.2e}  {:8.3} {:8.3}  {:9.2e}",
                        s.kind,
                        s.cond,
                        e / unit,
                        e_scipy / unit,
                        d
                    );
                }
            }
            Err(rot_core::Error::Degenerate { .. }) => {
                refused += 1;
                assert!(
                    unit > 1e-3,
                    "set {} refused at σ₁/(σ₂+σ₃) = {:e}",
                    s.id,
                    s.cond
                );
            }
            Err(e) => panic!("set {}: {e}", s.id),
        }
        // f32 on the inputs rounded to f32: the rounding alone moves the rotation by about
        // ε_f32·σ₁/(σ₂+σ₃).
        let unit32 = f32::EPSILON as f64 * s.cond;
        match align32(s) {
            Ok(fit) if unit32 <= 1e-2 => {
                ours32.see(angle(q32(fit.rotation), truth) / unit32, || s.id)
            }
            Ok(_) => {}
            Err(rot_core::Error::Degenerate { .. }) => {
                refused32 += 1;
                assert!(unit32 > 1e-3, "set {} refused in f32 at {:e}", s.id, s.cond);
            }
            Err(e) => panic!("set {}: {e}", s.id),
        }
    }
    println!(
        "near-degenerate, {total} sets: worst error/(ε·σ₁/(σ₂+σ₃)) f64 {:.3} (set {}), scipy {:.3} \
         (set {}), ours−scipy {:.2e} rad; f32 {:.3} (set {}); refused f64 {refused}, f32 {refused32}",
        ours.value, ours.at, theirs.value, theirs.at, apart.value, ours32.value, ours32.at
    );
    assert!(ours.value <= NEAR_F64 && ours32.value <= NEAR_F32);
}

/// Measured worst cases with headroom (the measured values print with `--nocapture`).
const F32_ROTATION: f64 = 4.0; // measured 2.54
const F32_RSSD: f64 = 2.0; // measured 0.92
const F32_SENSITIVITY: f64 = 6.0; // measured 3.44
const NEAR_F64: f64 = 2.0; // measured 0.92
const NEAR_F32: f64 = 1.5; // measured 0.66
