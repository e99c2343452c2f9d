"""Write a BehaviorModel to one glTF 2.0 binary file (.glb), atomically (DESIGN.md).

The model is checked first (:func:`~physcan.modelfile.check.check_model`), so nothing the
reader would reject is ever written; the bytes go to a temporary file in the target's
directory, which is then renamed over the target (``os.replace``): a failed write
leaves any existing file untouched and no temporary file behind.
"""
from __future__ import annotations

from pathlib import Path

from ..atomic import atomic_path
from ..errors import ModelFileError
from .behavior import BehaviorModel
from .check import check_model
from .encode import encode_model
from .glb import write_glb


def _generator() -> str:
    from .. import __version__  # late: physcan/__init__ may import this module

    return f"physcan {__version__}"


def write_model(model: BehaviorModel, path, *, u_encoding: str = "float32") -> Path:
    """Write ``model`` to ``path`` as a .glb with the ``PHYSCAN_behavior`` extension.

    Parameters
    ----------
    model : BehaviorModel
        Arrays must already have the documented dtypes (float32, uint32, uint8);
        nothing is cast.
    path : str or os.PathLike
        Target file; its directory must exist. Conventionally ends in ``.glb``.
    u_encoding : {"float32", "int8-block-scaled", "int8-near-refined"}
        How the Green's function U is stored (``physcan.modelfile.greens``): exactly (the
        default: every array reads back bit-identical); as int8 with every entry within
        1/254 of the largest magnitude in its 24-row block of its column; or
        ``"int8-near-refined"`` (``greens.PRODUCT_ENCODING``, what ``physcan scan`` and
        ``physcan fit`` write): int8 per 96 rows plus an int8 residual of every pair of
        free vertices within 4.5 mean edges, so the viewer's probe force stays within
        0.1 % (docs/format.md). All-zero block columns are never stored.

    Returns
    -------
    Path, the written file.

    Raises
    ------
    ModelFileError
        A field with a wrong dtype, shape or value (names the field and what is
        allowed), metadata that is not JSON, or a file over the 4 GiB GLB limit.

    Notes
    -----
    Layout: docs/format.md. The Green's function U takes up to 36·n² bytes (float32), 9·n²
    (int8) plus ~11 bytes per near pair (int8-near-refined, ~120 pairs per vertex).
    """
    path = Path(path)
    file = str(path)
    if not isinstance(model, BehaviorModel):
        raise ModelFileError(file, "model", type(model).__name__, "a physcan.modelfile.BehaviorModel")
    if not path.parent.is_dir():
        raise ModelFileError(file, "path", str(path.parent), "an existing directory")
    check_model(file, model)
    gltf, blobs, bin_length = encode_model(model, file, _generator(), u_encoding)
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        write_glb(f, gltf, blobs, bin_length, file)
    return path
