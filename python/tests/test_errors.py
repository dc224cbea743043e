"""Bad input raises strapbench.InputError (a ValueError) with the CLI's message: the same reason after
the place, which is the argument and 0-based row here ("imu[3]: ") and the file and line there."""
import numpy as np
import pytest

import strapbench
from conftest import cli_error, init_text, save_imu, save_nav


def reason(message):
    """The message without its place: what follows the first ': '."""
    return message.split(": ", 1)[1]


def py_error(fn, *args, **kw):
    with pytest.raises(strapbench.InputError) as e:
        fn(*args, **kw)
    assert isinstance(e.value, ValueError)
    return str(e.value)


def test_unknown_kernel(flight):
    d, imu, truth = flight
    cli = cli_error("mechanize", "--imu", d / "imu.txt", "--init-file", d / "truth.txt", "--kernel", "nope")
    assert cli == "--kernel: unknown kernel 'nope' (see `strapbench kernels`)"
    assert py_error(strapbench.mechanize, imu, truth, "nope") == "kernel" + cli[len("--kernel"):]
    cli = cli_error("propagate", "--init", init_text(truth[0]), "--imu", d / "imu.txt", "--kernel", "nope")
    assert py_error(strapbench.propagate, imu, truth[0], "nope") == "kernel" + cli[len("--kernel"):]


@pytest.mark.parametrize("case", ["time", "alias", "rate", "gap", "nan"])
def test_bad_samples(flight, tmp_path, case):
    d, imu, truth = flight
    bad = imu.copy()
    row = 5
    if case == "time":
        bad[row, 0] = bad[row - 1, 0]
    elif case == "alias":
        bad[row, 1] = 3.2  # |dtheta| >= pi in one sample
    elif case == "rate":
        bad[row, 3] = 0.5  # 0.5 rad in 5 ms: 5730 deg/s, above --max-rate-dps 3000 below
    elif case == "gap":
        bad[row:, 0] += 0.2
    else:
        bad[row, 2] = np.nan
    path = save_imu(tmp_path / "bad.txt", bad)
    cli = cli_error("mechanize", "--imu", path, "--init-file", d / "truth.txt", "--max-rate-dps", 3000)
    py = py_error(strapbench.mechanize, bad, truth, max_rate_dps=3000)
    assert cli.startswith(f"{path}:{row + 1}: ")  # line k + 1 holds row k
    assert py.startswith(f"imu[{row}]: ")
    assert reason(py) == reason(cli)
    if case in ("time", "gap", "nan"):  # what propagate checks too (it does not bound increments)
        cli = cli_error("propagate", "--init", init_text(truth[0]), "--imu", path)
        assert reason(py_error(strapbench.propagate, bad, truth[0])) == reason(cli)


@pytest.mark.parametrize("field,value", [(3, 2e5), (3, -2e4), (4, 13000.0), (1, 95.0), (9, np.inf)])
def test_bad_initial_state(flight, tmp_path, field, value):
    d, imu, truth = flight
    init = truth[0].copy()
    init[field] = value
    path = save_nav(tmp_path / "init.nav", init)
    cli = cli_error("mechanize", "--imu", d / "imu.txt", "--init-file", path)
    py = py_error(strapbench.mechanize, imu, init)
    assert py.startswith("init: ")
    assert reason(py) == reason(cli)
    cli = cli_error("propagate", "--init-file", path, "--imu", d / "imu.txt")  # "FILE: vehicle 0: h = ..."
    py = py_error(strapbench.propagate, imu, init[None])
    assert py.startswith("init: ") and cli.endswith(": " + reason(py))


def test_shape_and_dtype_are_named(flight):
    d, imu, truth = flight
    cases = [
        (strapbench.mechanize, (imu.astype(np.float32), truth), "imu", "float32 array of shape (600, 7)"),
        (strapbench.mechanize, (imu[:, :6].copy(), truth), "imu", "shape (600, 6)"),
        (strapbench.mechanize, (imu[::2], truth), "imu", "(not C-contiguous)"),
        (strapbench.mechanize, (imu.tolist(), truth), "imu", "got list"),
        (strapbench.mechanize, (imu, truth[0, :9].copy()), "init", "shape (9,)"),
        (strapbench.propagate, (imu[None, None], truth[0]), "imu", "shape (1, 1, 600, 7)"),
        (strapbench.propagate, (imu, truth[:2].astype(np.int64)), "init", "int64"),
    ]
    for fn, args, name, got in cases:
        msg = py_error(fn, *args)
        assert msg.startswith(name + ": expected a float64 C-contiguous array of shape ("), msg
        assert got in msg, msg
    msg = py_error(strapbench.propagate, np.repeat(imu[None], 3, axis=0), truth[:2])
    assert msg.startswith("imu: 3 streams for 2 vehicles")
    assert py_error(strapbench.propagate, imu, truth[:2], n=4).startswith("n: only with one initial state")
    assert py_error(strapbench.propagate, imu, truth[0], order="random") == "order: 'vehicle' or 'epoch'"


def test_reference_errors_are_the_cli_s(tmp_path):
    cli = cli_error("reference", "nosuchmotion", "--out", tmp_path)
    assert py_error(strapbench.reference, "nosuchmotion") == cli
    cli = cli_error("reference", "flight", "--rate", 0.5, "--out", tmp_path)
    assert py_error(strapbench.reference, "flight", rate=0.5) == cli


def test_unused_tail_warns(flight):
    d, imu, truth = flight
    with pytest.warns(UserWarning, match="the last 2 sample"):
        nav = strapbench.mechanize(imu[:598], truth, "quat4")
    assert nav.shape == (150, 10)
