"""A small s-expression reader for PDDL that remembers where each token came from.

Positions let the goal validator point at the offending part of an LLM's answer.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

_TOKEN = re.compile(r"\(|\)|[^\s()]+")


class SExprError(ValueError):
    """Unbalanced parentheses; ``pos`` is the offending character's offset."""

    def __init__(self, message: str, pos: int) -> None:
        super().__init__(message)
        self.pos = pos


@dataclass(frozen=True)
class Sym:
    """One atom of the text (a name, ``?variable``, ``-`` or ``:keyword``)."""

    text: str
    pos: int


@dataclass(frozen=True)
class SList:
    """A parenthesised list, with the offsets of its parentheses."""

    items: tuple[SList | Sym, ...]
    start: int
    end: int = field(default=-1)

    def head(self) -> str:
        """The first token in lower case if it is a symbol, else ''."""
        if self.items and isinstance(self.items[0], Sym):
            return self.items[0].text.lower()
        return ""


Node = SList | Sym


def strip_comments(text: str) -> str:
    """Blank out ``;`` comments, keeping every other character's offset."""
    return re.sub(r";[^\n]*", lambda m: " " * len(m.group()), text)


def read_all(text: str) -> list[Node]:
    """Every top-level node of ``text`` (comments already stripped by the caller if wanted)."""
    stack: list[tuple[int, list[Node]]] = []
    top: list[Node] = []
    for match in _TOKEN.finditer(text):
        token, pos = match.group(), match.start()
        if token == "(":
            stack.append((pos, []))
        elif token == ")":
            if not stack:
                raise SExprError(f"unbalanced parentheses: a ')' at offset {pos} closes nothing",
                                 pos)
            start, items = stack.pop()
            node = SList(tuple(items), start, pos)
            (stack[-1][1] if stack else top).append(node)
        else:
            (stack[-1][1] if stack else top).append(Sym(token, pos))
    if stack:
        start = stack[-1][0]
        raise SExprError(
            f"unbalanced parentheses: {len(stack)} '(' never closed, the first at offset {start}",
            start,
        )
    return top


def text_of(node: Node) -> str:
    """The node printed back on one line (for error messages)."""
    if isinstance(node, Sym):
        return node.text
    return "(" + " ".join(text_of(item) for item in node.items) + ")"
