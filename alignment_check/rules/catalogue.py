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


def severity(sev: str, lang: str = "en") -> str:
    return SEVERITY.get(sev, {}).get(lang, sev)


def status(st: str, lang: str = "en") -> str:
    return STATUS.get(st, {}).get(lang, st)


def message(finding, lang: str = "en") -> str:
    """The finding's message in ``lang`` (English: as the engine rendered it)."""
    from . import message as rule_message

    return rule_message(finding, lang)
