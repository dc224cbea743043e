"""Python functions beside the catalogue: strapbench.report(..., external=) and strapbench.gate_accuracy(...)
with the CLI's rows, verdicts and files. The example function is the seed in plain Python
(examples/python_seed/seed.py): its runs score as the built-in seed's, to 1e-12 relative or the gate's
rounding floor (as the Eigen plugin's, examples/check_examples.py); without its coning term the accuracy
gate fails it against its own baseline, naming the rows. A function that raises or returns something else
is a finding of its run, never an exception of the report."""
import importlib.util
import json
import pathlib

import numpy as np
import pytest

import strapbench
from conftest import run_cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("python_seed", ROOT / "examples" / "python_seed" / "seed.py")
python_seed = importlib.util.module_from_spec(spec)
spec.loader.exec_module(python_seed)

RELATIVE = 1e-12
METRICS = ("att_rad", "heading_rad", "vel_mps", "horiz_m", "vert_m")
# The accuracy gate's rounding floor (ci/gates/include/strapbench/gates/accuracy.hpp): 4 ulp per update
# times the metric's scale (examples/check_examples.py says why these scales).
SCALE = {"att_rad": 1.0, "heading_rad": 1.0, "vel_mps": 1e3, "horiz_m": 6378137.0, "vert_m": 1e4}


def runs_of(results, name):
    index = [k["index"] for k in results["kernels"] if k["name"] == name]
    assert index, f"results.json: no kernel {name}"
    return {(r["case"], r["imu_rate"]): r for r in results["runs"] if r["kernel"] == index[0]}


def kernel_entry(results, name):
    return next(k for k in results["kernels"] if k["name"] == name)


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    d = tmp_path_factory.mktemp("report")
    line = strapbench.report(str(d), preset="quick", kernels=["seed"], plots=False,
                             external={"python-seed": python_seed.mechanize})
    assert line.startswith("wrote "), line
    return d, json.loads((d / "results.json").read_text())


def test_the_python_seed_scores_as_the_seed(quick_report):
    d, results = quick_report
    seed, mine = runs_of(results, "seed"), runs_of(results, "python-seed")
    assert set(seed) == set(mine) and len(seed) > 0
    for key, s in seed.items():
        m = mine[key]
        assert m["finite"] and "problem" not in m, m
        floor = 4 * 2.0**-52 * max(1, s["updates"])
        for metric in METRICS:
            for stat in ("max", "rms", "final"):
                x, y = s[metric][stat], m[metric][stat]
                gap = abs(x - y)
                assert gap <= RELATIVE * max(abs(x), abs(y)) or gap <= floor * SCALE[metric], (key, metric, x, y)
    k = kernel_entry(results, "python-seed")
    assert k["kind"] == "python" and k["origin"] == "python_seed.mechanize", k
    assert k["flops_per_update"] is None and "Python function" in k["flops_per_update_null_reason"]
    report = (d / "report.md").read_text()
    assert "python-seed" in report and "python" in report


def test_the_module_writes_the_clis_rows(quick_report, tmp_path):
    d, results = quick_report
    run_cli("report", "--quick", "--kernels", "seed", "--no-plots", "--out", tmp_path)
    cli = json.loads((tmp_path / "results.json").read_text())
    assert runs_of(cli, "seed") == runs_of(results, "seed")
    assert (tmp_path / "runs.csv").read_text().splitlines()[0] == (d / "runs.csv").read_text().splitlines()[0]


def test_the_gate_passes_its_own_baseline_and_fails_the_regression(tmp_path):
    base, out = tmp_path / "mine.json", tmp_path / "outcome.json"
    assert strapbench.gate_accuracy(baseline=str(base), external={"python-seed": python_seed.mechanize},
                                    update=True) == 0
    rows = json.loads(base.read_text())["rows"]
    assert rows and {r["kernel"] for r in rows} == {"python-seed"}
    assert strapbench.gate_accuracy(baseline=str(base), external={"python-seed": python_seed.mechanize},
                                    json=str(out)) == 0
    assert json.loads(out.read_text())["status"] == "pass"
    assert strapbench.gate_accuracy(baseline=str(base), external={"python-seed": python_seed.mechanize_no_coning},
                                    json=str(out)) == 1
    verdict = json.loads(out.read_text())
    assert verdict["status"] == "fail" and verdict["regressions"] > 0, verdict
    assert all(m["baseline"]["kernel"] == "python-seed" for m in verdict["moved"]), verdict["moved"][:3]
    # the coning term's rows: the attitude on the coning cases
    assert any("coning" in m["baseline"]["item"] for m in verdict["moved"]), verdict["moved"][:3]


def raises(imu, init):
    raise ValueError("no convergence")


def wrong_shape(imu, init):
    return np.zeros((len(imu), 9))


def standing(imu, init):
    """The initial state at every update's time: records that read, with large errors."""
    nav = np.tile(init, (len(imu), 1))
    nav[:, 0] = imu[:, 0]
    return nav


def nan_at_ten(imu, init):
    nav = standing(imu, init)
    nav[10, 4] = np.nan
    return nav


def skips_one(imu, init):
    return np.delete(standing(imu, init), 5, axis=0)


def test_a_failing_function_is_a_finding_of_its_runs(tmp_path):
    ext = {"raises": raises, "wrong-shape": wrong_shape, "nan-at-ten": nan_at_ten, "skips-one": skips_one,
           "standing": standing}
    strapbench.report(str(tmp_path), preset="quick", kernels=["seed"], plots=False, external=ext)
    results = json.loads((tmp_path / "results.json").read_text())
    expect = {"raises": "raised ValueError: no convergence", "wrong-shape": "expected an array of shape (M, 10)",
              "nan-at-ten": "its row 10 (t = ", "skips-one": "skipped the epoch at t = "}
    for name, words in expect.items():
        runs = runs_of(results, name)
        assert runs and all(not r["finite"] and words in r["problem"] for r in runs.values()), \
            (name, next(iter(runs.values())).get("problem"))
    assert all(r["finite"] for r in runs_of(results, "standing").values())  # wrong, but whole: scored
    assert "no convergence" in (tmp_path / "report.md").read_text()


def py_error(fn, **kw):
    with pytest.raises(strapbench.InputError) as e:
        fn(**kw)
    return str(e.value)


def test_bad_external_arguments_name_the_argument(tmp_path):
    out = str(tmp_path / "r")
    assert py_error(strapbench.report, out=out, external=[raises]).startswith("external: expected a dict")
    assert py_error(strapbench.report, out=out, external={"x": 3}) == "external['x']: not callable (int)"
    msg = py_error(strapbench.report, out=out, external={"seed": raises})
    assert "'seed'" in msg and "the catalogue" in msg and "Python function" in msg, msg
    assert py_error(strapbench.report, out=out, external={"x": raises}, samples={"y": 2}).startswith("samples: 'y'")
    assert py_error(strapbench.report, out=out, preset="huge").startswith("preset: ")
    assert py_error(strapbench.report, out=out, kernels=["nope"]).startswith("kernels: unknown kernel 'nope'")
    assert py_error(strapbench.gate_accuracy, external={"x": raises}).startswith(
        "external: give your kernels' own baseline")
    assert not (tmp_path / "r").exists()  # nothing written
    # the kernels of a call are gone after it: the same name loads again
    assert py_error(strapbench.report, out=out, external={"x": raises}, kernels=["nope"]).startswith("kernels:")
    assert py_error(strapbench.report, out=out, external={"x": raises}, kernels=["nope"]).startswith("kernels:")
