"""Configuration: the bundled data files (through :mod:`importlib.resources`), TOML in
(tomllib) and out (tomli_w), one table-driven schema validator for rulesets and vehicles
(``schema``), and the vehicle files (``vehicle``).

Imports only the values (``model``, ``errors``): the ruleset loader (``ruleset.py``), which
validates rule tables against the rules' own declarations, builds on it.
"""

from .files import atomic_write, bundled, data_dir, read_toml, resolve, toml_text, write_toml
from .schema import KINDS, Table, check, check_choices, check_value

__all__ = ["KINDS", "Table", "atomic_write", "bundled", "check", "check_choices", "check_value", "data_dir", "read_toml", "resolve",
           "toml_text", "write_toml"]
