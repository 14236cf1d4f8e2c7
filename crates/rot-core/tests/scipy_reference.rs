//! rot-core against scipy's `Rotation`, on the vectors committed in `tests/reference/`
//! (generator and file descriptions there: `generate.py`, `README.md`).
//!
//! f64 runs every row; f32 runs the rows whose inputs are exact in f32 (column `f32 = 1`), so
//! scipy's f64 output is an exact-input reference for it too (matrices are the exception: they
//! are rounded to f32, and that rounding is inside the f32 bound). All comparisons are done in
//! f64. Quaternions are compared up to sign; rotations by the angle between them (`angle_to`);
//! Euler angles modulo 2π, and near gimbal lock only as rotations.
//!
//! Each test prints its measured worst case:
//! `cargo test -p rot-core --test scipy_reference -- --nocapture --test-threads=1 2>&1 | grep worst`

use rot_core::f64 as d;
use rot_core::glam::DQuat;

const QUATERNIONS: &str = include_str!("reference/quaternions.csv");
const ROTVECS: &str = include_str!("reference/rotvecs.csv");
const EULER_FROM: &str = include_str!("reference/euler_from.csv");
const EULER_TO: &str = include_str!("reference/euler_to.csv");
const MATRICES: &str = include_str!("reference/matrices.csv");

/// A CSV file with a header line; fields are looked up by column name.
struct Table {
    header: Vec<&'static str>,
    rows: Vec<Vec<&'static str>>,
}

struct Row<'a> {
    table: &'a Table,
    fields: &'a [&'static str],
    line: usize,
}

impl Table {
    fn parse(text: &'static str) -> Table {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().expect("header line").split(',').collect();
        let rows: Vec<Vec<&str>> = lines
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.split(',').collect::<Vec<_>>())
            .collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(
                r.len(),
                header.len(),
                "line {} has the wrong number of fields",
                i + 2
            );
        }
        assert!(!rows.is_empty());
        Table { header, rows }
    }

    fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.rows.iter().enumerate().map(move |(i, f)| Row {
            table: self,
            fields: f,
            line: i + 2,
        })
    }
}

impl Row<'_> {
    fn s(&self, name: &str) -> &'static str {
        let i = self.table.header.iter().position(|h| *h == name);
        self.fields[i.unwrap_or_else(|| panic!("no column {name}"))]
    }
    fn f(&self, name: &str) -> f64 {
        let s = self.s(name);
        s.parse()
            .unwrap_or_else(|_| panic!("line {}: {name} = {s:?}", self.line))
    }
    fn fs<const N: usize>(&self, names: [&str; N]) -> [f64; N] {
        names.map(|n| self.f(n))
    }
    fn exact_in_f32(&self) -> bool {
        self.s("f32") == "1"
    }
    fn quat(&self, names: [&str; 4]) -> DQuat {
        let [x, y, z, w] = self.fs(names);
        DQuat::from_xyzw(x, y, z, w)
    }
    fn what(&self) -> String {
        let kind = self.table.header.iter().position(|h| *h == "kind");
        let conv = self.table.header.iter().position(|h| *h == "conv");
        let mut s = format!("line {}", self.line);
        for i in [conv, kind].into_iter().flatten() {
            s.push(' ');
            s.push_str(self.fields[i]);
        }
        s
    }
}

const XYZW: [&str; 4] = ["x", "y", "z", "w"];
const IN_XYZW: [&str; 4] = ["in_x", "in_y", "in_z", "in_w"];
const M9: [&str; 9] = [
    "m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22",
];

/// Angle between two rotations given as (possibly non-unit) quaternions, both normalised in f64.
fn rot_err(got: DQuat, want: DQuat) -> f64 {
    d::Rotation::from_quat(got)
        .unwrap()
        .angle_to(d::Rotation::from_quat(want).unwrap())
}

/// Largest component difference of two quaternions up to sign (`got` as returned: its norm
/// error counts).
fn quat_err(got: DQuat, want: DQuat) -> f64 {
    let got = if got.dot(want) < 0.0 { -got } else { got };
    max_abs_diff((got - want).to_array(), [0.0; 4])
}

fn max_abs_diff<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// `a − b` reduced to `(−π, π]`: Euler angles that differ by 2π are equal.
fn angle_diff(a: f64, b: f64) -> f64 {
    let tau = 2.0 * core::f64::consts::PI;
    let d = (a - b) % tau;
    if d > tau / 2.0 {
        d - tau
    } else if d <= -tau / 2.0 {
        d + tau
    } else {
        d
    }
}

/// The worst value seen of one measure, with the row it came from.
struct Worst {
    name: String,
    value: f64,
    row: String,
}

impl Worst {
    fn new(prec: &str, name: &str) -> Worst {
        Worst {
            name: format!("[{prec}] {name}"),
            value: 0.0,
            row: String::new(),
        }
    }
    fn see(&mut self, value: f64, row: &Row) {
        assert!(!value.is_nan(), "{}: NaN at {}", self.name, row.what());
        if value > self.value {
            self.value = value;
            self.row = row.what();
        }
    }
    /// Prints the worst case and asserts the bound.
    fn check(&self, bound: f64) {
        eprintln!(
            "{}: worst = {:.3e} ({}), bound {bound:.1e}",
            self.name, self.value, self.row
        );
        assert!(
            self.value <= bound,
            "{} = {:e} at {} exceeds {bound:e}",
            self.name,
            self.value,
            self.row
        );
    }
}

/// Measured worst cases (asserted with a small margin) for one precision.
struct Bounds {
    /// Rotation error (rad) of constructors (`from_quat`, `from_rotvec` with `|v| ≤ 2π`,
    /// `from_euler`, `from_matrix`).
    rotation: f64,
    /// Component error of returned quaternions (up to sign).
    quat: f64,
    /// Matrix entries.
    matrix: f64,
    /// Rotation vectors (rad) and angles.
    rotvec: f64,
    /// Euler angles away from lock (rad): `euler_angle · (1 + 1/lock_distance)` is allowed,
    /// as first and third angles are conditioned like `1/distance`.
    euler_angle: f64,
    /// Rotation rebuilt from `to_euler` (rad), at and near gimbal lock included.
    euler_round_trip: f64,
    /// `from_rotvec` of a long vector, per unit of `|v|` (its rounding grows with `|v|`).
    long_rotvec_per_rad: f64,
}

macro_rules! scipy_tests {
    ($m:ident, $R:ident, $Q:ident, $V3:ident, $M3:ident, only_f32_rows = $only:expr, $b:expr) => {
        mod $m {
            use super::*;
            use rot_core::glam::{$M3 as M3, $Q as Q, $V3 as V3};
            use rot_core::$R::Rotation;
            use rot_core::Convention;

            type R = $R;
            const B: Bounds = $b;
            const PREC: &str = stringify!($R);

            fn usable(row: &Row) -> bool {
                !$only || row.exact_in_f32()
            }
            fn up(q: Q) -> DQuat {
                DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
            }
            fn down(q: DQuat) -> Q {
                Q::from_xyzw(q.x as R, q.y as R, q.z as R, q.w as R)
            }
            fn v3(row: &Row, names: [&str; 3]) -> V3 {
                let [x, y, z] = row.fs(names);
                V3::new(x as R, y as R, z as R)
            }
            fn up3(v: V3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }

            #[test]
            fn quaternion_inputs_match_scipy_from_quat_and_as_quat() {
                let t = Table::parse(QUATERNIONS);
                let mut rot = Worst::new(PREC, "from_quat rotation");
                let mut comp = Worst::new(PREC, "from_quat components (xyzw and scalar-first)");
                let mut unit = Worst::new(PREC, "from_quat | |q| - 1 |");
                for row in t.rows().filter(usable) {
                    let want = row.quat(XYZW);
                    let r = Rotation::from_quat(down(row.quat(IN_XYZW))).unwrap();
                    rot.see(rot_err(up(r.to_quat()), want), &row);
                    comp.see(quat_err(up(r.to_quat()), want), &row);
                    unit.see((up(r.to_quat()).length() - 1.0).abs(), &row);
                    // scipy's scalar-first output is the same quaternion reordered.
                    let [w, x, y, z] = row.fs(["sf_w", "sf_x", "sf_y", "sf_z"]);
                    let [iw, ix, iy, iz] = row.fs(["in_w", "in_x", "in_y", "in_z"]);
                    let sf = Rotation::from_wxyz(iw as R, ix as R, iy as R, iz as R).unwrap();
                    assert_eq!(sf, r, "{}", row.what());
                    let [gw, gx, gy, gz] = sf.to_wxyz().map(|c| c as f64);
                    comp.see(
                        quat_err(
                            DQuat::from_xyzw(gx, gy, gz, gw),
                            DQuat::from_xyzw(x, y, z, w),
                        ),
                        &row,
                    );
                    assert_eq!(sf.to_xyzw(), r.to_quat().to_array());
                }
                rot.check(B.rotation);
                comp.check(B.quat);
                unit.check(B.quat);
            }

            #[test]
            fn rotation_vectors_and_angles_match_scipy_as_rotvec() {
                let t = Table::parse(QUATERNIONS);
                let mut rv = Worst::new(PREC, "to_rotvec");
                let mut rvd = Worst::new(PREC, "to_rotvec_degrees / (180/π)");
                let mut mag = Worst::new(PREC, "angle, to_axis_angle vs magnitude");
                let mut axis = Worst::new(PREC, "to_axis_angle axis·angle vs as_rotvec");
                for row in t.rows().filter(usable) {
                    let r = Rotation::from_quat(down(row.quat(IN_XYZW))).unwrap();
                    let want = row.fs(["rv_x", "rv_y", "rv_z"]);
                    let want_deg = row.fs(["rvdeg_x", "rvdeg_y", "rvdeg_z"]);
                    let got = up3(r.to_rotvec());
                    let got_deg = up3(r.to_rotvec_degrees());
                    if row.f("in_w") == 0.0 {
                        // Exactly 180°: ±π·n are both right; scipy keeps the input's sign.
                        let dot: f64 = got.iter().zip(want).map(|(a, b)| a * b).sum();
                        let s = dot.signum();
                        rv.see(max_abs_diff(got.map(|c| c * s), want), &row);
                        rvd.see(
                            max_abs_diff(got_deg.map(|c| c * s), want_deg)
                                / (180.0 / core::f64::consts::PI),
                            &row,
                        );
                    } else {
                        rv.see(max_abs_diff(got, want), &row);
                        rvd.see(
                            max_abs_diff(got_deg, want_deg) / (180.0 / core::f64::consts::PI),
                            &row,
                        );
                    }
                    let m = row.f("magnitude");
                    mag.see((r.angle() as f64 - m).abs(), &row);
                    let (n, a) = r.to_axis_angle();
                    mag.see((a as f64 - m).abs(), &row);
                    if row.f("in_w") != 0.0 {
                        axis.see(max_abs_diff(up3(n * a), want), &row);
                    }
                }
                rv.check(B.rotvec);
                rvd.check(B.rotvec);
                mag.check(B.rotvec);
                axis.check(B.rotvec);
            }

            #[test]
            fn rotation_vector_inputs_match_scipy_from_rotvec() {
                let t = Table::parse(ROTVECS);
                let mut rot = Worst::new(PREC, "from_rotvec rotation (|v| <= 2π)");
                let mut comp = Worst::new(PREC, "from_rotvec components");
                let mut long = Worst::new(PREC, "from_rotvec rotation / |v| (|v| > 2π)");
                for row in t.rows().filter(usable) {
                    let v = v3(&row, ["vx", "vy", "vz"]);
                    let r = if row.s("unit") == "deg" {
                        Rotation::from_rotvec_degrees(v).unwrap()
                    } else {
                        Rotation::from_rotvec(v).unwrap()
                    };
                    let want = row.quat(XYZW);
                    let e = rot_err(up(r.to_quat()), want);
                    let len = row
                        .fs(["vx", "vy", "vz"])
                        .iter()
                        .map(|c| c * c)
                        .sum::<f64>()
                        .sqrt();
                    let len = if row.s("unit") == "deg" {
                        len.to_radians()
                    } else {
                        len
                    };
                    // |v| itself is rounded: beyond 2π the error grows like ε·|v|.
                    if len > 2.0 * core::f64::consts::PI {
                        long.see(e / len, &row);
                    } else {
                        rot.see(e, &row);
                        comp.see(quat_err(up(r.to_quat()), want), &row);
                    }
                }
                rot.check(B.rotation);
                comp.check(B.quat);
                long.check(B.long_rotvec_per_rad);
            }

            #[test]
            fn matrices_match_scipy_as_matrix() {
                let t = Table::parse(QUATERNIONS);
                let mut w = Worst::new(PREC, "to_rows / to_matrix vs as_matrix");
                for row in t.rows().filter(usable) {
                    let r = Rotation::from_quat(down(row.quat(IN_XYZW))).unwrap();
                    let want = row.fs(M9);
                    let rows = r.to_rows();
                    let got: [f64; 9] = core::array::from_fn(|k| rows[k / 3][k % 3] as f64);
                    w.see(max_abs_diff(got, want), &row);
                    // glam is column-major: column j, row i is the row-major entry (i, j).
                    let m = r.to_matrix();
                    let got: [f64; 9] = core::array::from_fn(|k| m.col(k % 3)[k / 3] as f64);
                    w.see(max_abs_diff(got, want), &row);
                }
                w.check(B.matrix);
            }

            #[test]
            fn orthonormal_matrices_match_scipy_from_matrix() {
                let t = Table::parse(MATRICES);
                let mut rot = Worst::new(PREC, "from_rows / from_matrix rotation");
                let mut comp = Worst::new(PREC, "from_rows / from_matrix components");
                for row in t.rows() {
                    let m = row.fs(M9).map(|c| c as R);
                    let rows = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
                    let want = row.quat(XYZW);
                    let a = Rotation::from_rows(rows).unwrap();
                    let b = Rotation::from_matrix(M3::from_cols_array(&m).transpose()).unwrap();
                    for r in [a, b] {
                        rot.see(rot_err(up(r.to_quat()), want), &row);
                        comp.see(quat_err(up(r.to_quat()), want), &row);
                    }
                }
                rot.check(B.rotation);
                comp.check(B.quat);
            }

            #[test]
            fn euler_inputs_match_scipy_from_euler_in_all_24_conventions() {
                let t = Table::parse(EULER_FROM);
                let mut rot = Worst::new(PREC, "from_euler rotation");
                let mut comp = Worst::new(PREC, "from_euler components");
                let mut lock = Worst::new(PREC, "from_euler rotation, near lock");
                let mut seen = std::collections::HashSet::new();
                for row in t.rows().filter(usable) {
                    let c: Convention = row.s("conv").parse().unwrap();
                    seen.insert(c);
                    let angles = row.fs(["a", "b", "c"]).map(|a| a as R);
                    let r = if row.s("unit") == "deg" {
                        Rotation::from_euler_degrees(c, angles).unwrap()
                    } else {
                        Rotation::from_euler(c, angles).unwrap()
                    };
                    let want = row.quat(XYZW);
                    let e = rot_err(up(r.to_quat()), want);
                    if row.s("kind") == "near_lock" {
                        lock.see(e, &row)
                    } else {
                        rot.see(e, &row)
                    }
                    comp.see(quat_err(up(r.to_quat()), want), &row);
                }
                assert_eq!(seen.len(), 24);
                rot.check(B.rotation);
                lock.check(B.rotation);
                comp.check(B.quat);
            }

            #[test]
            fn euler_outputs_match_scipy_as_euler_away_from_lock() {
                let t = Table::parse(EULER_TO);
                let mut ang = Worst::new(PREC, "to_euler angles × distance/(1 + distance)");
                let mut mid = Worst::new(PREC, "to_euler middle angle");
                let mut rt = Worst::new(PREC, "from_euler(to_euler(q)) rotation");
                for row in t.rows().filter(usable) {
                    let c: Convention = row.s("conv").parse().unwrap();
                    let r = Rotation::from_quat(down(row.quat(IN_XYZW))).unwrap();
                    let e = r.to_euler(c);
                    assert!(!e.gimbal_lock, "{}", row.what());
                    let want = row.fs(["a", "b", "c"]);
                    let dist = row.f("lock_distance");
                    let got = e.angles.map(|a| a as f64);
                    for k in [0, 2] {
                        let dd = angle_diff(got[k], want[k]).abs();
                        ang.see(dd * dist / (1.0 + dist), &row);
                    }
                    mid.see((got[1] - want[1]).abs(), &row);
                    let back = Rotation::from_euler(c, e.angles).unwrap();
                    rt.see(rot_err(up(back.to_quat()), up(r.to_quat())), &row);
                }
                ang.check(B.euler_angle);
                mid.check(B.euler_angle);
                rt.check(B.euler_round_trip);
            }

            #[test]
            fn euler_round_trip_keeps_scipy_rotations_at_and_near_gimbal_lock() {
                // scipy's as_euler is off by up to 2e-7 rad here: compare rotations, not angles.
                let t = Table::parse(EULER_FROM);
                let pi = core::$R::consts::PI;
                let mut rt = Worst::new(PREC, "from_euler(to_euler(q)) rotation, lock rows");
                let mut rt_all = Worst::new(PREC, "from_euler(to_euler(q)) rotation, all rows");
                for row in t.rows() {
                    let c: Convention = row.s("conv").parse().unwrap();
                    // The scipy quaternion (rounded to f32 for f32: then it is the input).
                    let q = down(row.quat(XYZW));
                    let r = Rotation::from_quat(q).unwrap();
                    let e = r.to_euler(c);
                    // Canonical ranges, in the precision's own π (f32's π/2 is above the real one).
                    let [a, b, cc] = e.angles;
                    assert!(
                        (-pi..=pi).contains(&a) && (-pi..=pi).contains(&cc),
                        "{} {:?}",
                        row.what(),
                        e
                    );
                    if c.is_proper() {
                        assert!((0.0..=pi).contains(&b), "{} {:?}", row.what(), e);
                    } else {
                        assert!(
                            (-pi / 2.0..=pi / 2.0).contains(&b),
                            "{} {:?}",
                            row.what(),
                            e
                        );
                    }
                    if e.gimbal_lock {
                        assert_eq!(e.angles[2], 0.0, "{}", row.what());
                    }
                    let back = Rotation::from_euler(c, e.angles).unwrap();
                    let err = rot_err(up(back.to_quat()), up(r.to_quat()));
                    if row.s("kind") == "near_lock" {
                        rt.see(err, &row)
                    } else {
                        rt_all.see(err, &row)
                    }
                }
                rt.check(B.euler_round_trip);
                rt_all.check(B.euler_round_trip);
            }
        }
    };
}

scipy_tests!(
    f64_vs_scipy,
    f64,
    DQuat,
    DVec3,
    DMat3,
    only_f32_rows = false,
    Bounds {
        rotation: 1e-15,
        quat: 5e-16,
        matrix: 7e-16,
        rotvec: 1.5e-15,
        euler_angle: 1e-15,
        euler_round_trip: 1e-15,
        long_rotvec_per_rad: 1e-16,
    }
);

scipy_tests!(
    f32_vs_scipy,
    f32,
    Quat,
    Vec3,
    Mat3,
    only_f32_rows = true,
    Bounds {
        rotation: 3e-7,
        quat: 1.5e-7,
        matrix: 2e-7,
        rotvec: 6e-7,
        euler_angle: 2.5e-7,
        euler_round_trip: 4.5e-7,
        long_rotvec_per_rad: 1e-7,
    }
);
