#!/usr/bin/python3
"""The work gate cannot rot into a pass: a test-only kernel (`selftest-seed`, the seed) built plain and with
about 10% more work (gates_probe_plain, gates_probe_heavy: a compile-time switch of work_probe.cpp).
Against a baseline the plain probe writes, the plain probe passes with every row unmoved (the counts are
deterministic) and the heavy one fails on the census and, under Valgrind, on both instruction rows.

usage: work_selftest.py STRAPBENCH PLAIN_PROBE HEAVY_PROBE census|valgrind
"""
import json
import os
import subprocess
import sys
import tempfile

strapbench, plain, heavy, mode = sys.argv[1:5]
census_only = ["--census-only"] if mode == "census" else []

if mode == "valgrind":
    info = subprocess.run([plain, "--info"], capture_output=True, text=True, check=True).stdout.split()
    lanes = int(info[info.index("lanes") + 1])
    if lanes >= 8:
        print("skipped: this build's probe uses AVX-512, which Valgrind 3.19 cannot decode "
              "(the release-v3 build runs this test)")
        sys.exit(77)


def gate(probe, *extra):
    cmd = [strapbench, "gate", "work", "--probe", probe, "--kernels", "selftest-seed", *census_only, *extra]
    p = subprocess.run(cmd, capture_output=True, text=True)
    print("$", " ".join(cmd), "->", p.returncode)
    print(p.stdout, p.stderr, sep="")
    return p


with tempfile.TemporaryDirectory() as d:
    base, out = os.path.join(d, "work.json"), os.path.join(d, "out.json")
    assert gate(plain, "--baseline", base, "--update").returncode == 0
    rows = {(r["item"], r["metric"]): r["value"] for r in json.load(open(base))["rows"]}
    flops = rows[("census", "flops")]
    assert flops > 500, rows
    if mode == "valgrind":
        instr = {k: v for k, v in rows.items() if k[1] == "Ir_per_vstep"}
        assert len(instr) == 2 and all(v > flops / 4 for v in instr.values()), instr

    p = gate(plain, "--baseline", base, "--json", out)
    assert p.returncode == 0, "the unchanged probe passes"
    verdict = json.load(open(out))
    assert verdict["status"] == "pass" and verdict["moved"] == [], verdict  # not one row moved, even by 0.01%
    assert verdict["compared"] == len(rows), verdict

    p = gate(heavy, "--baseline", base, "--json", out)
    assert p.returncode == 1, "10% more work fails the gate"
    verdict = json.load(open(out))
    regressed = {(m["baseline"]["item"].split("@")[0], m["baseline"]["metric"]): m["ratio"]
                 for m in verdict["moved"] if m["change"] == "REGRESSION"}
    # 62 more flops than the seed's 644 (a normalization, a DCM from the quaternion, an average): 9.6%.
    assert 1.08 < regressed[("census", "flops")] < 1.13, regressed
    if mode == "valgrind":
        for path in ("scalar", "batched"):
            assert 1.04 < regressed[(path, "Ir_per_vstep")] < 1.25, regressed
        # --census-only --update rewrites the census rows and leaves the instruction rows it did not measure.
        census_only.append("--census-only")
        assert gate(heavy, "--baseline", base, "--update").returncode == 0
        after = {(r["item"], r["metric"]): r["value"] for r in json.load(open(base))["rows"]}
        assert after[("census", "flops")] == 706 and all(after[k] == v for k, v in instr.items()), after
print("ok")
