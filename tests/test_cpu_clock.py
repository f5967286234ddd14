"""CPU-time clocks and the watchdogs that read them (issue 12b).

Every limit that can decide an outcome counts CPU time, never wall time: a
thread or process that waits uses none, one that works uses it at the same
rate on a busy machine as on a quiet one. No test here asserts a duration:
they check which clock moved, and which verdict a rule gives for readings.
"""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from collections.abc import Iterator

import pytest

from homebot.cpu_clock import (
    BACKSTOP_FACTOR,
    CpuDeadline,
    process_cpu,
    thread_clock,
    wall_backstop,
)
from homebot.cpu_watchdog import CpuTimer
from homebot.eval.watchdog import Watch


def _burn(seconds: float) -> None:
    """Use ``seconds`` of this thread's CPU time."""
    end = time.thread_time() + seconds
    while time.thread_time() < end:
        pass


def test_a_thread_clock_moves_with_work_and_not_with_waiting() -> None:
    clock = thread_clock()
    a = clock()
    time.sleep(0.2)
    b = clock()
    _burn(0.1)
    c = clock()
    assert b - a < 0.05  # sleeping used (almost) no CPU
    assert c - b >= 0.1


def test_another_thread_reads_a_threads_clock() -> None:
    seen: dict[str, float] = {}
    clocks: list[object] = []
    ready, go = threading.Event(), threading.Event()

    def worker() -> None:
        clocks.append(thread_clock())
        ready.set()
        go.wait()
        _burn(0.15)

    t = threading.Thread(target=worker)
    t.start()
    ready.wait()
    clock = clocks[0]
    assert callable(clock)
    seen["before"] = clock()
    _burn(0.15)  # this thread's work is not the worker's
    seen["mine"] = clock()
    go.set()
    t.join()
    assert seen["mine"] - seen["before"] < 0.05


@pytest.fixture
def children() -> Iterator[tuple[subprocess.Popen[bytes], subprocess.Popen[bytes]]]:
    code = "import sys, time\nif sys.argv[1] == 'busy':\n    while True: pass\ntime.sleep(60)"
    busy = subprocess.Popen([sys.executable, "-c", code, "busy"])
    idle = subprocess.Popen([sys.executable, "-c", code, "idle"])
    try:
        yield busy, idle
    finally:
        for p in (busy, idle):
            p.kill()
            p.wait()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc (Linux)")
def test_process_cpu_reads_a_childs_cpu_time(
    children: tuple[subprocess.Popen[bytes], subprocess.Popen[bytes]],
) -> None:
    busy, idle = children
    time.sleep(0.1)
    b0, i0 = process_cpu(busy.pid), process_cpu(idle.pid)
    assert b0 is not None and i0 is not None
    # wait until the busy child has used 0.3 s more (however long the load makes that)
    while (now := process_cpu(busy.pid)) is not None and now - b0 < 0.3:
        time.sleep(0.05)
    idle_now = process_cpu(idle.pid)
    assert idle_now is not None and idle_now - i0 < 0.1
    assert process_cpu(2**22 + 12345) is None  # no such process


def test_a_cpu_timer_fires_for_a_working_thread_never_for_a_waiting_one() -> None:
    timer = CpuTimer()
    fired: list[str] = []
    deadlines: dict[str, CpuDeadline] = {}
    ready = threading.Barrier(3)

    def run(name: str, work: bool) -> None:
        deadlines[name] = CpuDeadline.after(0.1)
        timer.add(deadlines[name], lambda: fired.append(name))
        ready.wait()
        if work:
            while "working" not in fired:  # works until the timer says its CPU is spent
                _burn(0.01)
        else:
            time.sleep(0.4)  # waits longer than the limit: uses no CPU

    threads = [threading.Thread(target=run, args=a) for a in (("working", True), ("idle", False))]
    for t in threads:
        t.start()
    ready.wait()
    for t in threads:
        t.join()
    assert fired == ["working"]  # the idle thread waited 4x its limit: never fired


def test_the_watchdog_rule_reads_cpu_and_backstops_with_wall_time() -> None:
    w = Watch(cpu_limit=2.0, cpu0=10.0, wall0=100.0)
    assert w.backstop == wall_backstop(2.0) == 2.0 * BACKSTOP_FACTOR and BACKSTOP_FACTOR >= 10
    # a worker that waited far longer than its CPU limit, using none: still running
    assert w.verdict(cpu=10.5, wall=100.0 + 5 * 2.0) is None
    hang = w.verdict(cpu=12.5, wall=100.5)  # its CPU time passed the limit: hang at once
    assert hang is not None and hang.status == "hang"
    assert hang.reason == "no result within 2 s of the worker's CPU time"
    stuck = w.verdict(cpu=10.5, wall=100.0 + w.backstop + 1)  # stuck without using CPU
    assert stuck is not None and stuck.status == "stalled"
    assert stuck.reason.startswith("infrastructure:") and "0.5 s of CPU" in stuck.reason
    blind = Watch(cpu_limit=2.0, cpu0=None, wall0=0.0)  # CPU unreadable: only the backstop
    assert blind.verdict(cpu=None, wall=5.0) is None
    late = blind.verdict(cpu=None, wall=blind.backstop + 1)
    assert late is not None and late.status == "stalled" and "unknown CPU" in late.reason
