"""gearwb's Python proxies and their state. An object's proxy marks the object
with its type (``GearWbType``, which survives a save where gearwb is missing)
and keeps only that type in the file; a view provider keeps nothing; everything
else is rebuilt from the properties. Both pairs of state methods, since 0.20 on
Python 3.11 uses one and 1.0 the other."""
from __future__ import annotations

from typing import Any


class TypedProxy:
    TYPE_ID = ""

    def __init__(self, obj: Any) -> None:
        obj.Proxy = self
        obj.addProperty("App::PropertyString", "GearWbType", "Base", "gearwb object type")
        obj.GearWbType = self.TYPE_ID
        obj.setEditorMode("GearWbType", 2)

    def dumps(self) -> dict:
        return {"type": self.TYPE_ID}

    def loads(self, state: Any) -> None:
        return None

    def __getstate__(self) -> dict:
        return self.dumps()

    def __setstate__(self, state: Any) -> None:
        return None


class StatelessView:
    def dumps(self) -> None:
        return None

    def loads(self, state: Any) -> None:
        return None

    def __getstate__(self) -> None:
        return None

    def __setstate__(self, state: Any) -> None:
        return None
