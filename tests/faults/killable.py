"""Run a physcan command that stops half-way through writing its output, to be SIGKILLed.

``python killable.py fit OUT.glb`` / ``python killable.py scan OUT_DIR``: the command's
measurement and estimation are replaced by stubs (they are not what is tested); the write
starts for real (a temporary file or folder beside the target), prints ``MIDWAY`` and
sleeps, so the test can kill the process exactly there.
"""
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bundle"))


def _stall():
    print("MIDWAY", flush=True)
    time.sleep(120)


def fit(out):
    import physcan.bundle
    import physcan.modelfile
    import physcan.scan
    from physcan.atomic import atomic_path
    from physcan.cli import app

    def write_model(model, path, **kw):
        with atomic_path(path) as tmp:
            tmp.write_bytes(b"glTF half a model")
            _stall()

    physcan.bundle.read_bundle = lambda path: None
    physcan.bundle.bundle_hash = lambda path: "0" * 64
    physcan.scan.fit_bundle = lambda *a, **kw: None
    physcan.modelfile.write_model = write_model
    app(["fit", "any.bundle", "--out", out])


def scan(out):
    import physcan.bundle.write as bundle_write
    import physcan.scan
    from conftest import make_bundle
    from physcan.cli import app
    real_write, written = bundle_write._write_file, []

    def write_file(path, data):
        real_write(path, data)
        written.append(path)
        if len(written) == 2:
            _stall()

    physcan.scan.acquire_bundle = lambda obj, **kw: make_bundle()
    bundle_write._write_file = write_file
    app(["scan", "block", "--out", out, "--geometry", "simplified-truth"])


if __name__ == "__main__":
    {"fit": fit, "scan": scan}[sys.argv[1]](sys.argv[2])
