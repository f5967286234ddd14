"""The readable action language: every construct, every error, the golden ASP."""

from __future__ import annotations

from pathlib import Path

import pytest

from homebot.errors import InputError
from homebot.planning.asp import translate_domain
from homebot.planning.domain import load_domain
from homebot.planning.lang.check import check_domain, checked
from homebot.planning.lang.parser import parse_domain

GOLDEN = Path(__file__).parent / "golden"

HEADER = """
domain toy
type thing
type place < thing
type box < thing
type robotkind < thing, place
constant robot : robotkind
constant yes, no : flag
type flag
static heavy(box)
static near(place, place)
fluent at(thing, place)
fluent holding(box)
assumable at
"""


def _parse(body: str) -> object:
    return checked(parse_domain(HEADER + body, "toy.hbd"))


def test_every_construct_parses() -> None:
    d = checked(
        parse_domain(
            HEADER
            + """
# a comment
@route(from: A, to: B)
action go(B: place, A: place)
    pre near(A, B), at(robot, A)   # trailing comment
    add at(robot, B)
    del at(robot, A)
end
action lift(X: box, P: place)
    pre at(robot, P), at(X, P), not heavy(X), not holding(X), assume(at(X, P))
    add holding(X)
    del at(X, P), assume(at(X, P))
    del at(Y, P) if at(Y, P), box(Y)
end
""",
            "toy.hbd",
        )
    )
    go = d.action("go")
    lift = d.action("lift")
    assert go is not None and lift is not None
    assert go.route is not None and (go.route.source, go.route.target) == ("A", "B")
    assert [str(p) for p in lift.pre][2:4] == ["not heavy(X)", "not holding(X)"]
    assert str(lift.pre[4]) == "assume(at(X,P))"
    cond = [e for e in lift.effects if e.condition]
    assert len(cond) == 1 and [str(c) for c in cond[0].condition] == ["at(Y,P)", "box(Y)"]
    assert d.is_subtype("robotkind", "place") and d.is_subtype("robotkind", "thing")
    assert d.var_types[("lift", "Y")] == "thing"
    assert d.constants[1].name == "yes" and d.constants[1].type == "flag"
    assert d.assumable == ("at",)


@pytest.mark.parametrize(
    ("body", "where", "message"),
    [
        ("action a(X: box)\n    pre\nend\n", "toy.hbd:17:", "syntax error"),
        ("action a(X: box)\n    add holding(X)\n", "toy.hbd:", "end of file"),
        ("action a(X: box) $\nend\n", "toy.hbd:15:", "unexpected character"),
        ("action a(X: crate)\nend\n", "toy.hbd:15:", "unknown type 'crate'"),
        ("action a(X: box)\n    pre holdng(X)\nend\n", "toy.hbd:16:", "did you mean 'holding'"),
        ("action a(X: box)\n    pre holding(X, X)\nend\n", "toy.hbd:16:", "takes 1 argument"),
        ("action a(X: box)\n    add heavy(X)\nend\n", "toy.hbd:16:", "is static"),
        ("action a(X: box)\n    add holding(Y)\nend\n", "toy.hbd:16:", "not bound"),
        ("action a(X: box)\n    pre at(X, robt)\nend\n", "toy.hbd:16:", "unknown constant 'robt'"),
        ("action a(X: box)\n    pre at(X, yes)\nend\n", "toy.hbd:16:", "has type 'flag'"),
        ("action a(X: box)\n    pre assume(holding(X))\nend\n", "toy.hbd:16:", "not assumable"),
        ("action a(X: box)\nend\naction a(X: box)\nend\n", "toy.hbd:17:", "declared twice"),
        ("action a(X: box, X: box)\nend\n", "toy.hbd:15:", "appears twice"),
        ("action a(x: box)\nend\n", "toy.hbd:15:", "upper-case"),
        ("action a(X: box)\n    pre not at(X, P)\nend\n", "toy.hbd:16:", "not bound"),
        (
            "@route(from: A, to: Q)\naction a(A: place, B: place)\nend\n",
            "toy.hbd:15:",
            "not a parameter",
        ),
        (
            "@route(from: A, to: B)\naction a(A: place, B: place)\nend\n",
            "toy.hbd:15:",
            "exactly one fluent precondition",
        ),
        ("action a(X: box)\n    pre near(X, X)\nend\n", "toy.hbd:16:", "expects 'place'"),
    ],
)
def test_errors_name_file_line_column(body: str, where: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        _parse(body)
    assert str(info.value).startswith(where), str(info.value)
    assert message in str(info.value)


def test_check_reports_every_problem() -> None:
    d = parse_domain(HEADER + "action a(X: crate)\n    pre holdng(X)\nend\n", "toy.hbd")
    problems = check_domain(d)
    assert len(problems) == 2
    assert all(p.where.startswith("toy.hbd:") for p in problems)


def test_declaration_errors() -> None:
    with pytest.raises(InputError, match="unknown parent type 'nothing'"):
        checked(parse_domain("domain d\ntype a < nothing\n", "d.hbd"))
    with pytest.raises(InputError, match="not a declared fluent"):
        checked(parse_domain("domain d\ntype a\nstatic p(a)\nassumable p\n", "d.hbd"))
    with pytest.raises(InputError, match="no 'domain NAME' line"):
        checked(parse_domain("type a\n", "d.hbd"))


def test_golden_translation_of_the_kejia_domain() -> None:
    d = load_domain("kejia")
    assert translate_domain(d).text() == (GOLDEN / "kejia.lp").read_text()
    assert (
        translate_domain(d, compress_routes=True).text() == (GOLDEN / "kejia_routes.lp").read_text()
    )


def test_kejia_domain_is_table1() -> None:
    d = load_domain("kejia")
    pre = {a.name: [str(p) for p in a.pre] for a in d.actions}
    assert pre["pickup"] == ["empty(G)", "graspable(O)", "isNear(robot,L)", "isPlaced(O,L)"]
    assert pre["putdown"] == ["inHand(O,G)", "isNear(robot,L)", "isPlacement(L,true)"]
    assert pre["give"] == ["inHand(O,G)", "isNear(robot,H)", "human(H)"]
    assert pre["findObj"] == ["assume(isPlaced(O,L))", "object(O)", "isNear(robot,L)"]
    assert pre["findPerson"] == ["assume(isNear(H,L))", "human(H)", "isNear(robot,L)"]
    assert pre["moveIn"] == ["door(D,R1,R2)", "open(D)", "inRoom(robot,R1)"]
    assert pre["moveTo"] == ["inRoom(robot,R)", "inRoom(L,R)", "not isNear(robot,L)"]
    eff = {
        a.name: sorted(
            ("+" if e.add else "-")
            + str(e.atom)
            + (" if " + ",".join(str(c) for c in e.condition) if e.condition else "")
            for e in a.effects
        )
        for a in d.actions
    }
    assert eff["pickup"] == sorted(
        [
            "+isHeld(O,robot)",
            "+inHand(O,G)",
            "-empty(G)",
            "-isPlaced(O,L)",
            "-inRoom(O,R) if inRoom(robot,R)",
        ]
    )
    assert eff["moveTo"] == sorted(["+isNear(robot,L)", "-isNear(robot,L1) if isNear(robot,L1)"])


def test_missing_domain_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such domain file"):
        load_domain(tmp_path / "nope.hbd")
