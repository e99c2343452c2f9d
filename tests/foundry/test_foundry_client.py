"""The client commands end to end: ``physcan foundry user add / submit --wait / status /
list / download / cancel`` against a live server and a real worker process (SQLite)."""
from __future__ import annotations

import json
import time

import pytest
from typer.testing import CliRunner

from physcan.cli import app
from physcan.foundry.client import FoundryClient, FoundryError

pytestmark = pytest.mark.parametrize("database_url", [None])     # SQLite; the API tests cover PostgreSQL


@pytest.fixture
def worker_first(foundry, workers):
    """A worker process, forked before the server thread starts (no thread's lock is copied)."""
    workers.start(foundry[0], "w1")


def _run(*args, env=None):
    result = CliRunner().invoke(app, list(map(str, args)), env=env)
    return result.exit_code, result.output


def test_cli_round_trip(worker_first, live_server, foundry, bundles, tmp_path):
    cfg, _ = foundry
    code, out = _run("foundry", "user", "add", "carol", "--data", cfg.data_dir, "--json")
    assert code == 0, out
    user = json.loads(out)
    assert user["token"].startswith("pcf_") and len(user["id"]) == 32
    env = {"PHYSCAN_SERVER": live_server, "PHYSCAN_TOKEN": user["token"]}
    code, out = _run("foundry", "submit", bundles["geometry"], "--wait", "--json", env=env)
    assert code == 0, out
    job = json.loads(out)
    assert job["state"] == "succeeded" and job["model_id"] and job["attempts"] == 1
    code, out = _run("foundry", "status", job["id"], "--json", env=env)
    assert json.loads(out)["model_id"] == job["model_id"]
    code, out = _run("foundry", "list", "--json", env=env)
    listed = json.loads(out)
    assert listed["id"] == user["id"] and [m["id"] for m in listed["models"]] == [job["model_id"]]
    code, out = _run("foundry", "download", job["id"], "--out", tmp_path / "g.glb", "--json", env=env)
    assert code == 0 and json.loads(out)["id"] == job["model_id"]
    from physcan.modelfile import read_model
    assert read_model(tmp_path / "g.glb").name == "template-geometry"
    code, out = _run("foundry", "status", "0" * 32, env=env)
    assert code == 2 and "no job" in out and "404" in out


def test_client_directory_bundle_and_cancel_running_job(worker_first, live_server, foundry, bundles, tmp_path):
    from physcan.bundle.template import write_template
    from physcan.foundry.users import add_user
    _, engine = foundry
    _, token = add_user(engine, "dave", quota_bytes=10 ** 8)
    with FoundryClient(live_server, token) as c:
        folder = write_template("geometry", tmp_path / "geometry.bundle")     # a directory: zipped by the client
        job = c.wait(c.submit_bundle(folder)["id"], timeout_s=60)
        assert job["state"] == "succeeded"
        seen = []
        virtual = c.submit_virtual("pot", modalities=["sound"])              # minutes of work: cancelled running
        deadline = time.monotonic() + 60
        while (state := c.job(virtual["id"])["state"]) != "running":
            assert time.monotonic() < deadline and state == "queued"
            time.sleep(0.05)
        code, out = _run("foundry", "cancel", virtual["id"], "--server", live_server, "--token", token)
        assert code == 0, out
        ended = c.wait(virtual["id"], progress=lambda f, s: seen.append(s), timeout_s=30)
        assert ended["state"] == "cancelled" and ended["model_id"] is None
        with pytest.raises(FoundryError, match="cancelled"):
            c.download(virtual["id"], tmp_path / "none.glb")
        assert not (tmp_path / "none.glb").exists()
