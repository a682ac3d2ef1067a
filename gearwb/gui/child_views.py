"""The pair's children in the GUI: a solid shows its icon and its sketch under
it (as a pad does); both let the pair be deleted without asking, since the
pair's own delete takes them with it (``onDelete``)."""
from __future__ import annotations

from typing import Any

from ..app.children import is_child
from ..app.proxy_state import StatelessView
from .icons import icon_path


class _PairChildView(StatelessView):
    def __init__(self, vobj: Any) -> None:
        vobj.Proxy = self

    def attach(self, vobj: Any) -> None:
        self.Object = vobj.Object

    def canDelete(self, obj: Any) -> bool:
        """Std_Delete asks before deleting an object others refer to; the pair
        removes its own children with it, so nothing is left to break."""
        return is_child(getattr(self, "Object", None), obj)


class ViewProviderWheelSketch(_PairChildView):
    """Everything else is the Sketcher's own view provider."""


class ViewProviderWheelSolid(_PairChildView):
    def getIcon(self) -> str:
        return icon_path("WheelSolid.svg")

    def claimChildren(self) -> list[Any]:
        base = getattr(getattr(self, "Object", None), "Base", None)
        return [base] if base is not None else []
