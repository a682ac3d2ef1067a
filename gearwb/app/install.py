"""Install the workbench for the FreeCAD on this machine: a link in its user
Mod folder, found by asking FreeCAD itself (0.20 and 1.0 differ)."""
from __future__ import annotations

import os
import shutil
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LINK_NAME = "gearwb"


def user_mod_dir() -> str:
    """The Mod folder of the user FreeCAD runs as (FREECAD_USER_HOME honoured)."""
    freecadcmd = shutil.which("freecadcmd") or shutil.which("FreeCADCmd")
    if freecadcmd is None:
        raise SystemExit("gearwb: freecadcmd not found; install FreeCAD first (bash run.sh install does)")
    run = subprocess.run([freecadcmd, "-c", "import FreeCAD; print('DIR=' + FreeCAD.getUserAppDataDir())"],
                         capture_output=True, text=True, timeout=120)
    found = [line[4:] for line in run.stdout.splitlines() if line.startswith("DIR=")]
    if not found:
        raise SystemExit(f"gearwb: could not ask FreeCAD for its user folder:\n{run.stderr}")
    return os.path.join(found[0], "Mod")


def install() -> int:
    mod = user_mod_dir()
    os.makedirs(mod, exist_ok=True)
    link = os.path.join(mod, LINK_NAME)
    if os.path.islink(link):
        os.unlink(link)
    elif os.path.exists(link):
        raise SystemExit(f"gearwb: {link} exists and is not a link of ours; remove it first")
    os.symlink(ROOT, link)
    print(f"gearwb: linked {link} -> {ROOT}; restart FreeCAD and pick the Gear Pair workbench")
    return 0


def uninstall() -> int:
    link = os.path.join(user_mod_dir(), LINK_NAME)
    if os.path.islink(link):
        os.unlink(link)
        print(f"gearwb: removed {link}")
    else:
        print(f"gearwb: nothing to remove at {link}")
    return 0
