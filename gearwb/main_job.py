"""The main job: a pair built from the defaults (or the inputs given), written
out as a FreeCAD document, a STEP file, the design report and a picture."""
from __future__ import annotations

import argparse
import os
from typing import Any, Sequence

from .cli import parse_properties


def build(args: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="gearwb build", description=__doc__)
    parser.add_argument("--out", default="out", help="folder for the files (default: out)")
    parser.add_argument("inputs", nargs="*", help="Property=value, e.g. Module=3 PinionTeeth=17")
    opts = parser.parse_args(list(args))
    inputs = parse_properties(opts.inputs)

    import FreeCAD as App

    from .design import design_pair
    from .feature import make_spur_gear_pair
    from .report import design_report

    design = design_pair(**{k: v for k, v in inputs.items() if k != "MakeSolids"})
    os.makedirs(opts.out, exist_ok=True)
    doc = App.newDocument("GearPair")
    pair = make_spur_gear_pair(doc, **inputs)
    paths = {
        "document": os.path.join(opts.out, "gear_pair.FCStd"),
        "report": os.path.join(opts.out, "design_report.txt"),
        "picture": os.path.join(opts.out, "gear_pair.svg"),
    }
    doc.saveAs(os.path.abspath(paths["document"]))
    with open(paths["report"], "w") as f:
        f.write(design_report(design) + "\n")
    with open(paths["picture"], "w") as f:
        f.write(pair_svg(pair))
    if pair.MakeSolids:
        import Part

        paths["STEP"] = os.path.join(opts.out, "gear_pair.step")
        Part.export([pair.PinionSolid, pair.GearSolid], os.path.abspath(paths["STEP"]))
    print(design_report(design))
    print()
    for what, path in paths.items():
        print(f"wrote {what:9} {path}")
    App.closeDocument(doc.Name)
    return 0 if design.status != "Error" else 1


def pair_svg(pair: Any, size_px: int = 900) -> str:
    """The two placed outlines as an SVG drawing, seen from +Z, from the built sketches."""
    outlines = []
    box = None
    for sketch, colour in ((pair.PinionSketch, "#3d85c6"), (pair.GearSketch, "#e6a23c")):
        points = []
        for edge in sketch.Shape.Edges:
            points += edge.discretize(Deflection=0.002)
        outlines.append((points, colour))
        bb = sketch.Shape.BoundBox
        box = bb if box is None else box.united(bb)
    scale = size_px / max(box.XLength, box.YLength)
    width, height = box.XLength * scale, box.YLength * scale

    def xy(p):
        return f"{(p.x - box.XMin) * scale:.2f},{(box.YMax - p.y) * scale:.2f}"

    body = "\n".join(
        f'<polygon points="{" ".join(xy(p) for p in pts)}" fill="{c}" fill-opacity="0.55" '
        f'stroke="#222" stroke-width="0.6"/>' for pts, c in outlines)
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
            f'viewBox="0 0 {width:.2f} {height:.2f}">\n'
            f'<rect width="100%" height="100%" fill="white"/>\n{body}\n'
            f'<text x="8" y="20" font-family="sans-serif" font-size="14">{pair.Label2}</text>\n'
            "</svg>\n")
