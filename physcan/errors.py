"""Errors raised at physcan's public boundary.

Every error names what was wrong (file, field, value) and what is allowed, so a user
can fix their input without reading the source.
"""
from __future__ import annotations


class PhyscanError(ValueError):
    """Base class: a bad input to a public physcan function."""


class BundleError(PhyscanError):
    """A scan bundle that cannot be read: names the file, the field, the value and what is allowed."""

    def __init__(self, file: str, field: str, value: object, allowed: str, hint: str = ""):
        self.file, self.field, self.value, self.allowed = file, field, value, allowed
        msg = f"{file}: field {field!r} has value {value!r}; allowed: {allowed}"
        if hint:
            msg += f" (hint: {hint})"
        super().__init__(msg)


class ModelFileError(PhyscanError):
    """A behavior-model file (.glb) that cannot be read or written."""

    def __init__(self, file: str, field: str, value: object, allowed: str):
        self.file, self.field, self.value, self.allowed = file, field, value, allowed
        super().__init__(f"{file}: field {field!r} has value {value!r}; allowed: {allowed}")
