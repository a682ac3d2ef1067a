# gearwb: runs in freecadcmd too, so it stays light: the gear math and the
# FreeCAD layer are imported only when a pair is made or a file holding one opens.
