"""Old path of the view provider's class, kept for good: documents saved by
gearwb 0.1 in the GUI name ``gearwb.viewprovider.ViewProviderSpurGearPair``."""
from .gui.viewprovider import ViewProviderSpurGearPair

__all__ = ["ViewProviderSpurGearPair"]
