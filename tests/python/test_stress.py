# pronk.stress against `pronk stress --json` of the built executable.
import json

import pytest

from conftest import PRESETS, cli_error, run_cli


def test_stress_is_pronk_stresss(pronk):
    preset = str(PRESETS / "walking_trot.json")
    report = pronk.stress(preset, seconds=1.0, seeds=1, only=["nominal", "noise_seed_1"], threads=2)
    rc, out, err = run_cli("stress", "--preset", preset, "--seconds", 1.0, "--seeds", 1, "--only",
                           "nominal,noise_seed_1", "--threads", 2, "--json")
    assert rc == 0, err
    assert report == json.loads(out)
    assert [s["name"] for s in report["scenarios"]] == ["nominal", "noise_seed_1"]
    assert report["total"] == 2


def test_severity_is_the_clis(pronk):
    preset = str(PRESETS / "stand.json")
    report = pronk.stress(preset, seconds=1.0, seeds=0, only=["step_up_5cm", "payload_3kg"], severity=2, threads=2)
    rc, out, err = run_cli("stress", "--preset", preset, "--seconds", 1.0, "--seeds", 0, "--only",
                           "step_up_5cm,payload_3kg", "--severity", 2, "--threads", 2, "--json")
    assert rc == 0, err
    assert report == json.loads(out)
    assert report["severity"] == 2
    assert [s["name"] for s in report["scenarios"]] == ["step_up_10cm", "payload_6kg"]


def test_errors_are_the_clis(pronk):
    preset = str(PRESETS / "walking_trot.json")
    with pytest.raises(pronk.Error) as raised:
        pronk.stress(preset, only=["no_such_scenario"])
    assert str(raised.value) == cli_error("stress", "--preset", preset, "--only", "no_such_scenario")
    with pytest.raises(pronk.Error) as raised:
        pronk.stress(preset, seconds=0.5)
    assert str(raised.value) == cli_error("stress", "--preset", preset, "--seconds", 0.5)
    with pytest.raises(pronk.Error) as raised:
        pronk.stress(preset, severity=9)
    assert str(raised.value) == cli_error("stress", "--preset", preset, "--severity", 9)
