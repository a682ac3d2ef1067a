"""A document saved by FreeCAD 0.20 (tests/fixtures, made by make_fixture.py)
opens, recomputes and gives the same results and geometry on the FreeCAD that
runs the tests, 0.20 or 1.0."""
from __future__ import annotations

import json
import os
import shutil

import subprocess

import pytest

import gearwb  # noqa: F401 (a plain Python process must import gearwb before opening a pair)
from conftest import ROOT

FIXTURES = os.path.join(ROOT, "tests", "fixtures")


def test_020_document_opens_recomputes_and_agrees(App, tmp_path):
    path = str(tmp_path / "pair.FCStd")
    shutil.copy(os.path.join(FIXTURES, "pair-freecad-0.20.FCStd"), path)
    measured = json.load(open(os.path.join(FIXTURES, "pair-freecad-0.20.json")))
    doc = App.openDocument(path)
    try:
        pair = doc.getObject("SpurGearPair")
        assert pair.Proxy.__class__.__name__ == "SpurGearPair"
        saved = {n: getattr(pair, n) for n in ("CentreDistance", "WorkingPressureAngle", "ContactRatio",
                                               "Backlash", "PinionSpan", "GearTipLimit", "Status")}
        saved = {n: (v.Value if hasattr(v, "Value") else v) for n, v in saved.items()}
        saved_findings = list(pair.Findings)
        for obj in doc.Objects:
            obj.touch()
        doc.recompute()
        assert all(o.State == ["Up-to-date"] for o in doc.Objects), [(o.Name, o.State) for o in doc.Objects]
        for name, value in saved.items():
            now = getattr(pair, name)
            now = now.Value if hasattr(now, "Value") else now
            assert now == (pytest.approx(value, rel=1e-12) if isinstance(value, float) else value), name
        assert list(pair.Findings) == saved_findings
        for solid, volume in zip((pair.PinionSolid, pair.GearSolid), measured["volumes"]):
            assert solid.Shape.Volume == pytest.approx(volume, rel=1e-7)
        for solid, centre in zip((pair.PinionSolid, pair.GearSolid), measured["centres"]):
            assert (solid.Shape.Solids[0].CenterOfMass - App.Vector(*centre)).Length < 1e-6
        for sketch, length in zip((pair.PinionSketch, pair.GearSketch), measured["sketch_lengths"]):
            assert sketch.Shape.Length == pytest.approx(length, rel=1e-9)
    finally:
        App.closeDocument(doc.Name)


def test_020_document_opens_in_freecadcmd_with_the_workbench_installed(tmp_path):
    """As a user has it: gearwb in FreeCAD's Mod folder, nothing imported by hand."""
    home = tmp_path / "home"
    (home / "Mod").mkdir(parents=True)
    os.symlink(ROOT, home / "Mod" / "gearwb")
    path = str(tmp_path / "pair.FCStd")
    shutil.copy(os.path.join(FIXTURES, "pair-freecad-0.20.FCStd"), path)
    probe = ("import FreeCAD as App, sys\n"
             f"d = App.openDocument({path!r})\n"
             "p = d.getObject('SpurGearPair')\n"
             "assert type(p.Proxy).__name__ == 'SpurGearPair', p.Proxy\n"
             "p.PinionTeeth = 16\n"
             "d.recompute()\n"
             "assert p.PinionSketch.GeometryCount == 16 * 6 + 4, p.PinionSketch.GeometryCount\n"
             "sys.exit(0 if all(o.State == ['Up-to-date'] for o in d.Objects) else 4)\n")
    run = subprocess.run(["freecadcmd", "-c", probe], capture_output=True, text=True, timeout=180,
                         env=dict(os.environ, FREECAD_USER_HOME=str(home), PYTHONPATH=""), cwd=str(tmp_path))
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
