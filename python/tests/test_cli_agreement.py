"""The module against the CLI, bit for bit: reference, mechanize, propagate, the catalogue."""
import io

import numpy as np
import pytest

import strapbench
from conftest import init_text, load, run_cli, same_bits, save_imu, save_nav

KERNELS = ["seed", "seed-dcm", "quat2", "quat4", "quat3-rot2", "dcm4-exp3", "taylor4", "seed-position-qne"]


def test_kernels_lists_the_catalogue_in_order():
    names = run_cli("kernels", "--names").stdout.split()
    got = strapbench.kernels()
    assert [k["name"] for k in got] == names
    assert len(names) >= 30
    seed = got[0]
    assert (seed["name"], seed["samples"], seed["coning_order"], seed["sculling_order"]) == ("seed", 1, 4, 4)
    assert {k["samples"] for k in got} == {1, 2, 3, 4, 5, 8, 10, 16}  # fiter8, fiter10, fiter16: 8, 10, 16


def test_reference_equals_the_cli_files(flight):
    d, imu, truth = flight
    assert imu.shape == (600, 7) and truth.shape == (601, 10)
    assert same_bits(load(d / "imu.txt", 7), imu)
    assert same_bits(load(d / "truth.txt", 10), truth)


@pytest.mark.parametrize("kernel", KERNELS)
def test_mechanize_equals_the_cli(flight, tmp_path, kernel):
    d, imu, truth = flight
    out = tmp_path / "nav.txt"
    run_cli("mechanize", "--imu", d / "imu.txt", "--init-file", d / "truth.txt", "--kernel", kernel, "--out", out)
    nav = strapbench.mechanize(imu, truth, kernel)
    n = strapbench.kernels()[[k["name"] for k in strapbench.kernels()].index(kernel)]["samples"]
    assert nav.shape == (1 + 600 // n, 10)
    assert same_bits(load(out, 10), nav)
    assert same_bits(nav[0], truth[0])
    # and it navigates: a metre-level error over 3 s of flight would be a wrong layout, not an algorithm
    assert abs(nav[-1, 3] - truth[600 // n * n, 3]) < 1e-3


@pytest.mark.parametrize("kernel,order,threads", [("seed", "vehicle", 1), ("quat4", "epoch", 2),
                                                  ("dcm4-exp3", "vehicle", 2), ("taylor4", "vehicle", 1)])
def test_propagate_shared_stream_equals_the_cli(flight, kernel, order, threads):
    d, imu, truth = flight
    p = run_cli("propagate", "--init", init_text(truth[0]), "--n", 19, "--imu", d / "imu.txt", "--kernel", kernel,
                "--order", order, "--threads", threads, "--block", 7)
    finals = strapbench.propagate(imu, truth[0], kernel, n=19, order=order, threads=threads, block=7)
    assert finals.shape == (19, 10)
    assert same_bits(load(io.StringIO(p.stdout), 10), finals)
    # every vehicle the same, and the same as one vehicle through the scalar path
    nav = strapbench.mechanize(imu, truth, kernel)
    assert same_bits(finals, np.repeat(nav[-1:], 19, axis=0))


def test_propagate_one_stream_per_vehicle_equals_the_cli(flight, tmp_path):
    d, imu, truth = flight
    v = 11
    inits = np.repeat(truth[:1], v, axis=0)
    inits[:, 1] += np.linspace(-20, 20, v)  # latitudes
    inits[:, 9] += np.linspace(0, 300, v)  # headings
    streams = np.repeat(imu[None], v, axis=0)
    streams[:, :, 1:7] *= (1 + 1e-3 * np.arange(v))[:, None, None]
    save_nav(tmp_path / "fleet.nav", inits)
    for i in range(v):
        save_imu(tmp_path / f"imu_{i}.txt", streams[i])
    p = run_cli("propagate", "--init-file", tmp_path / "fleet.nav", "--imu-each", tmp_path / "imu_{}.txt",
                "--kernel", "quat2")
    finals = strapbench.propagate(streams, inits, "quat2")
    assert same_bits(load(io.StringIO(p.stdout), 10), finals)
    for i in (0, 5, 10):  # vehicle i is its own stream from its own start
        assert same_bits(finals[i], strapbench.mechanize(streams[i], inits[i], "quat2")[-1])


def test_propagate_non_finite_vehicle_is_named_as_by_the_cli(flight, tmp_path):
    d, imu, truth = flight
    bad = imu.copy()
    # dvel_x 8e305 m/s per 5 ms sample: 1.6e308 m/s2, inside a --max-accel of 1.7e308 (the CLI bounds each
    # sample; the module's propagate takes increments as they are), and v_N overflows after ~225 samples.
    bad[:, 4] = 8e305
    path = save_imu(tmp_path / "bad.txt", bad)
    p = run_cli("propagate", "--init", init_text(truth[0]), "--n", 3, "--imu", path, "--max-accel", "1.7e308",
                check=False)
    assert p.returncode == 1, p.stderr
    cli = p.stderr.strip().splitlines()[-1].split("propagate: ", 1)[1]
    with pytest.raises(strapbench.NonFiniteError) as e:
        strapbench.propagate(bad, truth[0], n=3)
    # The same count and list; the CLI goes on with where it found the first, the module with how to
    # get the states anyway.
    assert cli.split(";")[0] == str(e.value).split(" (")[0]
    finals = strapbench.propagate(bad, truth[0], n=3, allow_nonfinite=True)
    assert not np.isfinite(finals).all()
