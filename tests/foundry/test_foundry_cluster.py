"""A fit spread over a real local Dask cluster (a scheduler and two workers, each a process
started by ``dask scheduler`` / ``dask worker`` as a user would) makes the very same model
bytes as a fit here; the pieces ran on both cluster workers; a cluster whose workers run other
code is refused by name; an unreachable cluster makes the foundry worker fit here instead."""
from __future__ import annotations

import dataclasses
import hashlib

import pytest

from foundry_helpers import add_user
from physcan.foundry.blobs import BlobStore
from physcan.foundry.db import Model, Upload, read_session, write_session
from physcan.foundry.queue import submit_job
from test_foundry_kill import _wait_for

ENDED = ("succeeded", "failed", "cancelled")


@pytest.fixture(scope="module")
def dask_cluster():
    from physcan.foundry.cluster import LocalProcessCluster
    with LocalProcessCluster(n_workers=2) as cluster:
        yield cluster


@pytest.fixture(scope="module")
def spread_bundle(tmp_path_factory):
    """A bundle whose fit splits: sound (4 bands of the pencil) and contact texture (3 rubs) —
    the templates put together. (The deformation template has one probed column: nothing to
    spread; a single piece is fitted in place.)"""
    from physcan.bundle.template import template_bundle
    from physcan.bundle.write import write_bundle
    sound, texture = template_bundle("sound"), template_bundle("contact_texture")
    rubs = tuple(dataclasses.replace(template_bundle("contact_texture", seed=k).contact_texture.rubs[0], rub_id=k)
                 for k in range(3))
    bundle = dataclasses.replace(sound, contact_texture=dataclasses.replace(texture.contact_texture, rubs=rubs))
    return write_bundle(bundle, tmp_path_factory.mktemp("spread") / "spread.zip")


def _model_sha(bundle_path, out) -> str:
    from physcan.bundle import bundle_hash, read_bundle
    from physcan.modelfile import write_model
    from physcan.modelfile.greens import PRODUCT_ENCODING
    from physcan.scan import fit_bundle
    model = fit_bundle(read_bundle(bundle_path), bundle_id={"name": "spread.zip", "sha256": bundle_hash(bundle_path)})
    return hashlib.sha256(write_model(model, out, u_encoding=PRODUCT_ENCODING).read_bytes()).hexdigest()


def _submit(cfg, engine, path) -> str:
    user, _ = add_user(engine, "alice")
    sha, size = BlobStore(cfg.blob_dir).put_file(path)
    with write_session(engine) as s:
        up = Upload(owner_id=user.id, kind="bundle", filename="spread.zip", sha256=sha, size=size, created_at=0.0)
        s.add(up)
        s.flush()
        return submit_job(s, user.id, "fit", {"texture": True, "max_modes": 100}, upload_id=up.id, max_attempts=1).id


def _model_of(engine, job_id) -> str:
    with read_session(engine) as s:
        [model] = s.query(Model).filter(Model.job_id == job_id).all()
    return model.sha256


def test_fit_on_cluster_is_bit_identical(tmp_path, workers, dask_cluster, spread_bundle):
    from distributed import Client, get_task_stream

    from physcan.foundry.server import open_foundry
    cfg, engine = open_foundry(tmp_path / "data", lease_s=5.0)
    local = _model_sha(spread_bundle, tmp_path / "local.glb")
    job_id = _submit(cfg, engine, spread_bundle)
    with Client(dask_cluster.address, set_as_default=False) as observer, get_task_stream(observer) as stream:
        _start_cluster_worker(workers, cfg, dask_cluster.address)
        done = _wait_for(engine, job_id, lambda j: j.state in ENDED, 120)
    ran = stream.data                                       # collected when the stream closes
    assert done.state == "succeeded", done.error
    assert "not spread" not in (done.stage or "")
    assert _model_of(engine, job_id) == local               # the same bytes as here
    names = [t["key"] for t in ran]
    assert sum("_band_poles" in k for k in names) == 4 and sum("_analyze_or_reason" in k for k in names) == 3, names
    assert len({t["worker"] for t in ran}) == 2            # both cluster workers took pieces


def _start_cluster_worker(workers, cfg, address):
    import multiprocessing
    p = multiprocessing.get_context("fork").Process(target=_cluster_worker_main, args=(cfg, address))
    p.start()
    workers.procs.append(p)


def _cluster_worker_main(cfg, address):
    from physcan.foundry.worker import Worker
    Worker(cfg, name="worker-c", poll_s=0.05, cluster=address).run_forever()


def test_unreachable_cluster_fits_here():
    """A foundry worker whose cluster does not answer fits the job here, saying so."""
    import socket

    from physcan.foundry.worker import _spread_over
    from physcan.parallel import current_executor
    with socket.socket() as s:                               # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        dead = f"tcp://127.0.0.1:{s.getsockname()[1]}"
    said = []
    with _spread_over(dead, lambda f, msg: said.append(msg), timeout_s=1.0):
        assert current_executor() is None                    # ordered_map runs here
    assert len(said) == 1 and said[0].startswith("not spread, fitting here") and dead in said[0]


def test_cluster_with_other_code_is_refused(dask_cluster, monkeypatch):
    import numpy

    from physcan.errors import PhyscanError
    from physcan.foundry.cluster import connect
    monkeypatch.setattr(numpy, "__version__", "0.0-other")  # here only: the workers import their own
    with pytest.raises(PhyscanError, match=r"numpy '2\..*this process '0.0-other'"):
        with connect(dask_cluster.address):
            pass
