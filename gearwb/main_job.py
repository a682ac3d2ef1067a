"""The main job: a pair built from the defaults (or the inputs given), written
out as a FreeCAD document, the design report, STEP, DXF, SVG (the picture),
point lists and parameter files."""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
from typing import Sequence

from .cli import parse_properties


def build(args: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="gearwb build", description=__doc__)
    parser.add_argument("--out", default="out", help="folder for the files (default: out)")
    parser.add_argument("--gui", action="store_true",
                        help="then open the document in the FreeCAD GUI (needs a display)")
    parser.add_argument("inputs", nargs="*", help="Property=value, e.g. Module=3 PinionTeeth=17")
    opts = parser.parse_args(list(args))
    inputs = parse_properties(opts.inputs)

    import FreeCAD as App

    from .design import design_pair
    from .exports import export_all
    from .feature import make_spur_gear_pair
    from .report import design_report

    design = design_pair(**{k: v for k, v in inputs.items() if k != "MakeSolids"})
    os.makedirs(opts.out, exist_ok=True)
    doc = App.newDocument("GearPair")
    pair = make_spur_gear_pair(doc, **inputs)
    paths = {"document": os.path.join(opts.out, "gear_pair.FCStd"),
             "design report": os.path.join(opts.out, "design_report.txt")}
    doc.saveAs(os.path.abspath(paths["document"]))
    with open(paths["design report"], "w") as f:
        f.write(design_report(design) + "\n")
    # the main job's own folder: re-running it replaces what it wrote before
    paths.update(export_all(pair, opts.out, overwrite=True))
    App.closeDocument(doc.Name)
    print(design_report(design))
    print()
    for what, path in paths.items():
        print(f"wrote {what:18} {path}")
    if opts.gui:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or not shutil.which("freecad"):
            print("gearwb: --gui needs a display and the freecad package; the files are written")
        else:
            subprocess.Popen(["freecad", os.path.abspath(paths["document"])])
    return 0 if design.status != "Error" else 1
