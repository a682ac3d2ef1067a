"""Run by the real FreeCAD GUI (under Xvfb) from test_gui.py: drives the
workbench as a user would and writes what it saw to $GEARWB_GUI_OUT (JSON).
Screenshots go to $GEARWB_SHOTS. Not collected by pytest."""
import json
import os
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

OUT = os.environ["GEARWB_GUI_OUT"]
SHOTS = os.environ.get("GEARWB_SHOTS", "")
seen = {}


def wait(ms=50):
    end = QtCore.QTime.currentTime().addMSecs(ms)
    while QtCore.QTime.currentTime() < end:
        QtGui.QApplication.processEvents()


def mw():
    return Gui.getMainWindow()


def panel():
    return mw().findChild(QtGui.QWidget, "GearPairTaskPanel")


def editor(name):
    return panel().findChild(QtGui.QWidget, name)


def label_text(name):
    return panel().findChild(QtGui.QLabel, name).text()


def press(which):
    for box in mw().findChildren(QtGui.QDialogButtonBox):
        for b in box.buttons():
            if box.standardButton(b) == which and b.isVisible():
                b.click()
                wait(300)
                return True
    return False


def tree_item(label):
    for tree in mw().findChildren(QtGui.QTreeWidget):
        items = tree.findItems(label, QtCore.Qt.MatchExactly | QtCore.Qt.MatchRecursive, 0)
        if items:
            return tree, items[0]
    return None, None


def nearest_icon(item, candidates):
    """Which of the candidate SVGs the tree item shows: the one whose rendering at
    the tree's icon size differs least, pixel by pixel."""
    full = item.icon(0).availableSizes()[0]
    # FreeCAD 1.0 draws a visibility eye left of the icon: the icon is the rightmost square
    side = full.height()
    size = QtCore.QSize(side, side)
    shown = item.icon(0).pixmap(full).toImage().copy(full.width() - side, 0, side, side)

    def difference(svg):
        other = QtGui.QIcon(svg).pixmap(size).toImage()
        total = 0
        for x in range(size.width()):
            for y in range(size.height()):
                a, b = QtGui.QColor(shown.pixel(x, y)), QtGui.QColor(other.pixel(x, y))
                total += abs(a.red() - b.red()) + abs(a.green() - b.green()) + abs(a.blue() - b.blue())
        return total

    return min(candidates, key=lambda name: difference(candidates[name]))


def report_view_text():
    for w in mw().findChildren(QtGui.QTextEdit):
        if "Report" in w.objectName() or "Report" in (w.parent().objectName() if w.parent() else ""):
            return w.toPlainText()
    return ""


def session():
    from gearwb import gui_commands
    from gearwb.viewprovider import ICONS, icon_path

    seen["workbench_listed"] = "GearPairWorkbench" in Gui.listWorkbenches()
    for other in ("PartWorkbench", "SketcherWorkbench", "PartDesignWorkbench"):
        Gui.activateWorkbench(other)  # so their shortcuts are registered too
    Gui.activateWorkbench("GearPairWorkbench")
    wait()
    cmd = Gui.Command.get(gui_commands.SPUR_GEAR_PAIR)
    seen["toolbar"] = [a.text() for tb in mw().findChildren(QtGui.QToolBar)
                       if tb.windowTitle() == "Gear Pair" for a in tb.actions()]
    seen["shortcut_users"] = list(Gui.Command.listByShortcut(gui_commands.SHORTCUT))
    seen["info"] = cmd.getInfo()
    seen["pixmaps"] = [Gui.Command.get(c).getInfo()["pixmap"] for c in gui_commands.COMMANDS]
    seen["active_without_document"] = cmd.isActive()
    doc = App.newDocument("GuiTest")
    doc.UndoMode = 1
    wait()
    seen["active_with_document"] = cmd.isActive()

    # insert: the panel opens, main inputs first, the rest folded
    Gui.runCommand(gui_commands.SPUR_GEAR_PAIR)
    wait(200)
    seen["panel_open"] = panel() is not None
    seen["folded_hidden"] = not panel().findChild(QtGui.QWidget, "FaceWidth").isVisible()
    grid = panel().layout().itemAt(0).layout()
    seen["first_inputs"] = [grid.itemAtPosition(r, 1).widget().objectName() for r in range(4)]
    seen["suffixes"] = [editor("Module").suffix(), editor("PressureAngle").suffix()]
    editor("Module").setValue(1.0)
    editor("PinionTeeth").setValue(13)
    editor("GearTeeth").setValue(17)
    wait()
    seen["live_results"] = label_text("results")
    seen["live_findings"] = label_text("findings")
    editor("PinionTeeth").setValue(2)
    wait()
    seen["live_bad_input"] = label_text("findings")
    seen["ok_refused_on_bad_input"] = press(QtGui.QDialogButtonBox.Ok) and panel() is not None
    editor("PinionTeeth").setValue(13)
    wait()
    seen["objects_before_ok"] = len(doc.Objects)
    press(QtGui.QDialogButtonBox.Ok)
    wait(300)
    pair = [o for o in doc.Objects if getattr(o, "GearWbType", "") == "SpurGearPair"][0]
    seen["pair"] = {"Status": pair.Status, "Label2": pair.Label2, "Module": pair.Module.Value,
                    "PinionTeeth": pair.PinionTeeth, "State": pair.State,
                    "children": [pair.PinionSketch.Name, pair.GearSketch.Name,
                                 pair.PinionSolid.Name, pair.GearSolid.Name],
                    "claimed": [o.Name for o in pair.ViewObject.Proxy.claimChildren()],
                    "colours": [tuple(pair.PinionSolid.ViewObject.ShapeColor[:3]),
                                tuple(pair.GearSolid.ViewObject.ShapeColor[:3])]}
    seen["panel_closed_after_ok"] = panel() is None
    seen["undo_names"] = list(doc.UndoNames)
    tree, item = tree_item(pair.Label)
    icons = {status: icon_path(name) for status, name in ICONS.items()}
    seen["tree_icon_after_insert"] = nearest_icon(item, icons)

    seen["tree_children"] = [item.child(i).text(0) for i in range(item.childCount())] if item else []

    Gui.SendMsgToActiveView("ViewFit")
    Gui.activeDocument().activeView().viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    wait(200)
    if SHOTS:
        Gui.activeDocument().activeView().saveImage(os.path.join(SHOTS, "pair-3d.png"), 1000, 700, "White")

    # reopen by double-click in the tree, make it a clean pair
    rect = tree.visualItemRect(item)
    double_click(tree.viewport(), rect.center())
    wait(300)
    seen["reopened_module"] = panel() is not None and editor("Module").value()
    editor("Module").setValue(2.0)
    editor("PinionTeeth").setValue(20)
    editor("GearTeeth").setValue(40)
    panel().findChild(QtGui.QToolButton, "more").click()
    wait()
    seen["folded_opens"] = editor("FaceWidth").isVisible()
    box = editor("BacklashSource")
    box.setCurrentIndex(box.findText("Recommended"))
    wait()
    if SHOTS:
        save_window(os.path.join(SHOTS, "pair-panel.png"))
    press(QtGui.QDialogButtonBox.Ok)
    wait(300)
    seen["clean"] = {"Status": pair.Status, "PinionTeeth": pair.PinionTeeth, "Backlash": pair.Backlash.Value}
    _, item = tree_item(pair.Label)
    seen["tree_icon_after_edit"] = nearest_icon(item, icons)
    seen["undo_names_after_edit"] = list(doc.UndoNames)

    # mesh check, animation and export on the selected pair
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(pair)
    seen["pair_commands_active"] = [Gui.Command.get(c).isActive() for c in
                                    (gui_commands.CHECK_MESH, gui_commands.ANIMATE, gui_commands.EXPORT)]
    Gui.runCommand(gui_commands.CHECK_MESH)
    wait(300)
    dialog = mw().findChild(QtGui.QDialog, "GearWbMeshCheck")
    seen["mesh_dialog"] = dialog.findChild(QtGui.QLabel, "summary").text() if dialog else None
    seen["mesh_plot_width"] = dialog.findChildren(QtGui.QLabel)[0].pixmap().width() if dialog else 0
    if dialog:
        dialog.close()
    seen["mesh_check_property"] = list(pair.MeshCheck)
    start = pair.PinionSolid.Placement.Rotation.Angle
    Gui.runCommand(gui_commands.ANIMATE)
    wait(500)
    seen["animation_turned_deg"] = abs(pair.PinionSolid.Placement.Rotation.Angle - start) * 57.2958
    if SHOTS:
        Gui.activeDocument().activeView().saveImage(os.path.join(SHOTS, "pair-animating.png"), 800, 560, "White")
    Gui.runCommand(gui_commands.ANIMATE)
    wait(100)
    seen["animation_restored"] = abs(pair.PinionSolid.Placement.Rotation.Angle - start) < 1e-12
    seen["states_after_animation"] = sorted({tuple(o.State) for o in doc.Objects})
    export_dir = os.path.join(os.path.dirname(OUT), "export")
    os.makedirs(export_dir)
    QtGui.QFileDialog.getExistingDirectory = staticmethod(lambda *a, **k: export_dir)
    asked = []
    QtGui.QMessageBox.question = staticmethod(lambda *a, **k: asked.append(a[2]) or QtGui.QMessageBox.Yes)
    Gui.runCommand(gui_commands.EXPORT)
    seen["exported"] = sorted(os.listdir(export_dir))
    first = os.path.getmtime(os.path.join(export_dir, "gear_pair.json"))
    wait(50)
    Gui.runCommand(gui_commands.EXPORT)
    seen["export_asked_to_replace"] = asked
    seen["export_replaced"] = os.path.getmtime(os.path.join(export_dir, "gear_pair.json")) >= first

    # the preferences page saves the defaults a new pair's panel starts from
    from gearwb.preferences_page import GearPairPreferencesPage

    page = GearPairPreferencesPage()
    page.loadSettings()
    page.module.setValue(3.5)
    page.source.setCurrentIndex(page.source.findText("None"))
    page.saveSettings()
    Gui.runCommand(gui_commands.SPUR_GEAR_PAIR)
    wait(200)
    seen["panel_from_preferences"] = [editor("Module").value(), editor("BacklashSource").currentText()]
    press(QtGui.QDialogButtonBox.Cancel)
    page.module.setValue(2.0)
    page.source.setCurrentIndex(page.source.findText("Model"))
    page.saveSettings()

    # cancel leaves the document untouched
    count = len(doc.Objects)
    Gui.runCommand(gui_commands.SPUR_GEAR_PAIR)
    wait(200)
    editor("GearTeeth").setValue(77)
    press(QtGui.QDialogButtonBox.Cancel)
    seen["cancel_untouched"] = len(doc.Objects) == count and panel() is None

    # one undo step takes the edit back, another the insertion
    doc.undo()
    doc.recompute()
    seen["after_undo_teeth"] = pair.PinionTeeth
    doc.undo()
    doc.recompute()
    seen["after_second_undo_objects"] = len(doc.Objects)
    seen["report_view"] = report_view_text()


def save_window(path):
    """The main window as the screen shows it: QWidget.grab() leaves the OpenGL
    3D view blank, the screen's own copy does not."""
    window = mw()
    window.showNormal()
    window.setGeometry(0, 0, 1500, 950)
    for dock in window.findChildren(QtGui.QDockWidget):
        if dock.isVisible() and dock.widget() is not None:
            window.resizeDocks([dock], [440], QtCore.Qt.Horizontal)
    Gui.SendMsgToActiveView("ViewFit")
    wait(600)
    shot = QtGui.QApplication.primaryScreen().grabWindow(0, 0, 0, 1500, 950)
    shot.save(path)


def double_click(widget, pos):
    """The mouse events of a real double-click (QtTest is not in Debian's FreeCAD)."""
    left, none = QtCore.Qt.LeftButton, QtCore.Qt.NoModifier
    for kind, buttons in ((QtCore.QEvent.MouseButtonPress, left),
                          (QtCore.QEvent.MouseButtonRelease, QtCore.Qt.NoButton),
                          (QtCore.QEvent.MouseButtonDblClick, left),
                          (QtCore.QEvent.MouseButtonRelease, QtCore.Qt.NoButton)):
        QtGui.QApplication.sendEvent(widget, QtGui.QMouseEvent(kind, QtCore.QPointF(pos), left, buttons, none))
        wait(20)


def run():
    code = 0
    try:
        session()
    except Exception:
        seen["exception"] = traceback.format_exc()
        code = 1
    with open(OUT, "w") as f:
        json.dump(seen, f, indent=1, default=str)
    os._exit(code)


QtCore.QTimer.singleShot(500, run)
