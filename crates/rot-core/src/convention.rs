//! Euler-angle conventions: axes, the 12 sequences, the two frames and the 24 conventions.
//!
//! These types carry no numbers, so they are shared by both precisions. The conversions
//! themselves live in `euler.rs`.

use core::fmt;
use core::str::FromStr;

use crate::Error;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Axis {
    /// The x axis (roll axis of a vehicle).
    X,
    /// The y axis (pitch axis of a vehicle).
    Y,
    /// The z axis (yaw axis of a vehicle).
    Z,
}

impl Axis {
    /// The three axes in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// 0 for x, 1 for y, 2 for z: the index of the axis in a vector `[x, y, z]`.
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The axis with the given index (0, 1 or 2), or `None`.
    #[inline]
    #[must_use]
    pub const fn from_index(i: usize) -> Option<Axis> {
        match i {
            0 => Some(Axis::X),
            1 => Some(Axis::Y),
            2 => Some(Axis::Z),
            _ => None,
        }
    }

    /// The axis as a letter; uppercase for intrinsic text, lowercase for extrinsic.
    #[inline]
    #[must_use]
    pub const fn letter(self, frame: EulerFrame) -> char {
        match (self, frame) {
            (Axis::X, EulerFrame::Intrinsic) => 'X',
            (Axis::Y, EulerFrame::Intrinsic) => 'Y',
            (Axis::Z, EulerFrame::Intrinsic) => 'Z',
            (Axis::X, EulerFrame::Extrinsic) => 'x',
            (Axis::Y, EulerFrame::Extrinsic) => 'y',
            (Axis::Z, EulerFrame::Extrinsic) => 'z',
        }
    }
}

/// Whether each turn of an Euler sequence is about the body's already-rotated axes
/// (intrinsic) or about the fixed world axes (extrinsic).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum EulerFrame {
    /// Each turn is about the axes as already rotated by the previous turns
    /// (text form: uppercase, `"ZYX"`).
    Intrinsic,
    /// Each turn is about the fixed world axes (text form: lowercase, `"zyx"`).
    Extrinsic,
}

impl EulerFrame {
    /// The other frame.
    #[inline]
    #[must_use]
    pub const fn other(self) -> EulerFrame {
        match self {
            EulerFrame::Intrinsic => EulerFrame::Extrinsic,
            EulerFrame::Extrinsic => EulerFrame::Intrinsic,
        }
    }
}

/// The 12 axis sequences: 6 Tait-Bryan (three distinct axes) and 6 proper Euler
/// (first axis repeated last).
#[allow(clippy::upper_case_acronyms)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Sequence {
    /// Tait-Bryan x, y, z.
    XYZ,
    /// Tait-Bryan x, z, y.
    XZY,
    /// Tait-Bryan y, x, z.
    YXZ,
    /// Tait-Bryan y, z, x.
    YZX,
    /// Tait-Bryan z, x, y.
    ZXY,
    /// Tait-Bryan z, y, x (yaw, pitch, roll when intrinsic).
    ZYX,
    /// Proper Euler x, y, x.
    XYX,
    /// Proper Euler x, z, x.
    XZX,
    /// Proper Euler y, x, y.
    YXY,
    /// Proper Euler y, z, y.
    YZY,
    /// Proper Euler z, x, z (the classical one).
    ZXZ,
    /// Proper Euler z, y, z.
    ZYZ,
}

impl Sequence {
    /// All 12 sequences, Tait-Bryan first.
    pub const ALL: [Sequence; 12] = [
        Sequence::XYZ,
        Sequence::XZY,
        Sequence::YXZ,
        Sequence::YZX,
        Sequence::ZXY,
        Sequence::ZYX,
        Sequence::XYX,
        Sequence::XZX,
        Sequence::YXY,
        Sequence::YZY,
        Sequence::ZXZ,
        Sequence::ZYZ,
    ];

    /// The three axes in the order they are named.
    #[inline]
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        use Axis::{X, Y, Z};
        match self {
            Sequence::XYZ => [X, Y, Z],
            Sequence::XZY => [X, Z, Y],
            Sequence::YXZ => [Y, X, Z],
            Sequence::YZX => [Y, Z, X],
            Sequence::ZXY => [Z, X, Y],
            Sequence::ZYX => [Z, Y, X],
            Sequence::XYX => [X, Y, X],
            Sequence::XZX => [X, Z, X],
            Sequence::YXY => [Y, X, Y],
            Sequence::YZY => [Y, Z, Y],
            Sequence::ZXZ => [Z, X, Z],
            Sequence::ZYZ => [Z, Y, Z],
        }
    }

    /// The sequence with these axes, or `None` if two neighbours are equal (e.g. `XXY`).
    #[inline]
    #[must_use]
    pub const fn from_axes(axes: [Axis; 3]) -> Option<Sequence> {
        let mut i = 0;
        while i < Sequence::ALL.len() {
            let s = Sequence::ALL[i];
            let a = s.axes();
            if a[0] as u8 == axes[0] as u8
                && a[1] as u8 == axes[1] as u8
                && a[2] as u8 == axes[2] as u8
            {
                return Some(s);
            }
            i += 1;
        }
        None
    }

    /// True for the 6 proper Euler sequences (first axis = last axis), e.g. `ZXZ`.
    #[inline]
    #[must_use]
    pub const fn is_proper(self) -> bool {
        let a = self.axes();
        a[0] as u8 == a[2] as u8
    }

    /// True for the 6 Tait-Bryan sequences (three distinct axes), e.g. `ZYX`.
    #[inline]
    #[must_use]
    pub const fn is_tait_bryan(self) -> bool {
        !self.is_proper()
    }

    /// The same axes in reverse order (`XYZ` → `ZYX`; proper sequences map to themselves
    /// reversed, `ZXZ` → `ZXZ`).
    #[inline]
    #[must_use]
    pub const fn reversed(self) -> Sequence {
        let a = self.axes();
        match Sequence::from_axes([a[2], a[1], a[0]]) {
            Some(s) => s,
            None => self, // unreachable: the reverse of a valid sequence is valid
        }
    }
}

/// One of the 24 Euler-angle conventions: a [`Sequence`] of axes plus an [`EulerFrame`].
///
/// Text form follows scipy: uppercase `"ZYX"` is intrinsic, lowercase `"zyx"` is extrinsic.
/// Angles are always listed in the order the axes are named. Intrinsic `XYZ` means
/// `R = Rx(a)·Ry(b)·Rz(c)`, which is the same rotation as extrinsic `zyx` with the angles
/// reversed (`[c, b, a]`): see [`Convention::equivalent`].
///
/// ```
/// use rot_core::{Convention, EulerFrame, Sequence};
/// let c: Convention = "ZYX".parse().unwrap();
/// assert_eq!(c, Convention::YAW_PITCH_ROLL);
/// assert_eq!(c.frame, EulerFrame::Intrinsic);
/// assert_eq!(c.to_string(), "ZYX");
/// let (e, angles) = c.equivalent([0.1, 0.2, 0.3]);
/// assert_eq!(e.to_string(), "xyz");
/// assert_eq!(angles, [0.3, 0.2, 0.1]);
/// assert!("zxq".parse::<Convention>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Convention {
    /// The axes, in the order they are named.
    pub sequence: Sequence,
    /// Intrinsic (body axes) or extrinsic (world axes).
    pub frame: EulerFrame,
}

impl Convention {
    /// Yaw, pitch, roll: intrinsic `ZYX`, `q = q_yaw · q_pitch · q_roll`.
    pub const YAW_PITCH_ROLL: Convention = Convention::intrinsic(Sequence::ZYX);

    /// All 24 conventions: the 12 sequences intrinsic, then the 12 extrinsic.
    pub const ALL: [Convention; 24] = {
        let mut all = [Convention::intrinsic(Sequence::XYZ); 24];
        let mut i = 0;
        while i < 12 {
            all[i] = Convention::intrinsic(Sequence::ALL[i]);
            all[i + 12] = Convention::extrinsic(Sequence::ALL[i]);
            i += 1;
        }
        all
    };

    /// A convention from its parts.
    #[inline]
    #[must_use]
    pub const fn new(sequence: Sequence, frame: EulerFrame) -> Convention {
        Convention { sequence, frame }
    }

    /// The intrinsic convention with this sequence (turns about the rotated body axes).
    #[inline]
    #[must_use]
    pub const fn intrinsic(sequence: Sequence) -> Convention {
        Convention::new(sequence, EulerFrame::Intrinsic)
    }

    /// The extrinsic convention with this sequence (turns about the fixed world axes).
    #[inline]
    #[must_use]
    pub const fn extrinsic(sequence: Sequence) -> Convention {
        Convention::new(sequence, EulerFrame::Extrinsic)
    }

    /// The axes in the order they are named.
    #[inline]
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        self.sequence.axes()
    }

    /// True for the proper Euler sequences (first axis repeated last).
    #[inline]
    #[must_use]
    pub const fn is_proper(self) -> bool {
        self.sequence.is_proper()
    }

    /// The convention in the other frame that describes the same rotations with the angles
    /// listed in reverse: intrinsic `XYZ` ↔ extrinsic `zyx` (the lecture's "intrinsic order is
    /// the reverse of extrinsic order").
    #[inline]
    #[must_use]
    pub const fn in_other_frame(self) -> Convention {
        Convention::new(self.sequence.reversed(), self.frame.other())
    }

    /// The equivalent convention in the other frame together with the angles re-listed for it:
    /// `from_euler(c, [a, b, c3])` and `from_euler(e, [c3, b, a])` are the same rotation.
    #[inline]
    #[must_use]
    pub fn equivalent<T: Copy>(self, angles: [T; 3]) -> (Convention, [T; 3]) {
        (self.in_other_frame(), [angles[2], angles[1], angles[0]])
    }

    /// Parses scipy's text form: three axis letters, all uppercase (intrinsic) or all
    /// lowercase (extrinsic), no two neighbours equal. Surrounding whitespace is ignored.
    ///
    /// # Errors
    /// [`Error::InvalidSequence`] with the reason.
    pub fn parse(text: &str) -> Result<Convention, Error> {
        let bytes = text.trim().as_bytes();
        if bytes.len() != 3 {
            return Err(Error::InvalidSequence {
                reason: "expected exactly three axis letters, e.g. \"ZYX\" or \"zyx\"",
            });
        }
        let mut axes = [Axis::X; 3];
        let mut upper = 0;
        for (slot, &b) in axes.iter_mut().zip(bytes) {
            *slot = match b {
                b'X' | b'x' => Axis::X,
                b'Y' | b'y' => Axis::Y,
                b'Z' | b'z' => Axis::Z,
                _ => {
                    return Err(Error::InvalidSequence {
                        reason: "axis letters must be x, y or z",
                    })
                }
            };
            upper += usize::from(b.is_ascii_uppercase());
        }
        let frame = match upper {
            3 => EulerFrame::Intrinsic,
            0 => EulerFrame::Extrinsic,
            _ => {
                return Err(Error::InvalidSequence {
                    reason:
                        "mixed case: use all uppercase (intrinsic) or all lowercase (extrinsic)",
                })
            }
        };
        match Sequence::from_axes(axes) {
            Some(sequence) => Ok(Convention::new(sequence, frame)),
            None => Err(Error::InvalidSequence {
                reason: "consecutive axes must differ",
            }),
        }
    }

    /// The three-letter text form (`"ZYX"` intrinsic, `"zyx"` extrinsic) as bytes.
    #[inline]
    #[must_use]
    pub const fn letters(self) -> [u8; 3] {
        let a = self.axes();
        [
            a[0].letter(self.frame) as u8,
            a[1].letter(self.frame) as u8,
            a[2].letter(self.frame) as u8,
        ]
    }
}

impl fmt::Display for Convention {
    #[inline]
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.letters();
        write!(f, "{}{}{}", a as char, b as char, c as char)
    }
}

impl FromStr for Convention {
    type Err = Error;
    #[inline]
    fn from_str(s: &str) -> Result<Convention, Error> {
        Convention::parse(s)
    }
}

impl From<Convention> for glam::EulerRot {
    /// glam's names: `XYZ` is intrinsic, `XYZEx` extrinsic, angles in named order (as here).
    #[inline]
    fn from(c: Convention) -> glam::EulerRot {
        use glam::EulerRot as G;
        use Sequence as S;
        match (c.sequence, c.frame) {
            (S::XYZ, EulerFrame::Intrinsic) => G::XYZ,
            (S::XZY, EulerFrame::Intrinsic) => G::XZY,
            (S::YXZ, EulerFrame::Intrinsic) => G::YXZ,
            (S::YZX, EulerFrame::Intrinsic) => G::YZX,
            (S::ZXY, EulerFrame::Intrinsic) => G::ZXY,
            (S::ZYX, EulerFrame::Intrinsic) => G::ZYX,
            (S::XYX, EulerFrame::Intrinsic) => G::XYX,
            (S::XZX, EulerFrame::Intrinsic) => G::XZX,
            (S::YXY, EulerFrame::Intrinsic) => G::YXY,
            (S::YZY, EulerFrame::Intrinsic) => G::YZY,
            (S::ZXZ, EulerFrame::Intrinsic) => G::ZXZ,
            (S::ZYZ, EulerFrame::Intrinsic) => G::ZYZ,
            (S::XYZ, EulerFrame::Extrinsic) => G::XYZEx,
            (S::XZY, EulerFrame::Extrinsic) => G::XZYEx,
            (S::YXZ, EulerFrame::Extrinsic) => G::YXZEx,
            (S::YZX, EulerFrame::Extrinsic) => G::YZXEx,
            (S::ZXY, EulerFrame::Extrinsic) => G::ZXYEx,
            (S::ZYX, EulerFrame::Extrinsic) => G::ZYXEx,
            (S::XYX, EulerFrame::Extrinsic) => G::XYXEx,
            (S::XZX, EulerFrame::Extrinsic) => G::XZXEx,
            (S::YXY, EulerFrame::Extrinsic) => G::YXYEx,
            (S::YZY, EulerFrame::Extrinsic) => G::YZYEx,
            (S::ZXZ, EulerFrame::Extrinsic) => G::ZXZEx,
            (S::ZYZ, EulerFrame::Extrinsic) => G::ZYZEx,
        }
    }
}

impl From<glam::EulerRot> for Convention {
    fn from(e: glam::EulerRot) -> Convention {
        // glam's 24 variants map one to one onto ours; find the one that maps back.
        let mut found = Convention::YAW_PITCH_ROLL;
        for c in Convention::ALL {
            if glam::EulerRot::from(c) == e {
                found = c;
            }
        }
        found
    }
}
