#!/usr/bin/python3
"""Writes the seed corpora (fuzz/corpus/<target>/): small valid and invalid files of each reader. Run from
anywhere; the files are checked in, so this only documents and regenerates them."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def npy(rows, cols, data=None, descr="<f8", fortran="False", shape=None, version=1):
    shape = shape if shape is not None else f"({rows}, {cols})"
    d = f"{{'descr': '{descr}', 'fortran_order': {fortran}, 'shape': {shape}, }}"
    lenb = 2 if version == 1 else 4
    pad = (64 - (6 + 2 + lenb + len(d) + 1) % 64) % 64
    d = d + " " * pad + "\n"
    head = b"\x93NUMPY" + bytes([version, 0]) + len(d).to_bytes(lenb, "little") + d.encode()
    values = data if data is not None else [float(i % 7) * 0.001 + (i // cols) * 0.005 * (i % cols == 0)
                                            for i in range(rows * cols)]
    return head + struct.pack(f"<{len(values)}d", *values)


def imu_rows(n):
    return [[0.005 * (k + 1), 1e-5, -2e-5, 3e-6, 0.01, -0.02, -0.049] for k in range(n)]


def nav_rows(n):
    return [[0.1 * k, 30.5, 114.2, 20.0, 1.0, 2.0, -0.1, 0.5, -1.0, 90.0] for k in range(n)]


def flat(rows):
    return [v for r in rows for v in r]


def text(rows, header="# header\n", sep=" "):
    return (header + "".join(sep.join(repr(v) for v in r) + "\n" for r in rows)).encode()


seeds = {
    "imu_text": {
        "valid": text(imu_rows(5)),
        "commas_crlf": text(imu_rows(3), sep=",").replace(b"\n", b"\r\n"),
        "history_t0": text([[0.0] + imu_rows(1)[0][1:]] + imu_rows(3)),
        "comments_blank": b"# c\n\n  \n" + text(imu_rows(2), header="") + b"0.02 0 0 0 0 0 0 # tail\n",
        "no_newline": text(imu_rows(2))[:-1],
        "bad_columns": b"0.005 1 2 3 4 5\n",
        "bad_number": b"0.005 1e400 0 0 0 0 0\n",
        "nan": b"0.005 nan 0 0 0 0 0\n",
        "time_back": b"0.01 0 0 0 0 0 0\n0.005 0 0 0 0 0 0\n",
        "gap": text([[t, 0, 0, 0, 0, 0, 0] for t in (0.005, 0.01, 0.015, 1.0)]),
        "implausible": b"0.005 4 0 0 0 0 0\n0.01 0 0 0 1e6 0 0\n",
        "empty": b"",
    },
    "nav_text": {
        "valid": text(nav_rows(4)),
        "commas": text(nav_rows(2), sep=","),
        "lat_91": b"0 91 0 0 0 0 0 0 0 0\n",
        "nine_columns": b"0 1 2 3 4 5 6 7 8\n",
        "comment_only": b"# nothing\n\n",
        "bad_second_line": text(nav_rows(1)) + b"0.1 x 0 0 0 0 0 0 0 0\n",
        "hex": b"0x1 0 0 0 0 0 0 0 0 0\n",
    },
    "nav_kf-gins": {
        "valid": b"2200 345600 30.5 114.2 20 1 2 -0.1 0.5 -1 90\n2200 345600.005 30.5 114.2 20 1 2 -0.1 0.5 -1 90\n",
        "rollover": b"2200 604799.995 0 0 0 0 0 0 0 0 0\n2201 0 0 0 0 0 0 0 0 0 0\n",
        "week_back": b"2201 1 0 0 0 0 0 0 0 0 0\n2200 2 0 0 0 0 0 0 0 0 0\n",
        "sow_past_week": b"2200 604800 0 0 0 0 0 0 0 0 0\n",
        "fractional_week": b"2200.5 1 0 0 0 0 0 0 0 0 0\n",
        "ten_columns": b"0 30 114 20 0 0 0 0 0 0\n",
        "lat_91": b"2200 1 91 0 0 0 0 0 0 0 0\n",
    },
    "init": {
        "valid": b"0,30.5,114.2,20,1,2,-0.1,0.5,-1,90",
        "spaces": b"0 30.5 114.2 20 1 2 -0.1 0.5 -1 90",
        "lat_91": b"0,91,0,0,0,0,0,0,0,0",
        "too_high": b"0,0,0,1e6,0,0,0,0,0,0",
        "too_fast": b"0,0,0,0,1e5,0,0,0,0,0",
        "short": b"0,1,2",
        "inf": b"0,inf,0,0,0,0,0,0,0,0",
        "empty": b"",
    },
    "param": {
        "alpha": b"alpha=1deg,omega=2Hz",
        "drive": b"speed=15m/s,ring=1.5km,meander=30m,hill_len=2000,vib_freq=12Hz,vib_accel=0.1g",
        "flight": b"speed=200,turn_accel=5m/s2,turn_period=2min,climb=1km,roll_rate=360deg/s",
        "spaces": b" lat = 45 deg , lon=-10deg, h=100 m",
        "exp": b"omega=1e-3rad/s,alpha=-2.5e-1mrad",
        "twice": b"lat=1deg,lat=2deg",
        "no_eq": b"lat",
        "unknown_unit": b"lat=1furlong",
        "out_of_range": b"lat=100deg",
        "no_number": b"lat=deg",
        "empty_items": b",,,",
    },
}
seeds["imu_npy"] = {
    "valid": npy(4, 7, flat(imu_rows(4))),
    "v2": npy(2, 7, flat(imu_rows(2)), version=2),
    "history_t0": npy(2, 7, [0.0] + imu_rows(2)[0][1:] + imu_rows(2)[1]),
    "zero_rows": npy(0, 7, []),
    "six_columns": npy(1, 6, [0.0] * 6),
    "big_endian": npy(1, 7, [0.0] * 7, descr=">f8"),
    "fortran": npy(1, 7, [0.0] * 7, fortran="True"),
    "truncated": npy(3, 7, flat(imu_rows(3)))[:-9],
    "trailing": npy(1, 7, flat(imu_rows(1))) + b"\0" * 8,
    "shape_1d": npy(1, 7, [0.0] * 7, shape="(7,)"),
    "nan": npy(1, 7, [0.005, float("nan"), 0, 0, 0, 0, 0]),
}
seeds["nav_npy"] = {
    "valid": npy(3, 10, flat(nav_rows(3))),
    "v3": npy(1, 10, flat(nav_rows(1)), version=3),
    "lat_91": npy(1, 10, [0, 91, 0, 0, 0, 0, 0, 0, 0, 0]),
    "eleven_columns": npy(1, 11, [0.0] * 11),
    "zero_rows": npy(0, 10, []),
    "huge_shape": npy(1, 10, flat(nav_rows(1)), shape="(99999999999999999, 10)"),
    "inf": npy(1, 10, [0, 0, float("inf"), 0, 0, 0, 0, 0, 0, 0]),
    "no_magic": b"NUMPY\x01\x00",
}

for target, files in seeds.items():
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for name, content in files.items():
        with open(os.path.join(d, name), "wb") as f:
            f.write(content)
