"""--out: checked before any work, one writer at a time, no leftovers after a SIGKILL and a
rerun, nothing left by a failed run (physcan/outdir.py and its callers in the CLI)."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from faults_helpers import assert_clean_exit_2, listing, run_physcan, run_physcan_readonly

from physcan.outdir import OutputError, claim_output

KILLABLE = Path(__file__).with_name("killable.py")


def test_a_read_only_out_exits_2_before_any_work_and_writes_nothing(tmp_path, sound_model):
    ro = tmp_path / "ro"
    ro.mkdir()
    commands = {"fit": ["fit", "no-such.bundle", "--out", ro / "m.glb"],
                "scan": ["scan", "block", "--out", ro / "scan"],
                "report": ["report", sound_model, "--out", ro / "report"],
                "render": ["render", sound_model, "--impact", "0", "--out", ro / "tap.wav"]}
    for name, run in zip(commands, run_physcan_readonly(ro, commands.values())):
        # fit names the output, not the missing bundle: the output was checked first
        assert_clean_exit_2(run, f"output {ro}", "allowed: a path in a directory you can write")
        assert "Read-only file system" in run.output or "Permission denied" in run.output, name
    assert listing(ro) == []


def test_an_out_subfolder_under_a_file_exits_2_and_writes_nothing(tmp_path):
    (tmp_path / "notes.txt").write_text("a file, not a folder")
    proc = run_physcan("fit", "no-such.bundle", "--out", tmp_path / "notes.txt" / "sub" / "m.glb")
    assert_clean_exit_2(proc, "notes.txt is not a directory")
    assert listing(tmp_path) == ["notes.txt"]


def test_an_out_model_that_is_a_directory_exits_2(tmp_path):
    (tmp_path / "m.glb").mkdir()
    proc = run_physcan("fit", "no-such.bundle", "--out", tmp_path / "m.glb")
    assert_clean_exit_2(proc, "m.glb: is a directory")
    assert listing(tmp_path) == ["m.glb"]


def test_a_second_writer_is_told_the_pid_of_the_first(tmp_path):
    with claim_output(tmp_path / "out", is_dir=True):     # flock: a second open conflicts too
        run = run_physcan("scan", "block", "--out", tmp_path / "out")
        assert_clean_exit_2(run, f"in use by PID {os.getpid()}", "one writer per output at a time")
    assert listing(tmp_path / "out") == []


def test_a_failed_scan_removes_the_out_it_created(tmp_path):
    proc = run_physcan("scan", "block", "--out", tmp_path / "new" / "out", "--geometry", "nonsense")
    assert_clean_exit_2(proc, "geometry='nonsense'")
    assert listing(tmp_path) == []


def test_a_failed_scan_leaves_an_existing_out_as_it_was(tmp_path):
    (tmp_path / "keep.txt").write_text("mine")
    proc = run_physcan("scan", "block", "--out", tmp_path, "--geometry", "nonsense")
    assert_clean_exit_2(proc, "geometry='nonsense'")
    assert listing(tmp_path) == ["keep.txt"]


def _kill_midway(mode: str, out: Path) -> None:
    proc = subprocess.Popen([sys.executable, str(KILLABLE), mode, str(out)], stdout=subprocess.PIPE,
                            text=True, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    try:
        lines = iter(proc.stdout.readline, "")      # progress bars may print first
        assert any(line.strip() == "MIDWAY" for line in lines)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()


def test_a_fit_killed_mid_write_leaves_leftovers_that_the_next_run_removes(tmp_path):
    out = tmp_path / "models" / "m.glb"
    _kill_midway("fit", out)
    left = listing(out.parent)
    assert ".m.glb.lock" in left and any(n.startswith(".m.glb.") and n.endswith(".tmp") for n in left), left
    proc = run_physcan("fit", tmp_path / "no-such.bundle", "--out", out)   # a rerun, failing itself
    assert_clean_exit_2(proc, "no-such.bundle")
    assert listing(out.parent) == []


def test_a_scan_killed_mid_bundle_leaves_a_folder_that_the_next_run_removes(tmp_path):
    out = tmp_path / "scan"
    _kill_midway("scan", out)
    left = listing(out)
    assert any(n.startswith(".block.bundle.") and n.endswith(".tmp") for n in left), left
    proc = run_physcan("scan", "block", "--out", out, "--geometry", "nonsense")
    assert_clean_exit_2(proc, "geometry='nonsense'")
    assert listing(out) == []


def test_leftovers_of_other_names_are_not_touched(tmp_path):
    mine, theirs = tmp_path / ".m.glb.abcd1234.tmp", tmp_path / ".other.glb.abcd1234.tmp"
    mine.write_bytes(b"x")
    theirs.write_bytes(b"x")
    (tmp_path / ".m.glb.notmine.tmp").write_bytes(b"x")   # not a mkstemp name: 7 characters
    with claim_output(tmp_path / "m.glb") as claim:
        assert claim.removed == [mine]
    assert listing(tmp_path) == [".m.glb.notmine.tmp", ".other.glb.abcd1234.tmp"]


def test_claim_on_a_file_where_a_directory_is_wanted_raises(tmp_path):
    (tmp_path / "out").write_text("x")
    with pytest.raises(OutputError, match="exists and is not a directory"):
        with claim_output(tmp_path / "out", is_dir=True):
            pass


def test_an_os_error_in_a_command_exits_2_with_the_file_named(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    import physcan.modelfile
    from physcan.cli import app

    def refuse(*a, **kw):
        raise FileExistsError(17, "File exists", str(tmp_path / "x.glb"))

    monkeypatch.setattr(physcan.modelfile, "read_model", refuse)
    result = CliRunner().invoke(app, ["info", str(tmp_path / "x.glb")])
    assert result.exit_code == 2
    assert f"{tmp_path / 'x.glb'}: File exists" in result.output


def test_import_sound_into_a_read_only_out_exits_2_before_reading_anything(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    command = ["bundle", "import-sound", "no-such-mesh.ply", "--tap", "no-such.wav=0",
               "--background", "no-such-room.wav", "--out", ro / "taps.bundle"]
    [run] = run_physcan_readonly(ro, [command])
    assert_clean_exit_2(run, f"output {ro / 'taps.bundle'}", "allowed: a path in a directory you can write")
    assert listing(ro) == []


def test_a_second_import_into_the_same_bundle_is_told_the_pid(tmp_path):
    out = tmp_path / "taps.bundle"
    out.mkdir()                                           # an existing bundle folder is a whole target
    with claim_output(out, whole=True):
        run = run_physcan("bundle", "import-sound", "m.ply", "--tap", "a.wav=0", "--background", "b.wav",
                          "--out", out)
        assert_clean_exit_2(run, f"in use by PID {os.getpid()}")
    assert listing(tmp_path) == ["taps.bundle"]


def test_bundle_template_into_a_bundle_in_use_exits_2(tmp_path):
    out = tmp_path / "kit.bundle"
    with claim_output(out, whole=True):
        run = run_physcan("bundle", "template", "--modality", "sound", "--out", out)
        assert_clean_exit_2(run, f"in use by PID {os.getpid()}")
    assert listing(tmp_path) == []
    run = run_physcan("bundle", "template", "--modality", "sound", "--out", out)
    assert run.returncode == 0, run.output
    assert (out / "bundle.json").is_file() and not any(p.name.endswith((".lock", ".tmp")) for p in tmp_path.iterdir())
