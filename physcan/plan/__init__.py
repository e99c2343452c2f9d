"""Planners: where and how to measure, from the object's mesh alone (paper §3, DESIGN "Plan").

Each planner returns JSON-serialisable data that a rig (``physcan.rig``) executes — the
virtual facility's instruments or a real robot — and that the bundle records as its plan.
Planners never read an object's ground truth.

- ``physcan.plan.range_scans``: ``plan_range_scans`` (turntable stops × sensor elevations, §4),
  ``cameras_from_plan`` (the colour cameras mounted with the range sensor)
- ``physcan.plan.probes``: ``plan_probes`` (probe vertices, directions, depth, §5),
  ``plan_views`` (the range-flow cameras)
- ``physcan.plan.rubs``: ``plan_rubs`` (every vertex of a level), ``plan_rubs_at`` (given vertices, §6)
- ``physcan.plan.pings``: ``plan_pings`` (ping vertices, repeats, recording settings, §7)
"""
