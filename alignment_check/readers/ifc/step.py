"""STEP pre-checks of an IFC file before IfcOpenShell sees it: the FILE_SCHEMA line, the raw
instances the reader looks up by id, and IfcOpenShell's log read back as issues."""

from __future__ import annotations

import json
import re

from ...model import Issue
from ...words import failure, issue


#: Schemas read with IfcOpenShell's IFC4X3_ADD2, and whether the substitution is exact.
SAME_AS_ADD2 = {"IFC4X3_ADD2": None, "IFC4X3_ADD1": "info", "IFC4X3_TC1": "info", "IFC4X3": "info"}
CANDIDATES = re.compile(r"^IFC4X3_RC\d$")
NO_VERTICAL = ("IFC2X3", "IFC4", "IFC4X1", "IFC4X2")


def line_at(text: str, offset: int) -> int:
    return text.count("\n", 0, max(0, offset)) + 1


def file_schema(text: str, path: str) -> tuple[str, tuple[int, int]]:
    """The FILE_SCHEMA name and where it stands in the text."""
    head = text[:min(len(text), 65536)]
    m = re.search(r"FILE_SCHEMA\s*\(\s*\(\s*'([^']*)'", head, re.I)
    if not m:
        raise failure(path, "file.ifc-no-schema", location="HEADER")
    if not re.match(r"\s*\)\s*\)\s*;", head[m.end():]):
        raise failure(path, "file.ifc-bad-schema", location=f"line {line_at(text, m.start())}")
    return m.group(1).strip().upper(), m.span(1)


def _log_entries(log: str) -> list[dict]:
    out = []
    for line in log.splitlines():
        try:
            entry = json.loads(line)
        except ValueError:
            continue
        if isinstance(entry, dict):
            out.append({"level": str(entry.get("level", "")), "message": str(entry.get("message", ""))})
    return out


class Log:
    """What IfcOpenShell says while it parses (it parses an instance when it is first used):
    instances with attributes its schema lacks, and problems (unknown entities, undefined
    references, invalid enumeration literals), with their line in the file. The log is the
    process's: emptied when reading starts, collected (in JSON form) when it ends."""

    _EXTRA = re.compile(r"Expected (\d+) attribute values, found (\d+) for instance #(\d+)")
    _OFFSET = re.compile(r" at offset (\d+)$")
    #: a token IfcOpenShell's lexer cannot read (``1.#INF``, ``12.5.3``): it stops reading there
    _TOKEN = re.compile(r"^token (.*) at offset (\d+) invalid")
    _SHOWN = 12  # problems listed one by one; the rest counted

    def __init__(self, text: str, header_end: int, shift: int):
        import ifcopenshell

        self.text, self.header_end, self.shift = text, header_end, shift
        #: (token, line) of the first token IfcOpenShell could not read, else None
        self.bad_token: tuple[str, int] | None = None
        #: the problems logged (their messages placed), known once :meth:`finish` has run
        self.problems: list[str] = []
        ifcopenshell.get_log()  # empties it
        ifcopenshell.ifcopenshell_wrapper.set_log_format_json()

    def finish(self, raw: bool = False):
        """The issues (``raw``: the problem messages) of what was logged since the start."""
        import ifcopenshell

        entries = _log_entries(ifcopenshell.get_log())
        ifcopenshell.ifcopenshell_wrapper.set_log_format_text()
        extra: set[int] = set()
        problems: list[str] = []
        for e in entries:
            m = self._EXTRA.search(e["message"])
            token = self._TOKEN.match(e["message"])
            if token and self.bad_token is None:
                self.bad_token = (token.group(1)[:40], self._line(int(token.group(2))))
            if m:
                extra.add(int(m.group(3)))
            elif e["level"] == "error":
                problems.append(self._placed(e["message"]))
        self.problems = problems
        if raw:
            return problems
        return self._attribute_issues(sorted(extra)) + self._problem_issues(problems)

    @staticmethod
    def _attribute_issues(ids: list[int]) -> list[Issue]:
        """One issue listing (the first ten of) the instances that have attributes the schema lacks."""
        if not ids:
            return []
        listed = f"#{', #'.join(map(str, ids[:10]))}{', ...' if len(ids) > 10 else ''}"
        return [issue("IFC-ATTRIBUTES", "ifc-attributes", len(ids), "IFC4X3_ADD2", listed, location="DATA")]

    def _placed(self, msg: str) -> str:
        off = self._OFFSET.search(msg)
        if not off:
            return msg
        return msg[:off.start()] + f" (line {self._line(int(off.group(1)))})"

    def _line(self, at: int) -> int:
        """The file's line of an offset into the text IfcOpenShell read (the schema name replaced)."""
        return line_at(self.text, at - (self.shift if at > self.header_end else 0))

    def _problem_issues(self, problems: list[str]) -> list[Issue]:
        out = []
        for msg in problems[:self._SHOWN]:
            out.append(issue("IFC-PARSE", "ifc-parse", "IfcOpenShell", msg, location="DATA"))  # its own words
        if len(problems) > self._SHOWN:
            out.append(issue("IFC-PARSE", "ifc-parse-more", len(problems) - self._SHOWN, "IfcOpenShell", location="DATA"))
        return out


class RawStep:
    """The arguments of one instance as written in the file, for the attributes IfcOpenShell's
    schema does not have (RC2 and draft files). Only instances IfcOpenShell has read are looked
    up, so the text is known to be well-formed there. The instances' offsets are indexed in one
    pass over the text, the first time one is needed (ADD2 files never need it)."""

    _MAX_ARGS = 1 << 20  # characters: no instance the reader looks at is longer
    _START = re.compile(r"(?:^|;)[ \t\r\n]*#(\d+)[ \t\r\n]*=[ \t\r\n]*([A-Za-z0-9_]+)[ \t\r\n]*\(", re.M)

    def __init__(self, text: str):
        self.text = text
        self._index: dict[int, re.Match] | None = None
        self._cache: dict[int, tuple[str, list[str], int] | None] = {}

    def args(self, ident: int) -> tuple[str, list[str], int] | None:
        """(entity name, its top-level arguments, line) of ``#ident``, or None."""
        if ident not in self._cache:
            if self._index is None:
                self._index = {}
                for start in self._START.finditer(self.text):
                    self._index.setdefault(int(start.group(1)), start)
            m = self._index.get(ident)
            self._cache[ident] = None if m is None else self._split(m)
        return self._cache[ident]

    def _split(self, m: re.Match) -> tuple[str, list[str], int] | None:
        parts, depth, quote, start = [], 0, False, m.end()
        for i in range(m.end(), min(len(self.text), m.end() + self._MAX_ARGS)):
            c = self.text[i]
            if quote:
                quote = c != "'"  # '' inside a string: closes and reopens
            elif c == "'":
                quote = True
            elif c == "(":
                depth += 1
            elif c == ")":
                if depth == 0:
                    parts.append(self.text[start:i].strip())
                    return m.group(2).upper(), parts, line_at(self.text, m.start(2))
                depth -= 1
            elif c == "," and depth == 0:
                parts.append(self.text[start:i].strip())
                start = i + 1
        return None

    def references(self, ident: int) -> tuple[str | None, list[int]]:
        """(entity name, the ids its arguments reference, in order) of ``#ident``; (None, [])
        where the text has no such instance."""
        found = self.args(ident)
        if found is None:
            return None, []
        return found[0], [r for arg in found[1] for r in self.refs(arg)]

    @staticmethod
    def refs(arg: str) -> list[int]:
        return [int(r) for r in re.findall(r"#(\d+)", arg)]
