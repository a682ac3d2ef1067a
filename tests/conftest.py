"""Shared test set-up. FreeCAD's modules are found where Debian installs them;
tests that need FreeCAD import it for real and fail (never skip) without it."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FREECAD_LIB_DIRS = ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib")
for _d in FREECAD_LIB_DIRS:
    if os.path.isdir(_d) and _d not in sys.path:
        sys.path.append(_d)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)


@pytest.fixture
def App():
    import FreeCAD

    return FreeCAD


@pytest.fixture
def doc(App):
    d = App.newDocument("gearwb_test")
    name = d.Name
    yield d
    if name in App.listDocuments():  # a test may have closed it to reopen its file
        App.closeDocument(name)


def reopen(App, doc, path):
    """Save ``doc`` to ``path``, close it, open the file again: a real round trip."""
    doc.saveAs(str(path))
    App.closeDocument(doc.Name)
    return App.openDocument(str(path))


def up_to_date(doc):
    return all(o.State == ["Up-to-date"] for o in doc.Objects)


def freecadcmd(code, home, cwd):
    """Run ``code`` in a fresh freecadcmd whose user folder is ``home``."""
    env = dict(os.environ, FREECAD_USER_HOME=str(home), PYTHONPATH="")
    return subprocess.run(["freecadcmd", "-c", code], capture_output=True, text=True, timeout=300,
                          env=env, cwd=str(cwd))


def freecad_homes(tmp_path):
    """Two FreeCAD user folders: one without gearwb, one with it in its Mod folder."""
    bare, installed = tmp_path / "bare", tmp_path / "installed"
    (bare / "Mod").mkdir(parents=True)
    (installed / "Mod").mkdir(parents=True)
    os.symlink(ROOT, installed / "Mod" / "gearwb")
    return bare, installed


def refused_cleanly(pair):
    """A value the pair refused: it says so (Error) and stays a valid, recomputed
    object, so FreeCAD prints no Python stack and reports no failed recompute."""
    return pair.Status == "Error" and pair.State == ["Up-to-date"]


def finished(page, timeout_s=120.0):
    """The page, once TechDraw has projected its views: from FreeCAD 1.0 it does so
    on worker threads whose results arrive through Qt's event loop, which a plain
    Python process must run itself (0.20 projects them at once)."""
    import locale
    import time

    views = [v for v in page.Views if v.TypeId == "TechDraw::DrawViewPart"]
    if all(v.getVisibleEdges() for v in views):
        return page
    try:
        from PySide6 import QtCore
    except ImportError:
        from PySide2 import QtCore
    # a QCoreApplication made after FreeCAD sets the C locale: text files and
    # pipes would then read as ASCII for the rest of the session
    ctype = locale.setlocale(locale.LC_CTYPE)
    app = QtCore.QCoreApplication.instance() or QtCore.QCoreApplication([])
    locale.setlocale(locale.LC_CTYPE, ctype)
    end = time.time() + timeout_s
    while not all(v.getVisibleEdges() for v in views) and time.time() < end:
        app.processEvents()
        time.sleep(0.02)
    return page
