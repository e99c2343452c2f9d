"""A portable seeded generator shared by the Python renderers and the viewer, bit-identical with viewer/src/physics/PortableRng.ts.

xoshiro128** (Blackman & Vigna 2018) on 32-bit words, seeded by murmur3's fmix32 over a Weyl
sequence; uniform doubles from 53 bits; normals by Box–Muller (cosine branch only). numpy's
Generator cannot be reproduced in a browser; a renderer that must give the same sequence in
Python and TypeScript for the same seed can draw from this instead (slow in pure Python:
~1 µs per deviate, fine for textures advanced by distance).
"""
from __future__ import annotations

import math

_M = 0xFFFFFFFF


def _fmix32(h: int) -> int:
    h ^= h >> 16
    h = (h * 0x85EBCA6B) & _M
    h ^= h >> 13
    h = (h * 0xC2B2AE35) & _M
    h ^= h >> 16
    return h


class PortableRng:
    """``PortableRng(seed)``; ``next_uint32()``, ``uniform()`` in [0, 1), ``normal()``, ``fill_normal(out)``."""

    def __init__(self, seed: int):
        z = int(seed) & _M
        s = []
        for _ in range(4):
            z = (z + 0x9E3779B9) & _M
            s.append(_fmix32(z))
        if not any(s):
            s[0] = 1
        self.s = s

    def next_uint32(self) -> int:
        s0, s1, s2, s3 = self.s
        m = (s1 * 5) & _M
        result = ((((m << 7) | (m >> 25)) & _M) * 9) & _M
        t = (s1 << 9) & _M
        s2 ^= s0
        s3 ^= s1
        s1 ^= s2
        s0 ^= s3
        s2 ^= t
        s3 = ((s3 << 11) | (s3 >> 21)) & _M
        self.s = [s0, s1, s2, s3]
        return result

    def uniform(self) -> float:
        a = self.next_uint32() >> 5
        b = self.next_uint32() >> 6
        return (a * 67108864 + b) / 9007199254740992.0

    def normal(self) -> float:
        u1 = 1.0 - self.uniform()
        u2 = self.uniform()
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)

    def fill_normal(self, out) -> None:
        for i in range(len(out)):
            out[i] = self.normal()
