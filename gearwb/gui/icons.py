"""The workbench's icons, found beside the package."""
from __future__ import annotations

import os

ICON_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                        "icons")
STATUS_ICONS = {"OK": "SpurGearPair.svg", "Warning": "SpurGearPair-warning.svg",
                "Error": "SpurGearPair-error.svg"}


def icon_path(name: str) -> str:
    return os.path.join(ICON_DIR, name)


def status_icon(status: str) -> str:
    """The pair's tree icon for its Status (an unknown status shows as OK)."""
    return icon_path(STATUS_ICONS.get(status, STATUS_ICONS["OK"]))
