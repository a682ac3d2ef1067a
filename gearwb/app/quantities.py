"""FreeCAD property values as plain Python values."""
from __future__ import annotations

from typing import Any


def plain(value: Any) -> Any:
    """A Quantity's number in FreeCAD's internal units (mm, deg); anything else as it is."""
    return value.Value if hasattr(value, "Value") else value
