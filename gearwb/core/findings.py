"""Findings: what the checks report, each with a level, a code and its numbers."""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Iterable


class Level(enum.IntEnum):
    INFO = 0
    WARNING = 1
    ERROR = 2

    @property
    def label(self) -> str:
        return self.name.lower()


@dataclass(frozen=True)
class Finding:
    level: Level
    code: str
    message: str

    def __str__(self) -> str:
        return f"{self.level.label}: {self.code}: {self.message}"


STATUS_BY_LEVEL = {Level.INFO: "OK", Level.WARNING: "Warning", Level.ERROR: "Error"}


def status_of(findings: Iterable[Finding]) -> str:
    """``OK``, ``Warning`` or ``Error``: the worst level among the findings."""
    worst = max((f.level for f in findings), default=Level.INFO)
    return STATUS_BY_LEVEL[worst]


def summary_of(findings: Iterable[Finding]) -> str:
    """One line for the tree's description column: the status and the codes behind it."""
    findings = list(findings)
    status = status_of(findings)
    codes = [f.code for f in findings if f.level >= Level.WARNING]
    return status if not codes else f"{status}: {', '.join(dict.fromkeys(codes))}"
