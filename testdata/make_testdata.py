#!/usr/bin/env python3
"""Generates the hand-made dumps in testdata/ (docs/dump-format.md, format 1).

Independent of the C++ writer on purpose: its own CRC-16/CCITT-FALSE (bitwise) and its own field
lists, so parse tests compare the C++ parser with a second implementation of the contract. The
expected values asserted in tests/parse/ are written by hand from the values below. Run once:
    python3 testdata/make_testdata.py            (rewrites the files; output is deterministic)
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def crc16(data: bytes) -> int:
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


assert crc16(b"123456789") == 0x29B1


def rec(payload: str) -> str:
    return f"{payload} *{crc16(payload.encode()):04X}"


YES, NO = 21331, 20046

FACTORY = [
    ("factory_calibrated", YES), ("date", "24/07/20"), ("place", "Brasilia"),
    ("gravity_standard_text", "9.80665"), ("gravity_local_text", "9.7808439"),
    ("gravity_standard_bin", 9807), ("gravity_local_bin", 9781), ("who_am_i", 113),
    ("sample_rate_hz", 100), ("dlpf_cfg", 6), ("sample_count", 256), ("accel_fs_code", 0),
    ("gyro_fs_code", 0),
]
MEANS = {"ax": 179, "ay": 322, "az": 18532, "temp": 1200, "gx": 67, "gy": 67, "gz": 44}
FACTORY += [(f"mean_{k}_raw", v) for k, v in MEANS.items()]
FACTORY += [(f"sum_{k}_raw", v * 256) for k, v in MEANS.items()]
FACTORY += [(f"first_{k}_raw", v + 3) for k, v in MEANS.items()]
FACTORY += [(f"last_{k}_raw", v - 2) for k, v in MEANS.items()]
FACTORY += [("imu_self_test_passed", YES)]
AX6 = ["ax", "ay", "az", "gx", "gy", "gz"]
FACTORY += [(f"st_off_{a}_raw", 100 + i) for i, a in enumerate(AX6)]
FACTORY += [(f"st_on_{a}_raw", 5100 + i) for i, a in enumerate(AX6)]
FACTORY += [(f"st_code_{a}", 170 + i) for i, a in enumerate(AX6)]
FACTORY += [(f"st_result_{a}", 3 + i) for i, a in enumerate(AX6)]
FACTORY += [("mag_calibrated", YES), ("mag_self_test_passed", YES),
            ("mag_st_hx_raw", -3), ("mag_st_hy_raw", -1), ("mag_st_hz_raw", -737),
            ("asa_x", 179), ("asa_y", 180), ("asa_z", 167),
            ("mag_offset_hx_x10", 971), ("mag_offset_hy_x10", 1143), ("mag_offset_hz_x10", -2558),
            ("mag_scale_hx_x10", 10), ("mag_scale_hy_x10", 9), ("mag_scale_hz_x10", 11),
            ("six_x_up_raw", 16563), ("six_x_down_raw", -16205), ("six_y_up_raw", 16706),
            ("six_y_down_raw", -16062), ("six_z_up_raw", 18532), ("six_z_down_raw", -14236),
            ("mag_min_hx_raw", -215), ("mag_max_hx_raw", 409), ("mag_min_hy_raw", -188),
            ("mag_max_hy_raw", 417), ("mag_min_hz_raw", -601), ("mag_max_hz_raw", 89)]
assert len(FACTORY) == 92

# m ring: 20 slots of 18 bytes; wrapped (oldest slot 7, newest slot 6); trigger at slot 2.
M_SLOTS, M_FIRST, M_LAST, M_TRIG = 20, 7, 6, 2
GPS_START, GPS_SLOTS = 229376, 8
GPS_MPU_SLOTS = [8, 12, 16, 0, 4]

POWERON = [
    ("power_on_calibrated", YES), ("crashed", YES), ("imu_self_test_passed", YES),
    ("mag_self_test_passed", YES), ("factory_calibration_present", YES),
    ("mag_factory_calibration_present", YES), ("cal_smplrt_div", 9), ("cal_dlpf_cfg", 6),
    ("cal_accel_fs_code", 2), ("cal_gyro_fs_code", 3), ("cal_count_ag", 8),
    ("cal_mean_ax_raw", 45), ("cal_mean_ay_raw", 80), ("cal_mean_az_raw", 4633),
    ("cal_mean_temp_raw", 1500), ("cal_mean_gx_raw", 4), ("cal_mean_gy_raw", 4),
    ("cal_mean_gz_raw", 3), ("cal_count_mag", 64), ("cal_mag_cntl1", 22),
    ("cal_mean_hx_raw", 210), ("cal_mean_hy_raw", -45), ("cal_mean_hz_raw", -1630),
    ("op_smplrt_div", 9), ("op_dlpf_cfg", 6), ("op_accel_fs_code", 2), ("op_gyro_fs_code", 3),
    ("op_mag_cntl1", 22), ("trigger_limit_ax_g", 4), ("trigger_limit_ay_g", 4),
    ("trigger_limit_az_g", 4), ("trigger_limit_gx_dps", 1000), ("trigger_limit_gy_dps", 1000),
    ("trigger_limit_gz_dps", 1000), ("trigger_mpu_address", M_TRIG * 18),
    ("trigger_gps_address", GPS_START + 3 * 128), ("trigger_temp_raw", 1510),
    ("trigger_fired_ax", YES), ("trigger_fired_ay", NO), ("trigger_fired_az", NO),
    ("trigger_fired_gx", NO), ("trigger_fired_gy", NO), ("trigger_fired_gz", NO),
    ("interrupted_by_user", NO), ("last_mpu_address", M_LAST * 18), ("crash_date", "240720"),
    ("crash_time", "153012.250"),
]
assert len(POWERON) == 47

M_HEADER = [
    ("sample_period_us", 10000), ("smplrt_div", 9), ("gyro_dlpf_cfg", 6), ("accel_dlpf_cfg", 6),
    ("accel_fs_code", 2), ("gyro_fs_code", 3), ("mag_bits", 16), ("mag_mode", 6),
    ("asa_x", 179), ("asa_y", 180), ("asa_z", 167), ("record_bytes", 18),
    ("ring_start_address", 0), ("ring_end_address", M_SLOTS * 18),
    ("first_address", M_FIRST * 18), ("last_address", M_LAST * 18),
    ("trigger_address", M_TRIG * 18),
]


def m_sample(s):
    ax, ay, az = -120 + s, 85 - s, 4100 + 2 * s
    gx, gy, gz = s - 10, 12, -s
    hx, hy, hz = 200 + s, -45, -1630 + s
    if s == M_TRIG:
        ax = 20000            # the crash spike (> 4 g at +-8 g = 16384 counts)
    if s == 3:
        az, gx = 32767, -32768  # saturated accel z and gyro x
    if s == 4:
        hx = 32765            # beyond the AK8963 16-bit range 32760
    return [s, s * 18, ax, ay, az, gx, gy, gz, hx, hy, hz]


G_HEADER = [("record_bytes", 128), ("ring_start_address", GPS_START),
            ("ring_end_address", GPS_START + GPS_SLOTS * 128), ("first_address", GPS_START),
            ("last_address", GPS_START + 4 * 128)]


def g_message(k):
    mpu = GPS_MPU_SLOTS[k] * 18
    if k == 4:  # void message: no fix yet, most fields empty
        text = ["V", f"15301{k}.000", "240720"] + ["-"] * 12 + ["00", "-", "-"]
    else:
        text = ["A", f"15301{k}.000", "240720", "1547.1234", "S", "04752.5678", "W",
                "21.6", "87.5", "1.8", "0.9", "1.5", "40.0", "K", "3", "09", "1172.0", "M"]
    return [str(k), str(GPS_START + k * 128), str(mpu)] + text


def section(letter, records):
    lines = [f"#[{letter}"]
    lines += [rec(r) for r in records]
    lines.append(rec(f"{letter}]# {len(records)}"))
    return lines


def named(fields):
    return [f"{n} {v}" for n, v in fields]


def full_dump():
    lines = ["BlackBox - Caixa Preta", "o1", "Operacao 1: aquisicao", "#[bbx 1]#"]
    lines += section("f", named(FACTORY))
    lines += ["calibracao ao ligar ok"]
    lines += section("l", named(POWERON))
    lines += section("m", named(M_HEADER) + [" ".join(map(str, m_sample(s))) for s in range(M_SLOTS)])
    lines += section("g", named(G_HEADER) + [" ".join(g_message(k)) for k in range(5)])
    lines += ["#[end]#", "fim"]
    return lines


# Small base for damaged copies: m and g only, 4-slot unwrapped ring, no trigger.
def small_dump():
    header = [("sample_period_us", 10000), ("smplrt_div", 9), ("gyro_dlpf_cfg", 6),
              ("accel_dlpf_cfg", 6), ("accel_fs_code", 0), ("gyro_fs_code", 0), ("mag_bits", 16),
              ("mag_mode", 6), ("asa_x", 128), ("asa_y", 128), ("asa_z", 128),
              ("record_bytes", 18), ("ring_start_address", 0), ("ring_end_address", 72),
              ("first_address", 0), ("last_address", 54), ("trigger_address", -1)]
    samples = [f"{s} {s * 18} {100 * s} {-100 * s} 16384 {s} {-s} 0 {300 + s} -20 -400" for s in range(4)]
    lines = ["console before", "#[bbx 1]#"]
    lines += section("m", named(header) + samples)
    lines += section("g", named(G_HEADER[:3] + [("first_address", GPS_START),
                                              ("last_address", GPS_START + 128)])
                     + [" ".join(g_message(0)[:2] + ["0"] + g_message(0)[3:]),
                        " ".join(g_message(1)[:2] + ["18"] + g_message(1)[3:])])
    lines += ["#[end]#"]
    return lines


def write(name, lines, eol="\n", final_eol=True):
    data = eol.join(lines) + (eol if final_eol else "")
    write_bytes(name, data.encode("latin-1"))


def write_bytes(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def find(lines, prefix):
    for i, l in enumerate(lines):
        if l.startswith(prefix):
            return i
    raise KeyError(prefix)


def main():
    full = full_dump()
    write("dump-full.txt", full)
    small = small_dump()
    write("dump-small.txt", small)
    # Legacy: no checksums, no counts (older firmware) -> accepted, flagged.
    legacy = [l.rsplit(" *", 1)[0] if " *" in l else l for l in small]
    legacy = [l[:3] if len(l) > 3 and l[1:3] == "]#" else l for l in legacy]
    write("dump-legacy-nochecksum.txt", legacy)

    c = "corrupt/"
    s1 = find(small, "1 18 ")  # second m sample, 0-based index
    write(c + "truncated-mid-line.txt", small[:s1] + [small[s1][:12]], final_eol=False)
    write(c + "truncated-mid-section.txt", small[:s1 + 1])
    mend = find(small, "m]#")
    write(c + "missing-end-delimiter.txt", small[:mend] + small[mend + 1:])
    bad = list(small)
    bad[s1] = bad[s1].replace("1 18 100", "1 18 900", 1)
    write(c + "bad-checksum.txt", bad)
    wc = list(small)
    wc[mend] = rec("m]# 20")
    write(c + "wrong-count.txt", wc)
    nn = list(small)
    nn[s1] = rec("1 18 100 -1O0 16384 1 -1 0 301 -20 -400")  # letter O in ay
    write(c + "non-numeric-field.txt", nn)
    oor = list(small)
    oor[s1] = rec("1 18 100 -100 40000 1 -1 0 301 -20 -400")
    write(c + "value-outside-int16.txt", oor)
    wf = list(small)
    wf[s1] = rec("1 18 100 -100 16384 1 -1 0 301 -20")
    write(c + "wrong-field-count.txt", wf)
    garbage = bytes((i * 73 + 41) % 256 for i in range(300))  # fixed pseudo-random bytes
    gb = "\n".join(small[:s1]).encode() + b"\n" + garbage + b"\n" + "\n".join(small[s1:]).encode() + b"\n"
    write_bytes(c + "binary-garbage.txt", gb)
    write_bytes(c + "empty.txt", b"")
    write(c + "crlf.txt", small, eol="\r\n")
    gbeg, gend = find(small, "#[g"), find(small, "g]#")
    write(c + "duplicated-section.txt", small[:gend + 1] + small[gbeg:gend + 1] + small[gend + 1:])
    ci = small[:s1] + ["MPU: leitura lenta"] + small[s1:]
    write(c + "console-interleaved.txt", ci)
    us = small[:mend + 1] + ["#[x", "experimental 1 2 3", "x]#"] + small[mend + 1:]
    write(c + "unknown-section.txt", us)
    nul = "\n".join(small).encode() + b"\n"
    line = small[s1].encode()
    nul = nul.replace(line, line[:5] + b"\x00\x00" + line[7:], 1)
    write_bytes(c + "nul-bytes.txt", nul)
    bv = list(small)
    bv[1] = "#[bbx 9]#"  # format 2 exists since firmware 2: 9 is unsupported
    write(c + "bad-version.txt", bv)
    write(c + "no-end-marker.txt", small[:-1])
    write(c + "duplicate-line.txt", small[:s1 + 1] + [small[s1]] + small[s1 + 1:])
    am = list(small)
    am[s1] = rec("1 36 100 -100 16384 1 -1 0 301 -20 -400")
    write(c + "address-mismatch.txt", am)
    nc = list(small)
    nc[s1] = small[s1].rsplit(" *", 1)[0]
    write(c + "no-checksum-line.txt", nc)
    write(c + "not-a-dump.txt", ["hello", "this is a serial console log", "no dump here"])
    ol = list(small)
    g0 = find(small, "0 229376 ")
    ol[g0] = rec("0 229376 0 A 153010.000 240720 1547.1234 S 04752.5678 W 21.6 87.5 1.8 0.9 1.5 40.0 K 3 09 1172.0 M EXTRA")
    write(c + "gps-wrong-field-count.txt", ol)
    tl = list(small)
    tl[s1] = rec("1 18 " + "1" * 200)
    write(c + "line-too-long.txt", tl)
    print("small: m sample 1 at line", s1 + 1, "m end at line", mend + 1, "g begin", gbeg + 1,
          "g end", gend + 1, "g0", g0 + 1, "lines", len(small))
    print("full: m begin", find(full, "#[m") + 1, "m end", find(full, "m]#") + 1,
          "g begin", find(full, "#[g") + 1, "lines", len(full))


if __name__ == "__main__":
    main()
