"""Vehicle files (``config.vehicle``), kept at this import path for callers and scripts."""

from __future__ import annotations

from .config.vehicle import available, load, sources
from .model import VEHICLE_NUMERIC, Vehicle

_NUMERIC = list(VEHICLE_NUMERIC)

__all__ = ["Vehicle", "available", "load", "sources"]
