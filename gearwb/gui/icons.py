"""The workbench's icons, found beside the package."""
from __future__ import annotations

import os

ICON_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                        "icons")
STATUS_ICONS = {"OK": "SpurGearPair.svg", "Warning": "SpurGearPair-warning.svg",
                "Error": "SpurGearPair-error.svg"}


def icon_path(name: str) -> str:
    return os.path.join(ICON_DIR, name)


def status_icon(status: str) -> str:
    """The pair's tree icon for its Status (an unknown status shows as OK)."""
    return icon_path(STATUS_ICONS.get(status, STATUS_ICONS["OK"]))


def warn_if_svg_unreadable() -> None:
    """Qt 6 reads SVG icons only with its SVG plugin, which Debian's FreeCAD 1.1
    does not pull in: without it every gearwb icon shows as FreeCAD's generic one."""
    import FreeCAD as App
    from PySide import QtGui

    if b"svg" not in [bytes(f) for f in QtGui.QImageReader.supportedImageFormats()]:
        App.Console.PrintWarning("gearwb: Qt cannot read SVG images here, so the gear pair's "
                                 "status icons cannot show; install Qt's SVG plugin "
                                 "(Debian: qt6-svg-plugins) and restart FreeCAD\n")
