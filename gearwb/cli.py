"""Command line: ``python -m gearwb COMMAND``.

  report [Property=value ...]     the design report of a pair (defaults otherwise)
  table2 [PINION GEAR]            the paper's Table 2 for that pair (default 20 40)
  build [--out DIR] [--gui] [Property=value ...]
                                  build the pair in FreeCAD: document, STEP, report
  install | uninstall             link the workbench into FreeCAD's Mod folder
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from typing import Sequence

from .core.errors import GearError


def parse_properties(words: Sequence[str]) -> dict[str, object]:
    """``Module=3 PinionTeeth=17 BacklashSource=Custom`` -> keyword inputs."""
    out: dict[str, object] = {}
    for word in words:
        name, sep, text = word.partition("=")
        if not sep:
            raise SystemExit(f"gearwb: expected Property=value, got {word!r}")
        out[name] = _number_or_text(text)
    return out


def _number_or_text(text: str) -> object:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    return text


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    command = args.pop(0) if args else "help"
    try:
        return _run(command, args)
    except GearError as e:
        print(f"gearwb: {e}", file=sys.stderr)
        return 2


def _run(command: str, args: list[str]) -> int:
    if command == "report":
        from .core.design import design_pair
        from .core.report import design_report

        print(design_report(design_pair(**parse_properties(args))))
        return 0
    if command == "table2":
        from .core.report import table2

        teeth = [int(a) for a in args[:2]] or [20, 40]
        print(table2(*teeth))
        return 0
    if command == "build":
        return _build(args)
    if command in ("install", "uninstall"):
        from .app import install

        return int(getattr(install, command)())
    print(__doc__)
    return 0 if command == "help" else 2


def _build(args: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="gearwb build",
                                     description="Build a pair in FreeCAD and write its files.")
    parser.add_argument("--out", default="out", help="folder for the files (default: out)")
    parser.add_argument("--gui", action="store_true",
                        help="then open the document in the FreeCAD GUI (needs a display)")
    parser.add_argument("inputs", nargs="*", help="Property=value, e.g. Module=3 PinionTeeth=17")
    opts = parser.parse_args(list(args))
    from .app.build_job import build_pair_files

    built = build_pair_files(parse_properties(opts.inputs), opts.out)
    print(built.report)
    print()
    for what, path in built.files.items():
        print(f"wrote {what:18} {path}")
    if opts.gui:
        _open_in_gui(built.files["document"])
    return 0 if built.design.status != "Error" else 1


def _open_in_gui(document: str) -> None:
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or not shutil.which("freecad"):
        print("gearwb: --gui needs a display and the freecad package; the files are written")
    else:
        subprocess.Popen(["freecad", os.path.abspath(document)])
