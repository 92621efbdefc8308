"""Rulesets: the bundled values against the paper and the standard, and strict validation."""

import pytest

from alignment_check import ruleset
from alignment_check.errors import ConfigError


def test_scenic_is_table_3():
    rs = ruleset.load("scenic")
    assert rs.speeds_kmh == (60, 50, 40, 30)
    assert rs.rules["MLS"].params["max_grade_percent"] == {"60": 7.8, "50": 8.4, "40": 9.7, "30": 10.2}
    assert rs.rules["LSL"].params["max_length_m"] == {
        "60": {"5": 955, "6": 720, "7": 512}, "50": {"6": 843, "7": 639, "8": 433},
        "40": {"7": 825, "8": 573, "9": 427}, "30": {"7": 960, "8": 730, "9": 505, "10": 296}}
    assert rs.rules["IVL"].params["ivl_kmh"] == 10
    assert rs.rules["MVL"].params["mvl_fraction"] == 0.5
    assert rs.vehicle == "jinlong-xmq6801g"


def test_scenic_takes_min_len_from_jtg_with_60_for_50():
    rs = ruleset.load("scenic")
    assert rs.rules["MIN-LEN"].params["min_length_m"]["50"] == 150  # JTG's 60 km/h column
    assert rs.rules["MIN-LEN"].params["min_length_m"]["40"] == 120
    assert any("50 km/h uses the 60 km/h column" in n for n in rs.notes)


def test_jtg_tables():
    rs = ruleset.load("jtg")
    assert rs.rules["MLS"].params["max_grade_percent"] == {"120": 3, "100": 4, "80": 5, "60": 6, "40": 7, "30": 8, "20": 9}
    lsl = rs.rules["LSL"].params["max_length_m"]
    assert lsl["100"]["3"] == 1000  # the paper's Table 1 misprints 100
    assert lsl["30"] == {"4": 1100, "5": 900, "6": 700, "7": 500, "8": 300, "9": 200}
    assert rs.rules["MIN-LEN"].params["min_length_m"] == {"120": 300, "100": 250, "80": 200, "60": 150, "40": 120, "30": 100, "20": 60}
    assert rs.between_rows == "next-steeper"


BASE = '''[ruleset]
name = "t"
title = "t"
source = "t"
speeds_kmh = [40]
default_speed_kmh = 40
default_speed_reason = "t"
between_rows = "next-steeper"
between_rows_reason = "t"
beyond_last_row = "extrapolate"
beyond_last_row_reason = "t"
limit_tolerance_fraction = 0.001
limit_tolerance_reason = "t"

[rules.MLS]
severity = "error"
clause = "c"
source = "s"
max_grade_percent = { "40" = 7 }
'''


@pytest.mark.parametrize("edit,match", [
    (lambda t: t.replace('clause = "c"\n', ""), r"\[rules.MLS\]: missing key 'clause'"),
    (lambda t: t + "colour = 1\n", r"\[rules.MLS\]: unknown key 'colour'"),
    (lambda t: t.replace('{ "40" = 7 }', '{ "40" = "seven" }'), r"max_grade_percent.*must be"),
    (lambda t: t.replace('{ "40" = 7 }', '{ "60" = 7 }'), r"no entry for 40 km/h"),
    (lambda t: t.replace('severity = "error"', 'severity = "fatal"'), r"severity must be one of"),
    (lambda t: t.replace("[rules.MLS]", "[rules.NOPE]"), r"\[rules.NOPE\]: unknown rule"),
    (lambda t: t.replace('between_rows = "next-steeper"', 'between_rows = "nearest"'), "between_rows must be"),
    (lambda t: t.replace("default_speed_kmh = 40", "default_speed_kmh = 50"), "not one of speeds_kmh"),
    (lambda t: t.replace('name = "t"\n', ""), r"\[ruleset\]: missing key 'name'"),
    (lambda t: t.replace("speeds_kmh = [40]", 'speeds_kmh = "40"'), "speeds_kmh"),
    (lambda t: t + "\n[extra]\n", "unknown top-level"),
    (lambda t: t.replace("= 0.001", "= 0.001\nwhatever = 1"), r"\[ruleset\]: unknown key 'whatever'"),
    (lambda t: t.replace("= 0.001", "= 0.01"), "limit_tolerance_fraction must be between 0 and 0.001"),
    (lambda t: t.replace('beyond_last_row = "extrapolate"', 'beyond_last_row = "guess"'), "beyond_last_row must be"),
    (lambda t: t.replace("[ruleset]", "[ruleset"), "not valid TOML"),
])
def test_strict_validation_names_file_rule_key(tmp_path, edit, match):
    p = tmp_path / "bad.toml"
    p.write_text(edit(BASE))
    with pytest.raises(ConfigError, match=match) as exc:
        ruleset.load(str(p))
    assert str(p) in str(exc.value) or "not found" in str(exc.value)


def test_valid_custom_ruleset_and_unknown_name(tmp_path):
    p = tmp_path / "ok.toml"
    p.write_text(BASE)
    assert ruleset.load(str(p)).rules["MLS"].params["max_grade_percent"] == {"40": 7}
    with pytest.raises(ConfigError, match="bundled: jtg, scenic"):
        ruleset.load("nonesuch")


def test_extends_loop(tmp_path):
    a = tmp_path / "a.toml"
    a.write_text(BASE.replace('[ruleset]\n', f'[ruleset]\nextends = "{tmp_path / "a.toml"}"\n'))
    with pytest.raises(ConfigError, match="loops"):
        ruleset.load(str(a))


def test_a_child_that_changes_a_parents_values_does_not_cite_the_parent_for_them(tmp_path):
    """A ruleset extending jtg with its own MLS maximum (5 % at 40 km/h, not JTG's 7 %) and no
    clause of its own: the findings would cite "JTG D20-2017 §8.2" for a number the standard does
    not give. The inherited clause and source say the values are the child file's, in both
    languages; a rule whose values the child leaves alone (LSL), and the bundled scenic ruleset's
    SSD (a key of its own, JTG's distances), keep the parent's clause as it is."""
    path = tmp_path / "mine.toml"
    path.write_text('[ruleset]\nname="mine"\ntitle="t"\nsource="s"\nextends="jtg"\nspeeds_kmh=[40]\n'
                    'default_speed_kmh=40\ndefault_speed_reason="r"\n'
                    '[rules.MLS]\nmax_grade_percent={ "40" = 5 }\n')
    rs = ruleset.load(str(path))
    jtg = ruleset.load("jtg")
    mls = rs.rules["MLS"].params
    assert mls["clause"] == "JTG D20-2017 §8.2, values set by mine.toml"
    assert rs.zh[mls["clause"]] == "JTG D20-2017 §8.2，数值按 mine.toml 设定"
    assert mls["source"].startswith("values set by mine.toml (not the parent's)")
    assert rs.rules["LSL"].params["clause"] == jtg.rules["LSL"].params["clause"]
    scenic = ruleset.load("scenic")
    assert scenic.rules["SSD"].params["clause"] == jtg.rules["SSD"].params["clause"]


CHILD = ('[ruleset]\nname="mine"\ntitle="t"\nsource="s"\nextends="jtg"\nspeeds_kmh=[40]\n'
         'default_speed_kmh=40\ndefault_speed_reason="r"\n')


@pytest.mark.parametrize("table,match", [
    # #23: an MLS of -9.7 % judged grades ("MLS error 6.00 % > -9.70 %"), an MVL of -0.5 fractions
    ('[rules.MLS]\nmax_grade_percent={ "40" = -9.7 }', r"\[rules.MLS\]: key 'max_grade_percent', 40 km/h: -9.7 must be above 0$"),
    ("[rules.MVL]\nmvl_fraction = -0.5", r"\[rules.MVL\]: key 'mvl_fraction': -0.5 must be above 0 and at most 1$"),
    ("[rules.MVL]\nmvl_fraction = 1.5", r"key 'mvl_fraction': 1.5 must be above 0 and at most 1$"),
    ("[rules.IVL]\nivl_kmh = -10", r"\[rules.IVL\]: key 'ivl_kmh': -10 must be above 0$"),
    ("[rules.IVL]\nivl_kmh = 0", r"key 'ivl_kmh': 0 must be above 0$"),
    ("[rules.IVL]\nivl_kmh = nan", r"key 'ivl_kmh': nan must be a finite number$"),
    ("[rules.SSD]\nstopping_m = { \"40\" = inf }", r"key 'stopping_m', 40 km/h: inf must be a finite number$"),
    ('[rules.LSL.max_length_m]\n"40" = { "7" = -5 }', r"\[rules.LSL\]: key 'max_length_m', 40 km/h, 7 %: -5 must be above 0$"),
    ("[rules.AVG]\nroad_classes = [2, 5]", r"key 'road_classes', item 2: 5 must be at least 1 and at most 4$"),
    ("[rules.HSD]\nbeam_angle_deg = 90", r"key 'beam_angle_deg': 90 must be at least 0 and below 90$"),
    ("[rules.COMBO-CONTAIN]\nmin_inside_percent = 101", r"must be above 0 and at most 100$"),
])
def test_a_value_out_of_its_range_is_the_files_error(tmp_path, table, match):
    """A ruleset value no rule can mean (a negative grade, an MVL fraction above the whole speed,
    a road class 5) is refused, naming the file, the rule's table, the key, the entry and the
    value; in Chinese too."""
    from alignment_check.words import said

    path = tmp_path / "mine.toml"
    path.write_text(CHILD + table + "\n")
    with pytest.raises(ConfigError, match=match) as exc:
        ruleset.load(str(path))
    assert str(exc.value).startswith(f"{path}: [rules.")
    zh = said(exc.value, "zh")
    assert zh.startswith(f"{path}：[rules.") and "须" in zh and "must" not in zh


def test_the_edges_of_the_ranges_are_allowed(tmp_path):
    """What the bundled files state at an edge (an object on the road, no rounding excused, a
    window with no least height) and the ends a closed range takes (the whole speed, 100 %)."""
    path = tmp_path / "mine.toml"
    path.write_text(CHILD + "[rules.MVL]\nmvl_fraction = 1\n[rules.COMBO-CONTAIN]\nmin_inside_percent = 100\n"
                    "[rules.SSD]\nobject_height_m = 0\n[rules.AVG]\nroad_classes = [1, 4]\n")
    rs = ruleset.load(str(path))
    assert rs.rules["MVL"].params["mvl_fraction"] == 1
    assert rs.rules["AVG"].params["window_min_height_m"] == 0


def test_every_numeric_parameter_declares_its_range():
    """Each spec's numeric parameters (numbers, lists, speed tables) have a range, declared once
    in the spec; a range names only a parameter of its spec."""
    from alignment_check.rules import FLOAT, FLOAT_LIST, INT, SPEED_GRADE_TABLE, SPEED_TABLE, load_all

    numeric = {FLOAT, FLOAT_LIST, INT, SPEED_GRADE_TABLE, SPEED_TABLE}
    for code, spec in load_all().items():
        params = {**spec.params, **spec.optional}
        assert {k for k, kind in params.items() if kind in numeric} == set(spec.ranges), code


@pytest.mark.parametrize("parent,reason", [("nosuch", "unknown ruleset 'nosuch'"),
                                           ("nosuch.toml", "ruleset file nosuch.toml not found")])
def test_a_parent_not_found_names_the_file_that_extends_it(tmp_path, parent, reason):
    """#23: `extends = "nosuch"` said "unknown ruleset 'nosuch'" without the file saying it."""
    from alignment_check.words import said

    path = tmp_path / "my2.toml"
    path.write_text(CHILD.replace('extends="jtg"', f'extends="{parent}"'))
    with pytest.raises(ConfigError) as exc:
        ruleset.load(str(path))
    assert str(exc.value).startswith(f"{path}: [ruleset]: key 'extends': {reason}")
    assert said(exc.value, "zh").startswith(f"{path}：[ruleset]：键 'extends'：")
