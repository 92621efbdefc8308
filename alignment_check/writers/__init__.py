"""Writers: text, JSON and Excel render the same report records (``report.py``)."""

from __future__ import annotations

from ..config.files import atomic_write

__all__ = ["atomic_write"]
