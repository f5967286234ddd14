"""Benchmark the home generator and check_world; prints one JSON object.

Usage: python benchmarks/bench_world_homes.py [--repeat N]
"""

from __future__ import annotations

import argparse
import json
import time

from homebot.eval.homes import catalogue, generate_home
from homebot.world import check_world, dumps_world, load_world, loads_world


def _best(fn: object, repeat: int) -> float:
    assert callable(fn)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    catalogue()  # kejia_home is read once per process; keep it out of the timings
    results: dict[str, float] = {}
    for rooms, objects in [(4, 20), (20, 200), (50, 1000)]:
        key = f"generate_{rooms}r_{objects}o_s"
        results[key] = _best(lambda r=rooms, o=objects: generate_home(r, o, 1), args.repeat)
    big = generate_home(50, 1000, 1)
    results["check_world_50r_1000o_s"] = _best(lambda: check_world(big), args.repeat)
    text = dumps_world(big)
    results["dumps_world_50r_1000o_s"] = _best(lambda: dumps_world(big), args.repeat)
    results["loads_world_50r_1000o_s"] = _best(lambda: loads_world(text), args.repeat)
    results["load_world_kejia_home_s"] = _best(lambda: load_world("kejia_home"), args.repeat)
    print(json.dumps({k: round(v, 4) for k, v in results.items()}, indent=2))


if __name__ == "__main__":
    main()
