"""The readers' options, one frozen dataclass per format, and the protocol every reader meets.

A batch's reader options are one typed value, :class:`ReaderOptions`, from the command line
(``cli.parsers.reader_options``) or the API's keywords (``api.reader_options``) through the
pipeline to every reader: each format takes its own options object from it
(:meth:`ReaderOptions.for_format`, :func:`options_for`), each field typed. ``KEYWORDS`` maps the
keyword to the format's field: the CLI's ``--dxf-layer`` is ``ReaderOptions.dxf_layer`` and
``DxfOptions.layer``.
"""

from __future__ import annotations

from collections.abc import Mapping
from ..frozen import asdict, dataclass
from typing import Any, ClassVar, Protocol, TypeVar

from ..model import ReadResult

# The bounds of the readers' numeric options, the CLI's (cli.parsers) and the API's
# (apiargs.reader_options) alike: sanity bounds, not limits of a standard: no profile is longer
# than 2000 km, no drawing scale beyond 10⁹ either way.
MAX_STATION_M = 2_000_000.0
SCALE_RANGE = (1e-9, 1e9)


@dataclass(frozen=True)
class CsvOptions:
    """A PVI table (CSV/TXT, and the IFC segment tables written as CSV)."""

    #: ``m``, ``ft`` or ``usft``: the length unit where the file cannot say (metres by default).
    units: str | None = None

    KEYWORDS: ClassVar[dict[str, str]] = {"units": "units"}


@dataclass(frozen=True)
class DxfOptions:
    """A DXF drawing (see :mod:`alignment_check.readers.dxf` for what each does)."""

    #: The layer of the design line; ``A,B`` joins the pieces of several layers.
    layer: str | None = None
    #: ``auto``, ``profile`` (a profile drawing) or ``3d`` (a 3D centreline).
    mode: str = "auto"
    #: The drawing point (x, y) of the origin station and datum elevation (profile drawings).
    origin: tuple[float, float] | None = None
    #: The station [m] at the origin (profile drawings) or at a centreline's start (3d).
    station0: float | None = None
    #: The elevation [m] at the origin (profile drawings).
    datum: float | None = None
    #: Drawing length per real length along the station (x) and the elevation (y).
    hscale: float | None = None
    vscale: float | None = None

    KEYWORDS: ClassVar[dict[str, str]] = {
        "dxf_layer": "layer", "dxf_mode": "mode", "dxf_origin": "origin", "dxf_station0": "station0",
        "dxf_datum": "datum", "dxf_hscale": "hscale", "dxf_vscale": "vscale"}


@dataclass(frozen=True)
class LandXmlOptions:
    """A LandXML file: it says its units itself (``<Units>``)."""

    #: ``m``, ``ft`` or ``usft``: the length unit of a file with no ``<Units>``; where the file
    #: states its unit and it differs, not applied (said).
    units: str | None = None

    KEYWORDS: ClassVar[dict[str, str]] = {"units": "units"}


@dataclass(frozen=True)
class ZdmOptions:
    """A 纬地 .zdm file (metres by definition)."""

    #: ``--units``: never applied (a unit other than metres is said).
    units: str | None = None

    KEYWORDS: ClassVar[dict[str, str]] = {"units": "units"}


@dataclass(frozen=True)
class IfcOptions:
    """An IFC 4.3 file: it says its units itself."""

    #: ``--units``: never applied (one that differs from the file's declared unit is said).
    units: str | None = None

    KEYWORDS: ClassVar[dict[str, str]] = {"units": "units"}


Options = CsvOptions | DxfOptions | LandXmlOptions | ZdmOptions | IfcOptions
OPTION_TYPES: tuple[type[Options], ...] = (CsvOptions, DxfOptions, LandXmlOptions, ZdmOptions, IfcOptions)
#: Every keyword some format takes.
KEYWORDS = frozenset(k for t in OPTION_TYPES for k in t.KEYWORDS)

O_contra = TypeVar("O_contra", contravariant=True)


class Reader(Protocol[O_contra]):
    """What a reader module offers: ``read(path, options)``, the options of its format's type
    (None: the defaults). ``readers.csvtable`` is a ``Reader[CsvOptions]``, and so on."""

    def read(self, path: str, options: O_contra | None = None) -> ReadResult: ...


def check_keywords(options: Mapping[str, Any]) -> None:
    """A ``TypeError`` naming an option no format takes (a misspelt one, say)."""
    unknown = sorted(set(options) - KEYWORDS)
    if unknown:
        raise TypeError(f"unknown reader option {unknown[0]!r} (the options are: {', '.join(sorted(KEYWORDS))})")


def options_for(kind: type[Options], options: Mapping[str, Any]) -> Options:
    """The format's options from the batch's keywords: those of other formats are left out, and
    so is a keyword given as None (the format's default). The values are as given: the reader
    checks them (a DXF scale that is not a positive number is an InputError naming the option)."""
    check_keywords(options)
    return kind(**{field: options[k] for k, field in kind.KEYWORDS.items() if options.get(k) is not None})


@dataclass(frozen=True)
class ReaderOptions:
    """The reader options of a batch, as the command line names them (``--units``,
    ``--dxf-layer``, ...): one value for files of every format, each of which takes its own
    (:meth:`for_format`; a DXF option means nothing to a CSV file). None: the format's default."""

    #: ``m``, ``ft`` or ``usft``: a table's length unit where the file cannot say (a LandXML
    #: file's with no ``<Units>``; where a file states its unit, one that differs is said).
    units: str | None = None
    #: the DXF options (:class:`DxfOptions`, whose fields they become)
    dxf_layer: str | None = None
    dxf_mode: str | None = None
    dxf_origin: tuple[float, float] | None = None
    dxf_station0: float | None = None
    dxf_datum: float | None = None
    dxf_hscale: float | None = None
    dxf_vscale: float | None = None

    @classmethod
    def of(cls, options: ReaderOptions | Mapping[str, Any] | None = None) -> ReaderOptions:
        """The value itself, or one from keywords (``TypeError`` naming a keyword no format
        takes; a keyword given as None is the default)."""
        if isinstance(options, ReaderOptions):
            return options
        options = dict(options or {})
        check_keywords(options)
        return cls(**{k: v for k, v in options.items() if v is not None})

    def keywords(self) -> dict[str, Any]:
        """The options given (not None), by keyword."""
        return {k: v for k, v in asdict(self).items() if v is not None}

    def for_format(self, kind: type[Options]) -> Options:
        """The options of one format (``CsvOptions``, ``DxfOptions``, ...)."""
        return options_for(kind, self.keywords())
