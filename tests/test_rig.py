"""physcan.rig: the virtual rubber and a replay of its recording are the same rig to exploration."""
import numpy as np
import pytest

from physcan.contact_texture.explore import explore_contact_texture
from physcan.facility.instruments.rubber import VirtualRubbingProbe
from physcan.facility.objects.block import make_block, top_face_mesh
from physcan.plan.rubs import plan_rubs_at
from physcan.rig import ReplayRubbingProbe, RubbingProbe


@pytest.fixture(scope="module")
def top():
    """A small block with a friction step at x = 0 and its top face as the scanned mesh."""
    block = make_block()
    return block, top_face_mesh(block)


def test_virtual_and_replay_rubbers_implement_the_protocol(top):
    block, mesh = top
    live = VirtualRubbingProbe(block, mesh, seed=1)
    assert isinstance(live, RubbingProbe)
    recs, inst = live.acquire(plan_rubs_at(mesh, [0, 1], seed=0))
    replay = ReplayRubbingProbe(recs, inst)
    assert isinstance(replay, RubbingProbe)
    assert len(recs.rubs) == 2 and inst["force_sensor"]


def test_replay_serves_each_recorded_rub_once_at_its_vertex(top):
    block, mesh = top
    recs, inst = VirtualRubbingProbe(block, mesh, seed=1).acquire(plan_rubs_at(mesh, [3, 3, 5], seed=0))
    replay = ReplayRubbingProbe(recs, inst)
    got, inst2 = replay.acquire({"rub_ids": [10, 11, 12, 13], "vertices": [3, 5, 3, 3]})
    assert [r.rub_id for r in got.rubs] == [10, 11, 12]             # the third rub at vertex 3 was never recorded
    assert [int(r.vertex) for r in got.rubs] == [3, 5, 3]
    np.testing.assert_array_equal(got.rubs[0].position, recs.rubs[0].position)
    np.testing.assert_array_equal(got.rubs[2].position, recs.rubs[1].position)
    assert inst2 == inst and replay.remaining(3) == 0


def test_exploration_on_a_replayed_recording_repeats_the_live_run(top):
    """Active exploration against recorded data: replaying what the live rig measured gives
    the same rubs in the same order (the exploration reads only records)."""
    block, mesh = top
    opts = {"path_length": 0.006}
    live = explore_contact_texture(mesh, VirtualRubbingProbe(block, mesh, seed=9), seed=0, budget=24,
                                   plan_options=opts)
    _, inst = VirtualRubbingProbe(block, mesh, seed=9).acquire(plan_rubs_at(mesh, [0], seed=0))
    again = explore_contact_texture(mesh, ReplayRubbingProbe(live, inst), seed=0, budget=24, plan_options=opts)
    assert len(live.rubs) >= 12
    assert [int(r.vertex) for r in again.rubs] == [int(r.vertex) for r in live.rubs]
    for a, b in zip(live.rubs, again.rubs):
        np.testing.assert_array_equal(a.force_raw, b.force_raw)
