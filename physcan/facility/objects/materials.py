"""Named isotropic materials for the virtual facility's ground-truth objects.

Values are literature-typical, not measurements of a particular specimen (sources:
Ashby, *Materials Selection in Mechanical Design*; engineeringtoolbox.com tables; for the
fired earthenware, ceramics handbooks give E ≈ 10–30 GPa, ν ≈ 0.2, ρ ≈ 1.8–2.2 g/cm³).

Damping is Rayleigh damping, C = alpha M + beta K, so a mode at angular frequency ω
decays at d = alpha/2 + beta ω²/2 (1/s, amplitude e-folding rate; T60 ≈ 6.91/d).
Symbols: E young (Pa), ν poisson, ρ density (kg/m³), μ Coulomb friction coefficient.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Material:
    """Attributes
    ----------
    name : str
    young : float, Pa
    poisson : float, in (-1, 0.5)
    density : float, kg/m³
    rayleigh : (alpha 1/s, beta s)
    mu : float, default Coulomb friction coefficient of the surface
    description : str
    roughness : (a1, a2, sigma, period_m), default AR(2) roughness of μ̃ (see SurfaceMaps)
    albedo : (3,) linear RGB in [0, 1], default surface colour
    """

    name: str
    young: float
    poisson: float
    density: float
    rayleigh: tuple
    mu: float
    description: str = ""
    roughness: tuple = (0.5, 0.1, 0.01, 0.0)
    albedo: tuple = (0.6, 0.6, 0.6)

    def __post_init__(self):
        if not self.young > 0:
            raise ValueError(f"Material {self.name!r}: young={self.young!r} Pa; must be > 0")
        if not -1.0 < self.poisson < 0.5:
            raise ValueError(f"Material {self.name!r}: poisson={self.poisson!r}; allowed: (-1, 0.5)")
        if not self.density > 0:
            raise ValueError(f"Material {self.name!r}: density={self.density!r} kg/m³; must be > 0")
        if len(self.rayleigh) != 2 or min(self.rayleigh) < 0:
            raise ValueError(f"Material {self.name!r}: rayleigh={self.rayleigh!r}; "
                             "allowed: (alpha ≥ 0 in 1/s, beta ≥ 0 in s)")
        if not self.mu >= 0:
            raise ValueError(f"Material {self.name!r}: mu={self.mu!r}; must be ≥ 0")


MATERIALS: dict[str, Material] = {m.name: m for m in (
    # Heavy damping: at 100 Hz d ≈ 20 + 200 1/s, a dull thud.
    Material("soft-toy", 30e3, 0.35, 150.0, (40.0, 1e-3), 0.55,
             "stuffed fabric toy (polyester fill)", (0.6, 0.1, 0.02, 0.0), (0.8, 0.45, 0.1)),
    # Light damping: d ≈ 3.3 1/s at 1 kHz (T60 ≈ 2.1 s), ≈ 10 1/s at 5 kHz (T60 ≈ 0.7 s).
    Material("clay", 20e9, 0.2, 2000.0, (6.0, 1.5e-8), 0.5,
             "fired earthenware (terracotta)", (0.7, 0.1, 0.01, 0.0), (0.62, 0.27, 0.13)),
    # ν kept below 0.49 so linear P1 tetrahedra do not lock.
    Material("rubber", 2e6, 0.45, 1100.0, (20.0, 1e-5), 0.8,
             "natural rubber", (0.4, 0.1, 0.02, 0.0), (0.1, 0.1, 0.1)),
    Material("wood", 11e9, 0.3, 600.0, (10.0, 1e-7), 0.4,
             "hardwood, isotropic approximation of along-grain values", (0.6, 0.2, 0.01, 0.0),
             (0.55, 0.38, 0.2)),
    Material("steel", 200e9, 0.3, 7850.0, (0.5, 1e-9), 0.5,
             "structural steel, dry contact", (0.3, 0.1, 0.003, 0.0), (0.55, 0.56, 0.58)),
    Material("plastic", 2.3e9, 0.35, 1050.0, (10.0, 5e-7), 0.35,
             "ABS thermoplastic", (0.4, 0.1, 0.005, 0.0), (0.7, 0.7, 0.72)),
)}


def get_material(name: str) -> Material:
    """The named material.

    Raises
    ------
    ValueError
        If ``name`` is not one of ``MATERIALS`` (the message lists the known names).
    """
    try:
        return MATERIALS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown material {name!r}; known materials: "
                         f"{', '.join(sorted(MATERIALS))}") from None


def as_material(material) -> Material:
    """A Material from a name, a Material, or a dict of explicit parameters.

    A dict needs ``young``, ``poisson``, ``density`` and may give ``rayleigh`` (default
    (0, 0)), ``mu`` (default 0.5), ``name`` (default "custom"), ``description``,
    ``roughness`` and ``albedo``.
    """
    if isinstance(material, Material):
        return material
    if isinstance(material, str):
        return get_material(material)
    if isinstance(material, dict):
        missing = {"young", "poisson", "density"} - set(material)
        if missing:
            raise ValueError(f"material dict is missing {sorted(missing)}; needs young (Pa), "
                             "poisson, density (kg/m³); optional rayleigh, mu, name")
        kw = {"name": "custom", "rayleigh": (0.0, 0.0), "mu": 0.5, **material}
        kw["rayleigh"] = tuple(kw["rayleigh"])
        return Material(**kw)
    raise ValueError(f"material={material!r}; allowed: a name ({', '.join(sorted(MATERIALS))}), "
                     "a Material, or a dict of explicit parameters")
