"""The GLB container (glTF 2.0 §4.4): a 12-byte header, a JSON chunk, a BIN chunk.

Written and read in streaming fashion so a large Green's function (36·n² bytes) is
never copied into one big ``bytes`` object: the writer emits each array's buffer at
its offset, the reader returns where the BIN chunk starts so accessors are read by
seeking.
"""
from __future__ import annotations

import json
import struct

import numpy as np

from ..errors import ModelFileError
from ..limits import JSONLimitError, loads_json_limited

MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
MAX_LENGTH = 2**32 - 1  # the header's uint32 length field


def align4(n: int) -> int:
    return (n + 3) & ~3


def write_glb(f, gltf: dict, blobs: list, bin_length: int, file: str = "<model>") -> None:
    """Write a GLB to the binary file object ``f``.

    Parameters
    ----------
    gltf : dict, the glTF JSON (``buffers[0].byteLength`` == ``bin_length``)
    blobs : list of (offset, bytes or C-contiguous ndarray), non-overlapping, ascending
    bin_length : int, a multiple of 4, the BIN chunk length
    """
    text = json.dumps(gltf, separators=(",", ":"), allow_nan=False, ensure_ascii=False).encode("utf-8")
    text += b" " * (align4(len(text)) - len(text))  # JSON chunk is space-padded (§4.4.3.1)
    total = 12 + 8 + len(text) + 8 + bin_length
    if total > MAX_LENGTH:
        raise ModelFileError(file, "length", f"{total} bytes", f"≤ {MAX_LENGTH} bytes (the GLB limit of 4 GiB); "
                             "hint: store the Green's function on a coarser level")
    f.write(struct.pack("<4sII", MAGIC, 2, total))
    f.write(struct.pack("<II", len(text), CHUNK_JSON))
    f.write(text)
    f.write(struct.pack("<II", bin_length, CHUNK_BIN))
    pos = 0
    for offset, data in blobs:
        f.write(b"\0" * (offset - pos))
        view = memoryview(np.ascontiguousarray(data) if isinstance(data, np.ndarray) else data).cast("B")
        f.write(view)
        pos = offset + view.nbytes
    f.write(b"\0" * (bin_length - pos))


def read_glb(f, file: str) -> tuple[dict, int, int]:
    """Parse the header and JSON chunk of the GLB open in ``f``.

    Returns
    -------
    gltf : dict, the parsed JSON
    bin_offset : int, file offset of the BIN chunk's first byte (−1 if there is none)
    bin_length : int, its length in bytes (0 if none)
    """
    f.seek(0, 2)
    size = f.tell()
    f.seek(0)
    head = f.read(12)
    if len(head) < 12 or head[:4] != MAGIC:
        hint = " (this looks like a text .gltf; physcan models are .glb)" if head.lstrip()[:1] == b"{" else ""
        raise ModelFileError(file, "magic", head[:4], "a binary glTF (.glb) starting with b'glTF'" + hint)
    _, version, length = struct.unpack("<4sII", head)
    if version != 2:
        raise ModelFileError(file, "GLB header version", version, "2 (glTF 2.0)")
    if length > size:
        raise ModelFileError(file, "GLB header length", length, f"≤ the file size, {size} bytes (file truncated?)")
    chunk = f.read(8)
    if len(chunk) < 8:
        raise ModelFileError(file, "JSON chunk", "missing", "a JSON chunk after the header")
    json_len, json_type = struct.unpack("<II", chunk)
    if json_type != CHUNK_JSON or 20 + json_len > length:
        raise ModelFileError(file, "JSON chunk", f"type {json_type:#x}, length {json_len}",
                             f"type {CHUNK_JSON:#x} within the file's {length} bytes")
    try:
        gltf = loads_json_limited(f.read(json_len))
    except JSONLimitError as e:
        raise ModelFileError(file, f"JSON chunk {e.field}", e.value, e.allowed) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ModelFileError(file, "JSON chunk", str(e), "UTF-8 JSON") from None
    if not isinstance(gltf, dict):
        raise ModelFileError(file, "JSON chunk", type(gltf).__name__, "a JSON object")
    pos = 20 + json_len
    if pos + 8 > length:
        return gltf, -1, 0
    bin_len, bin_type = struct.unpack("<II", f.read(8))
    if bin_type != CHUNK_BIN or pos + 8 + bin_len > length:
        raise ModelFileError(file, "BIN chunk", f"type {bin_type:#x}, length {bin_len}",
                             f"type {CHUNK_BIN:#x} within the file's {length} bytes")
    return gltf, pos + 8, bin_len
