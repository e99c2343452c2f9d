"""Planners: where and how to measure, from the object's mesh alone (paper §3, DESIGN "Plan").

Each planner returns JSON-serialisable data that a rig (``physcan.rig``) executes — the
virtual facility's instruments or a real robot — and that the bundle records as its plan.
Planners never read an object's ground truth.

- ``physcan.plan.rubs``: ``plan_rubs`` (every vertex of a level), ``plan_rubs_at`` (given vertices)
"""
