//! `rot integrate`, `rot velocity` and `rot unwrap` on real-shaped logs (PX4's
//! `sensor_combined` and `vehicle_imu`, a ROS `sensor_msgs/Imu` export, a yaw/pitch/roll
//! track; `tests/data/generate_time.py` writes them and scipy's results), against rot-core's
//! own functions bit for bit across block boundaries, time stamps read as integers, and
//! hostile input (line and column in every error, exit 2).

mod common;

use common::*;
use rot_core::f64::{
    angular_velocities, integrate_delta_angles, integrate_rates, unwrap_euler, wrap_euler,
    Rotation, Sampling,
};
use rot_core::glam::DVec3;
use rot_core::{Convention, DeltaAngleMethod, RateFrame, RateMethod};

/// The fields of a CSV line (no quotes in these files).
fn fields(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

/// The numbers of fields `cols` of every data line of `out` (after the header).
fn columns(out: &str, cols: std::ops::Range<usize>) -> Vec<Vec<f64>> {
    out.lines()
        .skip(1)
        .map(|l| {
            fields(l)[cols.clone()]
                .iter()
                .map(|x| x.parse().unwrap())
                .collect()
        })
        .collect()
}

/// Asserts that every field of `input`'s lines except `taken` is in `output`'s line, byte
/// for byte, with the output's `width` numbers where the first taken field was.
fn passes_through(input: &str, output: &str, taken: std::ops::Range<usize>, width: usize) {
    let (ins, outs): (Vec<&str>, Vec<&str>) = (input.lines().collect(), output.lines().collect());
    assert_eq!(ins.len(), outs.len());
    for (i, o) in ins.iter().zip(&outs).skip(1) {
        let (fi, fo) = (fields(i), fields(o));
        assert_eq!(fi[..taken.start], fo[..taken.start], "{o}");
        assert_eq!(fi[taken.end..], fo[taken.start + width..], "{o}");
    }
}

/// A small deterministic generator of test numbers in [-1, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

#[test]
fn px4_gyro_rates_integrate_to_scipys_attitudes_time_stamps_kept() {
    let input = data("px4-sensor-combined.csv");
    let want = read_csv("px4-sensor-combined.attitude.csv");
    for (method, at) in [("second-order", 0), ("zero-order-hold", 4)] {
        let out = rot_ok(
            &argv(&format!(
                "integrate --header --time timestamp --time-unit us --columns \
                 gyro_rad[0]..gyro_rad[2] --to quat-xyzw --method {method}"
            )),
            &input,
        );
        assert!(out.starts_with("timestamp,qx,qy,qz,qw,gyro_integral_dt,"));
        passes_through(&input, &out, 1..4, 4);
        let got = columns(&out, 1..5);
        let expected: Vec<Vec<f64>> = want.iter().map(|r| r[at..at + 4].to_vec()).collect();
        let err = worst(&got, &expected, quat_diff);
        println!("integrate {method}: worst |q - scipy| = {err:.2e} over 500 samples");
        assert!(err < 1e-14, "{method}: {err:e}");
        // The first sample is the initial attitude, exactly.
        assert_eq!(got[0], [0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
fn px4_delta_angles_integrate_with_and_without_the_coning_correction() {
    let input = data("px4-vehicle-imu.csv");
    let want = read_csv("px4-vehicle-imu.attitude.csv");
    for (method, at) in [("coning", 0), ("uncorrected", 4), ("", 0)] {
        let m = if method.is_empty() {
            String::new()
        } else {
            format!("--method {method}")
        };
        let out = rot_ok(
            &argv(&format!(
                "integrate --header --input delta-angle --columns \
                 delta_angle[0]..delta_angle[2] --to quat-xyzw {m}"
            )),
            &input,
        );
        passes_through(&input, &out, 4..7, 4);
        let got = columns(&out, 4..8);
        let expected: Vec<Vec<f64>> = want.iter().map(|r| r[at..at + 4].to_vec()).collect();
        let err = worst(&got, &expected, quat_diff);
        println!("delta angles {method:?}: worst |q - scipy| = {err:.2e}");
        assert!(err < 1e-14, "{method}: {err:e}");
    }
    // The two methods differ (by far more than the bound above): the correction is applied.
    let d = worst(
        &want.iter().map(|r| r[..4].to_vec()).collect::<Vec<_>>(),
        &want.iter().map(|r| r[4..].to_vec()).collect::<Vec<_>>(),
        quat_diff,
    );
    assert!(d > 1e-6, "{d:e}");
}

#[test]
fn ros_imu_export_gives_central_difference_rates_in_both_frames() {
    let input = data("ros-imu.csv");
    let want = read_csv("ros-imu.velocity.csv");
    for (frame, at) in [("body", 0), ("world", 3)] {
        let out = rot_ok(
            &argv(&format!(
                "velocity --header --time %time --time-unit ns --columns \
                 field.orientation.x..field.orientation.w --from quat-xyzw --frame {frame}"
            )),
            &input,
        );
        assert!(out.starts_with(
            "%time,field.header.seq,field.header.stamp,field.header.frame_id,wx,wy,wz,"
        ));
        passes_through(&input, &out, 4..8, 3);
        let got = columns(&out, 4..7);
        let expected: Vec<Vec<f64>> = want.iter().map(|r| r[at..at + 3].to_vec()).collect();
        let err = worst(&got, &expected, max_diff);
        println!("velocity {frame}: worst |w - scipy| = {err:.2e} rad/s over 300 samples");
        assert!(err < 1e-13, "{frame}: {err:e}");
    }
    // The header stamp is another time column of the same export: the same intervals here.
    let a = rot_ok(
        &argv(
            "velocity --header --time field.header.stamp --time-unit ns --columns 5-8 \
             --from quat-xyzw --frame body",
        ),
        &input,
    );
    let b = rot_ok(
        &argv(
            "velocity --header --time 1 --time-unit ns --columns 5-8 --from quat-xyzw --frame body",
        ),
        &input,
    );
    assert_eq!(columns(&a, 4..7), columns(&b, 4..7));
}

#[test]
fn euler_track_unwraps_to_the_continuous_angles_and_wraps_back() {
    let input = data("euler-track.csv");
    let truth = read_csv("euler-track.unwrapped.csv");
    let out = rot_ok(
        &argv("unwrap --header --columns yaw..roll --from ypr --degrees"),
        &input,
    );
    assert!(out.starts_with("timestamp,yaw,pitch,roll\n"));
    passes_through(&input, &out, 1..4, 3);
    let got = columns(&out, 1..4);
    let err = worst(&got, &truth, max_diff);
    println!("unwrap: worst |angle - the motion's| = {err:.2e} degrees");
    assert!(err < 1e-11, "{err:e}");
    // The pitch went over 90 degrees and the yaw past 180: the output says so.
    assert!(got.iter().any(|r| r[1] > 120.0) && got.iter().any(|r| r[0] > 300.0));
    // A row left as it was is written back as it was read (the first one here).
    assert_eq!(
        fields(out.lines().nth(1).unwrap()),
        fields(input.lines().nth(1).unwrap())
    );
    // Wrapping the continuous angles gives the canonical input back.
    let wrapped = rot_ok(
        &argv("unwrap --header --columns yaw..roll --from ypr --degrees --wrap"),
        &out,
    );
    let back = columns(&wrapped, 1..4);
    let canonical = columns(&input, 1..4);
    let err = worst(&back, &canonical, |a, b| euler_diff(a, b, 360.0));
    assert!(err < 1e-11, "{err:e}");
}

#[test]
fn one_nanosecond_apart_at_1_7e18_ns_is_a_time_step_of_1e_minus_9_s() {
    // 1.7e18 and 1.7e18 + 1 are the same f64: read as floats, the step would be 0 (or 256 ns).
    assert_eq!(1.7e18f64, 1.7e18f64 + 1.0);
    // A turn of 1e-9 rad about z in 1 ns is 1 rad/s.
    let half = (0.5e-9f64).sin();
    let input = format!(
        "t,qx,qy,qz,qw\n1700000000000000000,0,0,0,1\n1700000000000000001,0,0,{half:?},{:?}\n",
        (0.5e-9f64).cos()
    );
    let out = rot_ok(
        &argv("velocity --header --time t --time-unit ns --from quat-xyzw --frame body"),
        &input,
    );
    let rows = columns(&out, 1..4);
    assert_eq!(rows.len(), 2);
    for r in &rows {
        assert!(
            (r[2] - 1.0).abs() < 1e-15 && r[0] == 0.0 && r[1] == 0.0,
            "{r:?}"
        );
    }
    // 1 rad/s for 1 ns is a turn of 1e-9 rad: the step is exactly 1e-9 s.
    let out = rot_ok(
        &argv("integrate --header --time t --time-unit ns --method zero-order-hold --to rotvec"),
        "t,x,y,z\n1700000000000000000,0,0,1\n1700000000000000001,0,0,1\n",
    );
    assert_eq!(
        out,
        "t,rx,ry,rz\n1700000000000000000,0.0,0.0,0.0\n1700000000000000001,0.0,0.0,1e-9\n"
    );
    // Microseconds and decimal seconds alike.
    for (unit, t0, t1) in [
        ("us", "1700000000000000", "1700000000000001"),
        ("ms", "1700000000000.000", "1700000000000.001"),
        ("s", "1700000000.000000000", "1700000000.000001"),
    ] {
        let out = rot_ok(
            &argv(&format!(
                "integrate --time 1 --time-unit {unit} --method zero-order-hold --to rotvec"
            )),
            &format!("{t0},0,0,1\n{t1},0,0,1\n"),
        );
        let rz: f64 = fields(out.lines().nth(1).unwrap())[3].parse().unwrap();
        assert!((rz - 1e-6).abs() <= 1e-21, "{unit}: {rz:e}");
    }
}

/// `rot ARGS` on `input`, with one and with two threads (the same output), as rows.
fn both_threads(args: &str, input: &str) -> Vec<Vec<f64>> {
    let one = rot_ok(&argv(&format!("{args} --threads 1")), input);
    let two = rot_ok(&argv(&format!("{args} --threads 2")), input);
    assert_eq!(one, two, "{args}");
    parse_rows(&one)
}

/// A smooth random walk of `n` attitudes (steps well below a half turn), with the sign of
/// the quaternion flipped on some rows.
fn walk(n: usize, rng: &mut Lcg) -> Vec<Rotation> {
    let mut r = Rotation::IDENTITY;
    let mut w = DVec3::new(0.3, -0.2, 0.5);
    (0..n)
        .map(|_| {
            w += DVec3::new(rng.next(), rng.next(), rng.next()) * 0.05;
            r *= Rotation::from_rotvec(w * 0.25).unwrap();
            r
        })
        .collect()
}

#[test]
fn streams_longer_than_a_block_match_rot_core_bit_for_bit() {
    // 5000 rows: three blocks of 2048 rows, so velocity holds rows back across two of them.
    let n = 5000;
    let mut rng = Lcg(7);
    let rots = walk(n, &mut rng);
    let times: Vec<f64> = (0..n).map(|k| k as f64 * 0.25).collect();
    // The quaternions as written, the sign of every fifth flipped; rot-core is given the
    // same numbers.
    let flipped: Vec<[f64; 4]> = rots
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let q = r.to_xyzw();
            if k % 5 == 2 {
                q.map(|x| -x)
            } else {
                q
            }
        })
        .collect();
    let quats: String = flipped
        .iter()
        .map(|q| format!("{:?},{:?},{:?},{:?}\n", q[0], q[1], q[2], q[3]))
        .collect();
    let read: Vec<Rotation> = flipped
        .iter()
        .map(|q| Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap())
        .collect();
    for (frame, rf) in [("body", RateFrame::Body), ("world", RateFrame::World)] {
        let mut want = vec![DVec3::ZERO; n];
        angular_velocities(&times, &read, rf, &mut want).unwrap();
        let got = both_threads(
            &format!("velocity --from quat-xyzw --frame {frame} --rate 4"),
            &quats,
        );
        assert_eq!(got.len(), n);
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[..], w.to_array(), "{frame} row {k}");
        }
        // The same with the times in a column (seconds, exact quarters).
        let timed: String = quats
            .lines()
            .zip(&times)
            .map(|(l, t)| format!("{t:?},{l}\n"))
            .collect();
        let got = both_threads(
            &format!("velocity --from quat-xyzw --frame {frame} --time 1 --time-unit s"),
            &timed,
        );
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[1..], w.to_array(), "{frame} row {k} (time column)");
        }
    }
    // Gyro rates: the CLI's streaming state gives integrate_rates' attitudes.
    let rates: Vec<DVec3> = (0..n)
        .map(|_| DVec3::new(rng.next(), rng.next(), rng.next()) * 3.0)
        .collect();
    let text: String = rates
        .iter()
        .map(|w| format!("{:?},{:?},{:?}\n", w.x, w.y, w.z))
        .collect();
    let initial = Rotation::from_rotation_y(0.4);
    for (method, m) in [
        ("second-order", RateMethod::SecondOrder),
        ("zero-order-hold", RateMethod::ZeroOrderHold),
    ] {
        let mut want = vec![Rotation::IDENTITY; n];
        integrate_rates(initial, &rates, Sampling::Period(0.25), m, &mut want).unwrap();
        let q = initial.to_xyzw();
        let args = format!(
            "integrate --rate 4 --method {method} --to quat-xyzw --initial quat-xyzw:{:?},{:?},{:?},{:?}",
            q[0], q[1], q[2], q[3]
        );
        let got = both_threads(&args, &text);
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[..], w.canonical().to_xyzw(), "{method} row {k}");
        }
    }
    // Delta angles.
    let deltas: Vec<DVec3> = rates.iter().map(|w| *w * 0.01).collect();
    let text: String = deltas
        .iter()
        .map(|w| format!("{:?},{:?},{:?}\n", w.x, w.y, w.z))
        .collect();
    for (method, m) in [
        ("coning", DeltaAngleMethod::Coning),
        ("uncorrected", DeltaAngleMethod::Uncorrected),
    ] {
        let mut want = vec![Rotation::IDENTITY; n];
        integrate_delta_angles(Rotation::IDENTITY, &deltas, m, &mut want).unwrap();
        let got = both_threads(
            &format!("integrate --input delta-angle --method {method} --to quat-xyzw"),
            &text,
        );
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[..], w.canonical().to_xyzw(), "{method} row {k}");
        }
    }
    // Euler angles: canonical ZXZ angles of the walk, unwrapped as one slice.
    let c: Convention = "ZXZ".parse().unwrap();
    let canonical: Vec<[f64; 3]> = rots.iter().map(|r| r.to_euler(c).angles).collect();
    let text: String = canonical
        .iter()
        .map(|a| format!("{:?},{:?},{:?}\n", a[0], a[1], a[2]))
        .collect();
    let mut want = canonical.clone();
    unwrap_euler(c, &mut want).unwrap();
    let got = both_threads("unwrap --from euler:ZXZ", &text);
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g[..], w[..], "unwrap row {k}");
    }
    let unwrapped: String = want
        .iter()
        .map(|a| format!("{:?},{:?},{:?}\n", a[0], a[1], a[2]))
        .collect();
    let mut rewrapped = want.clone();
    wrap_euler(c, &mut rewrapped).unwrap();
    let got = both_threads("unwrap --from euler:ZXZ --wrap", &unwrapped);
    for (k, (g, w)) in got.iter().zip(&rewrapped).enumerate() {
        assert_eq!(g[..], w[..], "wrap row {k}");
    }
}

#[test]
fn degrees_formats_and_f32_work_as_for_the_other_commands() {
    // 90 deg/s about z for 1 s at 10 Hz: yaw 90 degrees.
    let input = "0,0,90\n".repeat(11);
    let out = rot_ok(
        &argv("integrate --rate 10 --degrees --to ypr --precision 6"),
        &input,
    );
    assert_eq!(out.lines().last().unwrap(), "90,0,0");
    let out = rot_ok(
        &argv("integrate --rate 10 --degrees --to ypr --precision 6 --f32"),
        &input,
    );
    assert_eq!(out.lines().last().unwrap(), "90,0,0");
    // --initial in degrees is the first line's attitude; 90 deg/s about the body's z after it.
    let out = rot_ok(
        &argv("integrate --rate 10 --degrees --initial ypr:30,0,0 --to ypr --precision 6"),
        &input,
    );
    assert_eq!(out.lines().next().unwrap(), "30,0,0");
    assert_eq!(out.lines().last().unwrap(), "120,0,0");
    // CRLF line ends, a byte-order mark and quoted stamps, as spreadsheets write them.
    let out = rot_ok(
        &argv("integrate --header --time t --time-unit ms --method zero-order-hold --to rotvec"),
        "\u{feff}t,x,y,z\r\n\"1000\",0,0,2\r\n\"1250\",0,0,2\r\n",
    );
    assert_eq!(
        out,
        "t,rx,ry,rz\n\"1000\",0.0,0.0,0.0\n\"1250\",0.0,0.0,0.5\n"
    );
    // Degrees per second out of velocity; JSON lines keep the 19-digit stamps as numbers.
    let out = rot_ok(
        &argv("velocity --header --time t --time-unit ns --from ypr --degrees --frame world --format jsonl --precision 6"),
        "t,yaw,pitch,roll\n1700000000000000000,10,0,0\n1700000000500000000,20,0,0\n",
    );
    assert_eq!(
        out,
        "{\"t\":1700000000000000000,\"wx\":0,\"wy\":0,\"wz\":20}\n\
         {\"t\":1700000000500000000,\"wx\":0,\"wy\":0,\"wz\":20}\n"
    );
    // Tab-separated, the time column last: the sample's columns are the others.
    let out = rot_ok(
        &argv(
            "integrate --time 4 --time-unit ms --method zero-order-hold --to rotvec --format tsv",
        ),
        "0,0,1,1000\n0,0,1,1500\n",
    );
    assert_eq!(out, "0.0\t0.0\t0.0\t1000\n0.0\t0.0\t0.5\t1500\n");
}

#[test]
fn hostile_input_is_located_and_exits_2() {
    let integrate = "integrate --header --time t --time-unit us --to quat-xyzw";
    let cases: &[(&str, &str, &str)] = &[
        (integrate, "t,x,y,z\n1,0,0,1\n2,nan,0,1\n", "error: line 3, column 3: \"nan\" is not a finite number\n"),
        (integrate, "t,x,y,z\n1,0,0,1\n2,0,1\n", "error: line 3, column 6: expected 4 fields (as the header has), found 3\n"),
        (integrate, "t,x,y,z\n1,0,0,1\n1,0,0,1\n", "error: line 3, column 1: time 1 is not after the previous sample's, 1: times must increase\n"),
        (integrate, "t,x,y,z\n5,0,0,1\n3,0,0,1\n", "error: line 3, column 1: time 3 is not after the previous sample's, 5: times must increase\n"),
        (integrate, "t,x,y,z\n1,0,0,1\n 2x ,0,0,1\n", "error: line 3, column 2: \"2x\" is not a time (an integer, or a decimal number such as 12.5)\n"),
        (integrate, "t,x,y,z\n1,0,0,1\n,0,0,1\n", "error: line 3, column 1: empty field (a time is missing)\n"),
        (integrate, "t,x,y,z\n99999999999999999999,0,0,1\n", "error: line 2, column 1: \"99999999999999999999\" is too large for a time (at most 9223372036854775807 of its unit)\n"),
        ("integrate --rate 100 --to rotvec", "0,0,1\n0,0\n", "error: line 2, column 4: expected 3 numbers (a rate x, y, z), found 2\n"),
        ("integrate --rate 100 --to rotvec", "0,0,1\n0,inf,0\n", "error: line 2, column 3: \"inf\" is not a finite number\n"),
        ("integrate --time 1 --time-unit s --method zero-order-hold --to rotvec", "0,0,0,1e300\n1e10,0,0,1\n", "error: line 2, column 6: the step overflows: the rate times the time step is not finite\n"),
        ("velocity --time 1 --time-unit ns --from quat-xyzw --frame body", "1,0,0,0,1\n2,0,0,0,1\n3,0,0,0,0\n", "error: line 3, column 3: quaternion is zero, it has no rotation\n"),
        ("velocity --time 1 --time-unit ns --from quat-xyzw --frame body", "1,0,0,0,1\n", "error: line 1, column 3: a single attitude: an angular velocity needs at least two\n"),
        ("velocity --time 1 --time-unit ns --from quat-xyzw --frame body", "1,0,0,0,1\n3,0,0,0,1\n2,0,0,0,1\n", "error: line 3, column 1: time 2 is not after the previous sample's, 3: times must increase\n"),
    ];
    for (args, input, want) in cases {
        let (stdout, stderr) = fails(&argv(args), input);
        assert_eq!(&stderr, want, "rot {args} on {input:?}");
        // Every line before the bad one is written.
        let good_lines = input.lines().count() - 1 - usize::from(args.contains("--header"));
        let written = stdout.lines().count() - usize::from(args.contains("--header"));
        if !want.contains("single attitude") {
            assert_eq!(written, good_lines, "rot {args} on {input:?}: {stdout}");
        }
    }
    // One attitude before a bad line: nothing to differentiate, the bad line is the error.
    let (stdout, stderr) = fails(
        &argv("velocity --time 1 --time-unit ns --from quat-xyzw --frame body"),
        "3,0,0,0,1\n2,0,0,0,1\n",
    );
    assert_eq!(stdout, "");
    assert_eq!(
        stderr,
        "error: line 2, column 1: time 2 is not after the previous sample's, 3: times must increase\n"
    );
    // Velocity: the row before a bad line is written with its one-sided rate, as if the
    // stream ended there.
    let input = "0,0,0,0,1\n1,0,0,0.0998334166468282,0.9950041652780258\n3,0,0,0.29552020666133955,0.955336489125606\n4,x,0,0,1\n";
    let (stdout, stderr) = fails(
        &argv("velocity --time 1 --time-unit s --from quat-xyzw --frame body"),
        input,
    );
    assert_eq!(stderr, "error: line 4, column 3: \"x\" is not a number\n");
    let cut = rot_ok(
        &argv("velocity --time 1 --time-unit s --from quat-xyzw --frame body"),
        &input[..input.rfind("4,x").unwrap()],
    );
    assert_eq!(stdout, cut);
}

#[test]
fn skip_invalid_leaves_bad_rows_out_of_the_sequence() {
    let good = "0,0,0,0,1\n1,0,0,0.0998334166468282,0.9950041652780258\n3,0,0,0.29552020666133955,0.955336489125606\n4,0,0,0.479425538604203,0.8775825618903728\n";
    // A zero quaternion after the second line, a time that goes back after the third.
    let mut lines: Vec<&str> = good.lines().collect();
    lines.insert(2, "2,0,0,0,0");
    lines.insert(4, "2,0,0,0,1");
    let with_bad = lines.join("\n") + "\n";
    let args = "velocity --time 1 --time-unit s --from quat-xyzw --frame world --skip-invalid";
    let r = rot(&argv(args), with_bad.as_bytes());
    assert_eq!(r.status, 0, "{}", r.stderr);
    let clean = rot_ok(
        &argv("velocity --time 1 --time-unit s --from quat-xyzw --frame world"),
        good,
    );
    // The rows kept are the good ones, with the rates of the sequence without the bad rows.
    assert_eq!(r.stdout, clean);
    assert!(
        r.stderr.contains(
            "warning: line 3, column 3: quaternion is zero, it has no rotation (line skipped)"
        ),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("warning: line 5, column 1: time 2 is not after the previous sample's, 3: times must increase (line skipped)"), "{}", r.stderr);
    assert!(r.stderr.contains("warning: skipped"), "{}", r.stderr);
}

#[test]
fn arguments_that_do_not_fit_are_refused_before_reading() {
    let cases: &[(&str, &str)] = &[
        ("integrate --to quat-xyzw", "give the samples' times: --rate HZ (a fixed rate), or --time COLUMN --time-unit s|ms|us|ns"),
        ("integrate --to quat-xyzw --rate 0", "--rate 0: the rate must be a finite number of Hz above 0"),
        ("integrate --to quat-xyzw --rate inf", "--rate inf: the rate must be a finite number of Hz above 0"),
        ("integrate --to quat-xyzw --rate 100 --skip-invalid", "--skip-invalid with --rate would lose the time of each skipped line"),
        ("integrate --to quat-xyzw --rate 100 --method coning", "--method: rate samples take zero-order-hold or second-order"),
        ("integrate --to quat-xyzw --input delta-angle --method second-order", "--method: delta angles take uncorrected or coning"),
        ("integrate --to quat-xyzw --input delta-angle --rate 100", "--input delta-angle: each increment is the rotation over its own interval"),
        ("integrate --to quat-xyzw --rate 100 --frame world", "--frame world: world rates are integrated by the exact step only"),
        ("integrate --to quat-xyzw --rate 100 --initial quat-xyzw:0,0,0", "--initial \"quat-xyzw:0,0,0\": expected 4 finite numbers"),
        ("integrate --to quat-xyzw --rate 100 --initial pose-xyzw:0,0,0,0,0,0,1", "pose-xyzw is a pose; the attitude is a rotation"),
        ("integrate --to pose-xyzw --rate 100", "pose-xyzw is a pose; this command reads rotations"),
        ("integrate --to quat-xyzw --time t --time-unit us", "--time 't': column names need --header"),
        ("integrate --to quat-xyzw --time 1", "--time-unit"),
        ("velocity --from quat-xyzw --rate 100", "--frame"),
        ("velocity --from quat-xyzw --frame sideways --rate 100", "sideways"),
        ("unwrap --from quat-xyzw", "quat-xyzw is not Euler angles; unwrap reads euler:SEQ (24 conventions) or ypr"),
        ("integrate --to quat-xyzw --time 1 --time-unit s --columns 1-3", "column 1 is both read as a number and the time (--time)"),
    ];
    for (args, want) in cases {
        let (stdout, stderr) = fails(&argv(args), "1,0,0,1\n2,0,0,1\n");
        assert_eq!(stdout, "", "rot {args}");
        assert!(stderr.contains(want), "rot {args}: {stderr}");
    }
    // Without --columns beside --time, the other columns are the sample's: four here.
    let (_, stderr) = fails(
        &argv("integrate --to quat-xyzw --time 1 --time-unit s"),
        "1,0,0,1,5\n",
    );
    assert!(stderr.contains("--columns (not given: the columns not read otherwise) selects 4 columns; a rate (x, y, z) needs 3"), "{stderr}");
}

#[test]
fn help_says_what_the_commands_do() {
    for (cmd, words) in [
        (
            "integrate",
            &[
                "zero-order-hold",
                "second-order",
                "coning",
                "--time-unit",
                "--initial",
                "one sample of latency",
                "body rates",
            ][..],
        ),
        (
            "velocity",
            &[
                "--frame",
                "w_world = R w_body",
                "(h+ w- + h- w+) / (h- + h+)",
                "--time-unit",
            ][..],
        ),
        (
            "unwrap",
            &["--wrap", "(a + pi, pi - b, c + pi)", "gimbal lock"][..],
        ),
    ] {
        let out = rot_ok(&[cmd, "--help"], "");
        for w in words {
            assert!(out.contains(w), "rot {cmd} --help lacks {w:?}:\n{out}");
        }
    }
}
