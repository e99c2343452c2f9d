"""Errors raised at physcan's public boundary.

Every error names what was wrong (file, field, value) and what is allowed, so a user
can fix their input without reading the source.
"""
from __future__ import annotations


def plain_value(value: object) -> object:
    """A value as a user wrote it: numpy scalars and arrays become Python numbers and lists."""
    tolist = getattr(value, "tolist", None)
    return tolist() if callable(tolist) else value


def field_message(file: str, field: str, value: object, allowed: str) -> str:
    """"FILE: field 'F' has value V; allowed: A" with V in plain Python (no numpy reprs;
    strings quoted, so a number 1.0 and a string '1.0' read differently)."""
    text = repr(plain_value(value))
    if len(text) > 200:
        text = text[:160] + f" … ({len(text)} characters)"
    return f"{file}: field {field!r} has value {text}; allowed: {allowed}"


class PhyscanError(ValueError):
    """Base class: a bad input to a public physcan function."""


class BundleError(PhyscanError):
    """A scan bundle that cannot be read: names the file, the field, the value and what is allowed."""

    def __init__(self, file: str, field: str, value: object, allowed: str, hint: str = ""):
        value = plain_value(value)
        self.file, self.field, self.value, self.allowed, self.hint = file, field, value, allowed, hint
        msg = field_message(file, field, value, allowed)
        if hint:
            msg += f" (hint: {hint})"
        super().__init__(msg)


class ModelFileError(PhyscanError):
    """A behavior-model file (.glb) that cannot be read or written."""

    def __init__(self, file: str, field: str, value: object, allowed: str):
        self.file, self.field, self.value, self.allowed = file, field, value, allowed
        super().__init__(f"{file}: field {field!r} has value {value!r}; allowed: {allowed}")
