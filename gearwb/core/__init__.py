"""gearwb's design core: the gear math, the paper's checks and the tooth
outline, as plain Python with numpy. Nothing here imports FreeCAD."""
