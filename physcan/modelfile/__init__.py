"""The behavior-model file: one glTF 2.0 binary (.glb) with the ``PHYSCAN_behavior``
extension (DESIGN.md "Behavior model", docs/format.md).

- :func:`write_model` / :func:`read_model`: BehaviorModel ⇄ .glb, bit-exact, atomic write
- :func:`summarize_model` / :func:`format_summary`: what ``physcan info`` prints
"""
from .behavior import BehaviorModel
from .read import read_model
from .summary import format_summary, summarize_model
from .write import write_model

__all__ = ["BehaviorModel", "write_model", "read_model", "summarize_model", "format_summary"]
