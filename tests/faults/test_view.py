"""physcan view refuses what is not a behavior model, before serving anything."""
from __future__ import annotations

from faults_helpers import assert_clean_exit_2, run_physcan


def test_view_of_a_text_file_exits_2_and_serves_nothing(tmp_path):
    (tmp_path / "secret.txt").write_text("password=hunter2")
    run = run_physcan("view", tmp_path / "secret.txt", "--no-browser")
    assert_clean_exit_2(run, "secret.txt", "a binary glTF (.glb)")
    assert "http://" not in run.output


def test_view_of_a_missing_file_exits_2(tmp_path):
    run = run_physcan("view", tmp_path / "none.glb", "--no-browser")
    assert_clean_exit_2(run, "none.glb", "no such file")
