# pronk.optimize against `pronk optimize` of the built executable: the same search (same
# best preset, same history), a callback per generation that can stop it, and errors.
import csv

import numpy as np
import pytest

from conftest import PRESETS, cli_error, run_cli

PRESET = str(PRESETS / "walking_trot.json")
FREE = ["control.vmc.kp_pitch=50,800", "control.vmc.kd_pitch=1,40"]
EVALS = 12   # two generations of 6


def test_the_search_is_pronk_optimizes(pronk, tmp_path):
    reports = []
    result = pronk.optimize(PRESET, evals=EVALS, seconds=0.5, free=FREE, threads=2, callback=reports.append)
    out, history = tmp_path / "best.json", tmp_path / "h.csv"
    args = ["--preset", PRESET, "--evals", EVALS, "--seconds", 0.5, "--threads", 2, "--out", out, "--history",
            history, "--quiet"]
    for f in FREE:
        args += ["--free", f]
    rc, _, err = run_cli("optimize", *args)
    assert rc == 0, err

    # One report per generation, counting up to the budget.
    assert [r["generation"] for r in reports] == [1, 2]
    assert [r["evaluations"] for r in reports] == [6, 12]
    assert reports[-1]["budget"] == EVALS and reports[-1]["finished"]
    assert not result["stopped_by_callback"]
    assert result["evaluations"] == EVALS and result["generations"] == 2

    # The same best preset as the CLI wrote (all but the date of its provenance).
    cli_best = pronk.load_preset(out)
    best = result["preset"]
    assert best.to_dict() == cli_best.to_dict()
    assert best["control.vmc.kp_pitch"] != pronk.load_preset(PRESET)["control.vmc.kp_pitch"]
    assert result["best_cost"] <= result["start_cost"] + 1e-12
    assert result["free"] == ["control.vmc.kp_pitch", "control.vmc.kd_pitch"]

    # The same history, column by column (the CSV keeps 10 digits).
    with open(history) as f:
        rows = list(csv.DictReader(f))
    h = result["history"]
    assert len(rows) == EVALS and len(h["cost"]) == EVALS
    for name in ["evaluation", "generation", "cost", "control.vmc.kp_pitch", "control.vmc.kd_pitch"]:
        np.testing.assert_allclose(h[name], [float(r[name]) for r in rows], rtol=1e-9, err_msg=name)
    assert result["best_cost"] == pytest.approx(min(h["cost"]), rel=1e-12)


def test_a_callback_returning_false_stops_after_its_generation(pronk):
    seen = []

    def once(report):
        seen.append(report["generation"])
        return False

    result = pronk.optimize(PRESET, evals=EVALS, seconds=0.5, free=FREE, threads=2, callback=once)
    assert seen == [1]
    assert result["stopped_by_callback"] and result["generations"] == 1 and result["evaluations"] == 6
    assert len(result["history"]["cost"]) == 6


def test_a_raising_callback_stops_and_propagates(pronk):
    calls = []

    def fail(report):
        calls.append(report)
        raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        pronk.optimize(PRESET, evals=EVALS, seconds=0.5, free=FREE, threads=2, callback=fail)
    assert len(calls) == 1


def test_errors_are_the_clis(pronk):
    with pytest.raises(pronk.Error) as raised:
        pronk.optimize(PRESET, evals=4, free=["gait.no_such_thing"])
    assert str(raised.value) == cli_error("optimize", "--preset", PRESET, "--free", "gait.no_such_thing", "--evals", 4)
    with pytest.raises(pronk.Error) as raised:
        pronk.optimize(PRESETS / "trot.json", evals=4)
    assert str(raised.value) == cli_error("optimize", "--preset", PRESETS / "trot.json", "--evals", 4)
