"""Old path of the feature's proxy class, kept for good: documents saved by
gearwb 0.1 name ``gearwb.feature.SpurGearPair``, and FreeCAD finds it here."""
from .app.feature import SpurGearPair

__all__ = ["SpurGearPair"]
