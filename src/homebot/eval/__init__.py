"""homebot.eval: scenarios, generators, batch evaluation (local pool or Ray), metrics, reports.

The entry points behind the CLI are :func:`homebot.eval.bench.bench`
(``homebot bench SUITE``) and :func:`homebot.eval.report.report`
(``homebot report DIR``). Modules:

* :mod:`.scenario`: scenario files (world, beliefs, command or goal, expected
  goal, uncertainty, seed, budgets), checked with ``file:LINE`` errors;
* :mod:`.expect`: expected goals checked against the world's truth;
* :mod:`.commands`: RoboCup@Home GPSR-style command generator;
* :mod:`.homes`: the home generator;
* :mod:`.suites`: bundled and file suites (scenarios × planners × seeds);
* :mod:`.episode`: one isolated episode → one result row;
* :mod:`.runner` / :mod:`.ray_runner`: local process pool / Ray tasks;
* :mod:`.results`, :mod:`.metrics`, :mod:`.report`: CSV rows, summaries, Markdown + PNG.
"""
