#!/usr/bin/env python3
"""Small seed dumps for bbx_parse_fuzz (fuzz/README.md), written into fuzz/corpus/dump/.

From one format-1 and two format-2 dumps it writes (every file under 4 KiB, so -max_len=4096 keeps
them whole):
  - per source, one dump per section (version line, that section shortened, end marker), and one
    with every section but f (f alone is 2.2 KiB);
  - corrupt variants of the shortened format-2 dump without f and l (h, e, m, g), one per
    structural line kind and damage.
Shortening keeps every named-field section (f, l, h) whole, the m / g / e header records and the
first few data records; the m and g ring headers are rewritten to a ring of exactly those records
and every end line gets its true count and CRC (docs/dump-format.md sections 2, 3, 6, 7), so the
seeds parse without error and reach the ring unrolling and the cross-checks.
  make_seeds.py FORMAT1_DUMP FORMAT2_DUMP FORMAT2_FACTORY_DUMP OUT_DIR
as run for the committed seeds:
  fuzz/make_seeds.py testdata/dump-full.txt testdata/rig/e2e_short_crash/dump.txt \
    testdata/rig/factory_calibration/dump.txt fuzz/corpus/dump
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "testdata"))
from make_testdata import rec  # noqa: E402  (the one Python CRC-16 of the repository)

KEEP = {"m": 4, "g": 2, "e": 2}  # data records kept per section (named sections stay whole)
HEADER = {"m": 17, "g": 5, "e": 4}  # header records (format 1; m has 18 in format 2)
M_RING = [0, 18]  # start address and record bytes of the last shortened m ring (m precedes g)


def sign(payload: str) -> str:  # a record line with its CRC (docs/dump-format.md section 2)
    return rec(payload)


def payload(line: str) -> str:
    return re.sub(r" \*[0-9A-Fa-f]{4}$", "", line)


def split(path):
    """-> (version line, [(letter, [record lines])]) of a dump."""
    version, sections, cur = None, [], None
    for line in open(path, encoding="ascii").read().splitlines():
        if line.startswith("#[bbx "):
            version = line
        elif re.fullmatch(r"#\[[a-z]", line):
            cur = (line[2], [])
            sections.append(cur)
        elif cur and re.match(rf"{cur[0]}\]#", line):
            cur = None
        elif cur:
            cur[1].append(line)
    return version, sections


def shorten(letter, records, version):
    if letter not in KEEP:
        return records
    n_header = HEADER[letter] + (1 if letter == "m" and version == "#[bbx 2]#" else 0)
    header, data = records[:n_header], records[n_header:n_header + KEEP[letter]]
    fields = dict(payload(r).split(" ", 1) for r in header)
    if "record_bytes" in fields and data:
        rb, start = int(fields["record_bytes"]), int(fields["ring_start_address"])
        fields["ring_end_address"] = str(start + len(data) * rb)
        fields["first_address"] = str(start)
        fields["last_address"] = str(start + (len(data) - 1) * rb)
        if fields.get("trigger_address", "-1") != "-1":
            fields["trigger_address"] = str(start + min(1, len(data) - 1) * rb)
        header = [sign(f"{k} {fields[k]}") for k in fields]
        # Data records: index and address of slot i of the new ring; a g record's mpu_address
        # (field 3) points into the shortened m ring.
        def slot(i, r):
            f = payload(r).split(" ")
            f[0], f[1] = str(i), str(start + i * rb)
            if letter == "g":
                f[2] = str(M_RING[0] + min(i, KEEP["m"] - 1) * M_RING[1])
            return sign(" ".join(f))
        data = [slot(i, r) for i, r in enumerate(data)]
        if letter == "m":
            M_RING[:] = [start, rb]
    return header + data


def agree_with_m(short):
    """Rewrites l's copies of the m ring addresses (cross-checked, docs/dump-format.md) to the
    shortened m header."""
    secs = dict(short)
    if "l" not in secs or "m" not in secs:
        return
    m = dict(payload(r).split(" ", 1) for r in secs["m"] if not r[0].isdigit())
    copy = {"trigger_mpu_address": m["trigger_address"], "last_mpu_address": m["last_address"]}
    l_records = secs["l"]
    for i, r in enumerate(l_records):
        name = payload(r).split(" ", 1)[0]
        if name in copy:
            l_records[i] = sign(f"{name} {copy[name]}")


def dump(version, sections):
    out = [version]
    for letter, records in sections:
        out += [f"#[{letter}"] + records + [sign(f"{letter}]# {len(records)}")]
    return "\n".join(out + ["#[end]#"]) + "\n"


def main():
    f1, f2, f2_factory, out_dir = sys.argv[1:5]
    os.makedirs(out_dir, exist_ok=True)
    files = {}
    for tag, path in (("f1", f1), ("f2", f2), ("f2-factory", f2_factory)):
        version, sections = split(path)
        short = [(l, shorten(l, r, version)) for l, r in sections]
        agree_with_m(short)
        for letter, records in short:
            files[f"seed-{tag}-{letter}.txt"] = dump(version, [(letter, records)])
        rest = [s for s in short if s[0] != "f"]
        if len(rest) > 1:
            files[f"seed-{tag}-all-but-f.txt"] = dump(version, rest)
        if tag == "f2":  # corrupt variants without the long named sections: small and fast
            base = dump(version, [s for s in short if s[0] not in "fl"])
    # Corrupt variants of the format-2 dump: one per structural line kind and kind of damage.
    files["seed-f2-hemg.txt"] = base
    lines = base.splitlines()
    def variant(name, edit):
        files[f"seed-f2-corrupt-{name}.txt"] = "\n".join(edit(list(lines))) + "\n"
    def at(pred):
        return next(i for i, l in enumerate(lines) if pred(l))
    m_begin, m_end = at(lambda l: l == "#[m"), at(lambda l: l.startswith("m]#"))
    g_begin = at(lambda l: l == "#[g")
    first_m = m_begin + 19  # the first sample record (18 header records in format 2)
    variant("begin-case", lambda ls: ls[:m_begin] + ["#[M"] + ls[m_begin + 1:])
    variant("begin-space", lambda ls: ls[:m_begin] + ["#[m "] + ls[m_begin + 1:])
    variant("end-case", lambda ls: ls[:m_end] + [ls[m_end].replace("m]#", "M]#")] + ls[m_end + 1:])
    variant("end-no-count", lambda ls: ls[:m_end] + ["m]#"] + ls[m_end + 1:])
    variant("end-missing", lambda ls: ls[:m_end] + ls[m_end + 1:])
    variant("end-bad-count", lambda ls: ls[:m_end] + [sign("m]# 3")] + ls[m_end + 1:])
    variant("version-damaged", lambda ls: ["#[bbx 2]"] + ls[1:])
    variant("version-3", lambda ls: ["#[bbx 3]#"] + ls[1:])
    variant("version-missing", lambda ls: ls[1:])
    variant("end-marker-damaged", lambda ls: ls[:-1] + ["#[End]#"])
    variant("end-marker-missing", lambda ls: ls[:-1])
    variant("after-end", lambda ls: ls + ["#[m", ls[first_m]])
    variant("record-outside", lambda ls: ls[:g_begin] + [ls[first_m]] + ls[g_begin:])
    variant("record-bad-crc", lambda ls: ls[:first_m] + [ls[first_m][:-4] + "0000"] + ls[first_m + 1:])
    variant("record-no-crc", lambda ls: ls[:first_m] + [payload(ls[first_m])] + ls[first_m + 1:])
    variant("header-bad-value", lambda ls: ls[:m_begin + 1] + [sign("sample_period_us x")] + ls[m_begin + 2:])
    variant("duplicated-section", lambda ls: ls[:g_begin] + ls[m_begin:m_end + 1] + ls[g_begin:])
    variant("unknown-section", lambda ls: ls[:g_begin] + ["#[x", "hello *0000", sign("x]# 1")] + ls[g_begin:])
    variant("crlf", lambda ls: [l + "\r" for l in ls])
    variant("truncated", lambda ls: ls[:first_m] + [ls[first_m][:20]])
    variant("console-inside", lambda ls: ls[:first_m] + ["#I console text"] + ls[first_m:])
    for name, text in sorted(files.items()):
        assert len(text) <= 4096, (name, len(text))
        with open(os.path.join(out_dir, name), "w", encoding="ascii", newline="") as f:
            f.write(text)


if __name__ == "__main__":
    main()
