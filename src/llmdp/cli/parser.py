"""The argument parser every `llmdp` command uses: true defaults in --help, help for typos.

argparse's own `ArgumentDefaultsHelpFormatter` prints "(default: None)" where None stands for
something the help text explains, and "(default: True)" for `--no-progress`, a flag that is off
unless given; `HelpFormatter` prints what the default really is. `Parser` adds "did you mean"
to argparse's errors for a mistyped option or subcommand, and reports an unknown option with
the subcommand's own usage (argparse reports it with the top-level one).
"""

from __future__ import annotations

import argparse
import difflib
import re
import textwrap
from collections.abc import Iterable
from typing import NoReturn

_CHOICE = re.compile(r"invalid choice: '([^']*)' \(choose from (.*)\)")
_UNRECOGNIZED = "unrecognized arguments: "


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's help ends with its true default: the value, "off" for a flag, or the
    help's own words where it already says what the default is. Lines break between words
    only: argparse broke "tw-⏎cooking" and game paths at their hyphens."""

    def _split_lines(self, text: str, width: int) -> list[str]:
        return textwrap.wrap(" ".join(text.split()), width, break_on_hyphens=False,
                             break_long_words=False)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return textwrap.fill(" ".join(text.split()), width, initial_indent=indent,
                             subsequent_indent=indent, break_on_hyphens=False,
                             break_long_words=False)

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if (not action.option_strings or action.default is argparse.SUPPRESS
                or "default" in text.lower()):
            return text
        if action.nargs == 0:  # a flag: store_true / store_false / store_const
            return f"{text} (default: off)"
        if action.default is None or action.default == "":
            return text  # the help must say what "unset" means (tests/cli/test_help.py)
        return f"{text} (default: %(default)s)"


def close_match(word: str, candidates: Iterable[str]) -> str | None:
    """The candidate ``word`` is most likely a typo of, if any is close enough."""
    found = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    return found[0] if found else None


def option_strings(parser: argparse.ArgumentParser) -> list[str]:
    """Every long option a parser accepts."""
    return [s for action in parser._actions for s in action.option_strings if s.startswith("--")]


def suggestion(message: str, parser: argparse.ArgumentParser) -> str:
    """" (did you mean X?)" for argparse's error ``message``, or "" when nothing is close."""
    choice = _CHOICE.search(message)
    if choice:
        near = close_match(choice.group(1), re.findall(r"'([^']*)'", choice.group(2)))
        return f" (did you mean {near}?)" if near else ""
    if message.startswith(_UNRECOGNIZED):
        known = option_strings(parser)
        pairs = [(flag, near) for flag in (w.split("=", 1)[0] for w in message.split()[2:])
                 if flag.startswith("--") and (near := close_match(flag, known))]
        if len(pairs) == 1:
            return f" (did you mean {pairs[0][1]}?)"
        if pairs:
            return " (did you mean " + ", ".join(f"{n} for {f}" for f, n in pairs) + "?)"
    return ""


class Parser(argparse.ArgumentParser):
    """argparse with `HelpFormatter` by default (subparsers too) and "did you mean" errors."""

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        super().error(message + suggestion(message, self))

    def parse_args(self, args=None, namespace=None):  # type: ignore[override]
        """Unknown options are reported by the subcommand that was given them, with its usage."""
        parsed, extras = self.parse_known_args(args, namespace)
        if extras:
            owner = getattr(parsed, "_parser", None) or self
            owner.error(_UNRECOGNIZED + " ".join(extras))
        return parsed
