"""The ``homebot`` command: a thin typer shell over the library.

Each subcommand parses options, calls one library function and prints.
Errors the user can fix (:class:`~homebot.errors.HomebotError`) and every
usage error print one line and exit 2 (:mod:`homebot.cli_checks`); an
outcome other than success exits 1. Start-up stays cheap: rich, the
language model and the backends are imported only by the commands that use
them, and help is plain click text.
"""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path
from typing import Annotated, Any

import typer

from homebot.cli_checks import (
    ANIMATION_SUFFIXES,
    PICTURE_SUFFIXES,
    click_exception_types,
    input_path,
    output_dir,
    output_file,
    usage_error_line,
)
from homebot.errors import HomebotError, InputError

__all__ = ["app", "main", "entry"]

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    help="homebot: a fast simulator of a domestic service robot for task planning.",
)
world_app = typer.Typer(no_args_is_help=True, rich_markup_mode=None, help="Check and show worlds.")
domain_app = typer.Typer(
    no_args_is_help=True, rich_markup_mode=None, help="Compile and check action domains."
)
map_app = typer.Typer(no_args_is_help=True, rich_markup_mode=None, help="2D and topological maps.")
app.add_typer(world_app, name="world")
app.add_typer(domain_app, name="domain")
app.add_typer(map_app, name="map")


class _Console:
    """rich's console, made on first use (importing rich costs start-up time)."""

    def __init__(self) -> None:
        self._c: Any = None

    def print(self, *objects: Any) -> None:
        if all(isinstance(o, str) and "[" not in o for o in objects):
            sys.stdout.write(" ".join(objects) + "\n")  # plain text needs no rich
            return
        if self._c is None:
            from rich.console import Console

            self._c = Console(highlight=False)
        self._c.print(*objects)


out = _Console()


def _table(title: str) -> Any:
    from rich.table import Table

    return Table(title=title)


# Allowed values, listed in --help (a test keeps them equal to the registries).
BACKENDS_HELP = "symbolic | mujoco | kinematic"
PLANNERS_HELP = "asp | fd | up"
BELIEFS_HELP = "map_and_people | map_only | omniscient"
SUITES_HELP = "smoke | standard"
AGENTS_HELP = "asp_replan | random"

WorldOpt = Annotated[str, typer.Option("--world", "-w", help="bundled world name or YAML path")]
JsonOpt = Annotated[bool, typer.Option("--json", help="print JSON")]


class _Exit(Exception):
    def __init__(self, code: int) -> None:
        self.code = code


def _world(name: str) -> Any:
    from homebot.api import load_world
    from homebot.world.bundled import UnknownWorldError

    try:
        return load_world(name)
    except UnknownWorldError:
        from homebot.eval.scenario import home_by_name

        home = home_by_name(name)  # a generated home's name: home_6r_12o_s42
        if home is None:
            raise
        return home


# ---- run / demo -------------------------------------------------------------------
def _run(
    command: str | None,
    world: str,
    backend: str,
    planner: str,
    beliefs: str,
    seed: int,
    as_json: bool,
    timeline: Path | None,
    render: Path | None,
    animate: Path | None,
    domain: str = "kejia",
    goal: str | None = None,
    *,
    view: bool = False,
    pace: float | None = None,
    record: Path | None = None,
    port: int = 8010,
    video: Path | None = None,
) -> None:
    from homebot.api import run as api_run

    # every output is checked before the run starts (a typo costs nothing)
    output_file("--timeline", timeline, PICTURE_SUFFIXES)
    output_file("--render", render, (".png",))
    output_file("--animate", animate, ANIMATION_SUFFIXES)
    output_file("--video", video, (".mp4",))
    if video is not None and backend != "mujoco":
        raise InputError("--video", f"videos are rendered by the mujoco backend, not {backend}")
    output_file("--record", record, (".mcap",))
    w = _world(world)
    server = live = None
    if view:
        from homebot.viz.viewer.live import open_live

        pace = pace or 10.0
        live, server = open_live(w, pace=pace, port=port)
    try:
        r = api_run(
            command,
            world=w,
            goal=goal,
            backend=backend,
            planner=planner,
            domain=domain,
            beliefs=beliefs,
            seed=seed,
            pace=pace,
            follow=live.attach if live is not None else None,
        )
    finally:
        if live is not None:
            live.finish()
    data = r.to_json()
    if record is not None:
        from homebot.viz.mcap_record import write_mcap

        write_mcap(data, r.episode.world, record)
    if timeline is not None:
        from homebot.viz.timeline import save_timeline

        save_timeline(data, timeline)
    if render is not None or animate is not None:
        _pictures(r.episode.world, r.backend, data, render, animate)
    if video is not None:
        r.backend.render_video(video)  # type: ignore[attr-defined]
    if as_json:
        sys.stdout.write(json.dumps(data, indent=2) + "\n")
    else:
        _print_run(data)
    if server is not None:
        _serve_until_interrupted(server)
    if not r.ok:
        raise _Exit(1)


def _serve_until_interrupted(server: Any) -> None:
    import time

    sys.stderr.write("the run has ended; the viewer stays open until Ctrl-C\n")
    try:
        while not server.should_exit:
            time.sleep(0.2)
    except KeyboardInterrupt:
        server.should_exit = True


def _pictures(
    world: Any, backend: Any, data: dict[str, Any], render: Path | None, animate: Path | None
) -> None:
    try:
        viz_render = importlib.import_module("homebot.viz.render")
    except ImportError as exc:  # pragma: no cover - the kinematic part ships the renderer
        raise InputError("--render", f"pictures are not available: {exc}") from None
    fn = getattr(viz_render, "render_trace", None)
    if fn is None:
        raise InputError("--render", "this build cannot draw runs yet")
    if render is not None and hasattr(backend, "render_views"):
        backend.render_views(render)  # a 3D backend draws the scene itself
    elif render is not None:
        fn(world, data, render)
    if animate is not None:
        viz_animate = importlib.import_module("homebot.viz.animate")
        viz_animate.animate_trace(world, data, animate)


def _print_run(data: dict[str, Any]) -> None:
    out.print(f"[bold]command[/bold]  {data['command']}")
    for f in data["frames"]:
        out.print(f"[bold]frame[/bold]    {f}")
    for g in data["goals"]:
        out.print(f"[bold]goal[/bold]     {g}")
    plan_i = 0
    for e in data["events"]:
        k = e["kind"]
        if k == "plan":
            t = _table(
                f"plan {plan_i} at t={e['t']:.1f} s "
                f"({e['planning_time'] * 1000:.0f} ms, {e['planner']})"
            )
            t.add_column("#", justify="right")
            t.add_column("action")
            for i, a in enumerate(e["actions"], 1):
                t.add_row(str(i), a)
            out.print(t)
            plan_i += 1
        elif k == "action_end":
            mark = "[green]ok[/green]" if e["status"] == "success" else f"[red]{e['status']}[/red]"
            why = f"  {e['reason']}" if e["reason"] else ""
            out.print(f"  t={e['t']:7.1f}  {e['action']:<52} {mark}{why}")
        elif k == "assumption":
            out.print(f"  t={e['t']:7.1f}  [magenta]assumption {e['change']}[/magenta] {e['atom']}")
        elif k == "replan":
            out.print(f"  t={e['t']:7.1f}  [yellow]replan[/yellow]: {e['cause']}")
        elif k == "conflict":
            out.print(f"  t={e['t']:7.1f}  [yellow]conflict[/yellow]: {e['reason']}")
    o = data["outcome"]
    m = data["metrics"]
    style = "green" if o["status"] == "success" else "red"
    out.print(f"[bold {style}]outcome {o['status']}[/bold {style}] {o['reason']}")
    out.print(
        f"sim time {m['sim_time']:.1f} s, wall {m['wall_time'] * 1000:.0f} ms, "
        f"planning {m['planning_time'] * 1000:.0f} ms, replans {m['replans']}, "
        f"distance {m['distance']:.1f} m"
    )


_PLUGIN = ", an installed plug-in or package.module:Class"
BackendOpt = Annotated[str, typer.Option("--backend", help=f"{BACKENDS_HELP}{_PLUGIN}")]
PlannerOpt = Annotated[str, typer.Option("--planner", help=f"{PLANNERS_HELP}{_PLUGIN}")]
BeliefOpt = Annotated[str, typer.Option("--beliefs", help=f"belief policy: {BELIEFS_HELP}")]
DomainOpt = Annotated[
    str, typer.Option("--domain", help="bundled domain (kejia) or a .hbd file of your own")
]
SeedOpt = Annotated[int, typer.Option("--seed", min=0, help="random seed (0 or more)")]
TimelineOpt = Annotated[
    Path | None, typer.Option("--timeline", help="save the timeline figure (.png, .svg or .pdf)")
]
RenderOpt = Annotated[Path | None, typer.Option("--render", help="draw the run's map (.png)")]
AnimateOpt = Annotated[Path | None, typer.Option("--animate", help="animate the run (.gif)")]
VideoOpt = Annotated[
    Path | None, typer.Option("--video", help="a video of the run (.mp4; --backend mujoco)")
]
ViewOpt = Annotated[bool, typer.Option("--view", help="watch the run live in the browser viewer")]
PaceOpt = Annotated[
    float | None,
    typer.Option("--pace", min=0.001, help="run at most this many times real time (--view: 10)"),
]
RecordOpt = Annotated[
    Path | None, typer.Option("--record", help="write the run as a ROS 2 recording (.mcap)")
]
ViewPortOpt = Annotated[
    int, typer.Option("--view-port", min=1, max=65535, help="port of the live viewer")
]


@app.command()
def demo(
    backend: BackendOpt = "symbolic",
    as_json: JsonOpt = False,
    timeline: TimelineOpt = None,
    render: RenderOpt = None,
    animate: AnimateOpt = None,
    seed: SeedOpt = 0,
    domain: DomainOpt = "kejia",
    planner: PlannerOpt = "asp",
    view: ViewOpt = False,
    pace: PaceOpt = None,
    record: RecordOpt = None,
    view_port: ViewPortOpt = 8010,
    video: VideoOpt = None,
) -> None:
    """The paper's serving-drink task: "Bring a beer from the kitchen for me"."""
    from homebot.session import DEMO_COMMAND

    _run(
        DEMO_COMMAND,
        "kejia_home",
        backend,
        planner,
        "map_and_people",
        seed,
        as_json,
        timeline,
        render,
        animate,
        domain,
        view=view,
        pace=pace,
        record=record,
        port=view_port,
        video=video,
    )


@app.command()
def run(
    command: Annotated[
        str | None, typer.Argument(help="the command in English (or give --goal)")
    ] = None,
    world: Annotated[
        str | None, typer.Option("--world", "-w", help="bundled world name or YAML path")
    ] = None,
    backend: Annotated[
        str | None, typer.Option("--backend", help=f"{BACKENDS_HELP}{_PLUGIN}")
    ] = None,
    planner: PlannerOpt = "asp",
    beliefs: Annotated[
        str | None, typer.Option("--beliefs", help=f"belief policy: {BELIEFS_HELP}")
    ] = None,
    seed: Annotated[
        int, typer.Option("--seed", min=0, help="random seed (with --scenario: the run seed)")
    ] = 0,
    scenario: Annotated[
        Path | None, typer.Option(help="run a scenario file as a bench row (no COMMAND)")
    ] = None,
    as_json: JsonOpt = False,
    timeline: TimelineOpt = None,
    render: RenderOpt = None,
    animate: AnimateOpt = None,
    domain: DomainOpt = "kejia",
    view: ViewOpt = False,
    pace: PaceOpt = None,
    record: RecordOpt = None,
    view_port: ViewPortOpt = 8010,
    goal: Annotated[
        str | None,
        typer.Option("--goal", help="goal atoms instead of a command, e.g. 'clean(kitchen_table)'"),
    ] = None,
    video: VideoOpt = None,
) -> None:
    """Run one command in a world: parse, plan, execute, monitor, replan.

    With --scenario FILE the scenario's world, command, uncertainty and budgets
    are run with --planner and --seed exactly as a bench row.
    """
    if scenario is not None:
        given: dict[str, object] = {"COMMAND": command, "--world": world, "--backend": backend}
        given.update({"--beliefs": beliefs, "--goal": goal})
        given.update({"--render": render, "--animate": animate})
        for opt, value in given.items():
            if value is not None:
                raise InputError(opt, "the scenario file gives this", f"leave {opt} out")
        if domain != "kejia":
            raise InputError("--domain", "the scenario file gives this", "leave --domain out")
        _run_scenario(scenario, planner, seed, as_json, timeline)
        return
    if (command is None) == (goal is None):
        raise InputError("run", "give a command or --goal (exactly one), or --scenario FILE")
    _run(
        command,
        world or "kejia_home",
        backend or "symbolic",
        planner,
        beliefs or "map_and_people",
        seed,
        as_json,
        timeline,
        render,
        animate,
        domain,
        goal,
        view=view,
        pace=pace,
        record=record,
        port=view_port,
        video=video,
    )


def _run_scenario(
    path: Path, planner: str, seed: int, as_json: bool, timeline: Path | None
) -> None:
    from homebot.eval.episode import EpisodeSpec, run_scenario, trace_json
    from homebot.eval.scenario import load_scenario
    from homebot.planning.planner import planner_names

    if planner not in planner_names():
        from homebot.errors import UnknownNameError

        raise UnknownNameError("--planner", "planner", planner, planner_names())
    row, trace = run_scenario(EpisodeSpec(load_scenario(path), planner, seed))
    data = trace_json(row, trace)
    if timeline is not None:
        from homebot.viz.timeline import save_timeline

        save_timeline(data, timeline)
    if as_json:
        sys.stdout.write(json.dumps(data, indent=2) + "\n")
    else:
        _print_run(data)
        _print_row(row)
    if not row.success:
        raise _Exit(1)


def _print_row(row: Any) -> None:
    out.print(
        f"[bold]row[/bold] {row.scenario}/{row.planner}/{row.seed}: {row.status}"
        + (f" ({row.reason})" if row.reason else "")
        + f", {row.plans} plans, {row.actions} actions, sim {row.sim_time:g} s"
    )


@app.command()
def view(
    path: Annotated[Path, typer.Argument(help="a trace JSON (run --json) or a bench --out folder")],
    world: Annotated[
        str | None, typer.Option("--world", "-w", help="the world, when the trace's is not found")
    ] = None,
    host: Annotated[str, typer.Option(help="address to listen on")] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="port")] = 8010,
) -> None:
    """Replay a run, or browse a bench, in the browser (read-only)."""
    from homebot.viz.viewer.app import serve_viewer
    from homebot.viz.viewer.sources import BenchSource, open_source

    source = open_source(path, _world(world) if world else None)
    if isinstance(source, BenchSource):
        source.rows()  # a bad folder is a one-line error here, not a 404 later
    else:
        source.document()
    sys.stderr.write(f"viewer at http://{host}:{port}/ (Ctrl-C to stop)\n")
    serve_viewer(source, host, port).run()


@app.command()
def record(
    trace: Annotated[Path, typer.Argument(help="a trace JSON (run --json)")],
    out_path: Annotated[Path, typer.Option("--out", help="the .mcap file to write")],
    world: Annotated[
        str | None, typer.Option("--world", "-w", help="the world, when the trace's is not found")
    ] = None,
) -> None:
    """Turn a saved trace into a ROS 2 recording (MCAP)."""
    from homebot.viz.mcap_record import write_mcap
    from homebot.viz.viewer.sources import TraceSource, resolve_world

    data = TraceSource(trace).trace_data()
    w = _world(world) if world else resolve_world(str(data.get("world", "")), (trace.parent,))
    write_mcap(data, w, out_path)
    out.print(f"wrote {out_path}")


@app.command()
def parse(
    command: Annotated[str, typer.Argument(help="the command in English")],
    world: WorldOpt = "kejia_home",
    as_json: JsonOpt = False,
) -> None:
    """Parse a command into the paper's action frames."""
    from homebot.language import frames_to_json, parse_command

    frames = parse_command(command, _world(world))
    if as_json:
        sys.stdout.write(json.dumps(frames_to_json(frames), indent=2) + "\n")
    else:
        for f in frames:
            out.print(str(f))


@app.command()
def plan(
    goal: Annotated[str, typer.Option(help="goal atoms, e.g. 'isHeld(beer1,jamie)'")],
    world: WorldOpt = "kejia_home",
    assume: Annotated[list[str] | None, typer.Option(help="an assumption isPlaced(O,L)")] = None,
    kind: Annotated[
        list[str] | None, typer.Option(help="category of an assumed object: O=beer")
    ] = None,
    beliefs: BeliefOpt = "map_and_people",
    planner: PlannerOpt = "asp",
    domain: DomainOpt = "kejia",
    as_json: JsonOpt = False,
) -> None:
    """Plan once from the beliefs a policy gives, and print the plan."""
    from homebot.knowledge.policies import make_beliefs
    from homebot.planning.atoms import parse_atom
    from homebot.planning.domain import load_domain
    from homebot.planning.plan import NoPlan
    from homebot.planning.planner import get_planner
    from homebot.planning.problem import goal_from_text

    w = _world(world)
    b = make_beliefs(w, beliefs)
    kinds = dict(_pair(k) for k in (kind or []))
    for text in assume or []:
        try:
            a = parse_atom(text)
        except ValueError as exc:
            raise InputError("--assume", str(exc), "write isPlaced(o1,kitchen_table)") from None
        if a.pred != "isPlaced" or len(a.args) != 2 or not all(isinstance(x, str) for x in a.args):
            raise InputError(
                "--assume",
                f"cannot assume {text!r}",
                "only isPlaced(OBJECT,LOCATION) can be assumed",
            )
        obj, loc = str(a.args[0]), str(a.args[1])
        if loc not in b.static.locations:
            from homebot.errors import UnknownNameError

            raise UnknownNameError("--assume", "location", loc, b.static.locations)
        b = b.assume(obj, kinds.get(obj, "object"), loc)
    result = get_planner(planner).plan(load_domain(domain), b.problem(goal_from_text(goal)))
    if isinstance(result, NoPlan):
        if as_json:
            sys.stdout.write(
                json.dumps({"plan": None, "reason": str(result.reason), "message": result.message})
                + "\n"
            )
        raise InputError("plan", f"no plan ({result.reason}): {result.message}")
    if as_json:
        sys.stdout.write(
            json.dumps(
                {
                    "plan": result.actions,
                    "planner": result.planner,
                    "planning_time": result.planning_time,
                },
                indent=2,
            )
            + "\n"
        )
        return
    t = _table(f"plan ({len(result)} actions, {result.planning_time * 1000:.1f} ms)")
    t.add_column("#", justify="right")
    t.add_column("action")
    for i, action in enumerate(result.actions, 1):
        t.add_row(str(i), action)
    out.print(t)


def _pair(text: str) -> tuple[str, str]:
    if "=" not in text:
        raise InputError("--kind", f"expected OBJECT=CATEGORY, got {text!r}")
    a, b = text.split("=", 1)
    return a.strip(), b.strip()


# ---- world / domain ----------------------------------------------------------------
@world_app.command("check")
def world_check(
    path: Annotated[str, typer.Argument(help="world YAML or bundled name")],
    strict: Annotated[bool, typer.Option("--strict", help="treat warnings as errors")] = False,
) -> None:
    """Load a world and check it: plausibility, then physical feasibility for the robot.

    Errors exit 1; warnings (a task needing that thing cannot succeed) are printed
    and exit 0, or 1 with --strict.
    """
    from homebot.sim.feasible import check_all

    problems = check_all(_world(path))
    for p in problems:
        tag = "" if p.severity == "error" else f"{p.severity}: "
        sys.stdout.write(f"{path}: {tag}{p.where}: {p.message}\n")
    if any(p.severity == "error" or strict for p in problems):
        raise _Exit(1)
    out.print(f"{path}: ok" + (f" ({len(problems)} warning(s))" if problems else ""))


@world_app.command("show")
def world_show(
    name: Annotated[str, typer.Argument(help="world YAML or bundled name")],
    out_path: Annotated[Path | None, typer.Option("--out", help="draw the map to a PNG")] = None,
) -> None:
    """Describe a world (and draw it with --out)."""
    from homebot.world.io import describe_world

    output_file("--out", out_path, (".png",))
    w = _world(name)
    out.print(describe_world(w))
    if out_path is not None:
        viz_render = importlib.import_module("homebot.viz.render")
        viz_render.render_world(w, out=out_path)
        out.print(f"wrote {out_path}")


@domain_app.command("compile")
def domain_compile(
    path: Annotated[str, typer.Argument(help=".hbd file or bundled domain name")],
    routes: Annotated[bool, typer.Option(help="compress @route actions")] = False,
) -> None:
    """Print the ASP program a domain translates to."""
    from homebot.planning.asp import translate_domain
    from homebot.planning.domain import load_domain

    sys.stdout.write(translate_domain(load_domain(path), compress_routes=routes).text())


@domain_app.command("check")
def domain_check(path: Annotated[str, typer.Argument(help=".hbd file or bundled name")]) -> None:
    """Report every problem of a domain file."""
    from homebot.planning.domain import domain_source
    from homebot.planning.lang.check import check_domain
    from homebot.planning.lang.parser import parse_domain

    text, label = domain_source(path)
    problems = check_domain(parse_domain(text, label))
    for p in problems:
        sys.stdout.write(f"{p}\n")  # one problem a line, never wrapped
    if problems:
        raise _Exit(1)
    out.print(f"{label}: ok")


@domain_app.command("pddl")
def domain_pddl(
    path: Annotated[str, typer.Argument(help=".hbd file or bundled domain name")] = "kejia",
    out_dir: Annotated[
        Path | None, typer.Option("--out", help="folder for the .pddl files")
    ] = None,
    goal: Annotated[str | None, typer.Option(help="also write a problem for this goal")] = None,
    world: WorldOpt = "kejia_home",
    beliefs: BeliefOpt = "map_and_people",
) -> None:
    """Export a domain (and, with --goal, the current problem) as PDDL."""
    from homebot.knowledge.policies import make_beliefs
    from homebot.planning.domain import load_domain
    from homebot.planning.pddl import domain_to_pddl, problem_to_pddl, write_pddl
    from homebot.planning.problem import goal_from_text

    d = load_domain(path)
    output_dir("--out", out_dir)
    problem = None
    if goal is not None:
        problem = make_beliefs(_world(world), beliefs).problem(goal_from_text(goal))
    if out_dir is None:
        sys.stdout.write(domain_to_pddl(d))
        if problem is not None:
            sys.stdout.write("\n" + problem_to_pddl(d, problem))
        return
    dom, prob = write_pddl(d, problem, out_dir)
    out.print(f"wrote {dom}" + (f" and {prob}" if prob else ""))


# ---- evaluation ---------------------------------------------------------------------
@app.command()
def bench(
    suite: Annotated[str, typer.Argument(help=f"bundled suite ({SUITES_HELP}) or a suite file")],
    planner: Annotated[
        list[str] | None,
        typer.Option(help=f"planner(s) to compare: {PLANNERS_HELP}{_PLUGIN}"),
    ] = None,
    agent: Annotated[
        list[str] | None,
        typer.Option(help=f"closed-loop agent(s), scored like planners: {AGENTS_HELP}{_PLUGIN}"),
    ] = None,
    workers: Annotated[int, typer.Option(min=1, help="local worker processes (1 or more)")] = 1,
    ray: Annotated[str | None, typer.Option(help="address of a Ray cluster")] = None,
    out_dir: Annotated[
        Path | None, typer.Option("--out", help="folder for results (made if missing)")
    ] = None,
    seeds: Annotated[
        int | None, typer.Option(min=1, help="number of seeds per scenario (1 or more)")
    ] = None,
    level: Annotated[str | None, typer.Option(help="run every scenario at this level")] = None,
    backend: Annotated[
        str | None, typer.Option(help=f"run every scenario on this backend: {BACKENDS_HELP}")
    ] = None,
    domain: Annotated[
        str | None, typer.Option(help="run every scenario with this domain (name or .hbd)")
    ] = None,
    limit: Annotated[
        int | None, typer.Option(min=1, help="only the first N episodes (1 or more)")
    ] = None,
    traces: Annotated[
        str, typer.Option(help="with --out, keep the traces of: failed, all or none episodes")
    ] = "failed",
    record: Annotated[
        bool, typer.Option("--record", help="with --out, also write kept traces as .mcap")
    ] = False,
    resume: Annotated[
        bool,
        typer.Option(
            help="finish the interrupted run in --out (its rows are kept; stalled ones rerun)"
        ),
    ] = False,
) -> None:
    """Run every scenario × planner × seed of a suite and summarise.

    With --out DIR the folder gets results.csv, summary.json, run.json, the
    traces of failed episodes (traces/) and every generated home (worlds/);
    'homebot replay DIR ROW' runs any row again. An episode's guard (budget
    cpu_time) counts CPU time, so load decides no row: past it the row is
    'hang'; a worker stuck without using CPU for 10x as long in wall time is
    'stalled' (an infrastructure failure: --resume and replay run it again).
    """
    from homebot.api import bench as run_bench

    output_dir("--out", out_dir)
    res = run_bench(
        suite,
        planner or (),
        agents=agent or (),
        workers=workers,
        ray_address=ray,
        out=out_dir,
        seeds=seeds,
        level=level,
        backend=backend,
        domain=domain,
        limit=limit,
        progress=True,
        traces=traces,
        record=record,
        resume=resume,
    )
    s = res.summary
    t = _table(
        f"{s['suite']}: {s['episodes']} episodes, {s['wall_time']:.1f} s, "
        f"{s['episodes_per_hour']:.0f} episodes/h"
    )
    for col in (
        "planner",
        "episodes",
        "success rate",
        "crashed",
        "hangs",
        "median planning ms",
        "median plan length",
        "mean replans",
    ):
        t.add_column(col)
    for name, v in s["by_planner"].items():
        t.add_row(
            name,
            str(v["episodes"]),
            f"{v['success_rate']:.2f}",
            str(v["crashed"]),
            str(v["hangs"]),
            f"{1000 * v['median_planning_time']:.1f}",
            f"{v['median_plan_length']:.0f}",
            f"{v['mean_replans']:.2f}",
        )
    out.print(t)
    if res.out is not None:
        out.print(f"results in {res.out}")


@app.command()
def replay(
    directory: Annotated[Path, typer.Argument(help="a folder written by homebot bench --out")],
    row: Annotated[
        str | None, typer.Argument(help="scenario/planner/seed, or the row's number")
    ] = None,
    all_failed: Annotated[
        bool, typer.Option("--all", help="replay every failed row instead of one ROW")
    ] = False,
    as_json: JsonOpt = False,
    trace_out: Annotated[Path | None, typer.Option("--out", help="write the new trace")] = None,
    workers: Annotated[
        int, typer.Option("--workers", "-w", help="with --all: worker processes", min=1)
    ] = 1,
) -> None:
    """Run one row of a bench folder again; exit 0 when row and trace are reproduced.

    With --all, every failed row: exit 0 when each one has its kept trace and
    both row and trace come out identical; the count is printed.
    """
    from homebot.eval.replay import replay as run_replay
    from homebot.fileio import atomic_write_text

    if all_failed:
        if row is not None or trace_out is not None:
            raise InputError("--all", "replays every failed row: give no ROW and no --out")
        _replay_all(directory, as_json, workers)
        return
    if workers != 1:
        raise InputError("--workers", "only with --all (one ROW runs in this process)")
    if row is None:
        raise InputError("ROW", "give one ROW or --all", "homebot replay DIR ROW, or DIR --all")
    r = run_replay(directory, row)
    if trace_out is not None:
        atomic_write_text(trace_out, json.dumps(r.trace, indent=1) + "\n")
    if as_json:
        doc = {
            "id": r.id,
            "row": r.row.as_dict(),
            "same_row": r.same_row,
            "same_trace": r.same_trace,
            "identical": r.identical,
            "differences": r.differences(),
            "trace": r.trace,
        }
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
    else:
        _print_row(r.row)
        said = {True: "identical", False: "DIFFERENT", None: "not recorded"}
        out.print(f"recorded row: {said[r.same_row]}; kept trace: {said[r.same_trace]}")
        for line in r.differences():
            out.print(f"  {line}")
    if not r.identical:
        raise _Exit(1)


def _replay_all(directory: Path, as_json: bool, workers: int = 1) -> None:
    """``homebot replay DIR --all``: every failed row again, one line per row that differs."""
    from homebot.eval.replay import replay_failed

    total = same = missing = 0
    differ: list[dict[str, Any]] = []
    rerun: list[dict[str, Any]] = []  # infrastructure failures: run again, not compared
    for r in replay_failed(directory, workers=workers):
        if r.rerun:
            rerun.append({"id": r.id, "status": r.row.status, "reason": r.row.reason})
            if not as_json:
                out.print(f"{r.id}: recorded stalled (infrastructure), run again: {r.row.status}")
            continue
        total += 1
        if r.same_trace is None:
            missing += 1
        if r.identical and r.same_trace is not None:
            same += 1
            continue
        why = r.differences() or ["no kept trace"]
        differ.append({"id": r.id, "differences": why})
        if not as_json:
            out.print(f"{r.id}: " + "; ".join(why))
    if as_json:
        doc = {
            "failed_rows": total,
            "identical": same,
            "no_trace": missing,
            "differ": differ,
            "rerun": rerun,
        }
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
    else:
        out.print(
            f"{same} of {total} failed rows replayed identically (row and kept trace); "
            f"{missing} without a kept trace"
            + (f"; {len(rerun)} infrastructure failures run again" if rerun else "")
        )
    if same != total:
        raise _Exit(1)


@app.command()
def report(
    directory: Annotated[Path, typer.Argument(help="a folder written by homebot bench --out")],
) -> None:
    """Write a Markdown report with plots from a bench folder."""
    from homebot.eval.report import report as make_report

    input_path("DIRECTORY", directory, folder=True)
    out.print(f"wrote {make_report(directory)}")


@app.command()
def schema(
    name: Annotated[str, typer.Argument(help="world | scenario | suite | trace")],
) -> None:
    """Print the JSON Schema of a file kind (shipped in homebot/data/schemas/)."""
    from homebot.schemas import schema_text

    sys.stdout.write(schema_text(name))


# ---- maps / editor --------------------------------------------------------------------
@map_app.command("export")
def map_export(
    world: Annotated[str, typer.Argument(help="world YAML or bundled name")],
    out_yaml: Annotated[Path, typer.Argument(help="map_server YAML to write (PGM beside it)")],
    resolution: Annotated[
        float, typer.Option(min=0.005, max=1.0, help="metres per cell (0.005 to 1)")
    ] = 0.05,
) -> None:
    """Rasterise a world into a ROS map_server map (PGM + YAML)."""
    from homebot.maps.grid import rasterise, save_map

    output_file("OUT_YAML", out_yaml, (".yaml", ".yml"))

    save_map(rasterise(_world(world), resolution), out_yaml)
    out.print(f"wrote {out_yaml}")


@map_app.command("segment")
def map_segment(
    map_yaml: Annotated[Path, typer.Argument(help="map_server YAML of the 2D map")],
    out_txt: Annotated[Path, typer.Option("--out", help="map-editor text file to write")],
    png: Annotated[Path | None, typer.Option("--png", help="picture of the rooms to write")] = None,
) -> None:
    """Propose rooms and doors from a 2D map (the editor's text format, polygons where needed)."""
    from homebot.maps.segment_map import segment_map_file

    seg = segment_map_file(map_yaml, out_txt, png)
    out.print(f"wrote {out_txt}: {len(seg.rooms)} rooms, {len(seg.doors)} doors")
    for line in seg.decisions:
        out.print(f"decide: {line}")
    if png is not None:
        out.print(f"wrote {png}")


@map_app.command("topo")
def map_topo(
    world: Annotated[str, typer.Argument(help="world YAML or bundled name")],
    out_path: Annotated[Path, typer.Option("--out", help="PNG or SVG to write")],
    grid: Annotated[bool, typer.Option(help="draw the occupancy grid underneath")] = True,
) -> None:
    """Draw the topological graph (rooms as nodes, doors as edges), like figure 4."""
    from homebot.viz.topo_draw import draw_world_topology

    output_file("--out", out_path, PICTURE_SUFFIXES)
    draw_world_topology(_world(world), out_path, with_grid=grid)
    out.print(f"wrote {out_path}")


@world_app.command("import-map")
def world_import_map(
    map_txt: Annotated[Path, typer.Argument(help="map-editor text file")],
    out_path: Annotated[Path, typer.Option("--out", help="world YAML to write")],
    grid: Annotated[Path | None, typer.Option(help="map_server YAML of the 2D map")] = None,
    facts: Annotated[Path | None, typer.Option(help="facts YAML: objects, people")] = None,
) -> None:
    """Build a homebot world from the map editor's text format (+ grid + facts)."""
    from homebot.maps.import_world import import_map_to_file

    input_path("MAP_TXT", map_txt)
    input_path("--grid", grid)
    input_path("--facts", facts)
    output_file("--out", out_path, (".yaml", ".yml"))
    import_map_to_file(map_txt, out_path, grid_yaml=grid, facts_yaml=facts)
    out.print(f"wrote {out_path}")


@world_app.command("export-map")
def world_export_map(
    world: Annotated[str, typer.Argument(help="world YAML or bundled name")],
    map_txt: Annotated[Path, typer.Option("--map", help="map-editor text file to write")],
    facts: Annotated[Path, typer.Option("--facts", help="facts YAML to write")],
) -> None:
    """Write a world as the map editor's text format plus a facts file."""
    from homebot.maps.import_world import export_map

    output_file("--map", map_txt, (".txt",))
    output_file("--facts", facts, (".yaml", ".yml"))
    export_map(_world(world), map_txt, facts)
    out.print(f"wrote {map_txt} and {facts}")


@app.command()
def edit(
    grid: Annotated[Path | None, typer.Argument(help="map_server YAML of the 2D map")] = None,
    semantic: Annotated[Path, typer.Option(help="map-editor text file to edit")] = Path(
        "semantic.txt"
    ),
    facts: Annotated[Path | None, typer.Option(help="facts YAML for saving a world")] = None,
    world_out: Annotated[Path | None, typer.Option(help="where 'save world' writes")] = None,
    host: Annotated[str, typer.Option(help="address to listen on")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=1, max=65535, help="port (1 to 65535)")] = 8000,
) -> None:
    """Serve the map editor in the browser (rooms, furniture, ways, doors)."""
    from homebot.viz.editor.app import serve_editor

    input_path("GRID", grid)
    input_path("--facts", facts)
    output_file("--semantic", semantic, (".txt",))
    output_file("--world-out", world_out, (".yaml", ".yml"))

    out.print(f"map editor on http://{host}:{port}/  (Ctrl-C to stop)")
    serve_editor(grid, semantic, host, port, world_path=world_out, facts_path=facts)


def _fail(line: str) -> int:
    sys.stderr.write("error: " + " ".join(line.split()) + "\n")
    return 2


def _command(argv: list[str] | None = None) -> Any:
    """The click command typer builds from :data:`app`, with pydantic-free coercion of plain values.

    What ``app(...)`` runs, plus :func:`homebot.cli_coerce.install` (start-up: no
    pydantic import for ``str``/``Path``/number parameters). When the first
    argument names one of the commands (or command groups) exactly, the group
    holds only that one (:func:`_lean_app`): typer builds every command by
    reading its signature and evaluating its annotations, ~0.1 s CPU of the
    start-up of any command for commands that will not run. Anything else (no
    argument, an option such as ``--help``, a misspelt command that needs the
    list for its suggestion) gets the whole group.
    """
    import typer.main

    from homebot.cli_coerce import install

    args = sys.argv[1:] if argv is None else argv
    lean = _lean_app(args[0]) if args else None
    command = typer.main.get_group(lean) if lean is not None else typer.main.get_command(app)
    install(command)
    return command


def _lean_app(name: str) -> typer.Typer | None:
    """A copy of :data:`app` with only the command or group called ``name`` (None: no such one)."""
    import copy

    commands = [c for c in app.registered_commands if _command_name(c) == name]
    groups = [g for g in app.registered_groups if g.name == name]
    if not commands and not groups:
        return None
    lean = copy.copy(app)
    lean.registered_commands = commands
    lean.registered_groups = groups
    return lean


def _command_name(info: Any) -> str:
    """The name typer gives a registered command (its own, or the function's with dashes)."""
    if info.name:
        return str(info.name)
    return str(info.callback.__name__).lower().replace("_", "-")


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 1 task failed, 2 bad input).

    Every usage error, bad value and file problem ends here as exit 2 and one
    line on stderr; a traceback means a bug in homebot.
    """
    click_errors = click_exception_types()
    try:
        rv = _command(argv)(args=argv, standalone_mode=False, prog_name="homebot")
    except _Exit as e:
        return e.code
    except HomebotError as e:
        return _fail(str(e))
    except typer.Exit as e:
        return int(e.exit_code or 0)
    except typer.Abort:
        return 130
    except KeyboardInterrupt:
        return 130
    except click_errors as e:
        if type(e).__name__ == "NoArgsIsHelpError":  # a bare group: its help, as asked
            ctx = getattr(e, "ctx", None)
            if ctx is not None:
                sys.stdout.write(ctx.get_help() + "\n")
            return 0
        return _fail(usage_error_line(e))
    except OSError as e:  # a file problem the checks before the run could not foresee
        where = f"{e.filename}: " if e.filename else ""
        return _fail(f"{where}{e.strerror or e}")
    return int(rv) if isinstance(rv, int) else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())


def entry() -> None:
    """Console-script entry point (the installed script runs :func:`homebot.console.entry`)."""
    from homebot.console import entry as console_entry

    console_entry()
