"""Command line: ``python -m gearwb COMMAND``.

  report [Property=value ...]     the design report of a pair (defaults otherwise)
  table2 [PINION GEAR]            the paper's Table 2 for that pair (default 20 40)
  build [--out DIR] [Property=value ...]
                                  build the pair in FreeCAD: document, STEP, report
  install | uninstall             link the workbench into FreeCAD's Mod folder
"""
from __future__ import annotations

import sys
from typing import Sequence

from .errors import GearError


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
        from .design import design_pair
        from .report import design_report

        print(design_report(design_pair(**parse_properties(args))))
        return 0
    if command == "table2":
        from .report import table2

        teeth = [int(a) for a in args[:2]] or [20, 40]
        print(table2(*teeth))
        return 0
    if command == "build":
        from .main_job import build

        return build(args)
    if command in ("install", "uninstall"):
        from . import install

        return getattr(install, command)()
    print(__doc__)
    return 0 if command == "help" else 2
