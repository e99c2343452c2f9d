"""The behaviour modalities a scan measures and a model holds (paper §5–7), named once.

Every list of modalities in the package (the scan pipeline, the CLI's ``--only``, the bundle's
writer, template and checks, the fit status) is this one, in this order.
"""

#: The measured behaviours: deformation (§5), contact texture (§6), sound (§7).
MODALITIES = ("deformation", "contact_texture", "sound")

#: The parts of a bundle and a model: the geometric model (§4), which every one has, and the modalities.
PARTS = ("geometry",) + MODALITIES
