"""The defaults a user keeps, in the workbench's parameter group."""
from __future__ import annotations

from gearwb.preferences import PARAM_PATH, save_defaults, saved_defaults


def test_defaults_round_trip_and_fall_back(App):
    group = App.ParamGet(PARAM_PATH)
    try:
        assert saved_defaults() == {"Module": 2.0, "PressureAngle": 20.0, "BacklashSource": "Model",
                                    "MakeSolids": True}
        save_defaults(2.5, 25.0, "Recommended", False)
        assert saved_defaults() == {"Module": 2.5, "PressureAngle": 25.0,
                                    "BacklashSource": "Recommended", "MakeSolids": False}
        group.SetString("BacklashSource", "Guesswork")  # a hand-edited file
        assert saved_defaults()["BacklashSource"] == "Model"
    finally:
        for name in ("Module", "PressureAngle"):
            group.RemFloat(name)
        group.RemString("BacklashSource")
        group.RemBool("MakeSolids")
