# pronk.rollout against `pronk eval` of the built executable: the same metrics document,
# the trace's columns and values, the same errors; and the GIL released while it runs.
import csv
import json
import threading
import time

import numpy as np
import pytest

from conftest import PRESETS, cli_error, run_cli

SECONDS = 1.5


def without_wall_clock(metrics):
    m = dict(metrics)
    del m["real_time_factor"]   # wall time: the one field that is not a function of the preset
    return m


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    trace = tmp_path_factory.mktemp("eval") / "trace.csv"
    rc, out, err = run_cli("eval", "--preset", PRESETS / "walking_trot.json", "--seconds", SECONDS, "--json",
                           "--trace", trace)
    assert rc == 0, err
    with open(trace) as f:
        rows = list(csv.reader(f))
    return json.loads(out), rows


@pytest.fixture(scope="module")
def py_run(pronk):
    return pronk.rollout(PRESETS / "walking_trot.json", seconds=SECONDS, trace=True)


def test_metrics_are_pronk_evals(py_run, cli_run):
    metrics, _ = py_run
    expected, _ = cli_run
    assert list(metrics) == list(expected), "the same keys in the same order"
    assert without_wall_clock(metrics) == without_wall_clock(expected)
    assert not metrics["fell"] and metrics["seconds"] == pytest.approx(SECONDS)
    assert metrics["real_time_factor"] > 0


def test_trace_is_the_csv_at_full_precision(py_run, cli_run):
    _, trace = py_run
    _, rows = cli_run
    header, body = rows[0], rows[1:]
    assert list(trace) == header
    assert all(isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (len(body),)
               for a in trace.values())
    table = np.array(body, dtype=float)
    for k, name in enumerate(header):
        np.testing.assert_allclose(trace[name], table[:, k], rtol=1e-5, atol=1e-12, err_msg=name)
    t = trace["time_s"]
    assert np.all(np.diff(t) > 0)


def test_without_trace_the_metrics_are_the_same(pronk, py_run):
    metrics, trace = pronk.rollout(pronk.load_preset(PRESETS / "walking_trot.json"), seconds=SECONDS)
    assert trace is None
    assert without_wall_clock(metrics) == without_wall_clock(py_run[0])


def test_an_edited_preset_rolls_out_as_its_file(pronk, tmp_path):
    p = pronk.load_preset(PRESETS / "walking_trot.json")
    p["gait.duty_fore"] = p["gait.duty_fore"] + 0.05
    path = tmp_path / "edited.json"
    p.save(path)
    metrics, _ = pronk.rollout(p, seconds=1.0)
    rc, out, err = run_cli("eval", "--preset", path, "--seconds", 1.0, "--json")
    assert rc == 0, err
    assert without_wall_clock(metrics) == without_wall_clock(json.loads(out))
    original, _ = pronk.rollout(PRESETS / "walking_trot.json", seconds=1.0)
    planned = metrics["legs"]["LF"]["planned_duty_factor"]
    assert planned != original["legs"]["LF"]["planned_duty_factor"]
    assert planned == pytest.approx(p["gait.duty_fore"])


def test_errors_are_the_clis(pronk):
    with pytest.raises(pronk.Error) as raised:
        pronk.rollout(PRESETS / "trot.json", seconds=0)
    assert str(raised.value) == cli_error("eval", "--preset", PRESETS / "trot.json", "--seconds", 0)
    with pytest.raises(pronk.Error) as raised:
        pronk.rollout(PRESETS / "trot.json", seconds=1, engine="ode")
    assert str(raised.value) == cli_error("eval", "--preset", PRESETS / "trot.json", "--seconds", 1, "--engine", "ode")


def test_the_engine_keyword_is_pronk_evals_engine_option(pronk):
    rc, out, err = run_cli("eval", "--preset", PRESETS / "walking_trot.json", "--seconds", 1, "--engine", "mujoco",
                           "--json")
    assert rc == 0, err
    in_mujoco, _ = pronk.rollout(PRESETS / "walking_trot.json", seconds=1, engine="mujoco")
    in_bullet, _ = pronk.rollout(PRESETS / "walking_trot.json", seconds=1)
    assert without_wall_clock(in_mujoco) == without_wall_clock(json.loads(out))
    assert in_mujoco["body_height_m"] != in_bullet["body_height_m"], "another engine, another roll-out"


def test_the_gil_is_released_during_a_rollout(pronk):
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        start = time.monotonic()
        # 10 s of gait: long enough (about 0.4 s here unloaded, 40 ms for 1 s) that a
        # ticker held off by the GIL would miss dozens of its 5 ms ticks.
        pronk.rollout(PRESETS / "trot.json", seconds=10.0)
        end = time.monotonic()
    finally:
        done.set()
        t.join()
    during = [x for x in ticks if start < x < end]
    # Holding the GIL, the roll-out would stop the ticker for its whole length.
    assert end - start > 0.1, "the roll-out was too short to tell"
    assert len(during) >= 10, f"{len(during)} ticks in {end - start:.2f} s"


def test_the_issues_check_from_a_shell(tmp_path):
    """Issue 15's check as a user types it: PYTHONPATH=build/python /usr/bin/python3 -c
    "import pronk; ..." on a shipped preset prints the metrics of `pronk eval --json`."""
    import os
    import subprocess

    preset = PRESETS / "trot.json"
    script = ("import json, pronk; m, _ = pronk.rollout(%r, seconds=2); print(json.dumps(m))" % str(preset))
    env = dict(os.environ, PYTHONPATH=os.environ["PYTHONPATH"])
    p = subprocess.run(["/usr/bin/python3", "-c", script], capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    rc, out, err = run_cli("eval", "--preset", preset, "--seconds", 2, "--json")
    assert rc == 0, err
    assert without_wall_clock(json.loads(p.stdout)) == without_wall_clock(json.loads(out))


def test_another_robot_rolls_out_as_pronk_eval_runs_it(pronk):
    """robot= is --robot; without it the preset's own "robot" field (presets/a1/) picks the A1."""
    start = PRESETS / "a1" / "trot_start.json"
    rc, out, err = run_cli("eval", "--preset", start, "--robot", "a1", "--seconds", 1, "--json")
    assert rc == 0, err
    expected = json.loads(out)
    by_keyword, _ = pronk.rollout(start, seconds=1, robot="a1")
    by_field, _ = pronk.rollout(start, seconds=1)
    assert without_wall_clock(by_keyword) == without_wall_clock(expected)
    assert without_wall_clock(by_field) == without_wall_clock(expected)
    # The same gait on StarlETH is a different roll-out (its body is 0.29 m high on the A1).
    on_starleth, _ = pronk.rollout(start, seconds=1, robot="starleth")
    assert on_starleth["body_height_m"] != expected["body_height_m"]
    assert expected["body_height_m"][1] < 0.32
    with pytest.raises(pronk.Error) as raised:
        pronk.rollout(start, seconds=1, robot="no_such_robot")
    assert str(raised.value) == cli_error("eval", "--preset", start, "--robot", "no_such_robot", "--seconds", 1)
