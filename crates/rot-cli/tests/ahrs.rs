//! `rot ahrs` on real-shaped logs (PX4's `sensor_combined` with and without the
//! magnetometer, a raw ROS `sensor_msgs/Imu` export; `tests/data/generate_estimation.py`
//! writes them and ahrs' results on them): against rot-core's Madgwick and Mahony filters
//! called directly (bit for bit), against ahrs, against the motion's true attitude, time
//! stamps kept, and hostile input (line and column in every error, exit 2).

mod common;

use common::*;
use rot_core::f64::{Madgwick, Mahony, Rotation};
use rot_core::glam::DVec3;
use rot_core::{Axes, FilterStep};

/// The reference rows of `name` as `[x, y, z, w]` from ahrs' `w, x, y, z`.
fn ahrs_quats(name: &str) -> Vec<[f64; 4]> {
    read_csv(name)
        .iter()
        .map(|r| [r[1], r[2], r[3], r[0]])
        .collect()
}

const PX4_GYRO: [&str; 3] = ["gyro_rad[0]", "gyro_rad[1]", "gyro_rad[2]"];
const PX4_ACC: [&str; 3] = [
    "accelerometer_m_s2[0]",
    "accelerometer_m_s2[1]",
    "accelerometer_m_s2[2]",
];
const PX4_MAG: [&str; 3] = [
    "magnetometer_ga[0]",
    "magnetometer_ga[1]",
    "magnetometer_ga[2]",
];
const ROS_GYRO: [&str; 3] = [
    "field.angular_velocity.x",
    "field.angular_velocity.y",
    "field.angular_velocity.z",
];
const ROS_ACC: [&str; 3] = [
    "field.linear_acceleration.x",
    "field.linear_acceleration.y",
    "field.linear_acceleration.z",
];

/// `--initial quat-xyzw:...` for `q`.
fn initial_arg(q: [f64; 4]) -> String {
    format!(
        "--initial quat-xyzw:{:?},{:?},{:?},{:?}",
        q[0], q[1], q[2], q[3]
    )
}

/// The seconds between two stamps of `per_second` ticks, as rot computes them (the integer
/// difference, in 10⁻⁹ of the unit, over the ticks of a second).
fn seconds(t0: i128, t1: i128, ticks_per_second: f64) -> f64 {
    ((t1 - t0) * 1_000_000_000) as f64 / ticks_per_second
}

/// rot-core's Madgwick along the rows of a PX4 table (IMU or MARG), from `q0` at the first row,
/// as `rot ahrs` runs it.
fn madgwick_along(
    t: &Table,
    gain: f64,
    q0: Rotation,
    step: FilterStep,
    mag: bool,
) -> Vec<[f64; 4]> {
    let mut f = Madgwick::new(gain)
        .unwrap()
        .with_attitude(q0)
        .with_step(step);
    let mut out = vec![canonical(q0)];
    for k in 1..t.rows.len() {
        let dt = seconds(t.int(k - 1, "timestamp"), t.int(k, "timestamp"), 1e15);
        let (g, a) = (t.vec3(k, PX4_GYRO), t.vec3(k, PX4_ACC));
        let q = if mag {
            f.update_marg(g, a, t.vec3(k, PX4_MAG), dt)
        } else {
            f.update(g, a, dt)
        };
        out.push(canonical(q.unwrap()));
    }
    out
}

#[test]
fn px4_flight_madgwick_is_rot_cores_filter_bit_for_bit_and_ahrs_to_1e_minus_12() {
    let input = data("px4-flight.csv");
    let reference = ahrs_quats("px4-flight.ahrs.csv");
    let q0 = reference[0];
    let out = rot_ok(
        &argv(&format!(
            "ahrs --filter madgwick --header --time timestamp --time-unit us \
             --gyro gyro_rad[0]..gyro_rad[2] \
             --accel accelerometer_m_s2[0]..accelerometer_m_s2[2] --to quat-wxyz {}",
            initial_arg(q0)
        )),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    assert!(
        out.starts_with("timestamp,qw,qx,qy,qz,gyro_integral_dt,"),
        "{out:.80}"
    );
    keeps_the_other_columns(&tin, &tout, &[1, 2, 3, 6, 7, 8], 4);
    let r0 = Rotation::from_xyzw(q0[0], q0[1], q0[2], q0[3]).unwrap();
    let want = madgwick_along(&tin, 0.033, r0, FilterStep::FirstOrder, false);
    for (k, w) in want.iter().enumerate() {
        assert_eq!(wxyz_at(&tout, k, 1), *w, "row {k}");
    }
    let err = (0..want.len())
        .map(|k| angle_between(wxyz_at(&tout, k, 1), reference[k]))
        .fold(0.0, f64::max);
    println!("ahrs madgwick (px4 IMU): worst angle to ahrs {err:.2e} rad over 400 samples");
    assert!(err < 1e-12, "{err:e}");
    // The filter follows the motion: within half a degree of the truth along the flight.
    let truth = read_csv("px4-flight.truth.csv");
    let off = (0..want.len())
        .map(|k| {
            angle_between(
                wxyz_at(&tout, k, 1),
                [truth[k][0], truth[k][1], truth[k][2], truth[k][3]],
            )
        })
        .fold(0.0, f64::max);
    println!(
        "ahrs madgwick (px4 IMU): worst angle to the truth {:.3} deg",
        off.to_degrees()
    );
    assert!(off.to_degrees() < 0.5, "{off}");
}

#[test]
fn px4_flight_with_magnetometer_starts_from_triad_and_runs_the_marg_update() {
    let input = data("px4-flight-mag.csv");
    let reference = ahrs_quats("px4-flight-mag.ahrs.csv");
    let out = rot_ok(
        &argv(
            "ahrs --filter madgwick --header --time timestamp --time-unit us \
             --gyro gyro_rad[0]..gyro_rad[2] \
             --accel accelerometer_m_s2[0]..accelerometer_m_s2[2] \
             --mag magnetometer_ga[0]..magnetometer_ga[2] --initial triad --to quat-xyzw",
        ),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    assert!(
        out.starts_with("timestamp,qx,qy,qz,qw,gyro_integral_dt,"),
        "{out:.80}"
    );
    let read = [1, 2, 3, 6, 7, 8, 11, 12, 13];
    assert_eq!(tin.col("magnetometer_ga[0]"), 11);
    keeps_the_other_columns(&tin, &tout, &read, 4);
    // TRIAD in the filter's world axes (Madgwick's: north, west, up), no declination.
    let r0 = Rotation::from_gravity_and_field(
        tin.vec3(0, PX4_ACC),
        tin.vec3(0, PX4_MAG),
        Axes::NWU,
        0.0,
    )
    .unwrap();
    let want = madgwick_along(&tin, 0.041, r0, FilterStep::FirstOrder, true);
    let got: Vec<[f64; 4]> = (0..want.len())
        .map(|k| std::array::from_fn(|c| tout.rows[k][1 + c].parse().unwrap()))
        .collect();
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g, w, "row {k}");
    }
    let err = (0..want.len())
        .map(|k| angle_between(got[k], reference[k]))
        .fold(0.0, f64::max);
    println!("ahrs madgwick (px4 MARG, TRIAD start): worst angle to ahrs {err:.2e} rad");
    assert!(err < 1e-12, "{err:e}");
    let truth = read_csv("px4-flight-mag.truth.csv");
    let off = (0..want.len())
        .map(|k| angle_between(got[k], [truth[k][0], truth[k][1], truth[k][2], truth[k][3]]))
        .fold(0.0, f64::max);
    println!(
        "ahrs madgwick (px4 MARG): worst angle to the truth {:.3} deg",
        off.to_degrees()
    );
    assert!(off.to_degrees() < 1.0, "{off}");
}

#[test]
fn ros_raw_imu_mahony_writes_the_attitude_and_the_bias_estimate() {
    let input = data("ros-imu-raw.csv");
    let reference = read_csv("ros-imu-raw.ahrs.csv");
    let q0 = [
        reference[0][1],
        reference[0][2],
        reference[0][3],
        reference[0][0],
    ];
    let out = rot_ok(
        &argv(&format!(
            "ahrs --filter mahony --header --time %time --time-unit ns \
             --gyro field.angular_velocity.x..field.angular_velocity.z \
             --accel field.linear_acceleration.x..field.linear_acceleration.z \
             --to quat-xyzw --bias {}",
            initial_arg(q0)
        )),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    let gx = tin.col("field.angular_velocity.x");
    let ax = tin.col("field.linear_acceleration.x");
    assert_eq!(
        tout.names[gx..gx + 7],
        ["qx", "qy", "qz", "qw", "bx", "by", "bz"]
    );
    let read: Vec<usize> = (gx..gx + 3).chain(ax..ax + 3).collect();
    keeps_the_other_columns(&tin, &tout, &read, 7);
    let r0 = Rotation::from_xyzw(q0[0], q0[1], q0[2], q0[3]).unwrap();
    let mut f = Mahony::new(1.0, 0.3).unwrap().with_attitude(r0);
    let (mut worst_q, mut worst_b) = (0.0f64, 0.0f64);
    assert_eq!(reference.len(), tin.rows.len());
    for (k, r) in reference.iter().enumerate() {
        let got: Vec<f64> = (gx..gx + 7)
            .map(|i| tout.rows[k][i].parse().unwrap())
            .collect();
        let want = if k == 0 {
            r0
        } else {
            let dt = seconds(tin.int(k - 1, "%time"), tin.int(k, "%time"), 1e18);
            f.update(tin.vec3(k, ROS_GYRO), tin.vec3(k, ROS_ACC), dt)
                .unwrap()
        };
        assert_eq!(got[..4], canonical(want), "row {k}");
        assert_eq!(got[4..], f.bias().to_array(), "row {k}");
        worst_q = worst_q.max(angle_between(
            [got[0], got[1], got[2], got[3]],
            [r[1], r[2], r[3], r[0]],
        ));
        worst_b = worst_b.max(max_diff(&got[4..], &r[4..]));
    }
    println!(
        "ahrs mahony (ROS IMU): worst angle to ahrs {worst_q:.2e} rad, bias {worst_b:.2e} rad/s"
    );
    assert!(
        worst_q < 1e-12 && worst_b < 1e-12,
        "{worst_q:e} {worst_b:e}"
    );
    // The bias estimate moves (k_I acts): it is not the initial zero at the end.
    let last = &tout.rows[tin.rows.len() - 1];
    assert!(last[gx + 4..gx + 7]
        .iter()
        .any(|b| b.parse::<f64>().unwrap().abs() > 1e-3));
}

#[test]
fn the_exact_step_is_rot_cores_exact_step_and_differs_from_the_first_order_one() {
    let input = data("px4-flight.csv");
    let args = "ahrs --filter madgwick --header --time timestamp --time-unit us --gyro 2-4 \
                --accel 7-9 --to quat-wxyz --gain 0.1";
    let first = Table::parse(&rot_ok(&argv(args), &input));
    let exact = Table::parse(&rot_ok(&argv(&format!("{args} --step exact")), &input));
    let tin = Table::parse(&input);
    let want = madgwick_along(&tin, 0.1, Rotation::IDENTITY, FilterStep::Exact, false);
    let mut apart = 0.0f64;
    for (k, w) in want.iter().enumerate() {
        assert_eq!(wxyz_at(&exact, k, 1), *w, "row {k}");
        apart = apart.max(angle_between(wxyz_at(&exact, k, 1), wxyz_at(&first, k, 1)));
    }
    // |w dt| is about 4e-3 rad a sample: the first-order step's error is visible.
    assert!(apart > 1e-7, "{apart:e}");
}

/// The first `n` lines of the PX4 flight as plain lines: gyro x, y, z, accel x, y, z.
fn plain_px4(n: usize) -> (String, Vec<(DVec3, DVec3)>) {
    let t = Table::parse(&data("px4-flight.csv"));
    let samples: Vec<(DVec3, DVec3)> = (0..n)
        .map(|k| (t.vec3(k, PX4_GYRO), t.vec3(k, PX4_ACC)))
        .collect();
    let text = samples
        .iter()
        .map(|(g, a)| {
            format!(
                "{:?} {:?} {:?} {:?} {:?} {:?}\n",
                g.x, g.y, g.z, a.x, a.y, a.z
            )
        })
        .collect();
    (text, samples)
}

#[test]
fn a_fixed_rate_steps_by_its_period_in_both_precisions() {
    let (text, samples) = plain_px4(120);
    let out = parse_rows(&rot_ok(
        &argv("ahrs --filter mahony --rate 250 --kp 2 --ki 0.1 --to quat-xyzw"),
        &text,
    ));
    let mut f = Mahony::new(2.0, 0.1).unwrap();
    assert_eq!(out[0], [0.0, 0.0, 0.0, 1.0]);
    for (k, (g, a)) in samples.iter().enumerate().skip(1) {
        let q = f.update(*g, *a, 1.0 / 250.0).unwrap();
        assert_eq!(out[k], canonical(q), "row {k}");
    }
    // --f32: rot-core's f32 filter on the numbers read as f32, written as f32.
    let out = rot_ok(
        &argv("ahrs --filter madgwick --rate 250 --to quat-xyzw --f32"),
        &text,
    );
    let got: Vec<Vec<f32>> = out
        .lines()
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let mut f = rot_core::Madgwick::new(0.033).unwrap();
    // The numbers as the CLI reads them: the text, correctly rounded to f32.
    let read: Vec<Vec<f32>> = text
        .lines()
        .map(|l| l.split(' ').map(|x| x.parse().unwrap()).collect())
        .collect();
    let v = |r: &[f32]| rot_core::glam::Vec3::new(r[0], r[1], r[2]);
    for (k, r) in read.iter().enumerate().skip(1) {
        let q = f
            .update(v(&r[..3]), v(&r[3..]), (1.0f64 / 250.0) as f32)
            .unwrap();
        assert_eq!(got[k], q.canonical().to_xyzw(), "f32 row {k}");
    }
}

#[test]
fn degrees_per_second_in_give_the_same_attitudes_in_degrees_out() {
    let (text, samples) = plain_px4(60);
    let deg: String = samples
        .iter()
        .map(|(g, a)| {
            let g = *g * (180.0 / std::f64::consts::PI);
            format!(
                "{:?},{:?},{:?},{:?},{:?},{:?}\n",
                g.x, g.y, g.z, a.x, a.y, a.z
            )
        })
        .collect();
    let rad = parse_rows(&rot_ok(
        &argv("ahrs --filter madgwick --rate 250 --to ypr"),
        &text,
    ));
    let out = parse_rows(&rot_ok(
        &argv("ahrs --filter madgwick --rate 250 --to ypr --degrees"),
        &deg,
    ));
    for (k, (d, r)) in out.iter().zip(&rad).enumerate() {
        let r: Vec<f64> = r.iter().map(|x| x.to_degrees()).collect();
        assert!(euler_diff(d, &r, 360.0) < 1e-11, "row {k}: {d:?} {r:?}");
    }
}

#[test]
fn a_non_finite_reading_stops_the_run_at_its_line_and_column() {
    let (text, _) = plain_px4(6);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut f: Vec<String> = lines[3].split(' ').map(String::from).collect();
    f[4] = "nan".into();
    lines[3] = f.join(" ");
    let column = lines[3].find("nan").unwrap() + 1;
    let (out, err) = fails(
        &argv("ahrs --filter madgwick --rate 100 --to quat-xyzw"),
        lines.join("\n") + "\n",
    );
    assert_eq!(out.lines().count(), 3, "the lines before are written");
    assert_eq!(
        err.trim(),
        format!("error: line 4, column {column}: \"nan\" is not a finite number")
    );
    // In a table, the column is the field's.
    let mut lines: Vec<String> = data("px4-flight.csv").lines().map(String::from).collect();
    let mut f: Vec<String> = lines[9].split(',').map(String::from).collect();
    f[7] = "inf".into();
    lines[9] = f.join(",");
    let col = lines[9].find("inf").unwrap() + 1;
    let input = lines.join("\n") + "\n";
    let bad = 9;
    let (_, err) = fails(
        &argv(
            "ahrs --filter mahony --header --time 1 --time-unit us --gyro 2-4 --accel 7-9 \
             --to quat-xyzw",
        ),
        &input,
    );
    assert!(
        err.starts_with(&format!("error: line {}, column {col}: \"inf\"", bad + 1)),
        "{err}"
    );
}

#[test]
fn times_must_increase_and_a_skipped_line_is_left_out_of_the_steps() {
    let input = "t,gx,gy,gz,ax,ay,az\n\
                 1000,0.1,0.2,0.3,0,0,9.8\n\
                 2000,0.1,0.2,0.3,0,0.5,9.8\n\
                 2000,0.1,0.2,0.3,0,0,9.8\n\
                 4000,0.1,0.2,0.3,0.5,0,9.8\n";
    let args = "ahrs --filter madgwick --header --time t --time-unit us --to quat-xyzw";
    let (out, err) = fails(&argv(args), input);
    assert_eq!(out.lines().count(), 3);
    assert_eq!(
        err.trim(),
        "error: line 4, column 1: time 2000 is not after the previous sample's, 2000: times \
         must increase"
    );
    // With --skip-invalid the filter steps from the last line taken (2000 to 4000 us).
    let r = rot(&argv(&format!("{args} --skip-invalid")), input.as_bytes());
    assert_eq!(r.status, 0);
    assert!(r.stderr.contains("line 4, column 1"), "{}", r.stderr);
    let got = parse_rows(&r.stdout.lines().skip(1).collect::<Vec<_>>().join("\n"));
    let mut f = Madgwick::new(0.033).unwrap();
    let g = DVec3::new(0.1, 0.2, 0.3);
    f.update(g, DVec3::new(0.0, 0.5, 9.8), 1e-3).unwrap();
    let q = f.update(g, DVec3::new(0.5, 0.0, 9.8), 2e-3).unwrap();
    assert_eq!(got.len(), 3);
    assert_eq!(got[2][1..], canonical(q));
}

#[test]
fn ahrs_refuses_arguments_that_do_not_fit_the_filter() {
    let input = "0,0,0,0,0,9.8\n";
    for (args, says) in [
        (
            "--filter madgwick --rate 100 --kp 1",
            "--kp, --ki, --initial-bias and --bias are Mahony's",
        ),
        (
            "--filter mahony --rate 100 --gain 0.1",
            "--gain is Madgwick's",
        ),
        ("--filter madgwick --rate 100 --gain -0.5", "--gain -0.5"),
        ("--filter mahony --rate 100 --ki inf", "--kp 1 --ki inf"),
        (
            "--filter madgwick --rate 100 --initial triad",
            "--initial triad needs a magnetometer",
        ),
        ("--filter madgwick --rate 0", "--rate 0"),
        ("--filter madgwick", "give the samples' times"),
        (
            "--filter madgwick --rate 100 --skip-invalid",
            "--skip-invalid with --rate",
        ),
        (
            "--filter madgwick --rate 100 --initial pose-xyzw:0,0,0,0,0,0,1",
            "is a pose",
        ),
        (
            "--filter mahony --rate 100 --initial-bias 1,2",
            "--initial-bias \"1,2\"",
        ),
    ] {
        let (out, err) = fails(&argv(&format!("ahrs --to quat-xyzw {args}")), input);
        assert_eq!(out, "", "{args}");
        assert!(err.contains(says), "{args}: {err}");
    }
}

#[test]
fn triad_on_readings_with_no_direction_is_an_error_at_the_first_line() {
    // The field along gravity: no heading.
    let (_, err) = fails(
        &argv("ahrs --filter madgwick --rate 100 --mag 7-9 --initial triad --to quat-xyzw"),
        "0,0,0,0,0,9.8,0,0,0.4\n0,0,0,0,0,9.8,0.2,0,0.4\n",
    );
    assert!(
        err.starts_with("error: line 1, column 7: no initial attitude from these readings (TRIAD)"),
        "{err}"
    );
}

#[test]
fn ahrs_help_names_the_filters_the_steps_and_the_world_axes() {
    let help = rot_ok(&["ahrs", "--help"], "");
    for needle in [
        "madgwick",
        "mahony",
        "first-order",
        "exact",
        "NWU",
        "ENU",
        "--initial triad",
        "--time-unit",
        "specific force",
    ] {
        assert!(help.contains(needle), "{needle}: {help}");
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

    fn vec(&mut self, centre: DVec3, spread: f64) -> DVec3 {
        centre + DVec3::new(self.next(), self.next(), self.next()) * spread
    }
}

#[test]
fn streams_longer_than_a_block_are_rot_cores_run_bit_for_bit() {
    // 5000 samples: three blocks of 2048 rows; the filter's state goes on across them.
    let n = 5000;
    let mut rng = Lcg(22);
    let gyr: Vec<DVec3> = (0..n)
        .map(|_| rng.vec(DVec3::new(0.1, -0.2, 0.4), 0.8))
        .collect();
    let acc: Vec<DVec3> = (0..n)
        .map(|_| rng.vec(DVec3::new(0.3, -0.5, 9.7), 0.6))
        .collect();
    let mag: Vec<DVec3> = (0..n)
        .map(|_| rng.vec(DVec3::new(0.2, 0.05, 0.43), 0.05))
        .collect();
    let text: String = (0..n)
        .map(|k| {
            let (g, a, m) = (gyr[k], acc[k], mag[k]);
            format!(
                "{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
                g.x, g.y, g.z, a.x, a.y, a.z, m.x, m.y, m.z
            )
        })
        .collect();
    let imu: String = text
        .lines()
        .map(|l| l.split(',').take(6).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    let initial = Rotation::from_rotvec(DVec3::new(0.2, -0.1, 0.7)).unwrap();
    let q = initial.to_xyzw();
    let init = format!("quat-xyzw:{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3]);
    let dt = 1.0 / 200.0;
    for (args, input, mag_used) in [
        (
            format!("--filter madgwick --mag 7-9 --initial {init}"),
            &text,
            true,
        ),
        (
            format!("--filter mahony --kp 0.8 --ki 0.05 --initial {init}"),
            &imu,
            false,
        ),
        (
            format!("--filter mahony --mag 7-9 --step exact --initial {init}"),
            &text,
            true,
        ),
    ] {
        let line = format!("ahrs --rate 200 --to quat-xyzw {args}");
        let one = rot_ok(&argv(&format!("{line} --threads 1")), input);
        let two = rot_ok(&argv(&format!("{line} --threads 2")), input);
        assert_eq!(one, two, "{line}");
        let got = parse_rows(&one);
        assert_eq!(got.len(), n);
        // The first line is the initial attitude; `run` filters the rest.
        let mut want = vec![Rotation::IDENTITY; n];
        want[0] = initial;
        let m = mag_used.then_some(&mag[1..]);
        if args.contains("madgwick") {
            let mut f = Madgwick::new(0.041).unwrap().with_attitude(initial);
            f.run(&gyr[1..], &acc[1..], m, dt, &mut want[1..]).unwrap();
        } else {
            let (kp, ki, step) = if mag_used {
                (1.0, 0.3, FilterStep::Exact)
            } else {
                (0.8, 0.05, FilterStep::FirstOrder)
            };
            let mut f = Mahony::new(kp, ki)
                .unwrap()
                .with_attitude(initial)
                .with_step(step);
            f.run(&gyr[1..], &acc[1..], m, dt, &mut want[1..]).unwrap();
        }
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[..], canonical(*w), "{line}: row {k}");
        }
    }
}

#[test]
fn beside_a_time_column_the_columns_not_given_are_the_others_in_order() {
    let input = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n\
                 0.00,0.1,0.2,0.3,0.1,0.2,9.8,0.2,0.0,0.4\n\
                 0.01,0.2,0.1,0.3,0.0,0.3,9.7,0.2,0.1,0.4\n";
    let out = rot_ok(
        &argv("ahrs --filter madgwick --header --time t --time-unit s --mag mx..mz --to quat-xyzw"),
        input,
    );
    let t = Table::parse(&out);
    assert_eq!(t.names, ["t", "qx", "qy", "qz", "qw"]);
    let mut f = Madgwick::new(0.041).unwrap();
    let q = f
        .update_marg(
            DVec3::new(0.2, 0.1, 0.3),
            DVec3::new(0.0, 0.3, 9.7),
            DVec3::new(0.2, 0.1, 0.4),
            0.01,
        )
        .unwrap();
    let got: Vec<f64> = t.rows[1][1..].iter().map(|x| x.parse().unwrap()).collect();
    assert_eq!(got, canonical(q));
    // Without --mag the six columns left are not nine: the count is named.
    let (_, err) = fails(
        &argv("ahrs --filter madgwick --header --time t --time-unit s --to quat-xyzw"),
        input,
    );
    assert_eq!(
        err.trim(),
        "error: --gyro, --accel (not given) read the columns that nothing else reads: 9 in the \
         header, they need 6; give the columns"
    );
}
