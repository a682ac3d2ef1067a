# gearwb workbench. FreeCAD exec's this file (no __file__, top-level names are not
# visible in the methods), so everything is imported inside the methods.
import FreeCADGui


class GearPairWorkbench(FreeCADGui.Workbench):
    MenuText = "Gear Pair"
    ToolTip = "Checked, parametric spur gear pairs"

    def __init__(self):
        import os
        import gearwb

        self.__class__.Icon = os.path.join(os.path.dirname(gearwb.__file__), "..", "icons",
                                           "gearwb.svg")

    def Initialize(self):
        from gearwb import gui_commands

        gui_commands.register()
        self.appendToolbar("Gear Pair", gui_commands.COMMANDS)
        self.appendMenu("&Gear Pair", gui_commands.COMMANDS)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(GearPairWorkbench())
