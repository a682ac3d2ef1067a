"""The main job: the default pair (or the given inputs), built and reported."""
from __future__ import annotations

from typing import Sequence

from .cli import parse_properties
from .design import design_pair
from .report import design_report


def build(args: Sequence[str]) -> int:
    print(design_report(design_pair(**parse_properties(args))))
    return 0
