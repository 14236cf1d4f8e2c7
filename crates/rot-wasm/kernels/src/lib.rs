//! The batch kernels of the npm package alone (no wasm-bindgen, no argument checks, data in
//! wasm memory), and loops that only move the same data, for `kernels.mjs`: what bounds the
//! benchmark rows that miss their targets. Pointers and counts come from the script, which
//! keeps every slice inside memory it has grown.
#![no_std]

use core::arch::wasm32::*;
use rot_core::{batch, Convention};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}

/// The slice of `n` values at `p`.
///
/// # Safety
/// `p .. p + n` must be inside wasm memory and hold `f32`s (the script's buffers).
unsafe fn at<'a>(p: *const f32, n: usize) -> &'a [f32] {
    core::slice::from_raw_parts(p, n)
}

/// The mutable slice of `n` values at `p`.
///
/// # Safety
/// As [`at`], and not overlapping another slice of the same call.
unsafe fn at_mut<'a>(p: *mut f32, n: usize) -> &'a mut [f32] {
    core::slice::from_raw_parts_mut(p, n)
}

/// The convention `Convention::ALL[c]` (intrinsic `ZYX` is 5).
fn convention(c: u32) -> Convention {
    Convention::ALL[c as usize % Convention::ALL.len()]
}

/// `batch::euler_to_quat` of `n` triples.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn euler_to_quat(e: *const f32, q: *mut f32, n: usize, c: u32) -> i32 {
    batch::euler_to_quat(convention(c), at(e, 3 * n), at_mut(q, 4 * n)).is_ok() as i32
}

/// `batch::quat_to_euler` of `n` quaternions.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn quat_to_euler(q: *const f32, e: *mut f32, n: usize, c: u32) -> i32 {
    batch::quat_to_euler(convention(c), at(q, 4 * n), at_mut(e, 3 * n)).is_ok() as i32
}

/// `batch::atan2` of `3n` pairs: as many `atan2` lanes as `n` quaternion → Euler conversions.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn atan2_x3(y: *const f32, x: *const f32, out: *mut f32, n: usize) -> i32 {
    batch::atan2(at(y, 3 * n), at(x, 3 * n), at_mut(out, 3 * n)).is_ok() as i32
}

/// The data movement of `quat_to_euler` alone: four quaternions loaded and transposed to
/// lanes, three of the lanes transposed back to records of three and stored, no arithmetic.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn quat_to_euler_moves(q: *const f32, e: *mut f32, n: usize) -> i32 {
    let (q, e) = (at(q, 4 * n), at_mut(e, 3 * n));
    for (q, e) in q.chunks_exact(16).zip(e.chunks_exact_mut(12)) {
        let p = q.as_ptr().cast::<v128>();
        let (a, b, c, d) = (
            v128_load(p),
            v128_load(p.add(1)),
            v128_load(p.add(2)),
            v128_load(p.add(3)),
        );
        let t0 = i32x4_shuffle::<0, 4, 1, 5>(a, b);
        let t1 = i32x4_shuffle::<0, 4, 1, 5>(c, d);
        let t2 = i32x4_shuffle::<2, 6, 3, 7>(a, b);
        let t3 = i32x4_shuffle::<2, 6, 3, 7>(c, d);
        let x = i32x4_shuffle::<0, 1, 4, 5>(t0, t1);
        let y = i32x4_shuffle::<2, 3, 6, 7>(t0, t1);
        let z = i32x4_shuffle::<0, 1, 4, 5>(t2, t3);
        let o = e.as_mut_ptr().cast::<v128>();
        v128_store(
            o,
            i32x4_shuffle::<0, 1, 4, 2>(i32x4_shuffle::<0, 4, 1, 5>(x, y), z),
        );
        v128_store(
            o.add(1),
            i32x4_shuffle::<0, 1, 6, 2>(i32x4_shuffle::<1, 5, 2, 6>(y, z), x),
        );
        v128_store(
            o.add(2),
            i32x4_shuffle::<2, 4, 5, 3>(z, i32x4_shuffle::<3, 7, 3, 7>(x, y)),
        );
    }
    1
}

/// `out[i] = a[i] + b[i]` for `n` quaternions: the memory traffic of a product alone.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn add_quats(a: *const f32, b: *const f32, out: *mut f32, n: usize) -> i32 {
    let (a, b, out) = (at(a, 4 * n), at(b, 4 * n), at_mut(out, 4 * n));
    for ((a, b), o) in a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .zip(out.chunks_exact_mut(4))
    {
        let s = f32x4_add(v128_load(a.as_ptr().cast()), v128_load(b.as_ptr().cast()));
        v128_store(o.as_mut_ptr().cast(), s);
    }
    1
}

/// `batch::quat_mul`, no checks.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn quat_mul(a: *const f32, b: *const f32, out: *mut f32, n: usize) -> i32 {
    batch::quat_mul(at(a, 4 * n), at(b, 4 * n), at_mut(out, 4 * n)).is_ok() as i32
}

/// `fused::f32::quat_mul`: the product with the unit checks of the package's `mulQuats`.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn quat_mul_checked(
    a: *const f32,
    b: *const f32,
    out: *mut f32,
    n: usize,
) -> i32 {
    matches!(
        batch::fused::f32::quat_mul(at(a, 4 * n), at(b, 4 * n), at_mut(out, 4 * n)),
        Ok(true)
    ) as i32
}

/// `fused::f32::quat_to_mat3`, column-major: the kernel of the package's `quatsToMatrices`.
///
/// # Safety
/// See [`at`].
#[no_mangle]
pub unsafe extern "C" fn quat_to_mat3_checked(q: *const f32, m: *mut f32, n: usize) -> i32 {
    matches!(
        batch::fused::f32::quat_to_mat3(at(q, 4 * n), at_mut(m, 9 * n), true),
        Ok(true)
    ) as i32
}
