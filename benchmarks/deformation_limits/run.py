"""The linear model's limits: linear FEM against a neo-Hookean reference (issue 4, paper §5).

The paper notes that its linear Green's-function model of the tiger shows "somewhat
exaggerated deformations" beyond ~15 % of the tiger's diameter (§5, footnote 5). Here
the truth is the same mesh, fixture and per-tet material solved two ways: linear elasticity
(``fem.solve_static``, the structure the Green's function has) and geometrically nonlinear
compressible neo-Hookean elasticity (``hyperelastic.solve_load_path``, Newton + load
stepping). One surface point is pushed by a dead-load patch traction (area-weighted over
the faces within ``RADIUS`` of the probe point, along the patch's inward normal), on the
tiger's back and on the centre of a rubber block's top face, with forces chosen so the
*linear* probe displacement is a set of fractions of the diameter; forces are added until
the nonlinear probe displacement reaches ``STOP_FRACTION`` of the diameter or Newton fails.

Per load: probe displacement (patch-weighted mean along the push direction) / diameter,
linear and nonlinear; the relative error of the whole surface displacement field
|U_lin − U_nl|_F / |U_nl|_F; the head's mean displacement (tiger); the smallest det F\nand how far its tet is from the probe centre.
Diameter: the largest distance between two surface vertices. The tiger is built at
``resolution=2000`` (4.8k nodes) by default: at the registry's 3000 (9.3k nodes) one Newton
iteration costs ~5 s here (tangent assembly 2 s, SuperLU 2.8 s) and the run exceeded 10 min. Prints a markdown table;
JSON to benchmarks/results/deformation_limits.json.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

from threadpoolctl import threadpool_limits

threadpool_limits(1)                        # 2-core shared machine: time the solver, not BLAS

import numpy as np  # noqa: E402
import scipy.spatial  # noqa: E402
import trimesh  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from physcan.facility.objects.block import make_block  # noqa: E402
from physcan.facility.objects.tiger import _is_head, make_tiger  # noqa: E402
from physcan.facility.truth.fem import assemble_elasticity, solve_static  # noqa: E402
from physcan.facility.truth.hyperelastic import NeoHookeanSystem, solve_load_path  # noqa: E402

RADIUS = 0.008                              # m, patch radius (FIELD-NOTES: 8 mm mask is mesh-stable)
LINEAR_FRACTIONS = [0.01, 0.025, 0.05, 0.075, 0.10, 0.125, 0.15, 0.20, 0.25, 0.30]
EXTRA_FRACTIONS = [0.35, 0.40, 0.50, 0.60]  # reached only while the nonlinear probe is below STOP
STOP_FRACTION = 0.30


def diameter(obj) -> float:
    """Largest distance (m) between two surface vertices."""
    hull = obj.surface_vertices[scipy.spatial.ConvexHull(obj.surface_vertices).vertices]
    return float(scipy.spatial.distance.pdist(hull).max())


def patch_load(obj, point):
    """(w (Nn,) patch weights summing to 1, d (3,) unit push direction, centre (3,) m)."""
    surf = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    centre = obj.surface_vertices[np.argmin(np.linalg.norm(obj.surface_vertices - point, axis=1))]
    sign = 1.0 if surf.volume > 0 else -1.0
    near = np.all(np.linalg.norm(obj.surface_vertices[obj.surface_faces] - centre, axis=2) < RADIUS, axis=1)
    area = surf.area_faces[near]
    d = -sign * (area[:, None] * surf.face_normals[near]).sum(axis=0)
    w = np.zeros(len(obj.tet_nodes))
    np.add.at(w, obj.surface_node[obj.surface_faces[near]].ravel(), np.repeat(area / 3.0, 3))
    return w / w.sum(), d / np.linalg.norm(d), centre


def measure(obj, u, w, d, D, head):
    """Probe displacement / D along d, the surface field (V, 3) and the head's mean displacement."""
    u = u.reshape(-1, 3)
    probe = float((w @ u) @ d) / D
    return probe, u[obj.surface_node], (u[obj.surface_node[head]].mean(axis=0) if head.any() else None)


def run_case(name, obj, point):
    t0 = time.perf_counter()
    D = diameter(obj)
    w, d, centre = patch_load(obj, point)
    f_unit = (w[:, None] * d[None, :]).reshape(-1)            # 1 N total, node-major
    u1 = solve_static(assemble_elasticity(obj), f_unit)        # m per N
    head = _is_head(obj.surface_vertices) if name == "tiger" else np.zeros(len(obj.surface_vertices), bool)
    probe1, _, _ = measure(obj, u1, w, d, D, head)
    system = NeoHookeanSystem(obj)
    fractions = LINEAR_FRACTIONS + EXTRA_FRACTIONS
    forces = np.array(fractions) / probe1                      # N: linear probe = fraction · D
    path = solve_load_path(obj, f_unit, forces, system=system, max_iter=15, max_halvings=3,
                           until=lambda u: measure(obj, u, w, d, D, head)[0] >= STOP_FRACTION)
    rows = []
    for F, u_nl, its in zip(path.factors, path.u, path.iterations):
        p_nl, s_nl, h_nl = measure(obj, u_nl, w, d, D, head)
        p_lin, s_lin, h_lin = measure(obj, F * u1, w, d, D, head)
        u_sk = np.empty_like(u_nl)
        u_sk[system.perm] = u_nl
        row = dict(force_N=float(F), probe_lin=p_lin, probe_nl=p_nl,
                   probe_rel_err=(p_lin - p_nl) / p_nl,
                   surface_rel_err=float(np.linalg.norm(s_lin - s_nl) / np.linalg.norm(s_nl)),
                   min_detF=system.min_jacobian(u_sk), newton_iterations=int(its),
                   min_detF_distance_mm=_worst_tet_distance(system, u_sk, centre) * 1e3)
        if h_nl is not None:
            row.update(head_lin_mm=float(np.linalg.norm(h_lin) * 1e3), head_nl_mm=float(np.linalg.norm(h_nl) * 1e3),
                       head_rel_err=float(np.linalg.norm(h_lin - h_nl) / np.linalg.norm(h_nl)))
        rows.append(row)
    return dict(object=name, nodes=int(len(obj.tet_nodes)), tets=int(len(obj.tets)),
                diameter_m=D, probe_point_m=centre.tolist(), push_direction=d.tolist(),
                patch_radius_m=RADIUS, patch_nodes=int((w > 0).sum()),
                linear_compliance_m_per_N=probe1 * D, rows=rows, newton_converged=bool(path.converged),
                newton_failure=path.failure, last_converged_force_N=path.last_factor,
                seconds=time.perf_counter() - t0)


def _worst_tet_distance(system, u_sk, centre) -> float:
    """Distance (m) from the probe centre to the tet with the smallest det F."""
    from skfem.helpers import det, grad, identity
    g = grad(system.basis.interpolate(u_sk))
    J = det(identity(g) + g).min(axis=1)
    return float(np.linalg.norm(system.basis.mesh.p[:, system.basis.mesh.t[:, np.argmin(J)]].mean(axis=1) - centre))


def print_case(c):
    print(f"\n### {c['object']}: {c['nodes']} nodes, {c['tets']} tets, diameter {c['diameter_m'] * 100:.1f} cm, "
          f"probe at {np.round(np.array(c['probe_point_m']) * 100, 1).tolist()} cm, {c['seconds']:.0f} s")
    head = c["object"] == "tiger"
    print("| force (N) | probe lin / D | probe NL / D | probe err | surface err |"
          + (" head lin (mm) | head NL (mm) | head err |" if head else "") + " min det F | its |")
    print("|---" * (10 if head else 7) + "|")
    for r in c["rows"]:
        print(f"| {r['force_N']:.3g} | {r['probe_lin']:.3f} | {r['probe_nl']:.3f} | {r['probe_rel_err']:+.1%} | "
              f"{r['surface_rel_err']:.1%} |"
              + (f" {r['head_lin_mm']:.2f} | {r['head_nl_mm']:.2f} | {r['head_rel_err']:.1%} |" if head else "")
              + f" {r['min_detF']:.2f} @ {r['min_detF_distance_mm']:.0f} mm | {r['newton_iterations']} |")
    print("Newton: " + ("reached every load" if c["newton_converged"] else c["newton_failure"]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tiger-resolution", type=int, default=2000, help="tiger surface vertices (500–20000)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    cases = [run_case("block", make_block(divisions=(16, 10, 8)), np.array([0.0, 0.0, 0.04])),
             run_case("tiger", make_tiger(resolution=args.tiger_resolution), np.array([-0.005, 0.0, 0.12]))]
    for c in cases:
        print_case(c)
    total = time.perf_counter() - t0
    print(f"\ntotal {total:.0f} s")
    result = dict(benchmark="deformation_limits", model="compressible neo-Hookean, dead loads, P1 tets",
                  tiger_resolution=args.tiger_resolution, stop_fraction=STOP_FRACTION, cases=cases,
                  seconds=total)
    write_result("deformation_limits", result)


if __name__ == "__main__":
    main()
