# gearwb: runs in freecadcmd too, so it stays light: the gear math and the
# FreeCAD layer are imported only when a pair is made or a file holding one opens.
import FreeCAD


class GearWbRevival:
    """A file saved where gearwb was not installed holds its pairs and wheel solids
    with a null proxy (FreeCAD could not restore it, and saved what it had); they
    still say GearWbType. When such a document becomes active, give them their
    proxy (and view provider) back. FreeCAD exec's this file: import inside methods."""

    def slotActivateDocument(self, doc):
        lost = [o for o in doc.Objects
                if getattr(o, "GearWbType", None) in ("SpurGearPair", "WheelSolid") and o.Proxy is None]
        if lost:
            from gearwb import revive

            revive(lost)


FreeCAD.addDocumentObserver(GearWbRevival())
