#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Crash-pulse figures of a rig dump against the scenario truth (issue 14, acceptance 2).

usage: crash_figures.py testdata/rig/<name>   (reads dump.txt and sim.json)

Prints the peak recorded acceleration (per axis, g), the number of samples with an accel axis at
at least 98 % of full scale (the DLPF after
the ADC smooths a clipped pulse to just below the rail), and the delta-V integrated over the crash pulse (trigger - 50 ms to
the truth pulse end + 50 ms; the mean of the 0.5 s before that window is removed: gravity and
offsets), in the vehicle frame (sim.json body_from_mpu), against sim.json's crash delta-V.
Reads format 1 and 2 dumps (only the m section and its header)."""
import json
import math
import sys


def main(folder):
    head, samples = {}, []
    in_m = False
    for line in open(folder + "/dump.txt", encoding="ascii", errors="replace"):
        line = line.rstrip("\n")
        if line == "#[m":
            in_m = True
            continue
        if line.startswith("m]#"):
            in_m = False
        if not in_m:
            continue
        tok = line.rsplit(" *", 1)[0].split(" ")
        if tok[0].isalpha() or "_" in tok[0]:
            head[tok[0]] = int(tok[1])
        else:
            samples.append([int(t) for t in tok])
    n_slots = (head["ring_end_address"] - head["ring_start_address"]) // head["record_bytes"]
    first = (head["first_address"] - head["ring_start_address"]) // head["record_bytes"]
    samples.sort(key=lambda s: (s[0] - first) % n_slots)
    trig_slot = (head["trigger_address"] - head["ring_start_address"]) // head["record_bytes"]
    k = next(i for i, s in enumerate(samples) if s[0] == trig_slot)
    lsb = 16384 >> head["accel_fs_code"]
    dt = head["sample_period_us"] * 1e-6
    sim = json.load(open(folder + "/sim.json"))
    crash = sim["crashes"][0]
    rot = sim["scenario"]["body_from_mpu"]
    a0 = k - int(0.05 / dt)
    a1 = k + int((crash["duration_s"] + 0.05) / dt)
    pre = samples[a0 - int(0.5 / dt):a0]
    mean = [sum(s[2 + i] for s in pre) / len(pre) for i in range(3)]
    dv_mpu = [sum(s[2 + i] - mean[i] for s in samples[a0:a1 + 1]) / lsb * 9.80665 * dt for i in range(3)]
    dv_body = [sum(rot[r][c] * dv_mpu[c] for c in range(3)) for r in range(3)]
    peak = [max(abs(s[2 + i]) for s in samples[a0:a1 + 1]) / lsb for i in range(3)]
    clipped = sum(1 for s in samples if any(abs(v) >= 32112 for v in s[2:5]))
    truth = crash["delta_v_body_mps"]
    mag = math.sqrt(sum(v * v for v in dv_body))
    print(f"{folder}: accel_fs_code {head['accel_fs_code']} (+-{2 << head['accel_fs_code']} g)")
    print(f"  peak |a| per MPU axis in the pulse: {peak[0]:.2f} {peak[1]:.2f} {peak[2]:.2f} g "
          f"(truth peak {crash['peak_mps2'] / 9.80665:.1f} g)")
    print(f"  samples with an accel axis >= 98 % of full scale: {clipped}")
    print(f"  delta-V body (x y z): {dv_body[0] * 3.6:.1f} {dv_body[1] * 3.6:.1f} {dv_body[2] * 3.6:.1f} km/h, "
          f"|dV| {mag * 3.6:.1f} km/h; truth {truth[0] * 3.6:.1f} {truth[1] * 3.6:.1f} {truth[2] * 3.6:.1f} km/h, "
          f"|dV| {crash['delta_v_kmh']:.1f} km/h; error {(mag * 3.6 - crash['delta_v_kmh']):+.1f} km/h")


if __name__ == "__main__":
    for f in sys.argv[1:]:
        main(f)
