"""The demo as a ROS 2 recording, read back with the MCAP library."""

from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path
from typing import Any

import pytest

from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.viz.mcap_record import TOPICS, urdf_joints, write_mcap
from homebot.world.io import load_world

pytest.importorskip("mcap_ros2")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], Path]:
    world = load_world("kejia_home")
    result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND, backend="kinematic"))
    trace = json.loads(json.dumps(result.trace.to_json()))
    path = tmp_path_factory.mktemp("mcap") / "demo.mcap"
    write_mcap(trace, world, path)
    return trace, path


class _Msg:
    def __init__(self, schema: Any, channel: Any, message: Any, ros_msg: Any) -> None:
        self.schema, self.channel, self.ros_msg = schema, channel, ros_msg
        self.log_time_ns = message.log_time


def _messages(path: Path) -> list[Any]:
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        return [_Msg(*rec) for rec in reader.iter_decoded_messages(log_time_order=True)]


def test_every_topic_is_there_with_its_schema(recorded: tuple[dict[str, Any], Path]) -> None:
    _, path = recorded
    schemas: dict[str, str] = {}
    for m in _messages(path):
        schemas[m.channel.topic] = m.schema.name
    assert schemas == TOPICS


def test_stamps_follow_the_sim_clock(recorded: tuple[dict[str, Any], Path]) -> None:
    trace, path = recorded
    last: dict[str, int] = defaultdict(lambda: -1)
    end = 0
    for m in _messages(path):
        assert m.log_time_ns >= last[m.channel.topic], m.channel.topic
        last[m.channel.topic] = m.log_time_ns
        end = max(end, m.log_time_ns)
        header = getattr(m.ros_msg, "header", None)
        if header is not None:
            stamp = header.stamp.sec * 1_000_000_000 + header.stamp.nanosec
            assert stamp == m.log_time_ns
    # the last message is at the end of the run in sim time (not wall-clock time)
    assert abs(end / 1e9 - trace["metrics"]["sim_time"]) < 0.01


def test_the_tf_tree_reaches_the_gripper_from_map(recorded: tuple[dict[str, Any], Path]) -> None:
    _, path = recorded
    parent: dict[str, str] = {}
    for m in _messages(path):
        if m.channel.topic in ("/tf", "/tf_static"):
            for tf in m.ros_msg.transforms:
                parent[tf.child_frame_id] = tf.header.frame_id
    from homebot.robot.urdf import kejia_urdf

    links = {j.child for j in urdf_joints(kejia_urdf())}
    for link in links | {"base_link", "gripper_link", "laser_link", "camera_link"}:
        frame, hops = link, 0
        while frame != "map":
            assert frame in parent, f"{link}: no transform to {frame}'s parent"
            frame = parent[frame]
            hops += 1
            assert hops < 30
    chain, frame = [], "gripper_link"
    while frame != "map":
        chain.append(frame)
        frame = parent[frame]
    assert chain[-2:] == ["base_link", "odom"]


def test_robot_poses_equal_the_trace(recorded: tuple[dict[str, Any], Path]) -> None:
    trace, path = recorded
    samples = [
        p
        for e in trace["events"]
        if e["kind"] == "action_end"
        for p in (e.get("details") or {}).get("trajectory", [])
    ]
    assert len(samples) > 50
    odom = [m.ros_msg for m in _messages(path) if m.channel.topic == "/odom"]
    got = {}
    for o in odom:
        t = o.header.stamp.sec + o.header.stamp.nanosec * 1e-9
        q = o.pose.pose.orientation
        got[round(t, 3)] = (
            o.pose.pose.position.x,
            o.pose.pose.position.y,
            2 * math.atan2(q.z, q.w),
        )
    for t, x, y, yaw in samples:
        gx, gy, gyaw = got[round(t, 3)]
        assert abs(gx - x) < 1e-9 and abs(gy - y) < 1e-9
        assert abs(math.remainder(gyaw - yaw, 2 * math.pi)) < 1e-9


def test_scans_joints_and_markers_carry_the_run(recorded: tuple[dict[str, Any], Path]) -> None:
    trace, path = recorded
    msgs = _messages(path)
    scans = [m.ros_msg for m in msgs if m.channel.topic == "/scan"]
    assert scans and all(len(s.ranges) > 100 for s in scans)
    assert any(r < s.range_max for s in scans for r in s.ranges)
    joints = [m.ros_msg for m in msgs if m.channel.topic == "/joint_states"]
    names = set(joints[0].name)
    assert {"neck_pan_joint", "elevator_joint", "arm_shoulder", "left_finger_joint"} <= names
    # the arm moved during the pickup
    shoulder = {round(j.position[j.name.index("arm_shoulder")], 4) for j in joints}
    assert len(shoulder) > 2
    markers = [m.ros_msg for m in msgs if m.channel.topic == "/markers"]
    texts = {mk.text for arr in markers for mk in arr.markers}
    assert {"kitchen_table", "beer1", "jamie"} <= texts
    events = [json.loads(m.ros_msg.data) for m in msgs if m.channel.topic == "/homebot/events"]
    assert [e["kind"] for e in events] == [e["kind"] for e in trace["events"]]
    grid = [m.ros_msg for m in msgs if m.channel.topic == "/map"][0]
    assert grid.info.width * grid.info.height == len(grid.data)
    assert 100 in set(grid.data) and 0 in set(grid.data)


def test_a_file_that_cannot_be_written_is_one_clear_error(tmp_path: Path) -> None:
    from homebot.errors import InputError

    world = load_world("kejia_home")
    with pytest.raises(InputError, match="cannot write"):
        write_mcap({"events": []}, world, tmp_path / "no" / "such" / "x.mcap")
