"""The behavior model: geometry plus every behavior registered to it (DESIGN.md).

This is the in-memory form of one ``.glb`` file; ``write_model`` / ``read_model``
convert it bit-exactly.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..contact_texture.model import ContactTexture
from ..deformation.model import GreensFunction
from ..geometry.display import DisplaySurface
from ..geometry.model import MultiresMesh
from ..sound.model import ModalModel


@dataclass(frozen=True, eq=False)
class BehaviorModel:
    """Attributes
    ----------
    name : str, the object's name
    mesh : MultiresMesh
    deformation, contact_texture, sound : the behaviors, or None where not scanned
    display : DisplaySurface or None, the surface drawn in place of the finest level (a user
        mesh's own detail, bound barycentrically to it; extension 1.4, ``geometry.display``)
    provenance : dict, JSON-serialisable: ``bundle`` (name and content hash), ``software``
        (physcan version), ``residuals`` (per-part fit figures), ``created_by``
    """

    name: str
    mesh: MultiresMesh
    deformation: GreensFunction | None = None
    contact_texture: ContactTexture | None = None
    sound: ModalModel | None = None
    provenance: dict = field(default_factory=dict)
    display: DisplaySurface | None = None
