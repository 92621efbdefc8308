"""Vehicle files: TOML in ``vehicles/``, loaded by name or path, validated strictly.

Every parameter must come with its source (or stated assumption) in ``[sources]``: anyone
reading a report can see where each number of the simulation came from.
"""

from __future__ import annotations

from pathlib import Path

from .errors import ConfigError
from .model import VEHICLE_NUMERIC, Vehicle
from .ruleset import bundled, read_toml, resolve


_NUMERIC = list(VEHICLE_NUMERIC)
_POSITIVE = {"mass_kg", "power_kw", "eta", "frontal_area_m2", "drive_axle_mass_kg", "mass_factor",
             "gravity_m_s2", "air_divisor"}


def load(name_or_path: str) -> Vehicle:
    path = resolve(name_or_path, "vehicles")
    data = read_toml(path, ("vehicle", "sources"))
    where = str(path)
    v = data.get("vehicle")
    src = data.get("sources")
    if not isinstance(v, dict):
        raise ConfigError(f"{where}: missing [vehicle] table")
    if not isinstance(src, dict):
        raise ConfigError(f"{where}: missing [sources] table (every parameter needs its source)")
    allowed = set(_NUMERIC) | {"name", "title"}
    for key in v:
        if key not in allowed:
            raise ConfigError(f"{where}: [vehicle]: unknown key {key!r} (allowed: {', '.join(sorted(allowed))})")
    for key in ["name", *_NUMERIC]:
        if key not in v:
            raise ConfigError(f"{where}: [vehicle]: missing key {key!r}")
    if not isinstance(v["name"], str):
        raise ConfigError(f"{where}: [vehicle]: key 'name' must be a string")
    for key in _NUMERIC:
        val = v[key]
        if not isinstance(val, (int, float)) or isinstance(val, bool):
            raise ConfigError(f"{where}: [vehicle]: key {key!r} must be a number, not {val!r}")
        if key in _POSITIVE and val <= 0 or val < 0:
            raise ConfigError(f"{where}: [vehicle]: key {key!r} must be {'positive' if key in _POSITIVE else 'non-negative'}, not {val!r}")
        if key not in src or not isinstance(src[key], str) or not src[key].strip():
            raise ConfigError(f"{where}: [sources]: missing source for {key!r}")
    for key in src:
        if key not in _NUMERIC:
            raise ConfigError(f"{where}: [sources]: unknown key {key!r}")
    return Vehicle(**{k: (float(v[k]) if k in _NUMERIC else v[k]) for k in ["name", *_NUMERIC]},
                   title=v.get("title", ""), path=where)


def sources(name_or_path: str) -> dict[str, str]:
    return dict(read_toml(resolve(name_or_path, "vehicles"))["sources"])


def available() -> dict[str, Path]:
    return bundled("vehicles")
