"""The viewer's local server (physcan/viewer/server.py): one test per attack — a foreign
Host header, symlinks out of the served folders, malformed paths, non-model files — and
the security headers on every answer."""
from __future__ import annotations

import http.client
import io
import os

import pytest

from physcan.errors import ModelFileError
from physcan.modelfile.glb import write_glb
from physcan.viewer.server import CSP, check_model_file, serve_viewer


def _glb(path, extensions=("PHYSCAN_behavior",)):
    buf = io.BytesIO()
    write_glb(buf, {"asset": {"version": "2.0"}, "extensionsUsed": list(extensions)}, [], 0)
    path.write_bytes(buf.getvalue())
    return path


@pytest.fixture
def served(tmp_path):
    folder = tmp_path / "models"
    folder.mkdir()
    model = _glb(folder / "m.glb")
    url, server = serve_viewer(model, open_browser=False, quiet=True)
    yield server.server_address[1], folder, tmp_path
    server.shutdown()
    server.server_close()


def _get(port, path, host=None, method="GET"):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
    conn.putheader("Host", host if host is not None else f"127.0.0.1:{port}")
    conn.endheaders()
    resp = conn.getresponse()
    body = resp.read()
    conn.close()
    return resp.status, dict(resp.getheaders()), body


def test_model_and_page_are_served_with_nosniff_and_csp(served):
    port, folder, _ = served
    status, headers, body = _get(port, "/model.glb")
    assert status == 200 and body[:4] == b"glTF"
    assert headers["Content-Type"] == "model/gltf-binary"
    status, headers, body = _get(port, "/?model=m.glb")
    assert status == 200 and b"viewer.js" in body
    assert headers["X-Content-Type-Options"] == "nosniff"
    assert headers["Content-Security-Policy"] == CSP
    assert "default-src 'none'" in CSP and "'unsafe-inline'" not in CSP and "'unsafe-eval'" not in CSP


@pytest.mark.parametrize("host", ["localhost", "[::1]", "127.0.0.1"])
def test_each_loopback_name_with_the_port_is_accepted(served, host):
    port = served[0]
    assert _get(port, "/model.glb", host=f"{host}:{port}")[0] == 200


@pytest.mark.parametrize("host", ["evil.example:{port}", "evil.example", "127.0.0.1", "localhost:1",
                                  "127.0.0.1.evil.example:{port}", ""])
def test_a_foreign_host_header_is_misdirected(served, host):
    """DNS rebinding: a page on evil.example whose name now resolves to 127.0.0.1."""
    port = served[0]
    status, headers, body = _get(port, "/model.glb", host=host.format(port=port))
    assert status == 421
    assert b"glTF" not in body
    assert headers["X-Content-Type-Options"] == "nosniff"


def test_a_symlinked_glb_pointing_outside_the_model_folder_is_not_followed(served):
    port, folder, tmp_path = served
    secret = tmp_path / "secret.txt"
    secret.write_text("glTF-looking secret")
    os.symlink(secret, folder / "x.glb")
    status, _, body = _get(port, "/x.glb")
    assert status == 404 and b"secret" not in body


def test_a_symlinked_glb_to_a_model_outside_is_not_followed_either(served):
    port, folder, tmp_path = served
    os.symlink(_glb(tmp_path / "outside.glb"), folder / "y.glb")
    assert _get(port, "/y.glb")[0] == 404


def test_a_sibling_glb_inside_the_folder_is_served_and_a_non_glb_one_is_not(served):
    port, folder, _ = served
    _glb(folder / "other.glb")
    (folder / "fake.glb").write_text("not a model")
    assert _get(port, "/other.glb")[0] == 200
    assert _get(port, "/fake.glb")[0] == 404


@pytest.mark.parametrize("path", ["/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd",
                                  "/..%2f..%2fetc%2fpasswd.glb", "/%2e%2e%2fsecret.glb", "/assets/", "/"
                                  "viewer.js/..%2f..%2f..%2fserver.py"])
def test_traversal_forms_are_not_found(served, path):
    status, _, body = _get(served[0], path)
    assert status == 404 and b"root:" not in body


@pytest.mark.parametrize("path", ["/x%00.glb", "/model.glb%00", "/%zz", "/%c3%28.glb", "/a%0a.js",
                                  "/..%5c..%5cetc%5cpasswd"])
def test_malformed_paths_are_a_bad_request(served, path):
    status, _, _ = _get(served[0], path)
    assert status == 400
    assert _get(served[0], "/model.glb")[0] == 200     # the server is still up


def test_a_directory_is_never_listed(served):
    assert _get(served[0], "/")[0] == 200            # index.html, not a listing
    status, _, body = _get(served[0], "/static/")
    assert status == 404 and b"Directory listing" not in body


def test_writes_are_refused(served):
    for method in ("POST", "PUT", "DELETE"):
        assert _get(served[0], "/model.glb", method=method)[0] == 405


def test_a_file_that_is_not_a_model_is_refused_before_serving(tmp_path):
    (tmp_path / "secret.txt").write_text("password")
    with pytest.raises(ModelFileError, match="binary glTF"):
        serve_viewer(tmp_path / "secret.txt", open_browser=False, quiet=True)
    with pytest.raises(ModelFileError, match="PHYSCAN_behavior"):
        check_model_file(_glb(tmp_path / "plain.glb", extensions=()))
    with pytest.raises(FileNotFoundError):
        check_model_file(tmp_path / "missing.glb")


def test_the_viewer_runs_under_its_csp(open_viewer, models):
    """Without Playwright's CSP bypass: the textured model loads, a tap starts the audio
    worklet and sounds, and the browser reports no CSP violation and no console error."""
    v = open_viewer(models["textured"], bypass_csp=False)
    page = v.page
    assert page.evaluate("document.body.dataset.state") == "ready"
    assert page.evaluate("!!physcan.viewer.mesh.material.map")          # the texture decoded
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + 0.5 * box["width"], box["y"] + 0.45 * box["height"])
    v.wait_for("(() => { const s = physcan.audioState(); return s.strikes === 1 && s.peak > 1e-3; })()",
               timeout_s=30.0)
    assert v.csp_violations == [] and v.errors == []
