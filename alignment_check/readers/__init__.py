"""Readers: one module per format, each a :class:`Reader`: ``read(path, options) -> ReadResult``
with the format's frozen options (:mod:`.options`).

``READERS`` maps a lower-case suffix to the module name (``FORMATS`` to the module and its
options type); modules are imported on first use so that checking a LandXML file never imports
ezdxf.
"""

from __future__ import annotations

import importlib
import os
from typing import Any, cast

from ..model import ReadResult
from ..words import failure
from .options import (
    CsvOptions, DxfOptions, IfcOptions, LandXmlOptions, Options, Reader, ReaderOptions, ZdmOptions)

__all__ = ["READERS", "FORMATS", "WALKED_SUFFIXES", "Reader", "Options", "CsvOptions", "DxfOptions",
           "LandXmlOptions", "ZdmOptions", "IfcOptions", "ReaderOptions", "reader_for", "read"]

#: suffix -> (module, the type of its options)
FORMATS: dict[str, tuple[str, type[Options]]] = {
    ".xml": ("landxml", LandXmlOptions),
    ".csv": ("csvtable", CsvOptions),
    ".txt": ("csvtable", CsvOptions),
    ".zdm": ("zdm", ZdmOptions),
    ".dxf": ("dxf", DxfOptions),
    ".ifc": ("ifc", IfcOptions),
}
READERS = {suffix: module for suffix, (module, _) in FORMATS.items()}

# Suffixes a folder walk picks up (the interface contract); .txt only when named explicitly.
WALKED_SUFFIXES = (".xml", ".csv", ".dxf", ".zdm", ".ifc")


def _format(path: str) -> tuple[str, type[Options]]:
    suffix = os.path.splitext(str(path))[1].lower()
    found = FORMATS.get(suffix)
    if found is None:
        # a mistyped name, or a folder (a manifest's row): say that, not what its suffix is
        if not os.path.lexists(path) or os.path.isdir(path):
            from ..files import check_regular
            check_regular(str(path))
        raise failure(str(path), "file.unsupported", repr(suffix or "(none)"),
                      ", ".join(sorted(READERS)))
    return found


def reader_for(path: str) -> Reader[Any]:
    """The reader module of the file's format (an InputError for a suffix no reader takes)."""
    return cast("Reader[Any]", importlib.import_module(f"{__name__}.{_format(path)[0]}"))


def read(path: str, options: ReaderOptions | None = None, **keywords: Any) -> ReadResult:
    """Read any supported file with the options of its format.

    ``options`` is the batch's :class:`ReaderOptions`, or its fields as keywords as the CLI
    names them (``units``, ``dxf_layer``, ``dxf_mode``, ``dxf_origin``, ``dxf_station0``,
    ``dxf_datum``, ``dxf_hscale``, ``dxf_vscale``). Callers pass one set for a whole batch of
    mixed files, so an option of another format (a DXF option on a CSV file) is ignored, and so
    is one given as None; a keyword no format takes is a ``TypeError`` naming it.

    Only a regular file is opened (a FIFO, a device, a socket or a folder is an InputError
    saying what it is): the readers never block on one or read one without end."""
    from ..files import check_regular

    if options is not None and keywords:
        raise TypeError("read() takes ReaderOptions or keywords, not both")
    typed = ReaderOptions.of(options if options is not None else keywords)
    kind = _format(path)[1]
    reader = reader_for(path)
    check_regular(str(path))
    return reader.read(str(path), typed.for_format(kind))
