"""Plug-ins: a third-party package's planner and backend found through entry points,
``package.module:Class`` names, and a domain with a new action run end to end.

The third-party package (``tests/plugin_pkg``) is installed into a fresh
virtual environment that sees this machine's packages (homebot included),
offline: ``pip install --no-index --no-build-isolation --no-deps``.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

from homebot.cli import main

ROOT = Path(__file__).resolve().parents[1]
PLUGIN_PKG = ROOT / "tests" / "plugin_pkg"
CMD = "Bring a beer from the kitchen for me"


@pytest.fixture(scope="module")
def plugin_python(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The python of a venv with the example plug-in installed (entry points and all)."""
    where = tmp_path_factory.mktemp("venv")
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(where)
    py = where / "bin" / "python"
    build = tmp_path_factory.mktemp("build")
    source = build / "pkg"  # built from a copy: the source tree stays clean
    shutil.copytree(PLUGIN_PKG, source, ignore=shutil.ignore_patterns("build", "*.egg-info"))
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-index", "--no-deps",
         "--no-build-isolation", "--target", str(build / "site"), str(source)],
        check=True, capture_output=True, text=True, cwd=build,
    )  # fmt: skip
    site = next((where / "lib").glob("python*/site-packages"))
    for item in (build / "site").iterdir():  # the package and its .dist-info (entry points)
        item.rename(site / item.name)
    return py


def _homebot(py: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ)
    src = str(ROOT / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run(
        [str(py), "-c", "import sys; from homebot.cli import main; sys.exit(main(sys.argv[1:]))",
         *args],
        capture_output=True, text=True, env=env, timeout=600,
    )  # fmt: skip


@pytest.mark.slow  # builds a virtual environment and installs a package into it
def test_third_party_planner_and_backend_via_entry_points(
    plugin_python: Path, tmp_path: Path
) -> None:
    r = _homebot(plugin_python, "run", CMD, "--planner", "tp_asp", "--backend", "tp_symbolic",
                 "--json")  # fmt: skip
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    plans = [e for e in data["events"] if e["kind"] == "plan"]
    assert plans and {e["planner"] for e in plans} == {"tp_asp"}
    assert data["metrics"]["backend"] == "tp_symbolic"
    out = tmp_path / "bench"
    r = _homebot(plugin_python, "bench", "smoke", "--planner", "tp_asp", "--limit", "2",
                 "--out", str(out))  # fmt: skip
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert [row["planner"] for row in rows] == ["tp_asp", "tp_asp"]
    assert all(row["status"] == "success" for row in rows)
    r = _homebot(plugin_python, "run", CMD, "--planner", "tp_aps")  # refused before parsing
    assert r.returncode == 2 and "did you mean 'tp_asp'" in r.stderr, r.stderr


def test_import_path_planner_without_installing(capsys: pytest.CaptureFixture[str]) -> None:
    sys.path.insert(0, str(PLUGIN_PKG))
    try:
        code = main(["run", CMD, "--planner", "homebot_plugin_example:CountingPlanner", "--json"])
    finally:
        sys.path.remove(str(PLUGIN_PKG))
    assert code == 0
    events = json.loads(capsys.readouterr().out)["events"]
    assert {e["planner"] for e in events if e["kind"] == "plan"} == {"tp_asp"}


WIPE = """
fluent clean(location)

action wipe(T: location)
    pre isNear(robot, T), isPlacement(T, true)
    add clean(T)
end
"""


@pytest.fixture
def wipe_domain(tmp_path: Path) -> Path:
    base = (ROOT / "src" / "homebot" / "data" / "domains" / "kejia.hbd").read_text()
    path = tmp_path / "wipe.hbd"
    path.write_text(base.replace("domain kejia", "domain kejia_wipe", 1) + WIPE)
    return path


def test_new_action_runs_end_to_end_on_symbolic(
    wipe_domain: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["run", "--goal", "clean(kitchen_table)", "--domain", str(wipe_domain), "--json"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    ends = [e for e in data["events"] if e["kind"] == "action_end"]
    assert ends[-1]["action"] == "wipe(kitchen_table)" and ends[-1]["status"] == "success"
    assert data["outcome"]["status"] == "success"
    # the commands keep working with the extended domain
    assert main(["run", CMD, "--domain", str(wipe_domain)]) == 0
    capsys.readouterr()
    # the kinematic body has no wiping skill: refused before anything runs
    code = main(argv + ["--backend", "kinematic"])
    err = capsys.readouterr().err
    assert code == 2 and "wipe (it has no skill for it)" in err and err.count("\n") == 1


def test_symbolic_backend_checks_a_new_actions_preconditions(wipe_domain: Path) -> None:
    from homebot.api import load_domain, load_world
    from homebot.planning.plan import GroundAction
    from homebot.sim.backend import ActionContext
    from homebot.sim.symbolic import SymbolicBackend

    be = SymbolicBackend(load_world("kejia_home"))
    assert be.bind_domain(load_domain(str(wipe_domain))) == []
    out = be.execute(GroundAction("wipe", ("kitchen_table",)), ActionContext())
    assert out.status == "precondition_failed" and "isNear(robot,kitchen_table)" in out.reason


def test_domain_in_scenario_file_and_bench(
    wipe_domain: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from homebot.eval.scenario import load_scenario

    sc = tmp_path / "s.yaml"
    sc.write_text(
        f"name: s\nworld: kejia_home\ncommand: {CMD}\ndomain: {wipe_domain}\n"
        "expect: ['held(beer, jamie)']\n"
    )
    assert load_scenario(sc).domain == str(wipe_domain)
    sc.write_text(f"name: s\nworld: kejia_home\ncommand: {CMD}\ndomain: kejja\n")
    with pytest.raises(Exception, match="did you mean 'kejia'"):
        load_scenario(sc)
    out = tmp_path / "b"
    assert (
        main(["bench", "smoke", "--domain", str(wipe_domain), "--limit", "2", "--out", str(out)])
        == 0
    )  # noqa: E501
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert [r["status"] for r in rows] == ["success", "success"]
    assert main(["bench", "smoke", "--domain", str(wipe_domain), "--backend", "kinematic",
                 "--limit", "1", "--out", str(tmp_path / "k")]) == 0  # fmt: skip
    rows = list(csv.DictReader((tmp_path / "k" / "results.csv").open()))
    assert rows[0]["status"] == "rejected" and "no skill" in rows[0]["reason"]
