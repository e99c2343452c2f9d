"""Ordered maps over independent work: the plain serial ``map`` by default, a cluster's
workers inside ``using(executor)``.

The fits call ``ordered_map`` where their work splits into independent pieces of one
function — deformation columns, sound bands, contact-texture vertices, geometry views — so a
fit spread over a cluster (``physcan.foundry.cluster``) runs the very same function on the
very same inputs, in other processes, and gathers the results in input order: the model is
bit-identical to a local fit as long as every process runs the same physcan, numpy and BLAS
with the same thread count (``OPENBLAS_NUM_THREADS=1``, as the foundry's workers set it).
Outside ``using`` nothing changes: ``ordered_map`` *is* ``map`` (lazy, in this process), so
progress reported inside a loop over its results advances as before.

A call made inside a cluster task finds no executor (the context is per process and per
thread), so nested work runs serially on that worker — never a task waiting on its own pool.
"""
from __future__ import annotations

import contextvars
from contextlib import contextmanager
from functools import partial
from typing import Callable, Iterable, Iterator, Protocol

_EXECUTOR: contextvars.ContextVar = contextvars.ContextVar("physcan_parallel_executor", default=None)


class OrderedExecutor(Protocol):
    def map(self, fn: Callable, items: list, shared: dict) -> Iterator:
        """``fn(item, **shared)`` for every item, results yielded in ``items``' order."""


def ordered_map(fn: Callable, items: Iterable, **shared) -> Iterator:
    """``fn(item, **shared)`` for each of ``items``, in order (an iterator).

    ``shared``: keyword arguments common to every call (e.g. a recording matrix): a cluster
    sends them to each worker once, not once per item. ``fn`` must be a module-level function
    (it is pickled by reference) and free of side effects on its arguments; its result, not a
    change to shared state, is what comes back.
    """
    executor = _EXECUTOR.get()
    if executor is None:
        return map(partial(fn, **shared) if shared else fn, items)
    return executor.map(fn, list(items), shared)


def current_executor():
    """The executor set by the innermost ``using`` (None: serial)."""
    return _EXECUTOR.get()


@contextmanager
def using(executor: OrderedExecutor | None):
    """Within the block, ``ordered_map`` runs on ``executor`` (None: serially, here)."""
    token = _EXECUTOR.set(executor)
    try:
        yield executor
    finally:
        _EXECUTOR.reset(token)
