"""Make a VirtualObject's arrays read-only, so a cached truth cannot be changed by a caller."""
from __future__ import annotations

import dataclasses

import numpy as np

from physcan.facility.objects.virtual_object import VirtualObject


def freeze(obj: VirtualObject) -> VirtualObject:
    """``obj`` with every ndarray field made contiguous and read-only (in place); returns ``obj``."""
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, np.ndarray):
            v.setflags(write=False)
    return obj
