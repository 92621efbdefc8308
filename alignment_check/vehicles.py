"""Vehicle files: TOML in ``vehicles/``, loaded by name or path, validated strictly.

Every parameter must come with its source (or stated assumption) in ``[sources]``: anyone
reading a report can see where each number of the simulation came from.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

from .errors import ConfigError
from .ruleset import bundled, read_toml, resolve


@dataclass(frozen=True)
class Vehicle:
    """Parameters of eqs. (1)-(7). Units in the names; ``eta``, ``cd``, ``cr``, ``mu`` dimensionless."""

    name: str
    mass_kg: float               # M, total mass (eqs. 3, 4, 6)
    power_kw: float              # P_e, output power held on a climb (eq. 1)
    eta: float                   # η_T, transmission efficiency (eq. 1)
    cd: float                    # C_d, air resistance coefficient (eq. 2)
    frontal_area_m2: float       # A (eq. 2)
    cr: float                    # C_r, rolling factor of the surface (eq. 3)
    c1: float                    # rolling coefficient, constant part (eq. 3)
    c2: float                    # rolling coefficient per km/h (eq. 3)
    mu: float                    # μ, tyre-road adhesion (eq. 1)
    drive_axle_mass_kg: float    # M_ta, mass on the driven axle (eq. 1)
    mass_factor: float           # δ, rotating-mass factor (1.0 reproduces the paper, eq. 6)
    xi: float                    # ξ, altitude coefficient of air density [1/m] (eq. 2)
    gravity_m_s2: float          # g as the paper writes it (eqs. 1, 3, 4)
    air_divisor: float           # 21.15 of eq. (2): V in km/h, force in N
    title: str = ""
    path: str = ""

    def params(self) -> dict:
        """Every parameter the simulation uses, with the interface's key names."""
        return {k: getattr(self, k) for k in _PARAMS}


_NUMERIC = [f.name for f in fields(Vehicle) if f.name not in ("name", "title", "path")]
_PARAMS = ("name", *_NUMERIC)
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
