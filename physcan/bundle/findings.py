"""Findings about a bundle: what a modality's fit needs and what looks implausible.

Each modality states its fit's preconditions once, as a function
``check_<modality>(bundle) -> list[Finding]`` in ``physcan/<modality>/preconditions.py``.
The same function is called by that modality's ``fit`` (errors raise, warnings are
reported) and by ``physcan bundle validate`` (every finding printed and in ``--json``),
so validation and fitting can never disagree.

A finding is an **error** when the fit would fail or mis-fit (a wrong sign, a unit that
cannot be SI, a probe on a fixed vertex) and a **warning** when the result would be of
lower quality (too few flow vectors on a vertex, a missing optional noise figure).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Iterable, Literal

from physcan.errors import BundleError, field_message, plain_value

Level = Literal["error", "warning"]


@dataclass(frozen=True)
class Finding:
    """One thing wrong or doubtful in a bundle.

    Attributes
    ----------
    level : "error" | "warning"
    file : str
        Bundle-relative file the finding is about (``bundle.json`` for manifest keys).
    field : str
        The manifest key, record field or column (e.g. ``deformation.probes[3].vertex``).
    value : object
        The offending value, as plain Python (no numpy reprs).
    allowed : str
        What is allowed or expected.
    hint : str
        What probably went wrong and how to fix it ("" when obvious).
    code : str
        A stable identifier for scripts and tests (e.g. ``deformation.probe_on_fixed_vertex``).
    """

    level: Level
    file: str
    field: str
    value: object
    allowed: str
    hint: str = ""
    code: str = ""

    def __post_init__(self):
        if self.level not in ("error", "warning"):
            raise ValueError(f"Finding.level must be 'error' or 'warning', not {self.level!r}")
        object.__setattr__(self, "value", plain_value(self.value))

    def message(self) -> str:
        msg = field_message(self.file, self.field, self.value, self.allowed)
        return msg + (f" (hint: {self.hint})" if self.hint else "")

    def to_json(self) -> dict:
        return asdict(self) | {"message": self.message()}

    def to_error(self) -> BundleError:
        return BundleError(self.file, self.field, self.value, self.allowed, self.hint)


def warnings_of(findings: Iterable[Finding]) -> list[Finding]:
    return [f for f in findings if f.level == "warning"]


def raise_first_error(findings: Iterable[Finding]) -> None:
    """Raise the first error finding as a :class:`BundleError`; do nothing if there is none."""
    for f in findings:
        if f.level == "error":
            raise f.to_error()
