"""The clay pot's profile: a hollow solid of revolution about z, 15 cm high.

Outer wall: a cubic spline through (z, r) control points with a belly and a neck flaring to
the rim; inner wall: the outer offset inward by the wall thickness; a rounded rim; a flat
foot on z = 0 and a flat inner floor. The cavity opens at the rim, so the surface is one
closed genus-0 sheet.
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

HEIGHT = 0.15          # m
WALL = 0.0055          # m, wall thickness
FLOOR = 0.008          # m, bottom thickness
_Z = np.array([0.0, 0.03, 0.065, 0.10, 0.125, HEIGHT])
_R = np.array([0.045, 0.060, 0.066, 0.050, 0.040, 0.046])
outer_radius = CubicSpline(_Z, _R, bc_type="natural")


def inner_radius(z):
    """Inner wall radius (m) at height z (m): the outer wall offset by WALL along its normal."""
    slope = outer_radius(z, 1)
    return outer_radius(z) - WALL * np.sqrt(1.0 + slope ** 2)


def pot_profile(spacing: float):
    """Closed profile (r, z) arrays, m, sampled every ~``spacing`` m along the arc, from the
    bottom centre out along the foot, up the outer wall, over the rim, down the inner wall,
    and in along the floor to the axis."""
    def line(p, q, n=None):
        n = n or max(1, int(np.ceil(np.hypot(q[0] - p[0], q[1] - p[1]) / spacing)))
        t = np.linspace(0, 1, n + 1)[1:]
        return np.outer(1 - t, p) + np.outer(t, q)

    def wall(radius, z0, z1):
        zd = np.linspace(z0, z1, 400)
        rd = radius(zd)
        s = np.r_[0, np.cumsum(np.hypot(np.diff(rd), np.diff(zd)))]
        n = max(2, int(np.ceil(s[-1] / spacing)))
        st = np.linspace(0, s[-1], n + 1)[1:]
        return np.column_stack([np.interp(st, s, rd), np.interp(st, s, zd)])

    r_top_o, r_top_i = float(outer_radius(HEIGHT)), float(inner_radius(HEIGHT))
    cx, rad = 0.5 * (r_top_o + r_top_i), 0.5 * (r_top_o - r_top_i)
    na = max(3, int(np.ceil(np.pi * rad / spacing)))
    ang = np.linspace(0, np.pi, na + 1)[1:]
    rim = np.column_stack([cx + rad * np.cos(ang), HEIGHT + rad * np.sin(ang)])
    r_floor = float(inner_radius(FLOOR))
    pts = [np.array([[0.0, 0.0]]),
           line((0.0, 0.0), (float(outer_radius(0.0)), 0.0)),
           wall(outer_radius, 0.0, HEIGHT),
           rim,
           wall(inner_radius, HEIGHT, FLOOR),
           line((r_floor, FLOOR), (0.0, FLOOR))]
    p = np.vstack(pts)
    return p[:, 0], p[:, 1]
