"""The shared C-kernel loader (physcan/ckernel.py), through both kernels that use it."""
import pytest

from physcan.deformation import kernel as contact_kernel
from physcan.sound import kernel as modal_kernel


@pytest.mark.parametrize("kernel_mod, stem", [(modal_kernel, "modal_kernel"), (contact_kernel, "contact_kernel")])
def test_kernel_is_cached_by_source_hash(monkeypatch, tmp_path, kernel_mod, stem):
    if kernel_mod.load_kernel() is None:
        pytest.skip("no C compiler")
    monkeypatch.setattr(kernel_mod, "_cache", {})
    monkeypatch.setenv("PHYSCAN_CACHE", str(tmp_path))
    k = kernel_mod.load_kernel()
    libs = list(tmp_path.glob(f"{stem}-*.so"))
    assert k is not None and libs == [k.path]
    assert not [p for p in tmp_path.iterdir() if p not in libs]   # no temporary left behind
    monkeypatch.setattr(kernel_mod, "_cache", {})
    assert kernel_mod.load_kernel().path == k.path
