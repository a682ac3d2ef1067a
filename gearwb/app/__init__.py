"""gearwb's FreeCAD document layer: the feature, its sketches and solids, the
mesh check on built pairs, exports, preferences and the build job. Imports
FreeCAD (not its GUI) and the design core; nothing here imports ``gearwb.gui``."""
