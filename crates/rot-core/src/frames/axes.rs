//! Named axis conventions (ENU, NED, FLU, camera and engine frames) and the exact change of
//! basis between two of them.
//!
//! These types carry no numbers, so they are shared by both precisions (like
//! [`Convention`](crate::Convention)). Rotations are re-expressed with them in `reexpress.rs`.

use core::fmt;
use core::hash::{Hash, Hasher};
use core::str::FromStr;

use crate::Error;

/// A direction of the common reference in which every [`Axes`] is described.
///
/// The reference is right-handed: `Forward`, `Left`, `Up` are its `+x`, `+y`, `+z`. For a
/// world frame on the Earth, forward is north, left is west, right is east (the associated
/// constants [`NORTH`](Self::NORTH), [`EAST`](Self::EAST), ... name them so): a vehicle at the
/// identity attitude faces north, and a frame with no geography of its own (a game engine's, a
/// camera's) has its forward axis north unless [`Axes::with_north`] says otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Direction {
    /// Forward (north): the reference's `+x`.
    Forward,
    /// Back (south): `−x`.
    Back,
    /// Left (west): `+y`.
    Left,
    /// Right (east): `−y`.
    Right,
    /// Up: `+z`.
    Up,
    /// Down: `−z`.
    Down,
}

impl Direction {
    /// North, the same direction as [`Direction::Forward`].
    pub const NORTH: Direction = Direction::Forward;
    /// South, [`Direction::Back`].
    pub const SOUTH: Direction = Direction::Back;
    /// West, [`Direction::Left`].
    pub const WEST: Direction = Direction::Left;
    /// East, [`Direction::Right`].
    pub const EAST: Direction = Direction::Right;

    /// The reference axis this direction lies on: 0 (forward/back), 1 (left/right), 2 (up/down).
    #[inline]
    #[must_use]
    pub const fn axis_index(self) -> usize {
        match self {
            Direction::Forward | Direction::Back => 0,
            Direction::Left | Direction::Right => 1,
            Direction::Up | Direction::Down => 2,
        }
    }

    /// True for `Back`, `Right` and `Down`, the negative reference axes.
    #[inline]
    #[must_use]
    pub const fn is_negative(self) -> bool {
        matches!(self, Direction::Back | Direction::Right | Direction::Down)
    }

    /// The opposite direction.
    #[inline]
    #[must_use]
    pub const fn opposite(self) -> Direction {
        match self {
            Direction::Forward => Direction::Back,
            Direction::Back => Direction::Forward,
            Direction::Left => Direction::Right,
            Direction::Right => Direction::Left,
            Direction::Up => Direction::Down,
            Direction::Down => Direction::Up,
        }
    }

    /// The direction turned by 90° about Up (counter-clockwise seen from above: forward turns
    /// to left, left to back); up and down stay.
    #[inline]
    const fn turned_left(self) -> Direction {
        match self {
            Direction::Forward => Direction::Left,
            Direction::Left => Direction::Back,
            Direction::Back => Direction::Right,
            Direction::Right => Direction::Forward,
            d => d,
        }
    }

    /// The body letter (`F B L R U D`).
    const fn body_letter(self) -> char {
        match self {
            Direction::Forward => 'F',
            Direction::Back => 'B',
            Direction::Left => 'L',
            Direction::Right => 'R',
            Direction::Up => 'U',
            Direction::Down => 'D',
        }
    }

    /// The direction of a letter: compass (`N E S W`), body (`F B L R`) or vertical (`U D`),
    /// and whether the letter was a compass one (`Some(true)`), a body one (`Some(false)`) or
    /// vertical (`None`).
    const fn from_letter(c: u8) -> Option<(Direction, Option<bool>)> {
        Some(match c.to_ascii_uppercase() {
            b'N' => (Direction::Forward, Some(true)),
            b'S' => (Direction::Back, Some(true)),
            b'W' => (Direction::Left, Some(true)),
            b'E' => (Direction::Right, Some(true)),
            b'F' => (Direction::Forward, Some(false)),
            b'B' => (Direction::Back, Some(false)),
            b'L' => (Direction::Left, Some(false)),
            b'R' => (Direction::Right, Some(false)),
            b'U' => (Direction::Up, None),
            b'D' => (Direction::Down, None),
            _ => return None,
        })
    }
}

/// One of a frame's own axes with a sign: `+x`, `−x`, `+y`, ... (for [`Axes::with_north`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SignedAxis {
    /// `+x`.
    PosX,
    /// `−x`.
    NegX,
    /// `+y`.
    PosY,
    /// `−y`.
    NegY,
    /// `+z`.
    PosZ,
    /// `−z`.
    NegZ,
}

impl SignedAxis {
    /// 0 for x, 1 for y, 2 for z.
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            SignedAxis::PosX | SignedAxis::NegX => 0,
            SignedAxis::PosY | SignedAxis::NegY => 1,
            SignedAxis::PosZ | SignedAxis::NegZ => 2,
        }
    }

    /// True for `NegX`, `NegY`, `NegZ`.
    #[inline]
    #[must_use]
    pub const fn is_negative(self) -> bool {
        matches!(self, SignedAxis::NegX | SignedAxis::NegY | SignedAxis::NegZ)
    }
}

/// A named axis convention: where a frame's `x`, `y`, `z` point, as [`Direction`]s of one
/// common right-handed reference (forward/north, left/west, up).
///
/// Not to be confused with [`EulerFrame`](crate::EulerFrame), which says whether Euler turns are
/// intrinsic or extrinsic. Two `Axes` are equal when their axes point the same way, whatever
/// their names (`Axes::ENU == "RFU".parse()?`).
///
/// | name | x | y | z | handed | used by |
/// |---|---|---|---|---|---|
/// | `ENU` | east | north | up | right | ROS world (REP 103), geodesy |
/// | `NED` | north | east | down | right | aerospace world, PX4, ArduPilot |
/// | `NWU` | north | west | up | right | a world with forward = north |
/// | `FLU` | forward | left | up | right | ROS body (REP 103) |
/// | `FRD` | forward | right | down | right | aerospace body, PX4 |
/// | `RDF` | right | down | forward | right | OpenCV camera (looks along +z) |
/// | `RUB` | right | up | back | right | OpenGL camera (looks along −z) |
/// | `Unity` | right | up | forward | **left** | Unity (RUF) |
/// | `Unreal` | forward | right | up | **left** | Unreal Engine (FRU) |
/// | `glTF` | left | up | forward | right | glTF 2.0, three.js (a model faces +z) |
/// | `Blender` | left | back | up | right | Blender (a model faces −y, the Front view looks along +y) |
///
/// "Forward" of a world frame is north: ROS's connector for Unity maps ENU east, north, up to
/// Unity `+x`, `+z`, `+y` and FLU forward, left, up to Unity `+z`, `−x`, `+y`, which is this
/// table. Where a non-geographic frame's north is elsewhere, say so with [`Axes::with_north`].
///
/// Text: [`Display`](fmt::Display) and [`FromStr`] use the names of the table (the engine
/// names case-insensitive; `three.js` parses as glTF); any other frame is written as three
/// letters, one per axis (`x` first), from the body letters `F B L R U D` or the compass letters
/// `N S E W U D` (`"ENU"`, `"ESD"`, `"FLU"`, `"LBU"`).
///
/// ```
/// use rot_core::{Axes, Direction};
/// assert!(Axes::UNITY.is_left_handed() && !Axes::ENU.is_left_handed());
/// assert_eq!(Axes::NED.x(), Direction::NORTH);
/// let opencv: Axes = "RDF".parse().unwrap();
/// assert_eq!(opencv, Axes::RDF);
/// assert_eq!(Axes::UNREAL.to_string(), "Unreal");
/// assert!("ENX".parse::<Axes>().is_err() && "ENE".parse::<Axes>().is_err());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Axes {
    dirs: [Direction; 3],
    name: Option<&'static str>,
}

/// The checked constructor [`Axes::new`] from `[x, y, z]` (also what `serde` reads: a frame is
/// stored as its three directions, validated on input). The result has the name of the table
/// when only one named frame has these axes (`ENU`, `Unity`, ...).
impl TryFrom<[Direction; 3]> for Axes {
    type Error = Error;
    fn try_from(d: [Direction; 3]) -> Result<Axes, Error> {
        let a = Axes::new(d[0], d[1], d[2])?;
        // A named frame gets its name back where the axes have one name only: NED and FRD
        // (NWU and FLU) share their axes, and stay unnamed (they print as FRD and FLU).
        for n in Axes::ALL_NAMED {
            let shared = matches!(n.name, Some("NED" | "FRD" | "NWU" | "FLU"));
            if n.dirs == a.dirs && !shared {
                return Ok(n);
            }
        }
        Ok(a)
    }
}

/// A frame is stored as its three directions (`["Right", "Up", "Forward"]`).
#[cfg(feature = "serde")]
impl serde::Serialize for Axes {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serde::Serialize::serialize(&self.dirs, s)
    }
}

/// Read as three directions and validated as [`Axes::new`] does.
#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Axes {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Axes, D::Error> {
        let dirs = <[Direction; 3] as serde::Deserialize>::deserialize(d)?;
        Axes::try_from(dirs).map_err(serde::de::Error::custom)
    }
}

/// Where `x`, `y`, `z` point ([`Axes::directions`]).
impl From<Axes> for [Direction; 3] {
    fn from(a: Axes) -> [Direction; 3] {
        a.dirs
    }
}

impl PartialEq for Axes {
    #[inline]
    fn eq(&self, other: &Axes) -> bool {
        self.dirs == other.dirs
    }
}

impl Eq for Axes {}

impl Hash for Axes {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.dirs.hash(state);
    }
}

impl Axes {
    const fn named(x: Direction, y: Direction, z: Direction, name: &'static str) -> Axes {
        Axes {
            dirs: [x, y, z],
            name: Some(name),
        }
    }

    /// East, north, up: the ROS world frame (REP 103).
    pub const ENU: Axes = Axes::named(Direction::EAST, Direction::NORTH, Direction::Up, "ENU");
    /// North, east, down: the aerospace world frame (PX4, ArduPilot).
    pub const NED: Axes = Axes::named(Direction::NORTH, Direction::EAST, Direction::Down, "NED");
    /// North, west, up.
    pub const NWU: Axes = Axes::named(Direction::NORTH, Direction::WEST, Direction::Up, "NWU");
    /// Forward, left, up: the ROS body frame (REP 103).
    pub const FLU: Axes = Axes::named(Direction::Forward, Direction::Left, Direction::Up, "FLU");
    /// Forward, right, down: the aerospace body frame.
    pub const FRD: Axes = Axes::named(Direction::Forward, Direction::Right, Direction::Down, "FRD");
    /// Right, down, forward: the OpenCV (and ROS optical) camera frame, looking along `+z`.
    pub const RDF: Axes = Axes::named(Direction::Right, Direction::Down, Direction::Forward, "RDF");
    /// Right, up, back: the OpenGL camera frame, looking along `−z`.
    pub const RUB: Axes = Axes::named(Direction::Right, Direction::Up, Direction::Back, "RUB");
    /// Unity: left-handed, `x` right, `y` up, `z` forward.
    pub const UNITY: Axes =
        Axes::named(Direction::Right, Direction::Up, Direction::Forward, "Unity");
    /// Unreal Engine: left-handed, `x` forward, `y` right, `z` up.
    pub const UNREAL: Axes = Axes::named(
        Direction::Forward,
        Direction::Right,
        Direction::Up,
        "Unreal",
    );
    /// glTF 2.0 and three.js: right-handed, `y` up, a model's front faces `+z` (so `x` is its
    /// left).
    pub const GLTF: Axes = Axes::named(Direction::Left, Direction::Up, Direction::Forward, "glTF");
    /// Blender: right-handed, `z` up, a model's front faces `−y` (so `x` is its left).
    pub const BLENDER: Axes =
        Axes::named(Direction::Left, Direction::Back, Direction::Up, "Blender");

    /// Every named frame, in the order of the table above.
    pub const ALL_NAMED: [Axes; 11] = [
        Axes::ENU,
        Axes::NED,
        Axes::NWU,
        Axes::FLU,
        Axes::FRD,
        Axes::RDF,
        Axes::RUB,
        Axes::UNITY,
        Axes::UNREAL,
        Axes::GLTF,
        Axes::BLENDER,
    ];

    /// A user-defined frame whose `x`, `y`, `z` point along `x`, `y`, `z` of the reference.
    ///
    /// Either handedness is allowed ([`Axes::is_left_handed`] tells which).
    ///
    /// # Errors
    /// [`Error::InvalidAxes`] unless the three directions lie on three different reference axes
    /// (a permutation with signs).
    ///
    /// ```
    /// use rot_core::{Axes, Direction::*, Error};
    /// assert_eq!(Axes::new(Right, Up, Forward), Ok(Axes::UNITY));
    /// assert!(matches!(Axes::new(Up, Down, Left), Err(Error::InvalidAxes { .. })));
    /// ```
    pub const fn new(x: Direction, y: Direction, z: Direction) -> Result<Axes, Error> {
        let (a, b, c) = (x.axis_index(), y.axis_index(), z.axis_index());
        if a == b || b == c || a == c {
            return Err(Error::InvalidAxes {
                reason: "two axes point along the same line",
            });
        }
        Ok(Axes {
            dirs: [x, y, z],
            name: None,
        })
    }

    /// Where `x` points.
    #[inline]
    #[must_use]
    pub const fn x(self) -> Direction {
        self.dirs[0]
    }

    /// Where `y` points.
    #[inline]
    #[must_use]
    pub const fn y(self) -> Direction {
        self.dirs[1]
    }

    /// Where `z` points.
    #[inline]
    #[must_use]
    pub const fn z(self) -> Direction {
        self.dirs[2]
    }

    /// Where `x`, `y`, `z` point.
    #[inline]
    #[must_use]
    pub const fn directions(self) -> [Direction; 3] {
        self.dirs
    }

    /// The name of a named frame (`"ENU"`, `"Unity"`, ...), `None` for a user-defined one.
    #[inline]
    #[must_use]
    pub const fn name(self) -> Option<&'static str> {
        self.name
    }

    /// True for a left-handed frame (`x × y = −z`): Unity, Unreal.
    #[inline]
    #[must_use]
    pub const fn is_left_handed(self) -> bool {
        self.to_reference().determinant() < 0
    }

    /// The same frame turned about Up so that its own `axis` points north (and its other axes
    /// turn with it); the frame's name is dropped unless nothing turned.
    ///
    /// This is the north-axis choice of a frame with no geography of its own: Unity's ROS
    /// connector lets the user say which Unity axis points north, and
    /// `Axes::UNITY.with_north(SignedAxis::PosX)` is its "Unity x is north". A frame's default
    /// north is its forward direction (`+z` for Unity, `+x` for Unreal, FLU and FRD).
    ///
    /// # Errors
    /// [`Error::InvalidAxes`] if `axis` points up or down.
    ///
    /// ```
    /// use rot_core::{Axes, Direction, SignedAxis};
    /// let unity = Axes::UNITY.with_north(SignedAxis::PosX).unwrap();
    /// assert_eq!(unity.x(), Direction::NORTH);
    /// assert_eq!(unity.z(), Direction::WEST); // z is a quarter turn left of x
    /// assert_eq!(Axes::UNITY.with_north(SignedAxis::PosZ), Ok(Axes::UNITY));
    /// ```
    pub const fn with_north(self, axis: SignedAxis) -> Result<Axes, Error> {
        let d = self.dirs[axis.index()];
        let d = if axis.is_negative() { d.opposite() } else { d };
        if matches!(d, Direction::Up | Direction::Down) {
            return Err(Error::InvalidAxes {
                reason: "the north axis must be horizontal",
            });
        }
        let mut out = self;
        let mut cur = d;
        while !matches!(cur, Direction::Forward) {
            cur = cur.turned_left();
            out.dirs = [
                out.dirs[0].turned_left(),
                out.dirs[1].turned_left(),
                out.dirs[2].turned_left(),
            ];
            out.name = None;
        }
        Ok(out)
    }

    /// The change of basis from this frame to the reference (its columns are where this
    /// frame's axes point): reference coordinates are `self.to_reference().vector(v)`.
    #[inline]
    #[must_use]
    pub const fn to_reference(self) -> BasisChange {
        // Column j of the matrix is reference direction dirs[j]: row dirs[j].axis_index()
        // has its entry in column j.
        let mut perm = [0u8; 3];
        let mut neg = [false; 3];
        let mut j = 0;
        while j < 3 {
            let i = self.dirs[j].axis_index();
            perm[i] = j as u8;
            neg[i] = self.dirs[j].is_negative();
            j += 1;
        }
        BasisChange { perm, neg }
    }

    /// The change of basis `C` from `self` to `target`: a vector with coordinates `v` in `self`
    /// has coordinates `C v` in `target`. Exact (a signed permutation), evaluable in `const`.
    ///
    /// ```
    /// use rot_core::Axes;
    /// const NED_TO_ENU: rot_core::BasisChange = Axes::NED.to(Axes::ENU);
    /// assert_eq!(NED_TO_ENU.vector([1.0, 2.0, 3.0]), [2.0, 1.0, -3.0]); // (n, e, d) → (e, n, u)
    /// assert_eq!(NED_TO_ENU.rows(), [[0, 1, 0], [1, 0, 0], [0, 0, -1]]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to(self, target: Axes) -> BasisChange {
        target
            .to_reference()
            .transpose()
            .then_after(self.to_reference())
    }
}

impl fmt::Display for Axes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.name {
            Some(n) => f.write_str(n),
            None => {
                for d in self.dirs {
                    fmt::Write::write_char(f, d.body_letter())?;
                }
                Ok(())
            }
        }
    }
}

impl FromStr for Axes {
    type Err = Error;

    /// Parses a name of the table (`"ENU"`, `"Unity"`, `"three.js"`, ...; engine names in any
    /// case) or three letters, one per axis, from `F B L R U D` or `N S E W U D`.
    ///
    /// # Errors
    /// [`Error::InvalidAxes`] for anything else: an unknown name or letter, compass and body
    /// letters mixed, or two letters on one line (`"NSU"`).
    fn from_str(s: &str) -> Result<Axes, Error> {
        for a in Axes::ALL_NAMED {
            if let Some(n) = a.name {
                if n.eq_ignore_ascii_case(s) {
                    return Ok(a);
                }
            }
        }
        if s.eq_ignore_ascii_case("three.js") || s.eq_ignore_ascii_case("threejs") {
            return Ok(Axes::GLTF);
        }
        let b = s.as_bytes();
        if b.len() != 3 {
            return Err(Error::InvalidAxes {
                reason: "expected a frame name or three direction letters",
            });
        }
        let mut dirs = [Direction::Up; 3];
        let mut compass: Option<bool> = None;
        for (k, c) in b.iter().enumerate() {
            let Some((d, kind)) = Direction::from_letter(*c) else {
                return Err(Error::InvalidAxes {
                    reason: "a direction letter must be one of N S E W F B L R U D",
                });
            };
            if let Some(kind) = kind {
                if compass.is_some_and(|c| c != kind) {
                    return Err(Error::InvalidAxes {
                        reason: "compass letters (N S E W) and body letters (F B L R) are mixed",
                    });
                }
                compass = Some(kind);
            }
            dirs[k] = d;
        }
        let axes = Axes::new(dirs[0], dirs[1], dirs[2])?;
        // The named frames by their letters keep their names.
        for a in Axes::ALL_NAMED {
            if a.dirs == axes.dirs && a.name.is_some_and(|n| n.eq_ignore_ascii_case(s)) {
                return Ok(a);
            }
        }
        Ok(axes)
    }
}

/// A change of basis between two [`Axes`]: a signed permutation matrix `C` (one `±1` in every
/// row and column), so applying it is exact, with no arithmetic but sign changes.
///
/// `C` maps coordinates: a vector `v` of the source frame is `C v` in the target frame. Its
/// determinant is `−1` when the two frames differ in handedness. Then positions transform by
/// `C` ([`vector`](Self::vector)) and pseudovectors (rotation vectors, angular velocities,
/// quaternion vector parts) by `det(C)·C` ([`pseudovector`](Self::pseudovector)), so that a
/// rotation stays a proper rotation.
///
/// ```
/// use rot_core::Axes;
/// let c = Axes::FLU.to(Axes::UNITY);               // ROS body to Unity: handedness changes
/// assert_eq!(c.determinant(), -1);
/// assert_eq!(c.vector([1.0, 0.0, 0.0]), [0.0, 0.0, 1.0]);     // forward is Unity +z
/// assert_eq!(c.vector([0.0, 1.0, 0.0]), [-1.0, 0.0, 0.0]);    // left is Unity −x
/// assert_eq!(c.pseudovector([0.0, 0.0, 0.5]), [0.0, -0.5, 0.0]); // a left turn about up
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BasisChange {
    /// Row `i` has its non-zero entry in column `perm[i]`.
    perm: [u8; 3],
    /// ... and that entry is `−1` if `neg[i]`.
    neg: [bool; 3],
}

impl BasisChange {
    /// The identity (a frame to itself).
    pub const IDENTITY: BasisChange = BasisChange {
        perm: [0, 1, 2],
        neg: [false; 3],
    };

    /// The matrix, rows of `0` and `±1`.
    #[must_use]
    pub const fn rows(self) -> [[i8; 3]; 3] {
        let mut m = [[0i8; 3]; 3];
        let mut i = 0;
        while i < 3 {
            m[i][(self.perm[i] % 3) as usize] = if self.neg[i] { -1 } else { 1 };
            i += 1;
        }
        m
    }

    /// For row `i`: the column of its entry and whether the entry is `−1`.
    #[inline]
    #[must_use]
    pub const fn entry(self, row: usize) -> (usize, bool) {
        let i = row % 3;
        ((self.perm[i] % 3) as usize, self.neg[i])
    }

    /// `+1` for a proper change (same handedness), `−1` for one that mirrors.
    #[must_use]
    pub const fn determinant(self) -> i8 {
        let [a, b, c] = self.perm;
        // The parity of the permutation: even if it is a cyclic shift of (0, 1, 2).
        let even = (a + 1) % 3 == b % 3 && (b + 1) % 3 == c % 3;
        let flips = self.neg[0] as u8 + self.neg[1] as u8 + self.neg[2] as u8;
        if even == (flips & 1 == 0) {
            1
        } else {
            -1
        }
    }

    /// `Cᵀ = C⁻¹`, the change back.
    #[must_use]
    pub const fn transpose(self) -> BasisChange {
        let mut perm = [0u8; 3];
        let mut neg = [false; 3];
        let mut i = 0;
        while i < 3 {
            let j = (self.perm[i] % 3) as usize;
            perm[j] = i as u8;
            neg[j] = self.neg[i];
            i += 1;
        }
        BasisChange { perm, neg }
    }

    /// The product `self · first`: `first` applied, then `self`.
    #[must_use]
    pub const fn then_after(self, first: BasisChange) -> BasisChange {
        let mut perm = [0u8; 3];
        let mut neg = [false; 3];
        let mut i = 0;
        while i < 3 {
            let k = (self.perm[i] % 3) as usize;
            perm[i] = first.perm[k] % 3;
            neg[i] = self.neg[i] != first.neg[k];
            i += 1;
        }
        BasisChange { perm, neg }
    }

    /// `C v`: a vector (a position, a direction) re-expressed in the target frame. Exact.
    #[inline]
    #[must_use]
    pub fn vector<T: Copy + core::ops::Neg<Output = T>>(self, v: [T; 3]) -> [T; 3] {
        let e = |i: usize| {
            let (j, n) = self.entry(i);
            if n {
                -v[j]
            } else {
                v[j]
            }
        };
        [e(0), e(1), e(2)]
    }

    /// `det(C)·C v`: a pseudovector (a rotation vector, an angular velocity, a quaternion's
    /// vector part) re-expressed in the target frame. Exact.
    #[inline]
    #[must_use]
    pub fn pseudovector<T: Copy + core::ops::Neg<Output = T>>(self, v: [T; 3]) -> [T; 3] {
        let w = self.vector(v);
        if self.determinant() < 0 {
            [-w[0], -w[1], -w[2]]
        } else {
            w
        }
    }

    /// `C M Cᵀ` for a matrix given as rows (a rotation operator re-expressed). Exact.
    #[inline]
    #[must_use]
    pub fn matrix<T: Copy + core::ops::Neg<Output = T>>(self, m: [[T; 3]; 3]) -> [[T; 3]; 3] {
        sandwich(self, m, self)
    }
}

/// `A M Bᵀ` for signed permutations `A`, `B`: entry `(i, j)` is `±M[a(i)][b(j)]`.
#[inline]
fn sandwich<T: Copy + core::ops::Neg<Output = T>>(
    a: BasisChange,
    m: [[T; 3]; 3],
    b: BasisChange,
) -> [[T; 3]; 3] {
    let e = |i: usize, j: usize| {
        let (ai, an) = a.entry(i);
        let (bj, bn) = b.entry(j);
        let x = m[ai][bj];
        if an != bn {
            -x
        } else {
            x
        }
    };
    [
        [e(0, 0), e(0, 1), e(0, 2)],
        [e(1, 0), e(1, 1), e(1, 2)],
        [e(2, 0), e(2, 1), e(2, 2)],
    ]
}

/// The re-expression of an attitude, a rotation that takes body coordinates to world
/// coordinates: `R′ = C_w R C_bᵀ`, with the world change `C_w` and the body change `C_b`
/// chosen separately (PX4's NED world and FRD body to ROS's ENU world and FLU body is two
/// changes, as mavros makes them).
///
/// The two changes must agree in handedness (both proper or both mirroring), else `R′` would be
/// a reflection. Built once (in `const` if wanted) and applied to many rotations by
/// [`Rotation::reexpress`](crate::Rotation::reexpress).
///
/// ```
/// use rot_core::{Attitude, Axes};
/// const PX4_TO_ROS: Attitude = match Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU) {
///     Ok(a) => a,
///     Err(_) => panic!(),
/// };
/// assert_eq!(PX4_TO_ROS.world(), Axes::NED.to(Axes::ENU));
/// assert!(Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::FLU).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Attitude {
    world: BasisChange,
    body: BasisChange,
}

impl Attitude {
    /// The re-expression from an attitude of `from_body` axes in `from_world` axes to one of
    /// `to_body` axes in `to_world` axes.
    ///
    /// # Errors
    /// [`Error::InvalidAxes`] if the world change and the body change differ in handedness
    /// (e.g. a left-handed world with a right-handed body from right-handed ones).
    pub const fn new(
        from_world: Axes,
        from_body: Axes,
        to_world: Axes,
        to_body: Axes,
    ) -> Result<Attitude, Error> {
        Attitude::from_changes(from_world.to(to_world), from_body.to(to_body))
    }

    /// The re-expression with the world change `world` and the body change `body`.
    ///
    /// # Errors
    /// As [`Attitude::new`].
    pub const fn from_changes(world: BasisChange, body: BasisChange) -> Result<Attitude, Error> {
        if world.determinant() != body.determinant() {
            return Err(Error::InvalidAxes {
                reason: "the world and body changes differ in handedness (the result would be a reflection)",
            });
        }
        Ok(Attitude { world, body })
    }

    /// The re-expression between two frame texts, each a world/body pair `"WORLD/BODY"` or one
    /// frame `"F"` (world and body both `F`: then, with one frame on both sides, the operator
    /// form `C R Cᵀ`). Frame names as [`Axes`]'s [`FromStr`]. This is what a command line's
    /// `--from-frame NED/FRD --to-frame ENU/FLU` or a JS `{ world: [...], body: [...] }` needs.
    ///
    /// # Errors
    /// [`Error::InvalidAxes`] for an unknown frame, more than one `/`, or world and body changes
    /// of different handedness.
    ///
    /// ```
    /// use rot_core::{Attitude, Axes};
    /// let a = Attitude::parse("NED/FRD", "ENU/FLU").unwrap();
    /// assert_eq!(a, Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap());
    /// let op = Attitude::parse("glTF", "Unreal").unwrap();
    /// assert_eq!(op, Attitude::operator(Axes::GLTF.to(Axes::UNREAL)));
    /// assert!(Attitude::parse("ENU/FLU", "Unity/FLU").is_err()); // a reflection
    /// ```
    pub fn parse(from: &str, to: &str) -> Result<Attitude, Error> {
        // The '/' found by a byte scan and the halves cut with `get`, so that no slice-index
        // panic path is linked in (the firmware's no-panic build calls this).
        let pair = |s: &str| -> Result<(Axes, Axes), Error> {
            let two = Err(Error::InvalidAxes {
                reason: "expected WORLD/BODY or one frame",
            });
            let Some(i) = s.bytes().position(|b| b == b'/') else {
                let world: Axes = s.trim().parse()?;
                return Ok((world, world));
            };
            let (Some(w), Some(b)) = (s.get(..i), s.get(i + 1..)) else {
                return two;
            };
            if b.bytes().any(|c| c == b'/') {
                return two;
            }
            Ok((w.trim().parse()?, b.trim().parse()?))
        };
        let (w0, b0) = pair(from)?;
        let (w1, b1) = pair(to)?;
        Attitude::new(w0, b0, w1, b1)
    }

    /// The operator re-expression `C R Cᵀ` as an attitude (the same change on both sides).
    #[must_use]
    pub const fn operator(change: BasisChange) -> Attitude {
        Attitude {
            world: change,
            body: change,
        }
    }

    /// The world change `C_w`.
    #[inline]
    #[must_use]
    pub const fn world(self) -> BasisChange {
        self.world
    }

    /// The body change `C_b`.
    #[inline]
    #[must_use]
    pub const fn body(self) -> BasisChange {
        self.body
    }

    /// The fixed rotation `D = C_w C_bᵀ` (proper by construction), so that
    /// `R′ = (C_w R C_wᵀ)·D`.
    #[inline]
    #[must_use]
    pub const fn offset(self) -> BasisChange {
        self.world.then_after(self.body.transpose())
    }

    /// The inverse re-expression (back to the source frames).
    #[must_use]
    pub const fn inverse(self) -> Attitude {
        Attitude {
            world: self.world.transpose(),
            body: self.body.transpose(),
        }
    }

    /// `C_w M C_bᵀ` for an attitude matrix given as rows. Exact.
    #[inline]
    #[must_use]
    pub fn matrix<T: Copy + core::ops::Neg<Output = T>>(self, m: [[T; 3]; 3]) -> [[T; 3]; 3] {
        sandwich(self.world, m, self.body)
    }

    /// An angular velocity in body axes (`ω_b`, a pseudovector) re-expressed in the new body
    /// axes: `det(C_b)·C_b ω_b`. Exact.
    #[inline]
    #[must_use]
    pub fn body_rate<T: Copy + core::ops::Neg<Output = T>>(self, w: [T; 3]) -> [T; 3] {
        self.body.pseudovector(w)
    }

    /// An angular velocity in world axes re-expressed in the new world axes:
    /// `det(C_w)·C_w ω`. Exact.
    #[inline]
    #[must_use]
    pub fn world_rate<T: Copy + core::ops::Neg<Output = T>>(self, w: [T; 3]) -> [T; 3] {
        self.world.pseudovector(w)
    }
}
