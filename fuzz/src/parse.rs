//! Target `parse`: Euler sequence text — `Convention::parse`, `FromStr`, `Display`,
//! `letters`, `Sequence::from_axes`, `Axis::from_index` — and the CLI's representation names
//! (`--from` / `--to`: `rot_cli::repr::Repr`'s `FromStr`).
//!
//! Input: any bytes, read as text (lossy UTF-8, and each valid UTF-8 prefix of up to 8 bytes);
//! the first three bytes also pick axes.

use rot_cli::repr::Repr;
use rot_core::{Axis, Convention, Error, EulerFrame, Sequence};

fn convention(s: &str) {
    let res = Convention::parse(s);
    assert_eq!(res, s.parse::<Convention>());
    let spelled = s.trim();
    match res {
        Ok(c) => {
            // Only the 24 spellings parse, and each prints as it was written.
            assert_eq!(c.to_string(), spelled);
            assert_eq!(&c.letters()[..], spelled.as_bytes());
            let upper = spelled.bytes().all(|b| b.is_ascii_uppercase());
            assert_eq!(c.frame == EulerFrame::Intrinsic, upper);
            assert!(Convention::ALL.contains(&c));
        }
        Err(e @ Error::InvalidSequence { reason }) => {
            assert!(!reason.is_empty());
            assert!(e.to_string().starts_with("invalid Euler sequence: "));
            assert!(
                Convention::ALL.iter().all(|c| c.to_string() != spelled),
                "{s:?} refused: {e}"
            );
        }
        Err(e) => panic!("Convention::parse({s:?}): unexpected {e:?}"),
    }
}

fn repr(s: &str) {
    match s.parse::<Repr>() {
        Ok(r) => {
            // Every accepted name prints as a name that reads back as the same representation.
            let printed = r.to_string();
            assert_eq!(printed.parse::<Repr>(), Ok(r), "{s:?}");
            assert!(r.arity() == 3 || r.arity() == 4 || r.arity() == 9);
        }
        Err(msg) => assert!(!msg.is_empty()),
    }
}

/// The fuzz target.
pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    convention(&text);
    repr(&text);
    repr(&format!("euler:{text}"));
    for n in 0..=data.len().min(8) {
        if let Ok(s) = std::str::from_utf8(&data[..n]) {
            convention(s);
            repr(&format!("euler:{s}"));
        }
    }
    // Axes from bytes: a sequence exists exactly when neighbours differ.
    let pick = |i: usize| data.get(i).map_or(0, |&b| usize::from(b));
    let idx = [pick(0), pick(1), pick(2)];
    for &i in &idx {
        assert_eq!(Axis::from_index(i).is_some(), i < 3);
    }
    let axes = idx.map(|i| Axis::ALL[i % 3]);
    match Sequence::from_axes(axes) {
        Some(seq) => {
            assert!(axes[0] != axes[1] && axes[1] != axes[2]);
            assert_eq!(seq.axes(), axes);
            assert_eq!(seq.is_proper(), axes[0] == axes[2]);
            assert_eq!(seq.is_tait_bryan(), !seq.is_proper());
            assert_eq!(seq.reversed().axes(), [axes[2], axes[1], axes[0]]);
            for frame in [EulerFrame::Intrinsic, EulerFrame::Extrinsic] {
                let c = Convention::new(seq, frame);
                assert_eq!(Convention::parse(&c.to_string()), Ok(c));
            }
        }
        None => assert!(axes[0] == axes[1] || axes[1] == axes[2]),
    }
}
