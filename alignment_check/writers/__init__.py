"""Writers: text, JSON and Excel render the same report records (``report.py``)."""
