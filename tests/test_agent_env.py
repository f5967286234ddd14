"""The agent API: Gymnasium's checker, observations from beliefs, reference agents in bench."""

from __future__ import annotations

import csv
from pathlib import Path

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env

from homebot.agents import ASPReplanAgent, RandomAgent, get_agent, run_agent
from homebot.cli import main
from homebot.env import ENV_ID, HomebotEnv
from homebot.errors import InputError


@pytest.mark.parametrize("backend", ["symbolic", "kinematic"])
def test_check_env_passes(backend: str) -> None:
    env = gym.make(ENV_ID, backend=backend).unwrapped
    check_env(env)  # raises on any breach of the API
    obs, info = env.reset(seed=0)
    assert obs["command"] == "Bring a beer from the kitchen for me"
    assert "action(robot, get, beer, kitchen, jamie)" in obs["frames"]
    assert "inRoom(robot,study)" in obs["beliefs"]
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step("moveTo(desk,study)")
    assert (obs["outcome"], terminated, truncated, reward) == ("success", False, False, 0.0)
    assert "isNear(robot,desk)" in obs["beliefs"] and info["sim_time"] > 0


def test_observations_come_from_beliefs_and_refusals_do_not_act() -> None:
    env = HomebotEnv()
    obs, info = env.reset(seed=0)
    assert "beer" not in obs["beliefs"].replace("o_a3_1", "")  # no object is known yet
    t0 = info["sim_time"]
    obs, *_rest, info = env.step("fly(me,to,the,moon)")
    assert obs["outcome"] == "invalid" and info["sim_time"] == t0
    obs, *_rest, info = env.step("give(o_a3_1,jamie,gripper)")
    assert obs["outcome"] == "precondition_failed" and "inHand" in obs["reason"]
    assert info["sim_time"] == t0
    assert "The robot believes" in obs["text"] and "precondition_failed" in obs["text"]
    env2 = HomebotEnv(render_mode="ansi")
    env2.reset(seed=0)
    assert env2.render() is not None and env2.render().startswith("The command is")  # type: ignore[union-attr]


def test_replanning_agent_succeeds_and_random_is_seeded() -> None:
    env = HomebotEnv()
    info = run_agent(env, ASPReplanAgent(), seed=0)
    assert info["status"] == "success" and env.trace.status == "success"
    a = run_agent(HomebotEnv(max_steps=15), RandomAgent(), seed=3)
    b = run_agent(HomebotEnv(max_steps=15), RandomAgent(), seed=3)
    assert a["steps"] == b["steps"] and a["sim_time"] == b["sim_time"]
    assert a["status"] in {"timeout", "success", "unreachable", "execution_failed"}


def test_bad_agent_names() -> None:
    with pytest.raises(InputError, match="did you mean 'random'"):
        get_agent("randm")
    with pytest.raises(InputError, match="not an agent"):
        get_agent("homebot.errors:did_you_mean")


def test_replanning_agent_matches_the_executive_on_smoke(tmp_path: Path) -> None:
    """agent:asp_replan reaches the same outcome as the asp executive on every smoke episode."""
    assert (
        main(
            ["bench", "smoke", "--planner", "asp", "--agent", "asp_replan", "--out", str(tmp_path)]
        )
        == 0
    )  # noqa: E501
    rows = list(csv.DictReader((tmp_path / "results.csv").open()))
    by: dict[tuple[str, str], dict[str, str]] = {}
    for r in rows:
        by.setdefault((r["scenario"], r["seed"]), {})[r["planner"]] = r["status"]
    assert len(by) >= 20 and all(len(v) == 2 for v in by.values())
    differ = {k: v for k, v in by.items() if v["asp"] != v["agent:asp_replan"]}
    assert not differ, differ
    assert {v["asp"] for v in by.values()} >= {"success", "not_found"}  # not all alike


def test_random_agent_in_bench(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["bench", "smoke", "--agent", "random", "--limit", "2", "--out", str(tmp_path)])
    assert code == 0
    rows = list(csv.DictReader((tmp_path / "results.csv").open()))
    assert [r["planner"] for r in rows] == ["agent:random", "agent:random"]
    assert all(int(r["actions"]) > 0 for r in rows)
