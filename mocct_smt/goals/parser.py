"""Parser of the goal language (SPEC Section 4).

Grammar, loosest binding first::

    formula  := implies
    implies  := or [ '->' implies ]                     (right associative)
    or       := and { ('|' | 'or') and }
    and      := unary { ('&' | 'and') unary }
    unary    := ('!' | 'not') unary | ('forall' | 'exists') VAR '.' formula | compare
    compare  := sum { CMP sum }        CMP := == = != < <= > >=
    sum      := term { ('+' | '-') term }               (left associative)
    term     := INT [ '*' term ] | '(' formula ')' | 'true' | 'false'
              | 'at' '(' OBJ ',' SITE ')' | TAG '(' OBJ ')'
              | 'num' '(' SITE ')' | 'mass' '(' SITE ')' | 'count' '(' VAR '.' formula ')'

A quantifier's body reaches as far right as it can (inside ``count(...)`` or
parentheses, up to the closing parenthesis). A chain ``0 < a < b`` means
``0 < a & a < b``; ``=`` is ``==``.

Lexical rules. Identifiers are ``[A-Za-z_][A-Za-z0-9_-]*``, as in instance
files, so a hyphen *inside* a name belongs to it: ``a-b`` is one name. Names
only ever stand inside ``at(...)``, ``TAG(...)``, ``num(...)``, ``mass(...)``
and ``count(...)``, so arithmetic rarely meets this: ``num(G1)-num(G2)`` and
``3-1`` are subtractions (a ``-`` right after ``)`` or a digit is an
operator); but write ``x - y`` with spaces where a name precedes the minus.
A ``-`` directly followed by ``>`` is always the arrow (``true->x``).

The keywords ``forall exists not and or true false at num mass count`` cannot
be variable or tag names; they are accepted as object and site names, where
the grammar leaves no doubt.

Names resolve as follows: OBJ is a variable bound around it or an object id;
SITE is a site of the vocabulary; TAG a known tag. A quantifier variable may
not be named like an object or like a variable bound around it (it would
shadow it). Every error carries line and column.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from mocct_smt.goals.ast import Node, NodeFactory, describe, need_bool, need_number
from mocct_smt.goals.errors import GoalNameError, GoalSyntaxError, GoalTypeError
from mocct_smt.goals.ops import Op
from mocct_smt.goals.suggest import closest_name
from mocct_smt.goals.vocab import GoalVocabulary
from mocct_smt.limits import MAX_GOAL_DIGITS

__all__ = ["KEYWORDS", "parse_goal"]

#: Reserved words of the goal language.
KEYWORDS: frozenset[str] = frozenset(
    {"forall", "exists", "not", "and", "or", "true", "false", "at", "num", "mass", "count"}
)

_TOKEN = re.compile(
    r"(?P<ws>\s+)"
    r"|(?P<ident>[A-Za-z_](?:[A-Za-z0-9_]|-(?!>))*)"
    r"|(?P<int>[0-9]+)"
    r"|(?P<op>->|==|!=|<=|>=|[=<>!&|+\-*(),.])"
)

_COMPARE_OPS = {
    "==": Op.EQ,
    "=": Op.EQ,
    "!=": Op.NE,
    "<": Op.LT,
    "<=": Op.LE,
    ">": Op.GT,
    ">=": Op.GE,
}


@dataclass(frozen=True, slots=True)
class _Token:
    kind: str  # "ident", "kw", "int", "op" or "eof"
    text: str
    offset: int

    def describe(self) -> str:
        return "end of goal" if self.kind == "eof" else f"'{self.text}'"


def _tokenize(text: str) -> list[_Token]:
    tokens: list[_Token] = []
    pos = 0
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None:
            raise GoalSyntaxError(f"unexpected character {text[pos]!r}", text, pos)
        kind = match.lastgroup or "ws"
        if kind != "ws":
            word = match.group()
            if kind == "ident" and word in KEYWORDS:
                kind = "kw"
            tokens.append(_Token(kind, word, pos))
        pos = match.end()
    tokens.append(_Token("eof", "", len(text)))
    return tokens


def _closest(name: str, candidates: Iterable[str]) -> str | None:
    return closest_name(name, list(candidates))


# A parsed subformula and the offset where its text starts.
_Parsed = tuple[Node, int]


class _Parser:
    def __init__(self, text: str, vocab: GoalVocabulary, factory: NodeFactory):
        self.text = text
        self.vocab = vocab
        self.objects = frozenset(vocab.objects)
        self.sites = frozenset(vocab.sites)
        self.f = factory
        self.tokens = _tokenize(text)
        self.i = 0
        self.scope: list[str] = []

    # Token helpers ----------------------------------------------------------

    @property
    def tok(self) -> _Token:
        return self.tokens[self.i]

    def at(self, *texts: str) -> bool:
        tok = self.tok
        return tok.kind in ("op", "kw") and tok.text in texts

    def advance(self) -> _Token:
        tok = self.tokens[self.i]
        if tok.kind != "eof":
            self.i += 1
        return tok

    def fail(self, expected: str, tok: _Token | None = None) -> GoalSyntaxError:
        tok = tok or self.tok
        return GoalSyntaxError(
            f"expected {expected} but found {tok.describe()}", self.text, tok.offset
        )

    def expect(self, text: str) -> _Token:
        if not self.at(text):
            raise self.fail(f"'{text}'")
        return self.advance()

    def name(self, what: str, keywords: bool) -> _Token:
        tok = self.tok
        if tok.kind == "ident" or (keywords and tok.kind == "kw"):
            return self.advance()
        raise self.fail(what)

    # Type checks with position ----------------------------------------------

    def need_bool(self, parsed: _Parsed, op: str, unary: bool = False) -> Node:
        try:
            need_bool(parsed[0], op, unary)
        except GoalTypeError as error:
            raise GoalTypeError(error.message, self.text, parsed[1]) from None
        return parsed[0]

    def need_number(self, parsed: _Parsed, context: str) -> Node:
        try:
            need_number(parsed[0], context)
        except GoalTypeError as error:
            raise GoalTypeError(error.message, self.text, parsed[1]) from None
        return parsed[0]

    # Grammar ----------------------------------------------------------------

    def goal(self) -> Node:
        if self.tok.kind == "eof":
            raise self.fail("a formula")
        parsed = self.implies()
        if self.tok.kind != "eof":
            raise self.fail("end of goal")
        node, offset = parsed
        if not node.is_bool:
            raise GoalTypeError(
                f"{describe(node)} is a number, but a goal must be a truth value", self.text, offset
            )
        return node

    def formula(self) -> _Parsed:
        return self.implies()

    def implies(self) -> _Parsed:
        left = self.or_()
        if not self.at("->"):
            return left
        self.advance()
        right = self.implies()
        premise = self.need_bool(left, "->")
        conclusion = self.need_bool(right, "->")
        return self.f.Implies(premise, conclusion), left[1]

    def _junction(self, operand_parser: str, symbols: tuple[str, str], op: Op) -> _Parsed:
        parse = getattr(self, operand_parser)
        first: _Parsed = parse()
        if not self.at(*symbols):
            return first
        operands = [self.need_bool(first, self.tok.text)]
        while self.at(*symbols):
            symbol = self.advance().text
            operands.append(self.need_bool(parse(), symbol))
        return self.f.apply(op, tuple(operands)), first[1]

    def or_(self) -> _Parsed:
        return self._junction("and_", ("|", "or"), Op.OR)

    def and_(self) -> _Parsed:
        return self._junction("unary", ("&", "and"), Op.AND)

    def unary(self) -> _Parsed:
        start = self.tok
        if self.at("!", "not"):
            self.advance()
            operand = self.need_bool(self.unary(), start.text, unary=True)
            return self.f.Not(operand), start.offset
        if self.at("forall", "exists"):
            self.advance()
            var = self.bind()
            self.expect(".")
            body = self.need_bool(self.formula(), start.text, unary=True)
            self.scope.pop()
            build = self.f.ForAll if start.text == "forall" else self.f.Exists
            return build(var, body), start.offset
        return self.compare()

    def bind(self) -> str:
        """Read a quantifier variable and push it on the scope."""
        tok = self.name("a variable", keywords=False)
        var = tok.text
        if var in self.objects:
            raise self.misnamed("shadowing", tok, f"variable '{var}' shadows object '{var}'")
        if var in self.scope:
            raise GoalNameError(
                "shadowing",
                var,
                message=f"variable '{var}' shadows variable '{var}' bound around it",
                source=self.text,
                offset=tok.offset,
            )
        self.scope.append(var)
        return var

    def compare(self) -> _Parsed:
        first = self.sum_()
        if self.tok.kind != "op" or self.tok.text not in _COMPARE_OPS:
            return first
        operands = [self.need_number(first, "comparison")]
        ops: list[Op] = []
        while self.tok.kind == "op" and self.tok.text in _COMPARE_OPS:
            ops.append(_COMPARE_OPS[self.advance().text])
            operands.append(self.need_number(self.sum_(), "comparison"))
        links = [
            self.f.Compare(op, a, b) for op, a, b in zip(ops, operands, operands[1:], strict=False)
        ]
        return self.f.And(*links), first[1]

    def sum_(self) -> _Parsed:
        left = self.term()
        while self.at("+", "-"):
            symbol = self.advance().text
            right = self.term()
            a = self.need_number(left, symbol)
            b = self.need_number(right, symbol)
            left = (self.f.Add(a, b) if symbol == "+" else self.f.Sub(a, b)), left[1]
        return left

    def term(self) -> _Parsed:
        tok = self.tok
        if tok.kind == "int":
            value = self.integer(tok)
            self.advance()
            if self.at("*"):
                self.advance()
                factor = self.need_number(self.term(), "*")
                return self.f.Mul(value, factor), tok.offset
            return self.f.Int(value), tok.offset
        if tok.kind == "ident":
            self.advance()
            if not self.at("("):
                raise self.fail("a formula", tok)
            self.advance()
            tag = self.tag(tok)
            ref = self.ref()
            self.expect(")")
            return self.f.Tag(tag, ref), tok.offset
        if tok.kind == "op" and tok.text == "(":
            self.advance()
            inner = self.formula()
            self.expect(")")
            return inner[0], tok.offset
        if tok.kind != "kw" or tok.text not in ("true", "false", "at", "num", "mass", "count"):
            raise self.fail("a formula")
        self.advance()
        if tok.text == "true":
            return self.f.TRUE(), tok.offset
        if tok.text == "false":
            return self.f.FALSE(), tok.offset
        self.expect("(")
        node: Node
        if tok.text == "at":
            ref = self.ref()
            self.expect(",")
            node = self.f.At(ref, self.site())
        elif tok.text == "num":
            node = self.f.Num(self.site())
        elif tok.text == "mass":
            node = self.f.Mass(self.site())
        else:
            var = self.bind()
            self.expect(".")
            body = self.need_bool(self.formula(), "count", unary=True)
            self.scope.pop()
            node = self.f.Count(var, body)
        self.expect(")")
        return node, tok.offset

    def integer(self, tok: _Token) -> int:
        """An integer literal, refused past MAX_GOAL_DIGITS digits (Python would refuse 4300)."""
        if len(tok.text) > MAX_GOAL_DIGITS:
            raise GoalSyntaxError(
                f"integer of {len(tok.text)} digits is out of range (at most {MAX_GOAL_DIGITS} digits)",
                self.text,
                tok.offset,
            )
        return int(tok.text)

    # Names ------------------------------------------------------------------

    def ref(self) -> Node:
        tok = self.name("an object", keywords=True)
        name = tok.text
        if name in self.scope:
            return self.f.Var(name)
        if name in self.objects:
            return self.f.Obj(name)
        in_scope = list(dict.fromkeys(reversed(self.scope)))
        if name in self.vocab.robots and name not in self.quantified_names():
            raise self.misnamed(
                "robot", tok, f"'{name}' is a robot; goals speak of objects (at(OBJECT, SITE)) and of sites, not robots"
            )
        if name in self.quantified_names():
            kind, suggestion = "unbound variable", _closest(name, in_scope)
        else:
            suggestion = _closest(name, in_scope + list(self.vocab.objects))
            kind = "unbound variable" if suggestion in in_scope else "unknown object"
        raise GoalNameError(kind, name, suggestion, source=self.text, offset=tok.offset)

    def misnamed(self, kind: str, tok: _Token, message: str) -> GoalNameError:
        """The error for a known name used where it does not belong (``tok`` locates it)."""
        return GoalNameError(kind, tok.text, message=message, source=self.text, offset=tok.offset)

    def quantified_names(self) -> set[str]:
        """Names bound by some quantifier anywhere in the goal."""
        names: set[str] = set()
        toks = self.tokens
        for k, tok in enumerate(toks[:-1]):
            if tok.kind == "kw" and tok.text in ("forall", "exists"):
                names.add(toks[k + 1].text)
            elif tok.kind == "kw" and tok.text == "count" and toks[k + 1].text == "(":
                names.add(toks[k + 2].text if k + 2 < len(toks) else "")
        return names

    def site(self) -> str:
        tok = self.name("a site", keywords=True)
        if tok.text not in self.sites and tok.text in self.vocab.robot_sites:
            raise self.misnamed(
                "robot start site",
                tok,
                f"'{tok.text}' is a robot start site; goals name object and goal sites "
                "(bundles never rest on a robot's start site)",
            )
        if tok.text not in self.sites and tok.text in self.vocab.robots:
            raise self.misnamed(
                "robot",
                tok,
                f"'{tok.text}' is a robot, not a site; goals name object and goal sites "
                "(this robot starts on a site given by id)",
            )
        if tok.text not in self.sites:
            suggestion = _closest(tok.text, self.vocab.sites)
            raise GoalNameError(
                "unknown site", tok.text, suggestion, source=self.text, offset=tok.offset
            )
        return tok.text

    def tag(self, tok: _Token) -> str:
        if tok.text not in self.vocab.tags:
            suggestion = _closest(tok.text, sorted(self.vocab.tags))
            raise GoalNameError(
                "unknown tag", tok.text, suggestion, source=self.text, offset=tok.offset
            )
        return tok.text


def parse_goal(text: str, vocab: GoalVocabulary, factory: NodeFactory | None = None) -> Node:
    """Parse a goal formula.

    Parameters
    ----------
    text
        The goal, in the language of SPEC Section 4 (it may span lines).
    vocab
        The objects, sites and tags the goal may name.
    factory
        The factory that builds (and shares) the nodes; a new one if omitted.
        Parse with the same factory to get identical nodes for equal goals.

    Returns
    -------
    Node
        The formula, a truth value, closed (no free variable).

    Raises
    ------
    GoalSyntaxError
        If the text does not follow the grammar.
    GoalNameError
        If a name is unknown or unbound, or a variable shadows a name.
    GoalTypeError
        If a number stands where a truth value belongs, or the reverse.
    """
    parser = _Parser(text, vocab, factory if factory is not None else NodeFactory())
    try:
        return parser.goal()
    except RecursionError:
        raise GoalSyntaxError("goal is nested too deeply", text, parser.tok.offset) from None
