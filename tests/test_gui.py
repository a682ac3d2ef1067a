"""The workbench in the real FreeCAD GUI on a virtual screen: one session
(gui_session.py) drives it as a user would; these tests read what it saw."""
from __future__ import annotations

import os

import pytest

from gui_run import ROOT, run_gui_session


@pytest.fixture(scope="module")
def gui(tmp_path_factory):
    shots = tmp_path_factory.mktemp("shots")
    seen, output = run_gui_session(str(shots))
    return seen, output, str(shots)


def test_session_ran_without_tracebacks(gui):
    seen, output, _ = gui
    assert seen, output[-3000:]
    assert "exception" not in seen, seen.get("exception")
    # the GUI swallows exceptions raised in commands and panels: look for them
    for text in (output, seen["report_view"]):
        assert "Traceback" not in text, text[-3000:]
        assert "Exception" not in text, text[-3000:]


def test_workbench_toolbar_and_command(gui):
    seen, _, _ = gui
    assert seen["workbench_listed"]
    assert seen["toolbar"] == ["Spur Gear Pair", "Check mesh", "Animate mesh", "Export pair..."]
    info = seen["info"]
    assert info["menuText"] == "Spur Gear Pair" and info["toolTip"] and info["statusTip"]
    assert info["pixmap"].endswith("SpurGearPair.svg")
    # every command its own icon, and every icon there
    names = [os.path.basename(p) for p in seen["pixmaps"]]
    assert len(set(names)) == 4
    assert all(os.path.isfile(os.path.join(ROOT, "icons", n)) for n in names)
    # no other command of Part, Sketcher or PartDesign uses the shortcut
    assert seen["shortcut_users"] == ["GearWB_SpurGearPair"]


def test_command_needs_a_document(gui):
    seen, _, _ = gui
    assert seen["active_without_document"] is False
    assert seen["active_with_document"] is True


def test_panel_layout_and_live_results(gui):
    seen, _, _ = gui
    assert seen["panel_open"] and seen["folded_hidden"]
    assert seen["first_inputs"] == ["Module", "PressureAngle", "PinionTeeth", "GearTeeth"]
    assert seen["suffixes"] == [" mm", " °"]
    # m = 1, 13 / 17 as typed: centre distance 15, the interference warning in warning colour
    assert "15.0000 mm" in seen["live_results"]
    assert '<span style="color:#b36b00">warning: interference: gear tip radius 9.5000 mm' \
        in seen["live_findings"]
    assert '<span style="color:#c00000">PinionTeeth = 2 is invalid' in seen["live_bad_input"]
    assert seen["ok_refused_on_bad_input"] and seen["objects_before_ok"] == 0


def test_ok_creates_the_pair_in_one_undo_step(gui):
    seen, _, _ = gui
    pair = seen["pair"]
    assert pair["Status"] == "Warning" and "interference" in pair["Label2"]
    assert (pair["Module"], pair["PinionTeeth"]) == (1.0, 13) and pair["State"] == ["Up-to-date"]
    assert pair["children"] == ["PinionSketch", "GearSketch", "PinionSolid", "GearSolid"]
    assert seen["panel_closed_after_ok"]
    assert seen["undo_names"] == ["Spur Gear Pair"]
    assert seen["after_second_undo_objects"] == 0


def test_tree_shows_children_and_status_icon(gui):
    seen, _, _ = gui
    assert seen["tree_children"] == ["SpurGearPair_Pinion", "SpurGearPair_Gear"]
    assert seen["tree_icon_after_insert"] == "Warning"
    assert seen["tree_icon_after_edit"] == "OK"
    pinion, gear = seen["pair"]["colours"]
    assert max(abs(a - b) for a, b in zip(pinion, gear)) > 0.3


def test_double_click_reopens_the_panel_on_the_pair(gui):
    seen, _, _ = gui
    assert seen["reopened_module"] == 1.0
    assert seen["folded_opens"]
    assert seen["clean"]["Status"] == "OK" and seen["clean"]["PinionTeeth"] == 20
    assert seen["clean"]["Backlash"] == pytest.approx((0.08 + 0.13) / 2)
    assert seen["undo_names_after_edit"] == ["Spur Gear Pair", "Spur Gear Pair"]
    assert seen["after_undo_teeth"] == 13


def test_cancel_leaves_the_document_untouched(gui):
    seen, _, _ = gui
    assert seen["cancel_untouched"]


def test_preferences_page_sets_the_panels_defaults(gui):
    seen, _, _ = gui
    assert seen["panel_from_preferences"] == [3.5, "None"]


def test_screenshots_saved(gui):
    _, _, shots = gui
    for name in ("pair-3d.png", "pair-panel.png"):
        path = os.path.join(shots, name)
        with open(path, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
        # a blank image of that size packs to a few kB; a drawn one does not
        assert os.path.getsize(path) > 10000, name


def test_mesh_check_animation_and_export_commands(gui):
    seen, _, _ = gui
    assert seen["pair_commands_active"] == [True, True, True]
    assert "backlash over the cycle" in seen["mesh_dialog"]
    assert seen["mesh_plot_width"] > 300
    lines = seen["mesh_check_property"]
    assert lines[0].startswith("inputs: ") and lines[1] == "overlap: no"
    # the clean pair: recommended backlash 0.105 mm measured at every step
    assert "0.105000-0.105000 mm" in lines[2]
    assert seen["animation_turned_deg"] > 3
    assert seen["animation_restored"] and seen["states_after_animation"] == [["Up-to-date"]]
    assert seen["exported"] == sorted(["gear_pair.json", "gear_pair_equations.txt", "gear_pair.dxf",
                                       "gear_pair.svg", "pinion_points.txt", "gear_points.txt",
                                       "gear_pair.step"])
    assert len(seen["export_asked_to_replace"]) == 1 and "exists" in seen["export_asked_to_replace"][0]
    assert seen["export_replaced"]
