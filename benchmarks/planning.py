"""The planner at scale: asp against Fast Downward's optimal plans on generated homes.

Prints one markdown table, measured in one run, and the paper's demo latency
(measured first, before any row)::

    python benchmarks/planning.py                    # 7 … 100 rooms, every case
    python benchmarks/planning.py --rooms 7 15 --limit 10 --out rows.jsonl

Rows: ``generate_home(rooms, 2 * rooms, 1)`` with omniscient beliefs and
the cases of :mod:`homebot.eval.planning_cases` (deliver 1–4 objects, a mix
of deliver and put, a held object the goal does not name, ``goal_not``, a
closed door on the way, a closed door with an open detour, a locked door,
a goal about a door). For each: asp's CPU time (``time.process_time``, the
solver runs in this thread) and plan length, and Fast Downward's (A* with
h^max on the exported PDDL, optimal for unit costs; CPU time of its
processes), each under the per-case CPU limit ``--limit``. ``optimal``
says whether asp's plan has the optimal length: against Fast Downward's
when it finished, else against the lower bound its A* had proved (the last
completed f-layer) or asp's own admissible bound
(:func:`homebot.planning.bounds.length_bounds`, whichever is higher; the
``bound`` column); ``?`` when asp's length exceeds both.
``--out`` appends every row as JSON as it is measured and skips rows
already there (a long run can resume). The issue's targets are printed
after the table (figures, never asserts), with two commands whose goals
put several interchangeable objects into a room (``inRoom``), planned
through the parser and the task layer.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

from homebot.eval.fd_reference import fd_optimal
from homebot.eval.planning_cases import CASES, GOAL_OBJECTS, make_case
from homebot.knowledge.observations import RobotAt
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom
from homebot.planning.bounds import length_bounds
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.domain import load_domain
from homebot.planning.plan import NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits
from homebot.world.io import load_world

ROOMS = (7, 15, 30, 50, 100)


def demo_ms(repeat: int = 21) -> dict[str, float]:
    """CPU median (ms) of the paper's Table 3 and Table 4 plans (demo beliefs)."""
    domain = load_domain("kejia")
    world = load_world("kejia_home")
    base = make_beliefs(world, "map_and_people")
    goal = [Atom("isHeld", ("o_a3_1", "jamie"))]
    t3 = base.assume("o_a3_1", "beer", "kitchen_table").problem(goal)
    t4 = (
        base.observe(RobotAt(5.0, "kitchen", "kitchen_table"))
        .assume("o_a3_1", "beer", "cupboard")
        .problem(goal)
    )
    out: dict[str, float] = {}
    planner = ClingoPlanner()
    for name, problem in (("table3", t3), ("table4", t4)):
        planner.plan(domain, problem)
        cpu = []
        for _ in range(repeat):
            c = time.process_time()
            planner.plan(domain, problem)
            cpu.append((time.process_time() - c) * 1000.0)
        out[name] = round(statistics.median(cpu), 2)
    return out


#: Commands over bundled worlds whose goals are ``inRoom`` of several interchangeable objects.
ROOM_COMMANDS = (
    ("robocup_arena", "Bring three drinks to the living room"),
    ("robocup_arena", "Bring four drinks to the living room"),
)


def room_commands() -> list[str]:
    """asp on :data:`ROOM_COMMANDS` through the parser and the task layer: CPU, length, bound."""
    from homebot.language import parse_command
    from homebot.tasks.goals import make_task

    domain = load_domain("kejia")
    out = []
    for world_name, text in ROOM_COMMANDS:
        world = load_world(world_name)
        task, beliefs = make_task(parse_command(text, world), make_beliefs(world, "map_and_people"))
        sub = task.subgoals[0]
        problem = beliefs.problem(sorted(sub.goal), sorted(sub.goal_not))
        c = time.process_time()
        res = ClingoPlanner().plan(domain, problem)
        cpu = time.process_time() - c
        bound = length_bounds(domain, problem)
        steps = f"{len(res.steps)} steps" if isinstance(res, Plan) else res.message
        out.append(
            f'"{text}" ({world_name}): asp {cpu:.2f} s CPU, {steps}, '
            f"bound {'—' if bound is None else bound.real}"
        )
    return out


def measure(
    rooms: int, kind: str, limit: float, fd_row: dict[str, object] | None = None
) -> dict[str, object]:
    """One row: asp and Fast Downward on one case (FD's figures from ``fd_row`` when given)."""
    domain = load_domain("kejia")
    case = make_case(rooms, kind)
    c = time.process_time()
    # the planner's budget is wall time: generous, so that the CPU limit is what counts
    res = ClingoPlanner().plan(domain, case.problem, Limits(timeout=4 * limit))
    asp_cpu = time.process_time() - c
    if asp_cpu > limit and isinstance(res, Plan):
        res = NoPlan(NoPlanReason.TIMEOUT, f"over the {limit:g} s CPU limit", "asp", 0.0)
    asp_len = len(res.steps) if isinstance(res, Plan) else None
    bound = _bound(rooms, kind)
    if fd_row is not None and fd_row.get("note") == case.note:
        return {
            "rooms": rooms,
            "case": kind,
            "objects": GOAL_OBJECTS[kind],
            "note": case.note,
            "asp_cpu": round(asp_cpu, 3),
            "asp_len": asp_len,
            "asp_status": "plan" if isinstance(res, Plan) else res.message,
            "asp_bound": bound,
            **{k: fd_row[k] for k in ("fd_cpu", "fd_len", "fd_bound", "fd_status")},
            "fd_from": "earlier run",
        }
    fd = fd_optimal(domain, case.problem, limit)
    return {
        "rooms": rooms,
        "case": kind,
        "objects": GOAL_OBJECTS[kind],
        "note": case.note,
        "asp_cpu": round(asp_cpu, 3),
        "asp_len": asp_len,
        "asp_status": "plan" if isinstance(res, Plan) else res.message,
        "asp_bound": bound,
        "fd_cpu": round(fd.cpu, 3),
        "fd_len": fd.length,
        "fd_bound": fd.lower_bound,
        "fd_status": fd.status,
    }


def _bound(rooms: int, kind: str) -> int | None:
    """asp's admissible lower bound on the real length (``None`` outside its premises)."""
    b = length_bounds(load_domain("kejia"), make_case(rooms, kind).problem)
    return None if b is None else b.real


def optimal(r: dict[str, object]) -> str:
    """``yes`` (equal to FD's optimum, or to a proven lower bound), ``NO``, or ``?``."""
    if r["asp_len"] is None:
        return "no plan"
    if r["fd_len"] is not None:
        return "yes" if r["asp_len"] == r["fd_len"] else "NO"
    bound = max(int(r["fd_bound"]), int(r.get("asp_bound") or 0))  # type: ignore[call-overload]
    if r["asp_len"] == bound:
        return "yes (= bound)"
    return "?" if int(r["asp_len"]) > bound else "NO"  # type: ignore[call-overload]


def _row(r: dict[str, object]) -> str:
    fd_len = r["fd_len"] if r["fd_len"] is not None else f"> (≥ {r['fd_bound']}, limit)"
    asp_len = r["asp_len"] if r["asp_len"] is not None else str(r["asp_status"])[:40]
    asp_cpu, fd_cpu = float(r["asp_cpu"]), float(r["fd_cpu"])  # type: ignore[arg-type]
    faster = "yes" if r["fd_len"] is None or asp_cpu < fd_cpu else "no"
    bound = r.get("asp_bound")
    return (
        f"| {r['rooms']} | {r['case']} | {r['objects']} | {asp_cpu:.3f} | {asp_len} "
        f"| {'—' if bound is None else bound} "
        f"| {fd_cpu:.2f} | {fd_len} | {optimal(r)} | {faster} | {r['note']} |"
    )


def main(argv: list[str] | None = None) -> int:
    """Measure every row and print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", type=int, nargs="*", default=list(ROOMS))
    ap.add_argument("--cases", nargs="*", default=list(CASES), choices=CASES)
    ap.add_argument("--limit", type=float, default=60.0, help="CPU seconds per planner and case")
    ap.add_argument("--out", type=Path, help="append rows as JSON lines; skip rows already there")
    ap.add_argument(
        "--fd-from",
        type=Path,
        help="take Fast Downward's figures from the rows of an earlier --out (same problems)",
    )
    args = ap.parse_args(argv)
    # the demo first, in a fresh process as a user starts it: measured after the rows of a
    # full run it was 2-3x higher once (session 6; the cause, the long run's state or the
    # machine's load then, was not found: a fresh process and short runs gave ~9 ms)
    demo = demo_ms()
    earlier: dict[tuple[int, str], dict[str, object]] = {}
    if args.fd_from is not None:
        for line in args.fd_from.read_text(encoding="utf-8").splitlines():
            if line.strip():
                r = json.loads(line)
                earlier[(int(r["rooms"]), str(r["case"]))] = r
    done: dict[tuple[int, str], dict[str, object]] = {}
    if args.out is not None and args.out.exists():
        for line in args.out.read_text(encoding="utf-8").splitlines():
            if line.strip():
                r = json.loads(line)
                done[(int(r["rooms"]), str(r["case"]))] = r
    rows = []
    for rooms in args.rooms:
        for kind in args.cases:
            r = done.get((rooms, kind))
            if r is not None and "asp_bound" not in r:
                r["asp_bound"] = _bound(rooms, kind)  # rows of a run before the column
            if r is None:
                r = measure(rooms, kind, args.limit, earlier.get((rooms, kind)))
                if args.out is not None:
                    with args.out.open("a", encoding="utf-8") as fh:
                        fh.write(json.dumps(r) + "\n")
                        fh.flush()
            rows.append(r)
            print(_row(r), file=sys.stderr, flush=True)
    print(
        "| rooms | case | objects | asp CPU s | asp steps | bound | FD CPU s | FD steps "
        "| asp optimal | asp faster | note |"
    )
    print("|---:|---|---:|---:|---:|---:|---:|---:|---|---|---|")
    for r in rows:
        print(_row(r))
    print(
        f"\npaper demo (CPU median of 21): Table 3 {demo['table3']} ms, Table 4 {demo['table4']} ms"
    )
    for line in room_commands():
        print(line)
    big = [r for r in rows if r["rooms"] == max(args.rooms)]
    small_ok = all(float(r["asp_cpu"]) <= 1.0 for r in big if int(r["objects"]) <= 2)  # type: ignore[arg-type]
    large_ok = all(float(r["asp_cpu"]) <= 5.0 for r in big if int(r["objects"]) > 2)  # type: ignore[arg-type]
    print(
        "targets: every asp plan optimal:",
        all(optimal(r).startswith("yes") for r in rows),
        f"| ≤ 1 s with ≤ 2 objects at {max(args.rooms)} rooms:",
        small_ok,
        "| ≤ 5 s with 3–4 objects:",
        large_ok,
        "| faster than FD on every row:",
        all(_row(r).split("|")[10].strip() == "yes" for r in rows),
        "| demo ≤ 20 ms:",
        max(demo.values()) <= 20.0,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
