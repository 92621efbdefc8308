import pytest

from alignment_check.model import StationEquation
from alignment_check.stations import display_station_m, format_k, parse_station


@pytest.mark.parametrize("text,expected", [
    ("K12+345.678", 12345.678), ("12+345.678", 12345.678), ("k0+050", 50.0), ("K1＋000.5", 1000.5),
    ("345.6", 345.6), ("-1.5448", -1.5448), ("0.", 0.0),
])
def test_parse_station(text, expected):
    assert parse_station(text) == pytest.approx(expected)


@pytest.mark.parametrize("bad", ["K1+1000", "abc", "nan", "inf", "K+1"])
def test_parse_station_rejects(bad):
    with pytest.raises(ValueError):
        parse_station(bad)


def test_format_k():
    assert format_k(600) == "K0+600.000"
    assert format_k(12345.6789) == "K12+345.679"
    assert format_k(-1.5448) == "-K0+001.545"
    assert format_k(999.9996) == "K1+000.000"
    assert format_k(0.0) == format_k(-0.0) == "K0+000.000" and format_k(5.5) == "K0+005.500"
    assert format_k(99999.9999) == "K100+000.000"
    assert format_k(1234.4, 0) == "K1+234" and format_k(12.34, 1) == "K0+012.3"


def test_display_applies_equation():
    eq = (StationEquation(internal_m=1000.0, back_m=1000.0, ahead_m=5000.0),)
    assert display_station_m(999.0, eq) == 999.0
    assert display_station_m(1010.0, eq) == 5010.0
