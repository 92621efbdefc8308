"""Loading a DXF drawing: ezdxf's recover loader, the audit, the drawing unit, and the bounds
(file size, exploded entities, block depth, coordinates) checked before anything is exploded."""

from __future__ import annotations

import math

from ...errors import InputError
from ...files import os_reason
from ...model import Issue
from ...words import both, failure, issue
from ..cleanup import MAX_PROFILE_LENGTH_M


# $INSUNITS codes to metres (DXF reference, HEADER section).
INSUNITS_M = {1: 0.0254, 2: 0.3048, 3: 1609.344, 4: 0.001, 5: 0.01, 6: 1.0, 7: 1000.0, 8: 2.54e-8, 9: 2.54e-5,
              10: 0.9144, 14: 0.1, 21: 1200.0 / 3937.0}
MAX_DXF_BYTES = 512 * 1024 * 1024


#: Entities a drawing may hold once its blocks are exploded: a profile drawing or a centreline
#: has tens of thousands; nested inserts that multiply (3 inserts a level, 14 levels: 4.8
#: million) would exhaust the memory and the time. Counted from the block table first.
MAX_EXPLODED = 500_000


#: Blocks nested deeper than this are refused (no drawing needs it; a chain of distinct blocks
#: would otherwise recurse without bound).
MAX_DEPTH = 16


#: No drawing coordinate is farther from the origin than this [m] (national grid coordinates
#: are below 10⁷ m); beyond it a number is garbage (1e300), refused like other formats refuse it.
MAX_COORD_M = 1e8


def check_options(path, origin, station0, datum, hscale, vscale) -> None:
    """Every number from an option finite, the scales positive: never silently 1.0."""
    _check_scales(path, hscale, vscale)
    for name, value in (("--dxf-station0", station0), ("--dxf-datum", datum)):
        if value is not None and not _finite_within(value, MAX_PROFILE_LENGTH_M):
            raise failure(path, "file.dxf-option-metres", name, repr(value))
    if origin is not None and not all(_finite_within(v, MAX_COORD_M) for v in origin):
        raise failure(path, "file.dxf-origin", repr(origin))


def _check_scales(path, hscale, vscale) -> None:
    for name, value in (("--dxf-hscale", hscale), ("--dxf-vscale", vscale)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise failure(path, "file.dxf-scale", name, repr(value))


def _finite_within(value: float, bound: float) -> bool:
    """Finite and within ±``bound``."""
    return math.isfinite(value) and abs(value) <= bound


def load(path: str):
    import ezdxf
    from ezdxf import recover

    _check_file(path)
    try:
        return recover.readfile(path)
    except OSError as exc:
        raise failure(path, "file.cannot-read", str(exc)) from None
    except ezdxf.DXFStructureError as exc:
        raise failure(path, "file.dxf-unreadable", str(exc)) from None
    except Exception as exc:  # ezdxf may raise others on garbage; the batch must go on
        raise failure(path, "file.dxf-unreadable", f"{type(exc).__name__}: {str(exc)[:120]}") from None


def _check_file(path: str) -> None:
    """A regular file within MAX_DXF_BYTES: checked before ezdxf reads it."""
    import os
    import stat

    try:
        st = os.stat(path)
    except OSError as exc:
        raise failure(path, "file.cannot-read", os_reason(exc)) from None
    if not stat.S_ISREG(st.st_mode):
        # A FIFO would block the reader and a device (/dev/zero) reports size 0 and never ends.
        raise failure(path, "file.dxf-not-regular")
    size = st.st_size
    if size > MAX_DXF_BYTES:
        # ezdxf holds a drawing in memory (several times its size): refuse what cannot be a
        # profile drawing rather than exhaust the machine.
        raise failure(path, "file.too-large-dxf", f"{size / 2**20:.0f}", MAX_DXF_BYTES // 2**20)


def audit_issues(auditor, decoded: bool = False) -> list[Issue]:
    """The auditor's errors and repairs as counts by kind (a damaged file has hundreds of the
    same repair), each with its first message and place as the example; its decoding errors
    left out where ``decoded`` (the reader read that text as GBK, and says so)."""
    out = []
    for entries, code, severity, verb in ((auditor.errors, "DXF-AUDIT-ERROR", "warning", "arg.dxf-unrepaired"),
                                          (auditor.fixes, "DXF-AUDIT-FIX", "info", "arg.dxf-repaired")):
        kinds: dict = {}
        for e in entries:
            if decoded and getattr(getattr(e, "code", None), "name", "") == "DECODING_ERROR":
                continue
            kinds.setdefault(getattr(e, "code", None), []).append(e)
        for kind, group in kinds.items():
            name = getattr(kind, "name", str(kind)).replace("_", " ").lower()
            first = group[0]
            # the kind's name and the first's message are ezdxf's (English)
            out.append(issue(code, "dxf-audit", both(verb), len(group), name, first.message, location=_where(first),
                             severity=severity))
    return out


def drawing_unit(doc, issues) -> float:
    code = doc.header.get("$INSUNITS", 0)
    unit = INSUNITS_M.get(code)
    if unit is None:
        unit = 1.0
        why = both("arg.dxf-unitless" if code == 0 else "arg.dxf-unsupported")
        issues.append(issue("UNITS-ASSUMED", "dxf-insunits", "$INSUNITS", code, why, location="HEADER/$INSUNITS"))
    return unit


def has_eof(path: str) -> bool:
    try:
        with open(path, "rb") as fh:
            fh.seek(0, 2)
            fh.seek(max(0, fh.tell() - 64))
            return b"EOF" in fh.read()
    except OSError:
        return False


def _where(entry) -> str:
    ent = getattr(entry, "entity", None)
    if ent is None:
        return ""
    try:
        return f"{ent.dxftype()} handle {ent.dxf.handle}"
    except Exception:
        return ""


def _repeats(insert) -> int:
    """How many copies an INSERT (or MINSERT, rows × columns) places."""
    try:
        return max(1, int(insert.dxf.get("row_count", 1))) * max(1, int(insert.dxf.get("column_count", 1)))
    except (TypeError, ValueError):
        return 1


def exploded_size(path: str, doc, container, chain: tuple = (), memo: dict | None = None) -> int:
    """The number of entities ``container`` holds once every INSERT is exploded, from the block
    table without exploding anything (each block counted once: linear in the drawing's size).
    A block that inserts itself, directly or through others, is refused naming the cycle."""
    memo = {} if memo is None else memo
    total = 0
    for e in container:
        if e.dxftype() != "INSERT":
            total += 1
            continue
        name = e.dxf.get("name", "")
        _check_nesting(path, name, chain)
        total += _repeats(e) * _block_size(path, doc, name, chain, memo)
        if total > MAX_EXPLODED:
            break  # enough to refuse; no need to count the rest
    return total


def _check_nesting(path: str, name: str, chain: tuple) -> None:
    """Block ``name`` inserted inside the blocks ``chain``: refused where it is one of them (a
    cycle) or the chain is MAX_DEPTH deep."""
    if name in chain:
        cycle = " → ".join(chain[chain.index(name):] + (name,))
        raise failure(path, "file.dxf-block-cycle", repr(name), cycle, location=f"block {name}")
    if len(chain) >= MAX_DEPTH:
        raise failure(path, "file.dxf-block-depth", MAX_DEPTH, " → ".join(chain[:4]), location=f"block {name}")


def _block_size(path: str, doc, name: str, chain: tuple, memo: dict) -> int:
    """The exploded size of block ``name`` (0 for a block the drawing lacks), counted once."""
    if name not in memo:
        block = doc.blocks.get(name)
        memo[name] = 0 if block is None else exploded_size(path, doc, block, chain + (name,), memo)
    return memo[name]


def explode(container, depth=0):
    for e in container:
        if e.dxftype() == "INSERT":
            # A station tick is often a block with the station as an attribute (ATTRIB).
            yield from ((a, True) for a in getattr(e, "attribs", ()))
            try:
                yield from ((v, True) for v, _ in explode(e.virtual_entities(), depth + 1))
            except InputError:
                raise
            except Exception:
                continue  # a broken block reference: skipped (the auditor reports it)
        else:
            yield e, depth > 0
