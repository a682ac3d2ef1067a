"""The workbench's page in Edit > Preferences: the defaults of a new pair."""
from __future__ import annotations

import FreeCADGui as Gui
from PySide import QtGui

from .inputs import BacklashSource
from .preferences import save_defaults, saved_defaults


class GearPairPreferencesPage:
    def __init__(self, parent=None) -> None:
        self.form = QtGui.QWidget()
        self.form.setWindowTitle("Gear Pair")
        grid = QtGui.QFormLayout(self.form)
        self.module = QtGui.QDoubleSpinBox()
        self.module.setRange(0.01, 100)
        self.module.setDecimals(4)
        self.module.setSuffix(" mm")
        self.angle = QtGui.QDoubleSpinBox()
        self.angle.setRange(0.5, 44.5)
        self.angle.setSuffix(" °")
        self.source = QtGui.QComboBox()
        self.source.addItems([e.value for e in BacklashSource])
        self.solids = QtGui.QCheckBox()
        grid.addRow("Module", self.module)
        grid.addRow("Pressure angle", self.angle)
        grid.addRow("Backlash source", self.source)
        grid.addRow("Make solids", self.solids)

    def loadSettings(self) -> None:
        d = saved_defaults()
        self.module.setValue(d["Module"])
        self.angle.setValue(d["PressureAngle"])
        self.source.setCurrentIndex(self.source.findText(d["BacklashSource"]))
        self.solids.setChecked(d["MakeSolids"])

    def saveSettings(self) -> None:
        save_defaults(self.module.value(), self.angle.value(), self.source.currentText(),
                      self.solids.isChecked())


def register() -> None:
    Gui.addPreferencePage(GearPairPreferencesPage, "Gear Pair")
