"""Bulk worksheet rows written straight as SpreadsheetML, spliced into the workbook openpyxl wrote.

openpyxl spends about 10 µs on each cell it writes (a cell object, its style, an lxml
element); a batch workbook has a quarter of a million plain cells (every finding of every
file, the speed samples). Those rows are serialised here, about 1 µs a cell, as the same
markup openpyxl's write-only mode writes (inline strings, numbers, a style index per
column), and put into the sheet parts of the finished workbook. Everything else in the
file (header rows, styles, conditional fills, filters, print set-up, links, charts) is
openpyxl's.

Text is always an inline string (never a formula, whatever it starts with); characters
XML cannot carry are replaced by U+FFFD.
"""

from __future__ import annotations

import io
import math
import re
import zipfile
import xml.etree.ElementTree as ET
from typing import NamedTuple

ROW = "\x01"  # stands for the row number in rendered rows; input text cannot carry it (_ILLEGAL)
_ILLEGAL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
_NS = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main",
       "r": "http://schemas.openxmlformats.org/officeDocument/2006/relationships",
       "p": "http://schemas.openxmlformats.org/package/2006/relationships"}


def column_letters(n: int) -> list[str]:
    """``A``, ``B``, ... for the first ``n`` columns."""
    out = []
    for i in range(1, n + 1):
        s = ""
        while i:
            i, rem = divmod(i - 1, 26)
            s = chr(65 + rem) + s
        out.append(s)
    return out


def xml_text(value: str) -> str:
    """``value`` as XML character data: escaped, and what XML cannot carry replaced by U+FFFD."""
    return _ILLEGAL.sub("\ufffd", value).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _text(value: str) -> str:
    value = xml_text(value)
    space = ' xml:space="preserve"' if value[:1].isspace() or value[-1:].isspace() else ""
    return f"<t{space}>{value}</t>"


class Styled(NamedTuple):
    """A cell with a style of its own (a link, say) among a column's plain ones."""

    value: object
    style: int


def row_bodies(rows, styles: list[int | None] | None = None) -> list[str]:
    """The cells of each row (lists of str, int, float, bool or None) as SpreadsheetML, with
    ``ROW`` where the row number goes: rows can be rendered before their place is known (a
    batch worker renders its files' rows; the parent numbers them in order).

    ``styles``: a cell-style index per column (openpyxl's ``style_id``) or None.
    """
    width = max((len(r) for r in rows), default=0)
    styles = list(styles or []) + [None] * width
    # Per column, what comes before and after the row number in a cell's reference.
    heads = [f'<c r="{letter}{ROW}' for letter in column_letters(width)]
    tails = [f'" s="{s}"' if s else '"' for s in styles]
    texts: dict[str, str] = {}  # the same file, code and clause recur on every row
    out = []
    for row in rows:
        cells = []
        for c, v in enumerate(row):
            if v is None:
                continue
            if type(v) is Styled:
                v, tail = v.value, f'" s="{v.style}"'
                cells.append(f'{heads[c]}{tail} t="inlineStr"><is>{_text(str(v))}</is></c>')
                continue
            if isinstance(v, str):
                t = texts.get(v)
                if t is None:
                    t = texts[v] = _text(v)
                cells.append(f'{heads[c]}{tails[c]} t="inlineStr"><is>{t}</is></c>')
            elif isinstance(v, bool):
                cells.append(f'{heads[c]}{tails[c]} t="b"><v>{int(v)}</v></c>')
            elif isinstance(v, int):
                cells.append(f"{heads[c]}{tails[c]}><v>{v}</v></c>")
            else:
                x = float(v)
                if math.isfinite(x):
                    cells.append(f"{heads[c]}{tails[c]}><v>{x!r}</v></c>")
        out.append("".join(cells))
    return out


def number_rows(bodies: list[str], first_row: int) -> str:
    """``<row>`` elements for ``row_bodies`` output, numbered from ``first_row``."""
    return "".join(f'<row r="{r}">{body.replace(ROW, str(r))}</row>' for r, body in enumerate(bodies, first_row))


def rows_xml(rows, first_row: int, styles: list[int | None] | None = None) -> str:
    """``<row>`` elements for ``rows`` from ``first_row`` (see :func:`row_bodies`)."""
    return number_rows(row_bodies(rows, styles), first_row)


def _sheet_parts(z: zipfile.ZipFile) -> dict[str, str]:
    """Sheet title -> part name, read from the workbook and its relationships."""
    rels = {rel.get("Id"): rel.get("Target") for rel in
            ET.fromstring(z.read("xl/_rels/workbook.xml.rels")).findall("p:Relationship", _NS)}
    out = {}
    for sh in ET.fromstring(z.read("xl/workbook.xml")).find("m:sheets", _NS).findall("m:sheet", _NS):
        target = rels[sh.get(f"{{{_NS['r']}}}id")]
        out[sh.get("name")] = target.lstrip("/") if target.startswith("/") else "xl/" + target
    return out


def hyperlinks_xml(links: list[tuple[str, str]]) -> str:
    """A sheet's ``<hyperlinks>`` to places in the workbook: (cell reference, location)."""
    items = "".join(f'<hyperlink ref="{ref}" location="{_attr(loc)}"/>' for ref, loc in links)
    return f"<hyperlinks>{items}</hyperlinks>" if items else ""


def _attr(value: str) -> str:
    return _ILLEGAL.sub("\ufffd", value).replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;")


class LikeSheet(NamedTuple):
    """A sheet made like another (its parts copied: columns, panes, print set-up, drawing),
    with rows and a chart of its own: the speed sheets after the first are these, openpyxl
    building one sheet, drawing and chart costing about 4 ms each."""

    title: str
    rows: str    # its ``<row>`` elements
    chart: str   # its chart part (the model sheet's drawing holds one chart)


def splice(workbook: bytes, rows: dict[str, str], path: str, links: dict[str, str] | None = None,
           like: str | None = None, sheets: list[LikeSheet] | tuple = ()) -> None:
    """Write ``workbook`` (an .xlsx in memory) to ``path`` with each sheet's extra rows
    (title -> ``rows_xml`` text) added after the rows openpyxl wrote, and its ``links``
    (title -> ``hyperlinks_xml``) where the schema puts them (before the page margins).
    ``sheets`` are added after the last sheet, each made like the sheet titled ``like``."""
    links = links or {}
    with zipfile.ZipFile(io.BytesIO(workbook)) as zin, \
            zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as zout:
        parts = _sheet_parts(zin)
        titles = {part: title for title, part in parts.items() if rows.get(title) or links.get(title)}
        changed = _like_sheets(zin, parts[like], sheets) if sheets else {}
        for info in zin.infolist():
            data = changed.pop(info.filename, None) or zin.read(info.filename)
            title = titles.get(info.filename)
            if title is not None:
                text = data.decode("utf-8")
                if links.get(title):
                    at = min(i for i in (text.find("<printOptions"), text.find("<pageMargins"), text.find("<pageSetup"),
                                         text.rfind("</worksheet>")) if i >= 0)
                    text = text[:at] + links[title] + text[at:]
                text = _add_rows(text, rows.get(title, ""))
                data = text.encode("utf-8")
            zout.writestr(info.filename, data)
        for name, data in changed.items():  # the new parts
            zout.writestr(name, data)


_REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
_TYPES = {"worksheets/sheet": "application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml",
          "drawings/drawing": "application/vnd.openxmlformats-officedocument.drawing+xml",
          "charts/chart": "application/vnd.openxmlformats-officedocument.drawingml.chart+xml"}


def _like_sheets(z: zipfile.ZipFile, model: str, sheets) -> dict[str, bytes]:
    """The parts that add ``sheets`` like the ``model`` sheet part: new sheets, drawings and
    charts (numbered on from openpyxl's), and the workbook, its relationships and the content
    types with them (name -> bytes)."""
    names = z.namelist()

    def last(kind: str) -> int:
        return max([int(m.group(1)) for n in names if (m := re.fullmatch(rf"xl/{kind}(\d+)\.xml", n))], default=0)

    def rels_of(part: str) -> str:
        folder, name = part.rsplit("/", 1)
        return f"{folder}/_rels/{name}.rels"

    sheet_xml = z.read(model).decode("utf-8")
    sheet_rels = z.read(rels_of(model)).decode("utf-8")
    drawing = re.search(r'Target="/?(xl/drawings/drawing\d+\.xml)"', sheet_rels).group(1)
    drawing_xml = z.read(drawing)
    drawing_rels = z.read(rels_of(drawing)).decode("utf-8")
    chart = re.search(r'Target="/?(xl/charts/chart\d+\.xml)"', drawing_rels).group(1)
    workbook = z.read("xl/workbook.xml").decode("utf-8")
    wb_rels = z.read("xl/_rels/workbook.xml.rels").decode("utf-8")
    types = z.read("[Content_Types].xml").decode("utf-8")
    model_title = next(t for t, p in _sheet_parts(z).items() if p == model)
    titles_def = re.search(r"<definedName name=\"_xlnm\.Print_Titles\" localSheetId=\"\d+\">"
                           rf"{re.escape(_attr(_quote(model_title)))}!([^<]*)</definedName>", workbook)
    n_sheets = len(re.findall(r"<sheet ", workbook))
    sheet_id = max(int(x) for x in re.findall(r'sheetId="(\d+)"', workbook))
    rel_id = max(int(x) for x in re.findall(r'Id="rId(\d+)"', wb_rels))
    k, d, c = last("worksheets/sheet"), last("drawings/drawing"), last("charts/chart")
    out: dict[str, bytes] = {}
    new_sheets, new_rels, new_types, new_names = [], [], [], []
    for n, sh in enumerate(sheets, start=1):
        sheet, draw, ch = f"xl/worksheets/sheet{k + n}.xml", f"xl/drawings/drawing{d + n}.xml", f"xl/charts/chart{c + n}.xml"
        out[sheet] = _add_rows(sheet_xml, sh.rows).encode("utf-8")
        out[rels_of(sheet)] = sheet_rels.replace(drawing, draw).encode("utf-8")
        out[draw] = drawing_xml
        out[rels_of(draw)] = drawing_rels.replace(chart, ch).encode("utf-8")
        out[ch] = sh.chart.encode("utf-8")
        new_sheets.append(f'<sheet xmlns:r="{_REL}" name="{_attr(sh.title)}" sheetId="{sheet_id + n}" '
                          f'state="visible" r:id="rId{rel_id + n}"/>')
        new_rels.append(f'<Relationship Type="{_REL}/worksheet" Target="/{sheet}" Id="rId{rel_id + n}"/>')
        new_types += [f'<Override PartName="/{part}" ContentType="{_TYPES[kind]}"/>'
                      for part, kind in ((sheet, "worksheets/sheet"), (draw, "drawings/drawing"), (ch, "charts/chart"))]
        if titles_def:
            new_names.append(f'<definedName name="_xlnm.Print_Titles" localSheetId="{n_sheets + n - 1}">'
                             f"{_attr(_quote(sh.title))}!{titles_def.group(1)}</definedName>")
    workbook = workbook.replace("</sheets>", "".join(new_sheets) + "</sheets>", 1)
    if new_names:
        workbook = workbook.replace("</definedNames>", "".join(new_names) + "</definedNames>", 1)
    out["xl/workbook.xml"] = workbook.encode("utf-8")
    out["xl/_rels/workbook.xml.rels"] = wb_rels.replace("</Relationships>", "".join(new_rels) + "</Relationships>", 1).encode("utf-8")
    out["[Content_Types].xml"] = types.replace("</Types>", "".join(new_types) + "</Types>", 1).encode("utf-8")
    return out


def _quote(title: str) -> str:
    """A sheet name as a formula refers to it (openpyxl's quoting)."""
    return "'" + title.replace("'", "''") + "'"


def _add_rows(text: str, rows: str) -> str:
    if not rows:
        return text
    if "</sheetData>" in text:
        at = text.rindex("</sheetData>")
        return text[:at] + rows + text[at:]
    # no rows of openpyxl's own: an empty element
    return re.sub(r"<sheetData\s*/>", lambda _: f"<sheetData>{rows}</sheetData>", text, 1)


__all__ = ["ROW", "LikeSheet", "Styled", "column_letters", "hyperlinks_xml", "number_rows", "row_bodies", "rows_xml", "splice",
           "xml_text"]
