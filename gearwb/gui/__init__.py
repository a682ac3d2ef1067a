"""gearwb in the FreeCAD GUI: the view provider, the task panel, the commands
and the preferences page, over the document layer (``gearwb.app``)."""
