"""The CLI: exit codes, one-line errors (never a traceback), JSON output, figures."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from homebot.cli import main


def _err(capsys: pytest.CaptureFixture[str], argv: list[str]) -> tuple[int, str]:
    code = main(argv)
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err + captured.out
    return code, captured.err


def test_plan_table3_json(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(
        [
            "plan",
            "--goal",
            "isHeld(o_a3_1,jamie)",
            "--assume",
            "isPlaced(o_a3_1,kitchen_table)",
            "--kind",
            "o_a3_1=beer",
            "--json",
        ]
    )
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["plan"]) == 11 and data["plan"][4] == "findObj(o_a3_1,kitchen_table)"


def test_parse_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["parse", "Bring a beer from the kitchen for me", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data == [
        {
            "actor": "robot",
            "action": "get",
            "object": "beer",
            "source": "kitchen",
            "goal": "jamie",
            "number": 1,
        }
    ]


def test_run_with_timeline(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "t.png"
    assert main(["run", "Bring me two cokes", "--timeline", str(out)]) == 0
    text = capsys.readouterr().out
    assert "plan 0" in text and "outcome success" in text
    assert out.stat().st_size > 5000
    from PIL import Image

    img = Image.open(out)
    assert img.size[0] > 500


def test_failed_task_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", "Bring me a beer from the bedroom", "--json"])
    assert code == 1
    assert json.loads(capsys.readouterr().out)["outcome"]["status"] == "not_found"


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["run", "Bring me a bear"], "did you mean 'beer'"),
        (["run", ""], "empty"),
        (["run", "sing a song for me"], "verb"),
        (["parse", "Bring me a beer", "--world", "kejia_hom"], "did you mean 'kejia_home'"),
        (["plan", "--goal", "isNear(robot,jamy)"], "did you mean 'jamie'"),
        (["plan", "--goal", "isHeld(beer1,"], "goal"),
        (
            ["plan", "--goal", "isHeld(o1,jamie)", "--assume", "isPlaced(o1,kitchn_table)"],
            "did you mean 'kitchen_table'",
        ),
        (
            ["plan", "--goal", "isPlaced(o1,oven)", "--assume", "isPlaced(o1,kitchen_table)"],
            "no plan",
        ),
        (["run", "Bring me a beer", "--planner", "nope"], "unknown planner"),
        (["run", "Bring me a beer", "--backend", "nope"], "unknown backend"),
    ],
)
def test_bad_input_one_line(
    capsys: pytest.CaptureFixture[str], argv: list[str], needle: str
) -> None:
    code, err = _err(capsys, argv)
    assert code == 2
    assert needle in err, err
    assert err.startswith("error: ") and err.count("\n") == 1


def test_domain_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.hbd"
    bad.write_text("domain d\ntype a\naction x(A: a)\n  pre foo(A)\nend\n")
    code, err = _err(capsys, ["domain", "compile", str(bad)])
    assert code == 2 and f"{bad}:4:" in err and "unknown predicate 'foo'" in err
    assert main(["domain", "check", str(bad)]) == 1
    assert "unknown predicate" in capsys.readouterr().out
    bad.write_text("domain d\ntype a\naction x(A: a\nend\n")
    code, err = _err(capsys, ["domain", "check", str(bad)])
    assert code == 2 and f"{bad}:4:1: syntax error" in err


def test_domain_compile_prints_asp(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["domain", "compile", "kejia"]) == 0
    text = capsys.readouterr().out
    assert "#program step(t)." in text and "#external query(t)." in text


def test_world_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "w.yaml"
    bad.write_text("name: w\nrooms: [\n")
    code, err = _err(capsys, ["world", "check", str(bad)])
    assert code == 2 and str(bad) in err
    assert main(["world", "check", "kejia_home"]) == 0
    assert main(["world", "show", "kejia_home"]) == 0
    assert "kitchen_table" in capsys.readouterr().out


def test_bench_report_and_pddl(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "bench"
    assert main(["bench", "smoke", "--limit", "3", "--out", str(out)]) == 0
    assert (out / "results.csv").read_text().count("\n") == 4  # header + 3 rows
    assert main(["report", str(out)]) == 0
    assert (out / "report.md").exists()
    assert (
        main(
            [
                "domain",
                "pddl",
                "kejia",
                "--out",
                str(tmp_path / "pddl"),
                "--goal",
                "inRoom(robot,kitchen)",
            ]
        )
        == 0
    )
    assert "(define (problem" in (tmp_path / "pddl" / "problem.pddl").read_text()
    code, err = _err(capsys, ["bench", "smok"])
    assert code == 2 and "smoke" in err
