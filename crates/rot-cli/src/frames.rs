//! Named frames on the command line: `--from-frame` / `--to-frame` (a world/body pair for
//! attitudes, one frame for operators) and the table that `rot frames` prints.

use std::fmt::Write as _;

use rot_core::{Attitude, Axes, Direction};

/// One side of `--from-frame` / `--to-frame`: `WORLD/BODY` (an attitude, body axes to world
/// axes) or one frame (a rotation acting within one space).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameSpec {
    /// The world frame, or the only one.
    pub world: Axes,
    /// The body frame of a `WORLD/BODY` pair.
    pub body: Option<Axes>,
}

impl std::fmt::Display for FrameSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.body {
            Some(b) => write!(f, "{}/{b}", self.world),
            None => write!(f, "{}", self.world),
        }
    }
}

/// What a frame may be, for messages.
pub fn frame_names() -> String {
    let names: Vec<String> = Axes::ALL_NAMED.iter().map(|a| a.to_string()).collect();
    format!(
        "a frame is one of {}, or three letters, one per axis, from F B L R U D or N S E W U D \
         (`rot frames` prints them)",
        names.join(", ")
    )
}

fn parse_axes(s: &str) -> Result<Axes, String> {
    s.trim().parse::<Axes>().map_err(|e| {
        let reason = e.to_string();
        let reason = reason.strip_prefix("invalid axes: ").unwrap_or(&reason);
        format!(
            "\"{}\" is not a frame ({reason}); {}",
            s.trim(),
            frame_names()
        )
    })
}

impl std::str::FromStr for FrameSpec {
    type Err = String;

    /// `WORLD/BODY` or one frame, each a name of [`Axes`] (`NED/FRD`, `ENU`, `Unity`, `RDF`).
    fn from_str(s: &str) -> Result<FrameSpec, String> {
        let mut parts = s.split('/');
        let world = parse_axes(parts.next().unwrap_or(""))?;
        let body = parts.next().map(parse_axes).transpose()?;
        if parts.next().is_some() {
            return Err(format!(
                "\"{s}\": expected WORLD/BODY (such as NED/FRD) or one frame (such as ENU)"
            ));
        }
        Ok(FrameSpec { world, body })
    }
}

/// The re-expression from `from` to `to`: an attitude (`C_w R C_bᵀ`) for two `WORLD/BODY`
/// pairs, an operator (`C R Cᵀ`) for two single frames.
///
/// # Errors
/// A pair on one side and one frame on the other, or a world change and a body change of
/// different handedness (the result would be a reflection).
pub fn attitude(from: FrameSpec, to: FrameSpec) -> Result<Attitude, String> {
    let both = format!("--from-frame {from} --to-frame {to}");
    match (from.body, to.body) {
        (Some(b0), Some(b1)) => Attitude::new(from.world, b0, to.world, b1).map_err(|_| {
            let mirrors = |a: Axes, b: Axes| {
                if a.is_left_handed() == b.is_left_handed() {
                    "keeps the handedness"
                } else {
                    "changes the handedness"
                }
            };
            format!(
                "{both}: the world change ({} to {}) {} and the body change ({b0} to {b1}) {}: \
                 the result would be a reflection, not a rotation",
                from.world,
                to.world,
                mirrors(from.world, to.world),
                mirrors(b0, b1)
            )
        }),
        (None, None) => Ok(Attitude::operator(from.world.to(to.world))),
        _ => Err(format!(
            "{both}: give both as WORLD/BODY pairs (an attitude, such as NED/FRD and ENU/FLU) \
             or both as one frame (a rotation within one space, such as ENU and Unity)"
        )),
    }
}

/// True for a frame named by compass letters (`ENU`, `NED`, `NWU`): its directions are
/// written north, east, ... rather than forward, right, ...
fn is_compass(a: Axes) -> bool {
    a.name()
        .is_some_and(|n| n.len() == 3 && n.bytes().all(|c| b"NESWUD".contains(&c)))
}

fn direction_word(d: Direction, compass: bool) -> &'static str {
    match (d, compass) {
        (Direction::Forward, false) => "forward",
        (Direction::Back, false) => "back",
        (Direction::Left, false) => "left",
        (Direction::Right, false) => "right",
        (Direction::Forward, true) => "north",
        (Direction::Back, true) => "south",
        (Direction::Left, true) => "west",
        (Direction::Right, true) => "east",
        (Direction::Up, _) => "up",
        (Direction::Down, _) => "down",
    }
}

/// The text `rot frames` prints: one line per named frame (name, where its `x`, `y`, `z`
/// point, its handedness), then how to write the others.
pub fn table() -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{:<8} {:<8} {:<8} {:<8} handed", "name", "x", "y", "z");
    for a in Axes::ALL_NAMED {
        let c = is_compass(a);
        let [x, y, z] = a.directions().map(|d| direction_word(d, c));
        let handed = if a.is_left_handed() { "left" } else { "right" };
        let _ = writeln!(s, "{:<8} {x:<8} {y:<8} {z:<8} {handed}", a.to_string());
    }
    s.push_str(
        "\nDirections are those of one right-handed reference: forward is north, left is west.\n\
         Any other frame: three letters, one per axis, from F B L R U D or N S E W U D (ESD, LBU).\n\
         --from-frame and --to-frame take WORLD/BODY for an attitude (body axes to world axes,\n\
         such as NED/FRD to ENU/FLU) or one frame for a rotation within one space (ENU to Unity).\n",
    );
    s
}
