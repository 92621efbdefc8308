"""The Excel workbook writer, under its old name: the writer is the :mod:`.xlsx` package (this
module re-exports what other modules and scripts import from it)."""

from __future__ import annotations

from .xlsx import (DetailData, RowsRenderer, cell_text, detail_data, file_rows, finding_row, issue_rows, lines,
                   preload, row_height, write, write_rows)
from .xlsx.book import CELL_LIMIT, CUT_MARK, LINE_PT
from .xlsx.grades import grade_rows
from .xlsx.rows import CHART_POINTS
from .xlsx.words import HEAD, SHEETS, WORDS

__all__ = ["write", "file_rows", "detail_data", "preload", "DetailData", "RowsRenderer", "cell_text", "lines",
           "row_height", "write_rows", "finding_row", "issue_rows", "grade_rows", "CELL_LIMIT", "CUT_MARK",
           "LINE_PT", "CHART_POINTS", "HEAD", "SHEETS", "WORDS"]
