//! rot-core beside glam and nalgebra: the per-element API (`scalar/<op>`) and the batch
//! kernels against a plain loop over each library's per-element call (`batch/<op>`, N = 4096
//! and N = 4194304, with `memcpy` of the same bytes for the large N), and the per-element
//! calls in a loop (`loop/<op>`), and orientation over time (`time/<op>`: the exact step, the C2
//! spline, the gyro integrator), and orientation from measurements (`est/<op>`: the Madgwick and
//! Mahony filters beside glam ports of ahrs' code, `align_vectors`). See `README.md`. It starts by printing the machine (CPU
//! model and vendor, detected features, rot's batch backend) and writing it to
//! `target/criterion/machine.json` for `ratios.py`.
//!
//!     cargo bench -p rot-benches                 # everything (~6 min on 2 cores)
//!     cargo bench -p rot-benches -- scalar/      # a filter
//!     python3 benches/ratios.py                  # the ratio table

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, BenchmarkId, Criterion, SamplingMode, Throughput};
use glam::{EulerRot, Mat3, Quat, Vec3};
use nalgebra as na;
use rot_core::{batch, Convention, Rotation};

mod ahrs_glam;
mod machine;

const SMALL: usize = 4096;
const LARGE: usize = 4_194_304;

/// splitmix64, for reproducible inputs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    }
    fn quat(&mut self) -> Quat {
        Quat::from_xyzw(self.next(), self.next(), self.next(), self.next()).normalize()
    }
    fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next()) * 3.0
    }
}

/// The inputs of every op, `n` of each.
struct Data {
    q: Vec<Quat>,
    p: Vec<Quat>,
    r: Vec<Rotation>,
    s: Vec<Rotation>,
    m: Vec<Mat3>,
    e: Vec<[f32; 3]>,
    v: Vec<Vec3>,
    nq: Vec<na::UnitQuaternion<f32>>,
    np: Vec<na::UnitQuaternion<f32>>,
    nm: Vec<na::Rotation3<f32>>,
    nv: Vec<na::Vector3<f32>>,
}

fn nq(q: Quat) -> na::UnitQuaternion<f32> {
    na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z))
}

impl Data {
    fn new(n: usize) -> Data {
        let mut rng = Rng(0x5EED);
        let q: Vec<Quat> = (0..n).map(|_| rng.quat()).collect();
        let p: Vec<Quat> = (0..n).map(|_| rng.quat()).collect();
        let v: Vec<Vec3> = (0..n).map(|_| rng.vec3()).collect();
        let e = (0..n)
            .map(|_| [rng.next() * 3.0, rng.next() * 1.5, rng.next() * 3.0])
            .collect();
        Data {
            r: q.iter()
                .map(|q| Rotation::from_quat_unchecked(*q))
                .collect(),
            s: p.iter()
                .map(|q| Rotation::from_quat_unchecked(*q))
                .collect(),
            m: q.iter().map(|q| Mat3::from_quat(*q)).collect(),
            nq: q.iter().map(|q| nq(*q)).collect(),
            np: p.iter().map(|q| nq(*q)).collect(),
            nm: q.iter().map(|q| nq(*q).to_rotation_matrix()).collect(),
            nv: v.iter().map(|v| na::Vector3::new(v.x, v.y, v.z)).collect(),
            q,
            p,
            e,
            v,
        }
    }
}

const ZYX: Convention = Convention::YAW_PITCH_ROLL;
const ZXZ: Convention = Convention::intrinsic(rot_core::Sequence::ZXZ);

/// The value behind a black-boxed reference: the per-element benches read their inputs through
/// it, every library alike, so that each call loads its input from memory that no call
/// writes. (With `black_box(x)` by value the input is spilled to a stack slot each iteration,
/// and the result, which criterion black-boxes in turn, may be stored over that slot: the next
/// load then waits on a store-forwarding stall that times the stack layout, not the op.)
#[inline(always)]
fn get<T: Copy>(x: &T) -> T {
    *black_box(x)
}

/// `scalar/<op>`: one call on black-boxed input, for each library that has the op (nalgebra has
/// no proper-Euler conversions: its `euler_angles_ordered` takes Tait-Bryan sequences only).
fn scalar(c: &mut Criterion) {
    let d = Data::new(1);
    let (q, p, r, s, m, v, e) = (d.q[0], d.p[0], d.r[0], d.s[0], d.m[0], d.v[0], d.e[0]);
    let (nq, np, nm, nv) = (d.nq[0], d.np[0], d.nm[0], d.nv[0]);
    macro_rules! op {
        ($name:literal, rot: $rot:expr, glam: $glam:expr $(, nalgebra: $na:expr)?) => {{
            let mut g = c.benchmark_group(concat!("scalar/", $name));
            g.bench_function("rot", |b| b.iter($rot));
            g.bench_function("glam", |b| b.iter($glam));
            $(g.bench_function("nalgebra", |b| b.iter($na));)?
            g.finish();
        }};
    }
    op!("quat_to_mat3",
        rot: || get(&r).to_matrix(),
        glam: || Mat3::from_quat(get(&q)),
        nalgebra: || get(&nq).to_rotation_matrix());
    op!("mat3_to_quat",
        rot: || Rotation::from_matrix_unchecked(get(&m)),
        glam: || Quat::from_mat3(&get(&m)),
        nalgebra: || na::UnitQuaternion::from_rotation_matrix(&get(&nm)));
    op!("euler_to_quat_zyx",
        rot: || Rotation::from_euler_unchecked(ZYX, get(&e)),
        glam: || { let e = get(&e); Quat::from_euler(EulerRot::ZYX, e[0], e[1], e[2]) },
        nalgebra: || { let e = get(&e); na::UnitQuaternion::from_euler_angles(e[2], e[1], e[0]) });
    op!("euler_to_quat_zxz",
        rot: || Rotation::from_euler_unchecked(ZXZ, get(&e)),
        glam: || { let e = get(&e); Quat::from_euler(EulerRot::ZXZ, e[0], e[1], e[2]) });
    op!("quat_to_euler_zyx",
        rot: || get(&r).to_euler(ZYX),
        glam: || get(&q).to_euler(EulerRot::ZYX),
        nalgebra: || get(&nq).euler_angles());
    op!("quat_to_euler_zxz",
        rot: || get(&r).to_euler(ZXZ),
        glam: || get(&q).to_euler(EulerRot::ZXZ));
    op!("quat_mul",
        rot: || get(&r) * get(&s),
        glam: || get(&q) * get(&p),
        nalgebra: || get(&nq) * get(&np));
    op!("rotate_vec3",
        rot: || get(&r) * get(&v),
        glam: || get(&q) * get(&v),
        nalgebra: || get(&nq) * get(&nv));
    op!("slerp",
        rot: || get(&r).slerp(get(&s), get(&0.3)),
        glam: || get(&q).slerp(get(&p), get(&0.3)),
        nalgebra: || get(&nq).slerp(&get(&np), get(&0.3)));
    op!("rotvec_to_quat",
        rot: || Rotation::from_rotvec_unchecked(get(&v)),
        glam: || Quat::from_scaled_axis(get(&v)),
        nalgebra: || na::UnitQuaternion::from_scaled_axis(get(&nv)));
}

/// `batch/<op>`: the batch kernel, a plain loop over glam's and nalgebra's per-element call,
/// and for the large N a memcpy of the larger side's bytes (input or output).
fn batch(c: &mut Criterion) {
    for n in [SMALL, LARGE] {
        let d = Data::new(n);
        let mut oq = vec![Quat::IDENTITY; n];
        let mut om = vec![Mat3::IDENTITY; n];
        let mut oe = vec![[0.0f32; 3]; n];
        let mut ov = vec![Vec3::ZERO; n];
        let mut nuq = vec![na::UnitQuaternion::<f32>::identity(); n];
        let mut num = vec![na::Rotation3::<f32>::identity(); n];
        let mut nue = vec![(0.0f32, 0.0f32, 0.0f32); n];
        let mut nuv = vec![na::Vector3::<f32>::zeros(); n];
        let src = vec![0u8; 36 * n];
        let mut dst = vec![0u8; 36 * n];
        macro_rules! op {
            ($name:literal, bytes: $bytes:expr, rot: $rot:expr, glam: $glam:expr
             $(, nalgebra: $na:expr)?) => {{
                let mut g = c.benchmark_group(concat!("batch/", $name));
                g.throughput(Throughput::Elements(n as u64));
                if n == LARGE {
                    g.sample_size(20)
                        .sampling_mode(SamplingMode::Flat)
                        .warm_up_time(Duration::from_millis(300))
                        .measurement_time(Duration::from_secs(2));
                }
                g.bench_with_input(BenchmarkId::new("rot", n), &n, |b, _| b.iter($rot));
                g.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| b.iter($glam));
                $(g.bench_with_input(BenchmarkId::new("nalgebra", n), &n, |b, _| b.iter($na));)?
                if n == LARGE {
                    let bytes = $bytes * n;
                    g.bench_with_input(BenchmarkId::new("memcpy", n), &n, |b, _| {
                        b.iter(|| dst[..bytes].copy_from_slice(black_box(&src[..bytes])))
                    });
                }
                g.finish();
            }};
        }
        op!("quat_to_mat3", bytes: 36,
            rot: || batch::quat_to_mat3(black_box(&d.q), &mut om).unwrap(),
            glam: || for (q, o) in black_box(&d.q).iter().zip(om.iter_mut()) { *o = Mat3::from_quat(*q) },
            nalgebra: || for (q, o) in black_box(&d.nq).iter().zip(num.iter_mut()) { *o = q.to_rotation_matrix() });
        op!("mat3_to_quat", bytes: 36,
            rot: || batch::mat3_to_quat(black_box(&d.m), &mut oq).unwrap(),
            glam: || for (m, o) in black_box(&d.m).iter().zip(oq.iter_mut()) { *o = Quat::from_mat3(m) },
            nalgebra: || for (m, o) in black_box(&d.nm).iter().zip(nuq.iter_mut()) { *o = na::UnitQuaternion::from_rotation_matrix(m) });
        op!("euler_to_quat_zyx", bytes: 16,
            rot: || batch::euler_to_quat(ZYX, black_box(&d.e), &mut oq).unwrap(),
            glam: || for (e, o) in black_box(&d.e).iter().zip(oq.iter_mut()) { *o = Quat::from_euler(EulerRot::ZYX, e[0], e[1], e[2]) },
            nalgebra: || for (e, o) in black_box(&d.e).iter().zip(nuq.iter_mut()) { *o = na::UnitQuaternion::from_euler_angles(e[2], e[1], e[0]) });
        op!("euler_to_quat_zxz", bytes: 16,
            rot: || batch::euler_to_quat(ZXZ, black_box(&d.e), &mut oq).unwrap(),
            glam: || for (e, o) in black_box(&d.e).iter().zip(oq.iter_mut()) { *o = Quat::from_euler(EulerRot::ZXZ, e[0], e[1], e[2]) });
        op!("quat_to_euler_zyx", bytes: 16,
            rot: || batch::quat_to_euler(ZYX, black_box(&d.q), &mut oe).unwrap(),
            glam: || for (q, o) in black_box(&d.q).iter().zip(oe.iter_mut()) { let (a, b, c) = q.to_euler(EulerRot::ZYX); *o = [a, b, c] },
            nalgebra: || for (q, o) in black_box(&d.nq).iter().zip(nue.iter_mut()) { *o = q.euler_angles() });
        op!("quat_to_euler_zxz", bytes: 16,
            rot: || batch::quat_to_euler(ZXZ, black_box(&d.q), &mut oe).unwrap(),
            glam: || for (q, o) in black_box(&d.q).iter().zip(oe.iter_mut()) { let (a, b, c) = q.to_euler(EulerRot::ZXZ); *o = [a, b, c] });
        op!("quat_mul", bytes: 32,
            rot: || batch::quat_mul(black_box(&d.q), black_box(&d.p), &mut oq).unwrap(),
            glam: || for ((a, b), o) in black_box(&d.q).iter().zip(&d.p).zip(oq.iter_mut()) { *o = *a * *b },
            nalgebra: || for ((a, b), o) in black_box(&d.nq).iter().zip(&d.np).zip(nuq.iter_mut()) { *o = a * b });
        op!("rotate_vec3", bytes: 28,
            rot: || batch::rotate(black_box(&d.q), black_box(&d.v), &mut ov).unwrap(),
            glam: || for ((q, v), o) in black_box(&d.q).iter().zip(&d.v).zip(ov.iter_mut()) { *o = *q * *v },
            nalgebra: || for ((q, v), o) in black_box(&d.nq).iter().zip(&d.nv).zip(nuv.iter_mut()) { *o = q * v });
        op!("slerp", bytes: 32,
            rot: || batch::slerp(black_box(&d.r), black_box(&d.s), 0.3, &mut oq).unwrap(),
            glam: || for ((a, b), o) in black_box(&d.q).iter().zip(&d.p).zip(oq.iter_mut()) { *o = a.slerp(*b, 0.3) },
            nalgebra: || for ((a, b), o) in black_box(&d.nq).iter().zip(&d.np).zip(nuq.iter_mut()) { *o = a.slerp(b, 0.3) });
        op!("rotvec_to_quat", bytes: 16,
            rot: || batch::rotvec_to_quat(black_box(&d.v), &mut oq).unwrap(),
            glam: || for (v, o) in black_box(&d.v).iter().zip(oq.iter_mut()) { *o = Quat::from_scaled_axis(*v) },
            nalgebra: || for (v, o) in black_box(&d.nv).iter().zip(nuq.iter_mut()) { *o = na::UnitQuaternion::from_scaled_axis(*v) });
        black_box((&oq, &om, &oe, &ov, &nuq, &num, &nue, &nuv));
    }
}

/// 60 samples over 1.5 s per function: the VM's clock is stolen from in bursts of a few hundred
/// milliseconds, which then shift a few samples, not the median.
fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1500))
        .sample_size(60)
}

/// `loop/<op>`: rot's per-element call in a plain loop over N = 4096 elements, beside glam's,
/// the way a program calls it (no target of its own: here the loop's throughput counts, where
/// `scalar/<op>` times one call's chain). `rotate_vec3_one_rotation` turns every vector by the
/// same rotation.
fn loops(c: &mut Criterion) {
    let n = SMALL;
    let d = Data::new(n);
    let mut ov = vec![Vec3::ZERO; n];
    let mut om = vec![Mat3::IDENTITY; n];
    macro_rules! op {
        ($name:literal, rot: $rot:expr, glam: $glam:expr) => {{
            let mut g = c.benchmark_group(concat!("loop/", $name));
            g.throughput(Throughput::Elements(n as u64));
            g.bench_with_input(BenchmarkId::new("rot", n), &n, |b, _| b.iter($rot));
            g.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| b.iter($glam));
            g.finish();
        }};
    }
    op!("rotate_vec3_pairs",
        rot: || for ((r, v), o) in black_box(&d.r).iter().zip(&d.v).zip(ov.iter_mut()) { *o = *r * *v },
        glam: || for ((q, v), o) in black_box(&d.q).iter().zip(&d.v).zip(ov.iter_mut()) { *o = *q * *v });
    op!("rotate_vec3_one_rotation",
        rot: || { let r = black_box(d.r[0]); for (v, o) in black_box(&d.v).iter().zip(ov.iter_mut()) { *o = r * *v } },
        glam: || { let q = black_box(d.q[0]); for (v, o) in black_box(&d.v).iter().zip(ov.iter_mut()) { *o = q * *v } });
    op!("quat_to_mat3",
        rot: || for (r, o) in black_box(&d.r).iter().zip(om.iter_mut()) { *o = r.to_matrix() },
        glam: || for (q, o) in black_box(&d.q).iter().zip(om.iter_mut()) { *o = Mat3::from_quat(*q) });
    black_box((&ov, &om));
}

// ---- rigid transforms (poses): `scalar/rigid_*`, `batch/rigid_*` -------------------------------
// rot's `RigidTransform` beside glam's `Affine3A` (a stored 3x3 matrix and translation) and
// nalgebra's `Isometry3` (a unit quaternion and translation). `cargo bench -p rot-benches -- rigid`.

/// The inputs of the rigid-transform ops, `n` of each: transforms `t` and `u` (rot, glam,
/// nalgebra forms of the same), points `v`.
struct Rigid {
    t: Vec<rot_core::RigidTransform>,
    u: Vec<rot_core::RigidTransform>,
    gt: Vec<glam::Affine3A>,
    gu: Vec<glam::Affine3A>,
    nt: Vec<na::Isometry3<f32>>,
    nu: Vec<na::Isometry3<f32>>,
    /// `t` and `u` as `[x, y, z, qx, qy, qz, qw]` poses (the flat layout of the batch API).
    pt: Vec<[f32; 7]>,
    pu: Vec<[f32; 7]>,
    v: Vec<Vec3>,
    np: Vec<na::Point3<f32>>,
}

impl Rigid {
    fn new(n: usize) -> Rigid {
        let d = Data::new(n);
        let mut rng = Rng(0x0515);
        let tr: Vec<Vec3> = (0..2 * n).map(|_| rng.vec3()).collect();
        let rot = |q: &[Quat], t: &[Vec3]| -> Vec<rot_core::RigidTransform> {
            q.iter()
                .zip(t)
                .map(|(q, t)| {
                    rot_core::RigidTransform::from_components_unchecked(
                        *t,
                        Rotation::from_quat_unchecked(*q),
                    )
                })
                .collect()
        };
        let gl = |q: &[Quat], t: &[Vec3]| -> Vec<glam::Affine3A> {
            q.iter()
                .zip(t)
                .map(|(q, t)| glam::Affine3A::from_rotation_translation(*q, *t))
                .collect()
        };
        let nal = |q: &[Quat], t: &[Vec3]| -> Vec<na::Isometry3<f32>> {
            q.iter()
                .zip(t)
                .map(|(q, t)| {
                    na::Isometry3::from_parts(na::Translation3::new(t.x, t.y, t.z), nq(*q))
                })
                .collect()
        };
        let (t1, t2) = tr.split_at(n);
        let (t, u) = (rot(&d.q, t1), rot(&d.p, t2));
        Rigid {
            pt: t.iter().map(|t| t.to_pose_xyzw()).collect(),
            pu: u.iter().map(|t| t.to_pose_xyzw()).collect(),
            t,
            u,
            gt: gl(&d.q, t1),
            gu: gl(&d.p, t2),
            nt: nal(&d.q, t1),
            nu: nal(&d.p, t2),
            np: d.v.iter().map(|v| na::Point3::new(v.x, v.y, v.z)).collect(),
            v: d.v,
        }
    }
}

/// `scalar/rigid_<op>` (one call, as `scalar/<op>`; `rot_affine`: `transform_point3` on
/// `RigidTransform::to_affine`, converted once) and `batch/rigid_<op>` (N = 4096: the batch
/// kernel on `[x, y, z, qx, qy, qz, qw]` poses, and on `RigidTransform` slices as
/// `rot_transforms`, against a plain loop over each library's per-element call).
fn rigid(c: &mut Criterion) {
    let d = Rigid::new(1);
    let (t, u, gt, gu, nt, nu, v, np) = (
        d.t[0], d.u[0], d.gt[0], d.gu[0], d.nt[0], d.nu[0], d.v[0], d.np[0],
    );
    let ta = t.to_affine();
    macro_rules! op {
        ($name:literal, rot: $rot:expr, $(rot_affine: $aff:expr,)? glam: $glam:expr, nalgebra: $na:expr) => {{
            let mut g = c.benchmark_group(concat!("scalar/", $name));
            g.bench_function("rot", |b| b.iter($rot));
            $(g.bench_function("rot_affine", |b| b.iter($aff));)?
            g.bench_function("glam", |b| b.iter($glam));
            g.bench_function("nalgebra", |b| b.iter($na));
            g.finish();
        }};
    }
    op!("rigid_transform_point",
        rot: || get(&t).transform_point(get(&v)),
        rot_affine: || get(&ta).transform_point3(get(&v)),
        glam: || get(&gt).transform_point3(get(&v)),
        nalgebra: || get(&nt).transform_point(&get(&np)));
    op!("rigid_compose",
        rot: || get(&t) * get(&u),
        glam: || get(&gt) * get(&gu),
        nalgebra: || get(&nt) * get(&nu));

    let n = SMALL;
    let d = Rigid::new(n);
    let mut ov = vec![Vec3::ZERO; n];
    let mut onp = vec![na::Point3::<f32>::origin(); n];
    let mut ot = vec![rot_core::RigidTransform::IDENTITY; n];
    let mut opt = vec![[0.0f32; 7]; n];
    let mut ogt = vec![glam::Affine3A::IDENTITY; n];
    let mut ont = vec![na::Isometry3::<f32>::identity(); n];
    macro_rules! op {
        ($name:literal, rot: $rot:expr, $(rot_transforms: $rt:expr,)? glam: $glam:expr, nalgebra: $na:expr) => {{
            let mut g = c.benchmark_group(concat!("batch/", $name));
            g.throughput(Throughput::Elements(n as u64));
            g.bench_with_input(BenchmarkId::new("rot", n), &n, |b, _| b.iter($rot));
            $(g.bench_with_input(BenchmarkId::new("rot_transforms", n), &n, |b, _| b.iter($rt));)?
            g.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| b.iter($glam));
            g.bench_with_input(BenchmarkId::new("nalgebra", n), &n, |b, _| b.iter($na));
            g.finish();
        }};
    }
    op!("rigid_transform_points_one",
        rot: || batch::transform_points_one(black_box(d.t[0]), black_box(&d.v), &mut ov).unwrap(),
        glam: || { let a = black_box(d.gt[0]); for (v, o) in black_box(&d.v).iter().zip(ov.iter_mut()) { *o = a.transform_point3(*v) } },
        nalgebra: || { let a = black_box(d.nt[0]); for (p, o) in black_box(&d.np).iter().zip(onp.iter_mut()) { *o = a.transform_point(p) } });
    op!("rigid_transform_points_pairs",
        rot: || batch::transform_points(black_box(&d.pt), black_box(&d.v), &mut ov).unwrap(),
        rot_transforms: || batch::transform_points(black_box(&d.t), black_box(&d.v), &mut ov).unwrap(),
        glam: || for ((a, v), o) in black_box(&d.gt).iter().zip(&d.v).zip(ov.iter_mut()) { *o = a.transform_point3(*v) },
        nalgebra: || for ((a, p), o) in black_box(&d.nt).iter().zip(&d.np).zip(onp.iter_mut()) { *o = a.transform_point(p) });
    op!("rigid_compose",
        rot: || batch::compose(black_box(&d.pt), black_box(&d.pu), &mut opt).unwrap(),
        rot_transforms: || batch::compose(black_box(&d.t), black_box(&d.u), &mut ot).unwrap(),
        glam: || for ((a, b), o) in black_box(&d.gt).iter().zip(&d.gu).zip(ogt.iter_mut()) { *o = *a * *b },
        nalgebra: || for ((a, b), o) in black_box(&d.nt).iter().zip(&d.nu).zip(ont.iter_mut()) { *o = a * b });
    black_box((&ov, &onp, &ot, &opt, &ogt, &ont));
}

criterion_group! { name = rigid_benches; config = config(); targets = rigid }
// ---- end of rigid transforms -----------------------------------------------------------------

// ===== Orientation over time (`time/<op>`) =====================================================
//
// The exact integration step, the C2 rotation spline and the gyroscope integrator, each beside
// what a user would write without them. Per sample, over N = 4096 samples in a loop (the
// samples independent, except for the integrators, where each step starts from the last).

/// Samples of the `time/` benches: attitudes, body rates (components up to 3 rad/s), 1 kHz.
struct TimeData {
    r: Vec<Rotation>,
    q: Vec<Quat>,
    nq: Vec<na::UnitQuaternion<f32>>,
    w: Vec<Vec3>,
    nw: Vec<na::Vector3<f32>>,
    dt: f32,
}

impl TimeData {
    fn new(n: usize) -> TimeData {
        let d = Data::new(n);
        TimeData {
            r: d.r,
            q: d.q,
            nq: d.nq,
            nw: d.nv,
            w: d.v,
            dt: 0.001,
        }
    }
}

/// Keys for the spline benches: 64 keys at uneven times (0.5–1.5 s apart), each a turn of up
/// to 1.7 rad from the one before; and 4096 sample times spread over them, in random order.
fn spline_keys() -> (Vec<f32>, Vec<Rotation>, Vec<f32>) {
    let mut rng = Rng(0x0057_112E);
    let mut times = vec![0.0f32];
    let mut keys = vec![Rotation::IDENTITY];
    for _ in 1..64 {
        let t = times[times.len() - 1] + 1.0 + 0.5 * rng.next();
        let turn = Rotation::from_rotvec_unchecked(rng.vec3() / 3.0);
        keys.push(keys[keys.len() - 1] * turn);
        times.push(t);
    }
    let end = times[times.len() - 1];
    let ts = (0..SMALL).map(|_| (rng.next() * 0.5 + 0.5) * end).collect();
    (times, keys, ts)
}

/// `time/exact_step` (1 kHz), `time/exact_step_10hz`: the exact step `q · exp(ω dt / 2)`
/// (body rates) on 4096 independent samples: rot's `integrate_unchecked` and checked `integrate`, glam's
/// `(q * Quat::from_scaled_axis(ω dt)).normalize()`, nalgebra's
/// `q * UnitQuaternion::from_scaled_axis(ω dt)` renormalised.
/// `time/spline_eval`: the C2 `RotationSpline::at` and the squad `Spline::squad` through the
/// same 64 keys at the same 4096 times (and the C2 spline's `state`: rotation, rate and
/// acceleration). `time/gyro_integrate`: `integrate_rates` over 4096 rate samples (both
/// methods) beside a loop of the hand-written glam and nalgebra steps (zero-order hold).
fn time(c: &mut Criterion) {
    use rot_core::{RateFrame, RateMethod, RotationSpline, Sampling, SegmentCoeffs, Spline};
    let n = SMALL;
    let d = TimeData::new(n);
    let dt = d.dt;
    let mut oq = vec![Quat::IDENTITY; n];
    let mut or = vec![Rotation::IDENTITY; n];
    let mut onq = vec![na::UnitQuaternion::<f32>::identity(); n];

    // At 1 kHz (|ω dt| ≤ 5.2e-3 rad: rot's exponential takes its series) and at 10 Hz
    // (|ω dt| up to 0.52 rad: nearly every sample takes the closed form, `sin_cos`).
    for (group, dt) in [("time/exact_step", d.dt), ("time/exact_step_10hz", 0.1f32)] {
        let mut g = c.benchmark_group(group);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new("rot", n), &n, |b, _| {
            b.iter(|| {
                let dt = get(&dt);
                for ((r, w), o) in black_box(&d.r).iter().zip(&d.w).zip(or.iter_mut()) {
                    *o = r.integrate_unchecked(*w, dt, RateFrame::Body);
                }
            })
        });
        g.bench_with_input(BenchmarkId::new("rot_checked", n), &n, |b, _| {
            b.iter(|| {
                let dt = get(&dt);
                for ((r, w), o) in black_box(&d.r).iter().zip(&d.w).zip(or.iter_mut()) {
                    *o = r.integrate(*w, dt, RateFrame::Body).unwrap_or(*r);
                }
            })
        });
        g.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| {
            b.iter(|| {
                let dt = get(&dt);
                for ((q, w), o) in black_box(&d.q).iter().zip(&d.w).zip(oq.iter_mut()) {
                    *o = (*q * Quat::from_scaled_axis(*w * dt)).normalize();
                }
            })
        });
        g.bench_with_input(BenchmarkId::new("nalgebra", n), &n, |b, _| {
            b.iter(|| {
                let dt = get(&dt);
                for ((q, w), o) in black_box(&d.nq).iter().zip(&d.nw).zip(onq.iter_mut()) {
                    let mut p = q * na::UnitQuaternion::from_scaled_axis(w * dt);
                    p.renormalize();
                    *o = p;
                }
            })
        });
        g.finish();
    }

    let (times, keys, ts) = spline_keys();
    let mut storage = vec![SegmentCoeffs::ZERO; RotationSpline::coeffs_len(keys.len())];
    let c2 = RotationSpline::new(&times, &keys, &mut storage).expect("the C2 spline converges");
    let squad = Spline::new(&times, &keys).expect("valid keys");
    let mut ov = vec![Vec3::ZERO; n];
    let mut g = c.benchmark_group("time/spline_eval");
    g.throughput(Throughput::Elements(n as u64));
    g.bench_with_input(BenchmarkId::new("c2", n), &n, |b, _| {
        b.iter(|| {
            for (t, o) in black_box(&ts).iter().zip(or.iter_mut()) {
                *o = c2.at(*t);
            }
        })
    });
    g.bench_with_input(BenchmarkId::new("squad", n), &n, |b, _| {
        b.iter(|| {
            for (t, o) in black_box(&ts).iter().zip(or.iter_mut()) {
                *o = squad.squad(*t);
            }
        })
    });
    g.bench_with_input(BenchmarkId::new("c2_state", n), &n, |b, _| {
        b.iter(|| {
            for ((t, o), v) in black_box(&ts).iter().zip(or.iter_mut()).zip(ov.iter_mut()) {
                let s = c2.state(*t);
                *o = s.rotation;
                *v = s.rate + s.acceleration;
            }
        })
    });
    g.finish();

    let mut g = c.benchmark_group("time/gyro_integrate");
    g.throughput(Throughput::Elements(n as u64));
    for (name, method) in [
        ("rot_zero_order_hold", RateMethod::ZeroOrderHold),
        ("rot_second_order", RateMethod::SecondOrder),
    ] {
        g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
            b.iter(|| {
                let start = get(&d.r[0]);
                rot_core::integrate_rates(
                    start,
                    black_box(&d.w),
                    Sampling::Period(dt),
                    method,
                    &mut or,
                )
                .unwrap()
            })
        });
    }
    g.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| {
        b.iter(|| {
            let (mut q, dt) = (get(&d.q[0]), get(&dt));
            for (w, o) in black_box(&d.w).iter().zip(oq.iter_mut()) {
                *o = q;
                q = (q * Quat::from_scaled_axis(*w * dt)).normalize();
            }
        })
    });
    g.bench_with_input(BenchmarkId::new("nalgebra", n), &n, |b, _| {
        b.iter(|| {
            let (mut q, dt) = (get(&d.nq[0]), get(&dt));
            for (w, o) in black_box(&d.nw).iter().zip(onq.iter_mut()) {
                *o = q;
                q *= na::UnitQuaternion::from_scaled_axis(w * dt);
                q.renormalize();
            }
        })
    });
    g.finish();
    black_box((&oq, &or, &onq, &ov));
}

// ===== end of orientation over time =============================================================

// ===== Orientation from measurements (`est/<op>`) ==============================================
//
// The Madgwick and Mahony filters, one update per sample along a recording (each update from
// the last, as a filter runs), beside the same algorithms ported from ahrs with glam
// (`ahrs_glam.rs`); and `align_vectors` for n = 3, 10, 100 pairs (per call; scipy's per-call
// time on the same vectors comes from `align_vs_scipy.sh`).

/// A synthetic IMU recording at 100 Hz: a smooth body rate, the attitude it integrates to, and
/// the ideal readings (specific force, +g up; a field of 50 units, 60° dip) with deterministic
/// noise. The filters' frames do not matter here, only that every branch of the common path
/// runs (non-zero gyroscope, accelerometer and magnetometer readings).
struct ImuData {
    gyr: Vec<Vec3>,
    acc: Vec<Vec3>,
    mag: Vec<Vec3>,
    dt: f32,
}

impl ImuData {
    fn new(n: usize) -> ImuData {
        let mut rng = Rng(0x1A45);
        let dt = 0.01f32;
        let up = Vec3::new(0.0, 0.0, 9.81);
        let field = Vec3::new(25.0, 0.0, -43.3);
        let mut q = Quat::from_xyzw(0.1, -0.2, 0.3, 0.9).normalize();
        let (mut gyr, mut acc, mut mag) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..n {
            let t = k as f32 * dt;
            let w = Vec3::new(
                0.6 * (0.5 * t).sin(),
                0.4 * (0.3 * t).cos(),
                0.2 + 0.1 * (0.7 * t).sin(),
            );
            q = (q * Quat::from_scaled_axis(w * dt)).normalize();
            let inv = q.conjugate();
            gyr.push(w + rng.vec3() * 0.003);
            acc.push(inv * up + rng.vec3() * 0.02);
            mag.push(inv * field + rng.vec3() * 0.2);
        }
        ImuData { gyr, acc, mag, dt }
    }
}

/// Vector pairs for `align_vectors`: `b` random, `a = R b` plus noise. The same splitmix64
/// stream as `align_vs_scipy.sh` reads (seed `0xA11C` + n), in f64 and rounded to f32.
fn align_pairs(n: usize) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let mut rng = Rng(0xA11C + n as u64);
    let mut next = move || {
        rng.0 = rng.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = rng.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let r = glam::DQuat::from_xyzw(0.3, -0.5, 0.4, 0.7).normalize();
    let mut a = Vec::new();
    let mut b = Vec::new();
    for _ in 0..n {
        let v = glam::DVec3::new(next(), next(), next());
        let noise = glam::DVec3::new(next(), next(), next()) * 0.01;
        b.push(v.to_array());
        a.push((r * v + noise).to_array());
    }
    (a, b)
}

/// `est/madgwick_imu`, `est/madgwick_marg`, `est/mahony_imu`, `est/mahony_marg`: per sample over
/// a 4096-sample recording: rot's `update` / `update_marg` (`rot`, the default first-order step;
/// `rot_exact`, `FilterStep::Exact`), its slice `run` (`rot_run`: every sample checked before
/// any is used), and the glam port of ahrs' code (`glam`). `est/align_vectors`: one call on n
/// pairs, rot in f32 (`rot`) and f64 (`rot_f64`).
fn est(c: &mut Criterion) {
    use rot_core::{FilterStep, Madgwick, Mahony};
    let n = SMALL;
    let d = ImuData::new(n);
    let dt = d.dt;
    let start = Rotation::from_quat_unchecked(Quat::from_xyzw(0.1, -0.2, 0.3, 0.9).normalize());
    let mut or = vec![Rotation::IDENTITY; n];
    let mut oq = vec![Quat::IDENTITY; n];
    let (gain, k_p, k_i) = (0.041f32, 1.0f32, 0.3f32);
    let madgwick = Madgwick::new(gain).unwrap().with_attitude(start);
    let mahony = Mahony::new(k_p, k_i).unwrap().with_attitude(start);
    let port_madgwick = ahrs_glam::Madgwick {
        q: start.to_quat(),
        gain,
    };
    let port_mahony = ahrs_glam::Mahony {
        q: start.to_quat(),
        b: Vec3::ZERO,
        k_p,
        k_i,
    };

    // The port computes what rot computes: the two runs' attitudes agree to f32 rounding.
    {
        let (mut f, mut g) = (madgwick, port_madgwick);
        let (mut h, mut k) = (mahony, port_mahony);
        let mut worst = 0.0f32;
        for i in 0..n {
            let a = f.update_marg(d.gyr[i], d.acc[i], d.mag[i], dt).unwrap();
            let b = g.update_marg(d.gyr[i], d.acc[i], d.mag[i], dt);
            let c = h.update_marg(d.gyr[i], d.acc[i], d.mag[i], dt).unwrap();
            let e = k.update_marg(d.gyr[i], d.acc[i], d.mag[i], dt);
            worst = worst.max(a.angle_to(Rotation::from_quat_unchecked(b)));
            worst = worst.max(c.angle_to(Rotation::from_quat_unchecked(e)));
        }
        assert!(
            worst < 1e-3,
            "the glam ports differ from rot's filters by {worst} rad"
        );
        eprintln!(
            "est: the glam ports and rot's filters agree within {worst:.1e} rad over {n} samples"
        );
    }

    macro_rules! filter {
        ($group:literal, $state:expr, $port:expr,
         rot: |$f:ident, $i:ident, $dt:ident| $rot:expr,
         glam: |$g:ident, $j:ident, $gdt:ident| $glam:expr,
         run: |$r:ident, $rdt:ident| $run:expr) => {{
            let mut grp = c.benchmark_group(concat!("est/", $group));
            grp.throughput(Throughput::Elements(n as u64));
            for (name, step) in [
                ("rot", FilterStep::FirstOrder),
                ("rot_exact", FilterStep::Exact),
            ] {
                grp.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                    b.iter(|| {
                        let (mut $f, $dt) = (get(&$state).with_step(step), get(&dt));
                        for ($i, o) in or.iter_mut().enumerate() {
                            *o = $rot.unwrap();
                        }
                    })
                });
            }
            grp.bench_with_input(BenchmarkId::new("rot_run", n), &n, |b, _| {
                b.iter(|| {
                    let (mut $r, $rdt) = (get(&$state), get(&dt));
                    $run.unwrap()
                })
            });
            grp.bench_with_input(BenchmarkId::new("glam", n), &n, |b, _| {
                b.iter(|| {
                    let (mut $g, $gdt) = (get(&$port), get(&dt));
                    for ($j, o) in oq.iter_mut().enumerate() {
                        *o = $glam;
                    }
                })
            });
            grp.finish();
        }};
    }
    let (gyr, acc, mag) = (black_box(&d.gyr), black_box(&d.acc), black_box(&d.mag));
    filter!("madgwick_imu", madgwick, port_madgwick,
        rot: |f, i, dt| f.update(gyr[i], acc[i], dt),
        glam: |g, i, dt| g.update_imu(gyr[i], acc[i], dt),
        run: |r, dt| r.run(gyr, acc, None, dt, &mut or));
    filter!("madgwick_marg", madgwick, port_madgwick,
        rot: |f, i, dt| f.update_marg(gyr[i], acc[i], mag[i], dt),
        glam: |g, i, dt| g.update_marg(gyr[i], acc[i], mag[i], dt),
        run: |r, dt| r.run(gyr, acc, Some(mag), dt, &mut or));
    filter!("mahony_imu", mahony, port_mahony,
        rot: |f, i, dt| f.update(gyr[i], acc[i], dt),
        glam: |g, i, dt| g.update_imu(gyr[i], acc[i], dt),
        run: |r, dt| r.run(gyr, acc, None, dt, &mut or));
    filter!("mahony_marg", mahony, port_mahony,
        rot: |f, i, dt| f.update_marg(gyr[i], acc[i], mag[i], dt),
        glam: |g, i, dt| g.update_marg(gyr[i], acc[i], mag[i], dt),
        run: |r, dt| r.run(gyr, acc, Some(mag), dt, &mut or));

    let mut grp = c.benchmark_group("est/align_vectors");
    for n in [3usize, 10, 100] {
        let (a, b) = align_pairs(n);
        let narrow = |s: &[[f64; 3]]| -> Vec<Vec3> {
            s.iter()
                .map(|v| Vec3::from_array(v.map(|x| x as f32)))
                .collect()
        };
        let wide = |s: &[[f64; 3]]| -> Vec<glam::DVec3> {
            s.iter().map(|v| glam::DVec3::from_array(*v)).collect()
        };
        let (a32, b32, a64, b64) = (narrow(&a), narrow(&b), wide(&a), wide(&b));
        grp.bench_with_input(BenchmarkId::new("rot", n), &n, |bch, _| {
            bch.iter(|| Rotation::align_vectors(black_box(&a32), black_box(&b32), None).unwrap())
        });
        grp.bench_with_input(BenchmarkId::new("rot_f64", n), &n, |bch, _| {
            bch.iter(|| {
                rot_core::f64::Rotation::align_vectors(black_box(&a64), black_box(&b64), None)
                    .unwrap()
            })
        });
    }
    grp.finish();
    black_box((&or, &oq));
}

// ===== end of orientation from measurements =====================================================

criterion_group! { name = scalar_benches; config = config(); targets = scalar, loops }
criterion_group! { name = batch_benches; config = config(); targets = batch }
criterion_group! { name = time_benches; config = config(); targets = time }
criterion_group! { name = est_benches; config = config(); targets = est }
/// `criterion_main!`'s `main`, after recording the machine (`machine.rs`).
fn main() {
    machine::Machine::detect().record();
    scalar_benches();
    batch_benches();
    rigid_benches();
    time_benches();
    est_benches();
    Criterion::default().configure_from_args().final_summary();
}
