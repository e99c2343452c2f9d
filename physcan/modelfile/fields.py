"""The field table of the ``PHYSCAN_behavior`` extension, version 1.3 (docs/format.md).

One place says, for every behavior, which dataclass attributes are arrays (and their
dtype and number of dimensions) and which are JSON scalars. The writer, the reader and
the checks all follow this table, so the extension's keys are exactly the dataclass
attribute names.
"""
from __future__ import annotations

import numpy as np

#: Name of the vendor extension on the glTF root object.
EXTENSION = "PHYSCAN_behavior"
#: Version a file with a sound residual (sound.residual_*) is written as (older files keep theirs)
RESIDUAL_VERSION = "1.5"
#: Versions this reader understands (readers reject any other; see docs/format.md).
VERSION = "1.3"
#: 1.0 files have no sound phases (the paper's real gains); they read as phases = None
SUPPORTED_VERSIONS = ("1.0", "1.1", "1.2", "1.3", "1.4", "1.5")   # 1.4: the optional display surface (display.py); 1.5: the optional sound residual

F32, U32, U8 = np.dtype(np.float32), np.dtype(np.uint32), np.dtype(np.uint8)

#: glTF accessor componentType codes (glTF 2.0 §3.6.2) for the dtypes glTF allows.
COMPONENT_TYPE = {
    np.dtype(np.int8): 5120,
    np.dtype(np.uint8): 5121,
    np.dtype(np.int16): 5122,
    np.dtype(np.uint16): 5123,
    np.dtype(np.uint32): 5125,
    np.dtype(np.float32): 5126,
}
DTYPE_OF_COMPONENT = {code: dt for dt, code in COMPONENT_TYPE.items()}

#: Accessor ``type`` for a given number of components per element.
TYPE_OF_WIDTH = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}
WIDTH_OF_TYPE = {t: w for w, t in TYPE_OF_WIDTH.items()}

#: behavior attribute on BehaviorModel -> [(array field, dtype, ndim)]
ARRAY_FIELDS = {
    "deformation": [
        ("free_ids", U32, 1),
        ("fixed_ids", U32, 1),
        ("vertex_areas", F32, 1),
        ("U", F32, 2),
        ("measured", U8, 1),
    ],
    "contact_texture": [
        ("vertex_ids", U32, 1),
        ("mu", F32, 1),
        ("reflection", F32, 2),
        ("order", U8, 1),
        ("sigma", F32, 1),
        ("measured", U8, 1),
    ],
    "sound": [
        ("frequencies", F32, 1),
        ("decay_rates", F32, 1),
        ("gains", F32, 2),
        ("vertex_ids", U32, 1),
        ("phases", F32, 2),
        ("residual_edges_hz", F32, 1),
        ("residual_rates", F32, 1),
        ("residual_envelopes", F32, 3),
    ],
}

#: behavior -> array fields that may be absent (attribute None; not written, read as None)
OPTIONAL_ARRAYS = {"sound": ("phases", "residual_edges_hz", "residual_rates", "residual_envelopes")}

#: behavior attribute -> [(scalar field, Python type)] stored as JSON numbers
SCALAR_FIELDS = {
    "deformation": [("level", int)],
    "contact_texture": [("step", float)],
    "sound": [("sample_rate", float)],
}

#: Mesh arrays: (attribute, dtype, ndim, width); faces are per level.
MESH_ARRAYS = [
    ("vertices", F32, 2, 3),
    ("vertex_colors", F32, 2, 3),
    ("uv", F32, 2, 2),
]
MESH_SOURCES = ("reconstructed", "simplified-truth", "user-mesh")
BEHAVIORS = tuple(ARRAY_FIELDS)
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
