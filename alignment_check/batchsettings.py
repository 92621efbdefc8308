"""Each file's settings in a batch: the batch's ruleset and options, or a manifest row's own
(its ruleset, which decides its vehicle too, its design speed and alignment), a row that is
wrong carrying its error."""

from __future__ import annotations

from .errors import AlignCheckError
from .frozen import replace
from .manifest import ManifestRow
from .pipeline import Options
from .report import shown
from . import ruleset as ruleset_mod
from .ruleset import Ruleset
from .words import both, issue, said_both


def settings(files: list[str], ruleset: Ruleset, options: Options,
             manifest: list[ManifestRow] | None, refused: dict[str, str]):
    """Per file: (path, ruleset, options, error, manifest row or None). The first
    ``len(manifest)`` files are the manifest's rows, each with its own settings; a row that is
    wrong carries its error (and no ruleset where its own could not be loaded)."""
    rows = manifest or []
    if options.alignment and len(files) > 1:
        options = replace(options, alignment_anywhere=True)
    if options.superelevation and len(files) > 1:
        options = replace(options, superelevation_shared=True)
    out = []
    cache: dict = {}  # rulesets by name, vehicles by ("vehicle", name)
    for n, f in enumerate(files):
        if n < len(rows):
            out.append((f, *_row_settings(rows[n], ruleset, options, cache), rows[n]))
        else:
            out.append((f, ruleset, options, refused.get(f), None))
    return out


def _row_settings(m: ManifestRow, ruleset: Ruleset, options: Options, cache: dict):
    """A manifest row's (ruleset, options, error)."""
    if m.error:
        return (None if m.ruleset_written else ruleset), options, m.error_both or m.error
    where = both("manifest.where", m.manifest, m.line)
    try:
        rs = _row_ruleset(m.ruleset, ruleset, cache)
    except AlignCheckError as exc:
        said, path = said_both(exc), shown(m.ruleset or "")
        if path in said.en:  # the file's own error names it: not twice
            return None, options, both("manifest.row-said", where, said)
        return None, options, both("manifest.row-ruleset", where, path, said)
    if m.design_speed_kmh is not None and not rs.has_speed(m.design_speed_kmh):
        return rs, options, both("manifest.row-speed", where, f"{m.design_speed_kmh:g}",
                                 repr(rs.name), ", ".join(map(str, rs.speeds_kmh)))
    try:
        opts = _row_vehicle(rs, ruleset, options, cache)
    except AlignCheckError as exc:
        return rs, options, both("manifest.row-vehicle", where, repr(rs.name), repr(rs.vehicle),
                                 said_both(exc))
    opts = _row_options(m, opts)
    if options.ruleset_given and str(rs.path) != str(ruleset.path):  # the row's own over --ruleset
        opts = _overridden(opts, "RULESET-ROW", "ruleset-row", m.line, rs.label, ruleset.label)
    return rs, opts, None


def _row_vehicle(rs: Ruleset, ruleset: Ruleset, options: Options, cache: dict) -> Options:
    """The options for a row checked with ``rs``: a row's own ruleset decides its vehicle too
    (its ``vehicle``, or none: JTG's rows simulate nothing), unless ``--vehicle`` chose one for
    every file or the batch runs no simulation."""
    if rs is ruleset or options.vehicle_requested or not options.simulate:
        return options
    if rs.vehicle is None:
        return replace(options, vehicle=None)
    key = ("vehicle", rs.vehicle)
    if key not in cache:
        from .config import vehicle as vehicles

        cache[key] = vehicles.load(rs.vehicle)
    return replace(options, vehicle=cache[key])


def _row_ruleset(name: str | None, ruleset: Ruleset, cache: dict) -> Ruleset:
    """The ruleset a manifest row names (each loaded once, ``cache``), else the batch's."""
    if not name:
        return ruleset
    rs = cache.get(name) or ruleset_mod.load(name)
    cache[name] = rs
    return rs


def _row_options(m: ManifestRow, options: Options) -> Options:
    """The batch's options with a manifest row's design speed and alignment, where it gives them."""
    opts = options
    if m.design_speed_kmh is not None:
        given = options.design_speed_kmh
        if given is not None and options.speed_source == "option" and given != m.design_speed_kmh:
            opts = _overridden(opts, "SPEED-ROW", "speed-row", m.line, f"{m.design_speed_kmh:g}",
                               f"{given:g}")
        opts = replace(opts, design_speed_kmh=m.design_speed_kmh, speed_source="manifest")
    if m.alignment:  # the row's own: its file must have it
        named = options.alignment
        if named is not None and named != m.alignment:
            opts = _overridden(opts, "ALIGNMENT-ROW", "alignment-row", m.line, repr(m.alignment),
                               repr(named))
        opts = replace(opts, alignment=m.alignment, alignment_anywhere=False)
    return opts


def _overridden(opts: Options, code: str, key: str, *args) -> Options:
    """``opts`` with one more note of an option given that a manifest row's own overrode
    (shown by default: it answers what the user asked for)."""
    return replace(opts, overrides=(*opts.overrides, issue(code, key, *args, asked=True)))
