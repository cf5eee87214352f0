# pronk.Preset: parameters by their file names, checked as the loader checks a file, and
# errors with the CLI's messages.
import json
import shutil

import pytest

from conftest import PRESETS, cli_error


def test_error_is_a_runtime_error(pronk):
    assert issubclass(pronk.Error, RuntimeError)


def test_values_are_the_files(pronk):
    p = pronk.load_preset(PRESETS / "trot.json")
    text = json.loads((PRESETS / "trot.json").read_text())
    assert p["gait.duty_fore"] == text["gait"]["duty_fore"]
    assert p["motion.swing_apex_m"] == text["motion"]["swing_apex_m"]
    assert p["motion.hip_height_fore_knots[2]"] == text["motion"]["hip_height_fore_knots"][2]
    names = p.names()
    assert "gait.duty_fore" in names and "control.vmc.kp_pitch" in names
    assert len(names) == len(set(names)) == len(p)
    assert p.to_dict()["gait.cycle_fore_s"] == text["gait"]["cycle_fore_s"]
    assert "gait.duty_fore" in p and "gait.no_such" not in p


def test_set_and_save_round_trip(pronk, tmp_path):
    p = pronk.load_preset(str(PRESETS / "trot.json"))
    p["gait.duty_fore"] = 0.3
    p["gait.duty_hind"] = 0.3
    assert p["gait.duty_fore"] == 0.3
    out = tmp_path / "edited.json"
    p.save(out)
    assert json.loads(out.read_text())["gait"]["duty_fore"] == 0.3
    again = pronk.load_preset(out)
    assert again == p
    assert not list(tmp_path.glob(".*")), "the atomic write left a temporary file"


def test_copy_is_independent(pronk):
    p = pronk.load_preset(PRESETS / "trot.json")
    q = p.copy()
    q["gait.duty_fore"] = 0.6
    assert p["gait.duty_fore"] == 0.5 and q["gait.duty_fore"] == 0.6


def test_out_of_range_value_has_the_loaders_message(pronk, tmp_path):
    path = tmp_path / "trot.json"
    shutil.copy(PRESETS / "trot.json", path)
    p = pronk.load_preset(path)
    with pytest.raises(pronk.Error) as raised:
        p["gait.duty_fore"] = 1.5
    assert p["gait.duty_fore"] == 0.5, "a rejected value must not be kept"
    # The same value in the file: what pronk eval says of it.
    text = json.loads(path.read_text())
    text["gait"]["duty_fore"] = 1.5
    path.write_text(json.dumps(text))
    assert str(raised.value) == cli_error("eval", "--preset", path)
    assert "gait.duty_fore is 1.5, expected a value in" in str(raised.value)


def test_unknown_name_and_missing_file(pronk, tmp_path):
    p = pronk.load_preset(PRESETS / "trot.json")
    with pytest.raises(pronk.Error, match="gait.duty_front is not a known field"):
        p["gait.duty_front"]
    with pytest.raises(pronk.Error):
        p["gait.duty_front"] = 0.3
    missing = tmp_path / "missing.json"
    with pytest.raises(pronk.Error) as raised:
        pronk.load_preset(missing)
    assert str(raised.value) == cli_error("eval", "--preset", missing)


def test_ranges(pronk):
    p = pronk.load_preset(PRESETS / "trot.json")
    r = p.range("gait.duty_fore")
    assert r["lower"] == 0.0 and r["upper"] == 1.0 and r["lower_open"] and not r["upper_open"]
    assert r["text"] == "(0, 1]"


def test_paths_are_str_or_pathlike(pronk, tmp_path):
    p = pronk.load_preset(str(PRESETS / "trot.json"))
    assert pronk.load_preset(PRESETS / "trot.json") == p
    p.save(tmp_path / "a.json")
    p.save(str(tmp_path / "b.json"))
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text() == p.to_json()
    with pytest.raises(TypeError):
        pronk.load_preset(42)
