#!/usr/bin/env python3
"""Writes testdata/ref/madgwick_input.csv: a deterministic 100 Hz SI input (bbx-parse imu.csv
column names, data already in one frame, i.e. for `bbx-fuse --alignment none`) used to compare
bbx's Madgwick filter with the reference output in madgwick_ref_{imu,marg}.csv (see README.md).

Motion: 3 s at rest tilted (roll 20 deg, pitch -10 deg, yaw 40 deg w.r.t. nwu), 4 s of smooth
three-axis rotation (peak ~3 rad/s), 3 s at rest. Sensor readings are the true specific force
and field in the sensor frame plus Gaussian noise and a constant gyro bias, from a fixed seed.
Two rows are special on purpose: row 500 has accel = 0 (the filter must skip the sample) and
row 700 has mag = 0 (MARG skips it, IMU does not). Pure standard library, no numpy.
"""
import math
import random

RATE_HZ = 100.0
N = 1000
G_MPS2 = 9.80665
FIELD_NWU_UT = (18.0, 0.0, -14.0)  # horizontal north + vertical component (~23 uT, 38 deg dip)
GYRO_BIAS_RADS = (0.004, -0.003, 0.002)


def qmul(a, b):
    return (a[0]*b[0] - a[1]*b[1] - a[2]*b[2] - a[3]*b[3],
            a[0]*b[1] + a[1]*b[0] + a[2]*b[3] - a[3]*b[2],
            a[0]*b[2] - a[1]*b[3] + a[2]*b[0] + a[3]*b[1],
            a[0]*b[3] + a[1]*b[2] - a[2]*b[1] + a[3]*b[0])


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def rotate_into_sensor(q_nwu_from_s, v_nwu):
    # v_s = q* v_nwu q
    r = qmul(qmul(qconj(q_nwu_from_s), (0.0,) + tuple(v_nwu)), q_nwu_from_s)
    return r[1:]


def qnorm(q):
    n = math.sqrt(sum(c*c for c in q))
    return tuple(c / n for c in q)


def from_euler_zyx(roll, pitch, yaw):
    cr, sr = math.cos(roll/2), math.sin(roll/2)
    cp, sp = math.cos(pitch/2), math.sin(pitch/2)
    cy, sy = math.cos(yaw/2), math.sin(yaw/2)
    return (cy*cp*cr + sy*sp*sr, cy*cp*sr - sy*sp*cr, cy*sp*cr + sy*cp*sr, sy*cp*cr - cy*sp*sr)


def omega_body(t):
    if 3.0 <= t < 7.0:
        s = math.sin(math.pi * (t - 3.0) / 4.0) ** 2  # smooth on/off
        return (3.0*s*math.sin(2.1*t), 2.0*s*math.cos(1.3*t), 2.5*s*math.sin(0.7*t + 1.0))
    return (0.0, 0.0, 0.0)


def main():
    rng = random.Random(20211)
    q = from_euler_zyx(math.radians(20), math.radians(-10), math.radians(40))
    dt = 1.0 / RATE_HZ
    rows = []
    for k in range(N):
        t = k * dt
        w = omega_body(t)
        f_s = rotate_into_sensor(q, (0.0, 0.0, G_MPS2))
        h_s = rotate_into_sensor(q, FIELD_NWU_UT)
        acc = [f_s[i] + rng.gauss(0.0, 0.05) for i in range(3)]
        gyr = [w[i] + GYRO_BIAS_RADS[i] + rng.gauss(0.0, 0.002) for i in range(3)]
        mag = [h_s[i] + rng.gauss(0.0, 0.3) for i in range(3)]
        if k == 500:
            acc = [0.0, 0.0, 0.0]
        if k == 700:
            mag = [0.0, 0.0, 0.0]
        rows.append((k, t, acc, gyr, mag))
        # true attitude propagation with 10 sub-steps (truth is not used by the comparison)
        for _ in range(10):
            wt = omega_body(t)
            dq = qmul(q, (0.0,) + wt)
            q = qnorm(tuple(q[i] + 0.5 * dq[i] * dt / 10 for i in range(4)))
            t += dt / 10
    with open("madgwick_input.csv", "w", newline="\n") as f:
        f.write("index,t_s,ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT\n")
        for k, t, acc, gyr, mag in rows:
            vals = ["%d" % k, "%.2f" % t] + ["%.6f" % v for v in acc] + \
                   ["%.7f" % v for v in gyr] + ["%.4f" % v for v in mag]
            f.write(",".join(vals) + "\n")


if __name__ == "__main__":
    main()
