//! The Madgwick and Mahony filters written straight from the `ahrs` package (0.4.0,
//! `ahrs/filters/madgwick.py` and `mahony.py`) with glam's `f32` types, as a user without rot
//! would port them: the same algorithm, the same maths and the same first-order step
//! `q ← normalise(q + q̇·dt)`, with ahrs' guards (an exactly zero gyroscope reading leaves `q`
//! unchanged; a zero accelerometer reading skips the correction; a zero magnetometer reading
//! falls back to the IMU update). The competitor of the `est/` benches, nothing else.
//!
//! Quaternions are glam's `[x, y, z, w]`; ahrs writes them `[w, x, y, z]`: the components below
//! are named as ahrs names them.

use glam::{Mat3, Quat, Vec3, Vec4};

/// `q ⊗ (ω, 0)`: the quaternion product with a pure quaternion on the right.
#[inline(always)]
fn times_pure(q: Quat, w: Vec3) -> Quat {
    q * Quat::from_xyzw(w.x, w.y, w.z, 0.0)
}

/// The first-order step of both filters: `normalise(q + q̇·dt)` (ahrs' eq. 13).
#[inline(always)]
fn first_order(q: Quat, q_dot: Quat, dt: f32) -> Quat {
    (q + q_dot * dt).normalize()
}

/// `∇f / |∇f|` as a quaternion, from ahrs' `[w, x, y, z]` gradient.
#[inline(always)]
fn unit_gradient(gw: f32, gx: f32, gy: f32, gz: f32) -> Quat {
    let g = Vec4::new(gx, gy, gz, gw).normalize();
    Quat::from_vec4(g)
}

/// Madgwick's gradient-descent filter (IMU and MARG), as ahrs' `Madgwick`.
#[derive(Clone, Copy, Debug)]
pub struct Madgwick {
    pub q: Quat,
    pub gain: f32,
}

impl Madgwick {
    /// ahrs' `updateIMU(q, gyr, acc, dt)`.
    #[inline]
    pub fn update_imu(&mut self, gyr: Vec3, acc: Vec3, dt: f32) -> Quat {
        let q = self.q;
        if gyr == Vec3::ZERO {
            return q;
        }
        let mut q_dot = times_pure(q, gyr) * 0.5; // (eq. 12)
        let a_norm = acc.length();
        if a_norm > 0.0 {
            let a = acc / a_norm;
            let (qw, qx, qy, qz) = (q.w, q.x, q.y, q.z);
            let f = Vec3::new(
                2.0 * (qx * qz - qw * qy) - a.x,
                2.0 * (qw * qx + qy * qz) - a.y,
                2.0 * (0.5 - qx * qx - qy * qy) - a.z,
            );
            if f != Vec3::ZERO {
                // J^T f, J the 3x4 Jacobian of ahrs' eq. 34 (columns w, x, y, z).
                let gw = -2.0 * qy * f.x + 2.0 * qx * f.y;
                let gx = 2.0 * qz * f.x + 2.0 * qw * f.y - 4.0 * qx * f.z;
                let gy = -2.0 * qw * f.x + 2.0 * qz * f.y - 4.0 * qy * f.z;
                let gz = 2.0 * qx * f.x + 2.0 * qy * f.y;
                q_dot -= unit_gradient(gw, gx, gy, gz) * self.gain; // (eq. 33)
            }
        }
        self.q = first_order(q, q_dot, dt);
        self.q
    }

    /// ahrs' `updateMARG(q, gyr, acc, mag, dt)`: the earth field as `[b_x, 0, b_z]`.
    #[inline]
    pub fn update_marg(&mut self, gyr: Vec3, acc: Vec3, mag: Vec3, dt: f32) -> Quat {
        let q = self.q;
        if gyr == Vec3::ZERO {
            return q;
        }
        let m_norm = mag.length();
        if m_norm == 0.0 {
            return self.update_imu(gyr, acc, dt);
        }
        let mut q_dot = times_pure(q, gyr) * 0.5; // (eq. 12)
        let a_norm = acc.length();
        if a_norm > 0.0 {
            let a = acc / a_norm;
            let m = mag / m_norm;
            let h = q * m; // q ⊗ (m, 0) ⊗ q*  (eq. 45)
            let bx = Vec3::new(h.x, h.y, 0.0).length(); // (eq. 46)
            let bz = h.z;
            let (qw, qx, qy, qz) = (q.w, q.x, q.y, q.z);
            let f = [
                2.0 * (qx * qz - qw * qy) - a.x,
                2.0 * (qw * qx + qy * qz) - a.y,
                2.0 * (0.5 - qx * qx - qy * qy) - a.z,
                2.0 * bx * (0.5 - qy * qy - qz * qz) + 2.0 * bz * (qx * qz - qw * qy) - m.x,
                2.0 * bx * (qx * qy - qw * qz) + 2.0 * bz * (qw * qx + qy * qz) - m.y,
                2.0 * bx * (qw * qy + qx * qz) + 2.0 * bz * (0.5 - qx * qx - qy * qy) - m.z,
            ];
            if f != [0.0; 6] {
                // J^T f, J the 6x4 Jacobian of ahrs' updateMARG (columns w, x, y, z).
                let j = [
                    [-2.0 * qy, 2.0 * qz, -2.0 * qw, 2.0 * qx],
                    [2.0 * qx, 2.0 * qw, 2.0 * qz, 2.0 * qy],
                    [0.0, -4.0 * qx, -4.0 * qy, 0.0],
                    [
                        -2.0 * bz * qy,
                        2.0 * bz * qz,
                        -4.0 * bx * qy - 2.0 * bz * qw,
                        -4.0 * bx * qz + 2.0 * bz * qx,
                    ],
                    [
                        -2.0 * bx * qz + 2.0 * bz * qx,
                        2.0 * bx * qy + 2.0 * bz * qw,
                        2.0 * bx * qx + 2.0 * bz * qz,
                        -2.0 * bx * qw + 2.0 * bz * qy,
                    ],
                    [
                        2.0 * bx * qy,
                        2.0 * bx * qz - 4.0 * bz * qx,
                        2.0 * bx * qw - 4.0 * bz * qy,
                        2.0 * bx * qx,
                    ],
                ];
                let mut g = Vec4::ZERO;
                for (row, fi) in j.iter().zip(f) {
                    g += Vec4::from_array(*row) * fi;
                }
                q_dot -= unit_gradient(g.x, g.y, g.z, g.w) * self.gain; // (eq. 33)
            }
        }
        self.q = first_order(q, q_dot, dt);
        self.q
    }
}

/// Mahony's complementary filter (proportional and integral gains), as ahrs' `Mahony`; `b` is
/// ahrs' `self.b`, the integral (gyro-bias) estimate.
#[derive(Clone, Copy, Debug)]
pub struct Mahony {
    pub q: Quat,
    pub b: Vec3,
    pub k_p: f32,
    pub k_i: f32,
}

impl Mahony {
    /// ahrs' `updateIMU(q, gyr, acc, dt)`.
    #[inline]
    pub fn update_imu(&mut self, gyr: Vec3, acc: Vec3, dt: f32) -> Quat {
        let q = self.q;
        if gyr == Vec3::ZERO {
            return q;
        }
        let mut omega = gyr;
        let a_norm = acc.length();
        if a_norm > 0.0 {
            let r = Mat3::from_quat(q);
            let v_a = r.transpose() * Vec3::Z; // expected gravity
            let omega_mes = (acc / a_norm).cross(v_a); // (eqs. 32c, 48a)
            self.b += -self.k_i * omega_mes * dt; // (eqs. 32b, 48c)
            omega = omega - self.b + self.k_p * omega_mes;
        }
        let q_dot = times_pure(q, omega) * 0.5; // (eqs. 45, 48b)
        self.q = first_order(q, q_dot, dt);
        self.q
    }

    /// ahrs' `updateMARG(q, gyr, acc, mag, dt)`: the reference field `[0, |h_xy|, h_z]`.
    #[inline]
    pub fn update_marg(&mut self, gyr: Vec3, acc: Vec3, mag: Vec3, dt: f32) -> Quat {
        let q = self.q;
        if gyr == Vec3::ZERO {
            return q;
        }
        let mut omega = gyr;
        let a_norm = acc.length();
        if a_norm > 0.0 {
            let m_norm = mag.length();
            if m_norm == 0.0 {
                return self.update_imu(gyr, acc, dt);
            }
            let a = acc / a_norm;
            let m = mag / m_norm;
            let r = Mat3::from_quat(q);
            let rt = r.transpose();
            let v_a = rt * Vec3::Z;
            let h = r * m; // the field in the world frame
            let v_m = (rt * Vec3::new(0.0, Vec3::new(h.x, h.y, 0.0).length(), h.z)).normalize();
            let omega_mes = a.cross(v_a) + m.cross(v_m);
            self.b += -self.k_i * omega_mes * dt;
            omega = omega - self.b + self.k_p * omega_mes;
        }
        let q_dot = times_pure(q, omega) * 0.5;
        self.q = first_order(q, q_dot, dt);
        self.q
    }
}
