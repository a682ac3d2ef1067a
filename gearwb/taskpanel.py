"""The task panel: the FreeCAD counterpart of the paper's design window. The
four main inputs first, the rest folded; results and findings update as the
user types; OK creates (or changes) the pair in one undo step."""
from __future__ import annotations

from typing import Any

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

from .design import PairDesign, design_pair
from .errors import GearError
from .feature import INPUTS, ENUMS, make_spur_gear_pair, read_inputs
from .findings import Level
from .inputs import GearPairInputs, MAX_MODULE_MM, MAX_TEETH
from .preferences import saved_defaults

translate = App.Qt.translate
LEVEL_COLOURS = {Level.INFO: "#333333", Level.WARNING: "#b36b00", Level.ERROR: "#c00000"}
MAIN = ("Module", "PressureAngle", "PinionTeeth", "GearTeeth")
PANEL_NAME = "GearPairTaskPanel"


def _double(minimum: float, maximum: float, decimals: int, suffix: str = "") -> QtGui.QDoubleSpinBox:
    box = QtGui.QDoubleSpinBox()
    box.setRange(minimum, maximum)
    box.setDecimals(decimals)
    box.setSuffix(suffix)
    box.setKeyboardTracking(True)
    return box


def _editor(name: str) -> QtGui.QWidget:
    """A widget for one input, with a range a little wider than the valid one so
    the panel can say what is wrong instead of silently stopping."""
    if name in ENUMS:
        box = QtGui.QComboBox()
        box.addItems(ENUMS[name])
        return box
    if name in ("PinionTeeth", "GearTeeth"):
        box = QtGui.QSpinBox()
        box.setRange(1, 10 * MAX_TEETH)
        return box
    if name in ("Module", "FaceWidth", "CustomBacklash"):
        return _double(0.0, 100 * MAX_MODULE_MM, 4, " mm")
    if name == "PressureAngle":
        return _double(0.0, 90.0, 3, " °")
    return _double(-10.0, 10.0, 4)


class SpurGearPairTaskPanel:
    def __init__(self, doc: Any = None, pair: Any = None) -> None:
        self.doc = pair.Document if pair is not None else (doc or App.ActiveDocument)
        self.pair = pair
        self.form = QtGui.QWidget()
        self.form.setObjectName(PANEL_NAME)
        self.form.setWindowTitle(translate("GearWB", "Spur Gear Pair"))
        self.editors: dict[str, QtGui.QWidget] = {}
        layout = QtGui.QVBoxLayout(self.form)
        layout.addLayout(self._inputs_grid(MAIN))
        self.more = QtGui.QToolButton()
        self.more.setObjectName("more")
        self.more.setText(translate("GearWB", "More inputs"))
        self.more.setCheckable(True)
        self.more.setToolButtonStyle(QtCore.Qt.ToolButtonTextBesideIcon)
        self.more.setArrowType(QtCore.Qt.RightArrow)
        layout.addWidget(self.more)
        self.folded = QtGui.QWidget()
        self.folded.setLayout(self._inputs_grid([n for n in INPUTS if n not in MAIN]))
        self.make_solids = QtGui.QCheckBox(translate("GearWB", "Make solids"))
        self.make_solids.setObjectName("MakeSolids")
        self.folded.layout().addWidget(self.make_solids, len(INPUTS), 0, 1, 2)
        self.folded.setVisible(False)
        layout.addWidget(self.folded)
        self.more.toggled.connect(self._fold)
        self.results = QtGui.QLabel()
        self.results.setObjectName("results")
        self.results.setTextInteractionFlags(QtCore.Qt.TextSelectableByMouse)
        layout.addWidget(self.results)
        self.findings = QtGui.QLabel()
        self.findings.setObjectName("findings")
        self.findings.setWordWrap(True)
        layout.addWidget(self.findings)
        layout.addStretch(1)
        self._load()
        for name, box in self.editors.items():
            signal = box.currentIndexChanged if isinstance(box, QtGui.QComboBox) else box.valueChanged
            signal.connect(self.update)
        self.update()

    def _inputs_grid(self, names) -> QtGui.QGridLayout:
        grid = QtGui.QGridLayout()
        for row, name in enumerate(names):
            box = _editor(name)
            box.setObjectName(name)
            box.setToolTip(INPUTS[name][2])
            self.editors[name] = box
            grid.addWidget(QtGui.QLabel(translate("GearWB", _label(name))), row, 0)
            grid.addWidget(box, row, 1)
        return grid

    def _fold(self, open_: bool) -> None:
        self.folded.setVisible(open_)
        self.more.setArrowType(QtCore.Qt.DownArrow if open_ else QtCore.Qt.RightArrow)

    def _load(self) -> None:
        if self.pair is not None:
            values = read_inputs(self.pair).as_properties()
            make_solids = self.pair.MakeSolids
        else:
            values = GearPairInputs().as_properties()
            saved = saved_defaults()
            make_solids = saved.pop("MakeSolids")
            values.update(saved)
        for name, value in values.items():
            box = self.editors[name]
            if isinstance(box, QtGui.QComboBox):
                box.setCurrentIndex(box.findText(value))
            else:
                box.setValue(value)
        self.make_solids.setChecked(make_solids)

    def values(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for name, box in self.editors.items():
            out[name] = box.currentText() if isinstance(box, QtGui.QComboBox) else box.value()
        return out

    def update(self, *_: Any) -> None:
        try:
            d = design_pair(**self.values())
        except GearError as e:
            self.results.setText("")
            self.findings.setText(f'<span style="color:{LEVEL_COLOURS[Level.ERROR]}">{_html(str(e))}</span>')
            return
        self.results.setText(_results_html(d))
        self.findings.setText("<br>".join(
            f'<span style="color:{LEVEL_COLOURS[f.level]}">{_html(str(f))}</span>' for f in d.findings))

    def accept(self) -> bool:
        values = self.values()
        try:
            design_pair(**values)
        except GearError:
            return False  # the panel already says what is wrong; stay open
        self.doc.openTransaction(translate("GearWB", "Spur Gear Pair"))
        try:
            if self.pair is None:
                self.pair = make_spur_gear_pair(self.doc, MakeSolids=self.make_solids.isChecked(), **values)
            else:
                for name, value in values.items():
                    setattr(self.pair, name, value)
                self.pair.MakeSolids = self.make_solids.isChecked()
                self.doc.recompute()
        finally:
            self.doc.commitTransaction()
        self._close()
        return True

    def reject(self) -> bool:
        self._close()
        return True

    def _close(self) -> None:
        Gui.Control.closeDialog()
        if Gui.ActiveDocument is not None and Gui.ActiveDocument.getInEdit() is not None:
            Gui.ActiveDocument.resetEdit()

    def getStandardButtons(self) -> int:
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)


def _label(name: str) -> str:
    words, word = [], ""
    for ch in name:
        if ch.isupper() and word:
            words.append(word)
            word = ch.lower()
        else:
            word += ch.lower()
    words.append(word)
    return " ".join(words).capitalize()


def _html(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _results_html(d: PairDesign) -> str:
    rows = [
        ("Pitch diameters", f"{2 * d.pinion.pitch_radius:.3f} / {2 * d.gear.pitch_radius:.3f} mm"),
        ("Tip diameters", f"{2 * d.pinion.tip_radius:.3f} / {2 * d.gear.tip_radius:.3f} mm"),
        ("Centre distance", f"{d.centre_distance:.4f} mm"),
        ("Contact ratio", f"{d.contact_ratio:.4f}"),
        ("Backlash", f"{d.backlash:.4f} mm"),
        ("Min pinion teeth", f"{d.min_pinion_teeth:.2f}"),
        ("Status", d.status),
    ]
    cells = "".join(f"<tr><td>{translate('GearWB', k)}</td><td>&nbsp;{v}</td></tr>" for k, v in rows)
    return f"<table>{cells}</table>"
