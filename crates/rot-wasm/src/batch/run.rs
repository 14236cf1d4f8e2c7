//! How a batch call runs, the same for every operation: the whole batch's lengths checked, then
//! block by block ([`BLOCK`] elements): the inputs taken from their slots, the operation's
//! fused kernel on them as given, and only if it finds an input it does not accept, the
//! checks ([`Input`]: normalised quaternions, finite numbers) and the kernel again on the
//! checked inputs; last the output reordered for scalar-first quaternions.

use super::checks::{finite, normalized, swizzle};
use super::precision::Precision;
use crate::buffers::{busy, grow, out_mut, take};
use crate::error::{status, Fail};

/// Elements per block of a batch call: the kernels run block by block, so that the checks and
/// the kernel of one block read numbers still in the cache (2048 elements of up to 16 `f64`
/// are 256 KB), instead of one pass over the whole batch each.
pub const BLOCK: usize = 2048;

/// What an input slot holds and how it is checked before the kernel on checked inputs.
#[derive(Clone, Copy, PartialEq)]
enum Check {
    /// Quaternions in the call's order, normalised as `Rotation::from_quat` does (scalar last).
    Quats,
    /// Numbers that must be finite.
    Finite,
    /// Numbers that the kernel checks itself.
    Unchecked,
}

/// One input slot of a batch call: how it is checked, numbers per element (0: the slot is
/// unused) and element count (`n`, or 1 for one element used for all).
#[derive(Clone, Copy)]
pub(crate) struct Input {
    check: Check,
    stride: usize,
    count: usize,
}

impl Input {
    /// No input in this slot.
    pub(crate) const NONE: Input = Input::unchecked(0, 0);

    /// `count` quaternions.
    pub(crate) const fn quats(count: usize) -> Input {
        Input {
            check: Check::Quats,
            stride: 4,
            count,
        }
    }

    /// `count` elements of `stride` numbers that must be finite.
    pub(crate) const fn finite(stride: usize, count: usize) -> Input {
        Input {
            check: Check::Finite,
            stride,
            count,
        }
    }

    /// `count` elements of `stride` numbers that the kernel checks.
    pub(crate) const fn unchecked(stride: usize, count: usize) -> Input {
        Input {
            check: Check::Unchecked,
            stride,
            count,
        }
    }
}

/// What each output element of a batch call holds.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Output {
    /// A quaternion, written `[x, y, z, w]` by the kernel and reordered for scalar-first calls.
    Quat,
    /// This many numbers, written as they are returned.
    Numbers(usize),
}

impl Output {
    /// Numbers per output element.
    fn stride(self) -> usize {
        match self {
            Output::Quat => 4,
            Output::Numbers(k) => k,
        }
    }
}

/// The layout of a batch call's buffers: input slots 0–2 and the output (slot 3).
#[derive(Clone, Copy)]
pub(crate) struct Shape {
    ins: [Input; 3],
    out: Output,
}

impl Shape {
    /// The inputs `ins` in slots 0.. (the rest unused) and the output `out`.
    pub(crate) fn new<const K: usize>(ins: [Input; K], out: Output) -> Shape {
        let mut all = [Input::NONE; 3];
        for (slot, input) in all.iter_mut().zip(ins) {
            *slot = input;
        }
        Shape { ins: all, out }
    }
}

/// What a kernel gets for one block of a batch call.
pub(crate) struct Block<'a, R> {
    /// Inputs 0–2: `counts[k]` elements each (empty when unused).
    pub(crate) ins: [&'a [R]; 3],
    /// Elements in each input: the block's `n`, 1 (one element used for all), or 0 (unused).
    pub(crate) counts: [usize; 3],
    /// Elements in the block.
    pub(crate) n: usize,
    /// The block's output, `n` elements.
    pub(crate) out: &'a mut [R],
    /// Quaternions given and returned as `[w, x, y, z]`.
    pub(crate) scalar_first: bool,
}

/// One batch operation: its kernels on a [`Block`]. Each batch export is one of these,
/// declared by one entry of the table in `batch/mod.rs`; [`run`] does the rest.
pub(crate) trait Operation {
    /// The kernel on the inputs as given, for an operation whose rot-core kernel checks its
    /// inputs in the same pass (`rot_core::batch::fused`): `Ok(true)` if every input passed
    /// and `out` holds the result. `Ok(false)` sends the block through the checks and
    /// [`Operation::kernel`]. Not called for scalar-first quaternion inputs.
    fn fused<R: Precision>(&self, _block: &mut Block<'_, R>) -> Result<bool, Fail> {
        Ok(false)
    }

    /// The kernel on checked inputs (quaternions unit and scalar last, numbers finite): by
    /// default the fused kernel again.
    fn kernel<R: Precision>(&self, block: &mut Block<'_, R>) -> Result<(), Fail> {
        self.fused(block).map(|_| ())
    }
}

/// A batch call's work on one block, called through `dyn` by [`blocks`]: a trait of one method
/// (a closure's `dyn FnMut` would bring a `call_once` shim per operation and precision).
trait BlockWork<R> {
    /// The work on `block`, with a temporary per input.
    fn on_block<'b>(&self, block: Block<'b, R>, tmp: [&'b mut Vec<R>; 3]) -> Result<(), Fail>;
}

/// A batch call: the layout of its buffers and what makes its operation.
struct Call<'s, M> {
    shape: &'s Shape,
    make: M,
}

impl<R: Precision, O: Operation, M: Fn() -> Result<O, Fail>> BlockWork<R> for Call<'_, M> {
    fn on_block<'b>(&self, block: Block<'b, R>, tmp: [&'b mut Vec<R>; 3]) -> Result<(), Fail> {
        tail(&(self.make)()?, self.shape, block, tmp)
    }
}

/// Runs the operation that `make` gives (made for each block, so that its refusal comes
/// after the length checks, as the kernel's own would) on the `f64` buffers if `double`, else
/// on the `f32` ones, block by block; a refusal names its element in the whole batch.
/// Returns the status (see [`crate::error_kind`]).
pub(crate) fn run<O: Operation>(
    double: bool,
    n: usize,
    shape: Shape,
    scalar_first: bool,
    make: impl Fn() -> Result<O, Fail>,
) -> u32 {
    let call = Call {
        shape: &shape,
        make,
    };
    status(if double {
        blocks::<f64>(n, &shape, scalar_first, &call)
    } else {
        blocks::<f32>(n, &shape, scalar_first, &call)
    })
}

/// An operation on one block: the fused kernel on the inputs as given, else the checks and the
/// kernel on the checked inputs; then the output's quaternions in the call's order.
fn tail<'a, R: Precision, O: Operation>(
    op: &O,
    shape: &Shape,
    mut block: Block<'a, R>,
    tmp: [&'a mut Vec<R>; 3],
) -> Result<(), Fail> {
    let reordered = block.scalar_first && shape.ins.iter().any(|i| i.check == Check::Quats);
    if reordered || !op.fused(&mut block)? {
        check(&shape.ins, &mut block, tmp)?;
        op.kernel(&mut block)?;
    }
    if block.scalar_first && shape.out == Output::Quat {
        swizzle(block.out, false);
    }
    Ok(())
}

/// Checks the inputs of `block` as `inputs` say, in slot order: normalised quaternions (in
/// `tmp` where they are not unit already, or not scalar last) replace the given ones.
// One per precision (not per operation).
#[inline(never)]
fn check<'a, R: Precision>(
    inputs: &[Input; 3],
    block: &mut Block<'a, R>,
    tmp: [&'a mut Vec<R>; 3],
) -> Result<(), Fail> {
    for ((v, tmp), input) in block.ins.iter_mut().zip(tmp).zip(inputs) {
        match input.check {
            Check::Quats => *v = normalized(v, block.scalar_first, tmp)?,
            Check::Finite => finite(v, input.stride)?,
            Check::Unchecked => {}
        }
    }
    Ok(())
}

/// Runs `k` on the buffers of precision `R`, block by block: each call gets a block of at most
/// [`BLOCK`] of the `n` elements (its inputs: the block's elements, or the one element used for
/// all) and a refusal names its element in the whole batch.
// One block loop per precision (not per operation): the kernel is called through `dyn`.
#[inline(never)]
fn blocks<R: Precision>(
    n: usize,
    shape: &Shape,
    scalar_first: bool,
    k: &dyn BlockWork<R>,
) -> Result<(), Fail> {
    R::buffers().with(|b| {
        let mut b = b.try_borrow_mut().map_err(|_| busy())?;
        let [a, bb, c, out, ta, tb, tc] = &mut *b;
        let ins: [&[R]; 3] = [a, bb, c];
        // The counts and lengths for the whole batch, before any work.
        for (input, v) in shape.ins.iter().zip(ins) {
            let (stride, count) = (input.stride, input.count);
            if stride == 0 {
                continue;
            }
            if count != 1 && count != n {
                return Err(Fail::length(
                    stride.saturating_mul(n),
                    stride.saturating_mul(count),
                ));
            }
            take(v, count, stride)?;
        }
        let out_stride = shape.out.stride();
        let len = n
            .checked_mul(out_stride)
            .ok_or(Fail::length(usize::MAX, out.len()))?;
        grow(out, len)?;
        let mut i0 = 0;
        loop {
            let i1 = n.min(i0 + BLOCK);
            let bn = i1 - i0;
            // Lengths checked above: `count · stride` numbers are there.
            let part = |k: usize| -> (&[R], usize) {
                let Input { stride, count, .. } = shape.ins[k];
                let v: &[R] = ins[k];
                match count {
                    _ if stride == 0 => (&[], 0),
                    _ if count == n => (v.get(i0 * stride..i1 * stride).unwrap_or(&[]), bn),
                    _ => (v.get(..count * stride).unwrap_or(&[]), count),
                }
            };
            let ((a, ca), (b, cb), (c, cc)) = (part(0), part(1), part(2));
            let out = out_mut(
                out.get_mut(i0 * out_stride..).unwrap_or(&mut []),
                bn,
                out_stride,
            )?;
            let block = Block {
                ins: [a, b, c],
                counts: [ca, cb, cc],
                n: bn,
                out,
                scalar_first,
            };
            k.on_block(block, [&mut *ta, &mut *tb, &mut *tc])
                .map_err(|f| Fail {
                    index: f.index.map(|i| i + i0),
                    ..f
                })?;
            i0 = i1;
            if i0 >= n {
                return Ok(());
            }
        }
    })
}
