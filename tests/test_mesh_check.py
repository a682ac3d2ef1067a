"""The kinematic mesh check on real built pairs: the play it measures by turning
the gear against the held pinion, against the backlash applied. Lengths in mm."""
from __future__ import annotations

import math

import pytest

import gearwb
from gearwb.app.mesh_check import check_mesh, record_on_pair
from gearwb.app.mesh_plot import plot_mesh_check

UM = 1e-3


def checked(doc, **inputs):
    pair = gearwb.make_spur_gear_pair(doc, MakeSolids=False, **inputs)
    return pair, check_mesh(pair)


def test_default_pair_play_equals_backlash_at_every_step(doc):
    pair, m = checked(doc)
    assert len(m.steps) == 60
    # one angular pitch of the pinion: one base pitch along the line of action
    assert m.steps[-1].pinion_angle_deg == pytest.approx(360 / 20 * 59 / 60)
    for s in m.steps:
        assert s.play_mm == pytest.approx(0.05, abs=1 * UM)
        assert s.clearance_mm == pytest.approx(0.05 * math.cos(math.radians(20)) / 2, abs=1e-6)
    assert not m.overlap_steps
    assert m.transmission_error_pp_um < 0.01       # involute: constant ratio
    assert m.contact_ratio_seen == pytest.approx(1.6352, abs=1 / 30)


def test_play_by_centre_distance(doc):
    pair, m = checked(doc, BacklashSource="Custom", CustomBacklash=0.2, BacklashBy="CentreDistance")
    for s in m.steps:
        assert s.play_mm == pytest.approx(0.2, abs=1 * UM)
    assert not m.overlap_steps


def test_no_backlash_no_play_no_overlap(doc):
    pair, m = checked(doc, BacklashSource="None")
    assert max(s.play_mm for s in m.steps) < 1e-6
    assert not m.overlap_steps and m.max_overlap_area_mm2 < 1e-6


def test_tips_engaging_below_the_form_circle_overlap(doc):
    # k = 1.2 against a rack whose straight flank ends 1.0 m below the pitch line:
    # the gear tip meets the pinion's fillet, which is not conjugate (eq. 6-8 agrees)
    pair, m = checked(doc, Module=1, PinionTeeth=10, GearTeeth=30, AddendumFactor=1.2,
                      BacklashSource="None")
    assert any(f.startswith("warning: interference") for f in pair.Findings)
    assert len(m.overlap_steps) > 30 and m.max_overlap_area_mm2 > 1e-5
    record_on_pair(pair, m)
    assert pair.Status == "Error"
    assert any(f.startswith("error: overlap: the kinematic mesh check") for f in pair.Findings)
    pair.GearTeeth = 31  # the check was for other inputs: the finding goes
    doc.recompute()
    assert not any("overlap" in f for f in pair.Findings)


def test_generated_pinion_clears_the_interference_eq7_predicts(doc):
    # 13 / 17 interferes by eq. 6-8 for unmodified flanks, but the rack that cut the
    # pinion removed that material (undercut): the built pair turns freely
    pair, m = checked(doc, Module=1, PinionTeeth=13, GearTeeth=17)
    assert any(f.startswith("warning: interference") for f in pair.Findings)
    assert not m.overlap_steps
    assert min(s.play_mm for s in m.steps) == pytest.approx(0.025, abs=1 * UM)


def test_plot_is_written(doc, tmp_path):
    pair = gearwb.make_spur_gear_pair(doc, MakeSolids=False, PinionTeeth=25, GearTeeth=31)
    m = check_mesh(pair, steps=12)
    png = plot_mesh_check(m, str(tmp_path / "mesh.png"))
    svg = plot_mesh_check(m, str(tmp_path / "mesh.svg"), "25 / 31")
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    text = open(svg).read()
    assert "<svg" in text and "25 / 31" in text and "backlash, um" in text
