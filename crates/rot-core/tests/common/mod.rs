//! Helpers shared by the integration tests (each test file does `mod common;`).
#![allow(dead_code)]

/// splitmix64: a small deterministic generator, so every sweep is reproducible.
#[derive(Clone)]
pub struct Rng(pub u64);

impl Rng {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[−1, 1)`.
    pub fn sym(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// A uniformly distributed unit quaternion `[x, y, z, w]` (Shoemake's subgroup method).
    pub fn quat(&mut self) -> [f64; 4] {
        let (u1, u2, u3) = (self.unit(), self.unit(), self.unit());
        let tau = core::f64::consts::TAU;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        [
            a * (tau * u2).sin(),
            a * (tau * u2).cos(),
            b * (tau * u3).sin(),
            b * (tau * u3).cos(),
        ]
    }
    /// A uniformly distributed unit vector in N dimensions (rejection from the ball).
    pub fn unit_n<const N: usize>(&mut self) -> [f64; N] {
        loop {
            let v: [f64; N] = core::array::from_fn(|_| self.sym());
            let n2: f64 = v.iter().map(|c| c * c).sum();
            if n2 > 1e-4 && n2 <= 1.0 {
                let n = n2.sqrt();
                return v.map(|c| c / n);
            }
        }
    }
    /// A uniformly distributed unit vector.
    pub fn unit3(&mut self) -> [f64; 3] {
        self.unit_n()
    }
    /// A uniformly distributed unit quaternion `[x, y, z, w]` (rejection from the 4-ball).
    pub fn ball_quat(&mut self) -> [f64; 4] {
        self.unit_n()
    }
}

/// The rotations of both precisions, for the suites written once for both.
pub trait TestRotation: Sized {
    /// The rotation of the unit quaternion `[x, y, z, w]`, rounded to this precision.
    fn from_xyzw(q: [f64; 4]) -> Self;
}

macro_rules! test_rotation {
    ($m:ident, $t:ty) => {
        impl TestRotation for rot_core::$m::Rotation {
            fn from_xyzw(q: [f64; 4]) -> Self {
                let q = rot_core::$m::Quat::from_array(q.map(|c| c as $t));
                rot_core::$m::Rotation::from_quat(q).unwrap()
            }
        }
    };
}
test_rotation!(f32, f32);
test_rotation!(f64, f64);

impl Rng {
    /// A uniformly distributed random rotation ([`Rng::quat`]) in either precision.
    pub fn rotation<R: TestRotation>(&mut self) -> R {
        R::from_xyzw(self.quat())
    }
}

/// The rows of a CSV text with a header line (as the reference files in `tests/reference/`),
/// each as a lookup of its field by column name; empty lines are skipped.
pub fn rows(text: &'static str) -> Vec<impl Fn(&str) -> &'static str> {
    let mut lines = text.lines();
    let header: Vec<&'static str> = lines.next().unwrap().split(',').collect();
    lines
        .filter(|l| !l.is_empty())
        .map(move |l| {
            let fields: Vec<&'static str> = l.split(',').collect();
            assert_eq!(fields.len(), header.len());
            let header = header.clone();
            move |name: &str| fields[header.iter().position(|h| *h == name).unwrap()]
        })
        .collect()
}

/// The field `name` of a CSV row (see [`rows`]) as a number.
pub fn f(r: &impl Fn(&str) -> &'static str, name: &str) -> f64 {
    r(name).parse().unwrap()
}

/// `|err| / scale`, or `|err|` itself when the scale is zero (then both sides should be zero).
pub fn rel(err: f64, scale: f64) -> f64 {
    if scale > 0.0 {
        err.abs() / scale
    } else {
        err.abs()
    }
}

/// A worst case: the largest value seen and where it came from.
#[derive(Default)]
pub struct Worst<A> {
    pub value: f64,
    pub at: A,
}

impl<A: core::fmt::Display> Worst<A> {
    /// Keeps `value` if it is the largest so far, with `at()` (called only then, or to name a
    /// NaN, which fails the test).
    pub fn see(&mut self, value: f64, at: impl FnOnce() -> A) {
        if value.is_nan() {
            panic!("NaN error at {}", at());
        }
        if value > self.value {
            self.value = value;
            self.at = at();
        }
    }
}
