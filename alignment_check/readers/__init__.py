"""Readers: one module per format, each ``read(path, **options) -> ReadResult``.

``READERS`` maps a lower-case suffix to the module name; modules are imported on first use so
that checking a LandXML file never imports ezdxf.
"""

from __future__ import annotations

import importlib
import os

from ..errors import InputError
from ..model import ReadResult

READERS = {
    ".xml": "landxml",
    ".csv": "csvtable",
    ".txt": "csvtable",
    ".zdm": "zdm",
    ".dxf": "dxf",
    ".ifc": "ifc",
}

# Suffixes a folder walk picks up (the interface contract); .txt only when named explicitly.
WALKED_SUFFIXES = (".xml", ".csv", ".dxf", ".zdm", ".ifc")


def reader_for(path: str):
    suffix = os.path.splitext(str(path))[1].lower()
    module = READERS.get(suffix)
    if module is None:
        raise InputError(str(path), f"unsupported file type {suffix or '(none)'!r} "
                         f"(supported: {', '.join(sorted(READERS))})")
    return importlib.import_module(f"{__name__}.{module}")


def read(path: str, **options) -> ReadResult:
    """Read any supported file; options a reader does not know are ignored by it.

    Only a regular file is opened (a FIFO, a device, a socket or a folder is an InputError
    saying what it is): the readers never block on one or read one without end."""
    from ._common import check_regular

    reader = reader_for(path)
    check_regular(str(path))
    return reader.read(str(path), **options)
