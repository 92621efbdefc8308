"""Words of the reports in each language: severities, statuses, rule names and the findings' messages.

A finding's English message is rendered by the engine from its rule's template; a writer that
renders another language asks :func:`message` for it. Templates are keyed by the finding's
``params["template"]`` (else its code); where no template in the language exists, or the
finding's params do not fill it, the English message stands.

Params hold numbers as numbers (the templates format them, as the English messages do; grades
signed, in percent) and stations as the display strings (``K1+250.000``); ``speed_kmh`` is
always the design (operating) speed. Enumerated words among the params (``direction``:
forward/reverse, ``kind``: crest/sag/climb/descent, ``bound``: general/limit) are translated
before the template is filled.
"""

from __future__ import annotations

LANGS = ("en", "zh")

SEVERITY = {"error": {"en": "error", "zh": "错误"},
            "warning": {"en": "warning", "zh": "警告"},
            "info": {"en": "info", "zh": "提示"}}

STATUS = {"pass": {"en": "pass", "zh": "通过"}, "warning": {"en": "warning", "zh": "警告"},
          "error": {"en": "error", "zh": "错误"}, "failed": {"en": "failed", "zh": "失败"},
          "ok": {"en": "ok", "zh": "正常"}}

#: Words a finding's params or a report's fields take from a fixed set, in Chinese.
ZH_WORDS = {
    "direction": {"forward": "正向", "reverse": "反向"},
    "kind": {"crest": "凸", "sag": "凹", "climb": "上坡", "descent": "下坡"},
    "bound": {"general": "一般值", "limit": "极限值"},
    "unit": {"share": "比值"},
    "speed_source": {"option": "命令行", "file": "文件", "default": "规则集默认值"},
}

#: The rules' names, for the Ruleset sheet and the cover.
RULE_NAMES = {"MLS": ("最大纵坡", "Maximum grade"), "LSL": ("最大坡长", "Maximum slope length"),
              "LSL-SUM": ("连续陡坡坡长", "Consecutive steep grades"), "MIN-LEN": ("最小坡长", "Minimum slope length"),
              "VC-R": ("竖曲线半径", "Vertical-curve radius"), "VC-L": ("竖曲线长度", "Vertical-curve length"),
              "DRAIN": ("排水最小纵坡", "Drainage grade"), "AVG": ("平均纵坡", "Average grade"),
              "IVL": ("理想速度损失", "Ideal velocity loss"), "MVL": ("最大速度损失", "Maximum velocity loss")}

#: zh message templates by ``params["template"]`` (or the finding's code); filled by str.format
#: with the finding's params (after :data:`ZH_WORDS`). The placeholders are the contract with
#: the rules: see the module docstring.
ZH: dict[str, str] = {
    "MLS": "纵坡 {grade_percent:+.2f} % 大于最大纵坡 {limit_percent:.2f} %（设计速度 {speed_kmh:g} km/h）",
    "LSL": "纵坡 {grade_percent:+.2f} % 的坡长 {length_m:.1f} m 大于最大坡长 {limit_m:g} m（设计速度 {speed_kmh:g} km/h）",
    "LSL-SUM": "{direction}连续上坡 {start}–{end}：Σ L/Lmax = {parts} = {total:.2f} > 1，"
               "在坡段 {segment_start}–{segment_end} 超过 1（设计速度 {speed_kmh:g} km/h）",
    "MIN-LEN": "{start} 至 {end} 的纵坡 {grade_percent:+.2f} % 坡长 {length_m:.1f} m，小于最小坡长 {limit_m:g} m"
               "（设计速度 {speed_kmh:g} km/h）",
    "VC-R": "{station} 处{kind}形竖曲线半径 {value_m:.1f} m 小于{bound} {limit_m:g} m（设计速度 {speed_kmh:g} km/h）",
    "VC-L": "{station} 处{kind}形竖曲线长度 {value_m:.1f} m 小于{bound} {limit_m:g} m（设计速度 {speed_kmh:g} km/h）",
    "VC-L-none": "{station} 处变坡 {delta_percent:+.2f} % 未设竖曲线（最小长度 {limit_m:g} m，设计速度 {speed_kmh:g} km/h）",
    "DRAIN": "纵坡 {grade_percent:+.2f} % 小于 {limit_percent:g} %：位于挖方、低填方或排水不良路段时需设纵向排水",
    "AVG": "连续{kind}高差 {height_m:.0f} m、长 {length_m:.0f} m，平均纵坡 {value_percent:.2f} % 大于 {limit_percent:g} %",
    "AVG-window": "{kind}中自 {start} 起 {window_m:g} m 的平均纵坡 {value_percent:.2f} % 大于 {limit_percent:g} %",
    "IVL": "{vehicle} {direction}行驶：速度在 {station} 降至 {min_speed_kmh:.1f} km/h（速度损失 {loss_kmh:.1f} km/h，"
           "大于理想速度损失 {ivl_kmh:g} km/h）",
    "MVL": "{vehicle} {direction}行驶：速度在 {station} 降至 {min_speed_kmh:.1f} km/h（速度损失 {loss_kmh:.1f} km/h，"
           "大于运行速度 {speed_kmh:g} km/h 的 {mvl_percent:g} %）",
}

#: Appended to a zh message when the param is present and not empty.
ZH_SUFFIX = {"stall_station": "；车辆在 {stall_station} 处停驶",
             "road_classes": "（未给出公路等级；本条适用于 {road_classes} 级公路）"}


def severity(sev: str, lang: str = "en") -> str:
    return SEVERITY.get(sev, {}).get(lang, sev)


def status(st: str, lang: str = "en") -> str:
    return STATUS.get(st, {}).get(lang, st)


def word(kind: str, value: str | None, lang: str = "en") -> str:
    """A word of a fixed set (``ZH_WORDS[kind]``) in ``lang``; unknown words stand as they are."""
    if value is None:
        return ""
    return ZH_WORDS.get(kind, {}).get(value, value) if lang == "zh" else value


def rule_name(code: str, lang: str = "en") -> str:
    zh, en = RULE_NAMES.get(code, (code, code))
    return zh if lang == "zh" else en


def message(finding, lang: str = "en") -> str:
    """The finding's message in ``lang`` (English: as the engine rendered it)."""
    if lang == "en" or not finding.params:
        return finding.message
    params = dict(finding.params)
    template = ZH.get(params.get("template", finding.code)) if lang == "zh" else None
    if template is None:
        return finding.message
    for key, words in ZH_WORDS.items():
        if isinstance(params.get(key), str):
            params[key] = words.get(params[key], params[key])
    try:
        text = template.format(**params)
        for key, suffix in ZH_SUFFIX.items():
            if params.get(key):
                text += suffix.format(**params)
        return text
    except (KeyError, IndexError, ValueError, TypeError):
        return finding.message
