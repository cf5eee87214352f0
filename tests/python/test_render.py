# pronk.render against `pronk render` of the built executable: the same picture, the
# same checks of the options.
import pytest

from conftest import PRESETS, cli_error, run_cli

PRESET = str(PRESETS / "walking_trot.json")


def test_the_snapshot_is_pronk_renders(pronk, tmp_path):
    ours, theirs = tmp_path / "py.png", tmp_path / "cli.png"
    # Two drawing threads here, the CLI's default (one per core) there: the same bytes.
    summary = pronk.render(PRESET, snapshot=ours, seconds=0.4, size="96x64", fps=10, snapshot_msaa=0, threads=2)
    rc, _, err = run_cli("render", "--preset", PRESET, "--snapshot", theirs, "--seconds", 0.4, "--size", "96x64",
                         "--fps", 10, "--snapshot-msaa", 0, "--quiet")
    assert rc == 0, err
    assert summary["frames"] == 4 and summary["width"] == 96 and summary["height"] == 64
    assert summary["snapshot_frame"] == 3
    data = ours.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data == theirs.read_bytes()


def test_an_edited_preset_renders_its_own_robot(pronk, tmp_path):
    p = pronk.load_preset(PRESET)
    before = tmp_path / "before.png"
    pronk.render(p, snapshot=before, seconds=0.6, size="96x64", fps=10, snapshot_msaa=0)
    p["motion.hip_height_fore_m"] = p["motion.hip_height_fore_m"] - 0.06
    after = tmp_path / "after.png"
    pronk.render(p, snapshot=after, seconds=0.6, size="96x64", fps=10, snapshot_msaa=0)
    assert before.read_bytes() != after.read_bytes()


def test_errors_are_the_clis(pronk, tmp_path):
    out = tmp_path / "x.png"
    with pytest.raises(pronk.Error) as raised:
        pronk.render(PRESET, snapshot=out, size="12x12")
    assert str(raised.value) == cli_error("render", "--preset", PRESET, "--snapshot", out, "--size", "12x12")
    with pytest.raises(pronk.Error) as raised:
        pronk.render(PRESET)
    assert str(raised.value) == cli_error("render", "--preset", PRESET)
    with pytest.raises(pronk.Error) as raised:
        pronk.render(PRESET, snapshot=out, threads=-1)
    assert str(raised.value) == cli_error("render", "--preset", PRESET, "--snapshot", out, "--threads", -1)
    assert not out.exists()
