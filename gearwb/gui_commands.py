"""The workbench's commands."""
from __future__ import annotations

import FreeCAD as App
import FreeCADGui as Gui

from .viewprovider import icon_path

QT_TRANSLATE_NOOP = App.Qt.QT_TRANSLATE_NOOP
SPUR_GEAR_PAIR = "GearWB_SpurGearPair"
COMMANDS = [SPUR_GEAR_PAIR]
SHORTCUT = "G, P"


class SpurGearPairCommand:
    def GetResources(self) -> dict:
        return {
            "Pixmap": icon_path("SpurGearPair.svg"),
            "MenuText": QT_TRANSLATE_NOOP("GearWB_SpurGearPair", "Spur Gear Pair"),
            "ToolTip": QT_TRANSLATE_NOOP(
                "GearWB_SpurGearPair",
                "Insert a checked, parametric spur gear pair: involute sketches, solids, "
                "interference, backlash, cutter, contact ratio and undercut checks"),
            "StatusTip": QT_TRANSLATE_NOOP("GearWB_SpurGearPair",
                                           "Insert a checked spur gear pair into the active document"),
            "Accel": SHORTCUT,
        }

    def IsActive(self) -> bool:
        # like FreeCAD's own part primitives: needs a document to add to
        return App.ActiveDocument is not None

    def Activated(self) -> None:
        from .taskpanel import SpurGearPairTaskPanel

        Gui.Control.showDialog(SpurGearPairTaskPanel(doc=App.ActiveDocument))


def register() -> None:
    if SPUR_GEAR_PAIR not in Gui.listCommands():
        Gui.addCommand(SPUR_GEAR_PAIR, SpurGearPairCommand())
