"""Words of the reports in each language: severities, statuses and the findings' messages.

A finding's English message is rendered by the engine from its rule's template; a writer that
renders another language asks :func:`message` for it. Templates are keyed by the finding's
code and ``params``; where no template in the language exists the English message stands.
"""

from __future__ import annotations

LANGS = ("en", "zh")

SEVERITY = {"error": {"en": "error", "zh": "错误"},
            "warning": {"en": "warning", "zh": "警告"},
            "info": {"en": "info", "zh": "提示"}}

STATUS = {"pass": {"en": "pass", "zh": "通过"}, "warning": {"en": "warning", "zh": "警告"},
          "error": {"en": "error", "zh": "错误"}, "failed": {"en": "failed", "zh": "失败"},
          "ok": {"en": "ok", "zh": "正常"}}

#: zh message templates by finding code (and variant, see :func:`message`); filled by str.format
#: with the finding's params.
ZH: dict[str, str] = {}


def severity(sev: str, lang: str = "en") -> str:
    return SEVERITY.get(sev, {}).get(lang, sev)


def status(st: str, lang: str = "en") -> str:
    return STATUS.get(st, {}).get(lang, st)


def message(finding, lang: str = "en") -> str:
    """The finding's message in ``lang`` (English: as the engine rendered it)."""
    if lang == "en" or not finding.params:
        return finding.message
    params = dict(finding.params)
    template = ZH.get(params.get("template", finding.code))
    if template is None:
        return finding.message
    try:
        return template.format(**params)
    except (KeyError, IndexError, ValueError):
        return finding.message
