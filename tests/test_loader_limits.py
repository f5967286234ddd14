"""Loaders with limits: every input the issue found breaking homebot is one line, exit 2.

Each case is one of the edges found by fuzzing (issue #15): alias bombs,
401-digit integers, coordinates no grid can hold, resolutions near zero,
decompression bombs, a facts file of the wrong shape, deep nesting, type
cycles and counts no home holds.
"""

from __future__ import annotations

import io
import struct
import time
import zlib
from pathlib import Path

import pytest
from PIL import Image

from homebot.cli import main
from homebot.errors import MAX_MESSAGE, InputError
from homebot.maps.editor_format import parse_map_text
from homebot.maps.grid import load_map, rasterise
from homebot.maps.import_world import world_from_semantic
from homebot.planning.lang.check import check_domain
from homebot.planning.lang.parser import parse_domain
from homebot.world.io import load_world, loads_world, parse_yaml

SMALL = """\
name: small
categories: [{name: object}]
rooms:
  - {name: hall, rect: [0, 0, 3, 3]}
locations: []
robot: {room: hall, pose: [1, 1]}
"""


def _bomb(levels: int = 9, width: int = 9) -> str:
    lines = ["a0: &a0 [lol]"]
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def _one_line(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err[:300]
    lines = err.strip().splitlines()
    assert len(lines) == 1 and len(lines[0]) <= MAX_MESSAGE + len("error: "), err[:300]
    return lines[0]


def test_a_world_alias_bomb_is_refused_at_once(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "bomb.yaml"
    f.write_text(_bomb() + SMALL)  # 9^9 = 387 million values once expanded
    t0 = time.process_time()
    line = _one_line(capsys, ["world", "check", str(f)])
    assert time.process_time() - t0 < 5.0
    assert "values once aliases are expanded" in line and "bomb.yaml:" in line


def test_a_map_yaml_alias_bomb_in_the_origin_is_one_short_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "m.yaml"
    f.write_text(_bomb(7, 9) + "image: m.pgm\nresolution: 0.05\norigin: *a6\n")
    line = _one_line(capsys, ["world", "import-map", str(tmp_path / "x.txt"), "--out",
                              str(tmp_path / "w.yaml"), "--grid", str(f)])  # fmt: skip
    assert "m.yaml" in line or "x.txt" in line


def test_deep_yaml_nesting_is_an_error_not_a_crash() -> None:
    # homebot's own limit (64 levels) or, from PyYAML 6.0.5 on, the scanner's, which
    # meets the unclosed brackets first: either way one clean error naming the file
    with pytest.raises(InputError, match=r"deep\.yaml.*nesting (deeper than 64|depth)"):
        parse_yaml("a: " + "[" * 100_000, "deep.yaml")


def test_huge_integers_are_out_of_range_not_overflow(tmp_path: Path) -> None:
    text = SMALL.replace("[0, 0, 3, 3]", f"[0, 0, {'9' * 401}, 3]")
    with pytest.raises(InputError, match=r"small\.yaml:4: rooms\[0\]\.rect\[2\]: expected a fin"):
        loads_world(text, "small.yaml")
    (tmp_path / "m.yaml").write_text(f"image: m.pgm\nresolution: 0.05\norigin: [{'9' * 401}, 0]\n")
    with pytest.raises(InputError, match=r"origin\[0\]: expected a finite number"):
        load_map(tmp_path / "m.yaml")


def test_a_world_no_grid_can_hold_is_refused_at_load() -> None:
    text = SMALL + "people: [{name: ann, room: hall, pose: [1, 1]}]\n"
    big = text.replace("[0, 0, 3, 3]", "[0, 0, 1000000, 3]")
    with pytest.raises(InputError, match=r"out of range \(at most 10000"):
        loads_world(big)
    far = "  - {name: far, rect: [900, 0, 903, 3]}"
    hall = "  - {name: hall, rect: [0, 0, 3, 3]}"
    wide = text.replace(hall, hall + "\n" + far)
    with pytest.raises(InputError, match="rooms span 903 m along x, more than 300 m"):
        loads_world(wide)
    # what loads can be rasterised at the default resolution
    edge = text.replace("[0, 0, 3, 3]", "[0, 0, 299, 3]")
    assert rasterise(loads_world(edge), 0.05).cols > 5000


def test_map_resolution_and_export_resolution_are_bounded(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "m.pgm").write_bytes(b"P5\n2 2\n255\n" + bytes(4))
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 1.0e-320\norigin: [0, 0, 0]\n")
    with pytest.raises(InputError, match="out of range"):
        load_map(tmp_path / "m.yaml")
    line = _one_line(capsys, ["map", "export", "kejia_home", str(tmp_path / "o.yaml"),
                              "--resolution", "1e-320"])  # fmt: skip
    assert "resolution" in line
    assert not (tmp_path / "o.yaml").exists()
    for res in (1e-320, 1e-5):  # the library refuses before allocating, whatever calls it
        with pytest.raises(InputError, match="more than the 64000000"):
            rasterise(load_world("kejia_home"), res)


def _png_claiming(width: int, height: int) -> bytes:
    buf = io.BytesIO()
    Image.new("L", (2, 2), 0).save(buf, format="PNG")
    data = buf.getvalue()
    chunk = b"IHDR" + struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    crc = struct.pack(">I", zlib.crc32(chunk) & 0xFFFFFFFF)
    return data[:8] + struct.pack(">I", 13) + chunk + crc + data[33:]


@pytest.mark.parametrize("side", [9000, 40_000])
def test_a_png_decompression_bomb_is_refused_from_its_header(tmp_path: Path, side: int) -> None:
    (tmp_path / "m.png").write_bytes(_png_claiming(side, side))
    (tmp_path / "m.yaml").write_text("image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n")
    t0 = time.process_time()
    with pytest.raises(InputError, match="m.png"):
        load_map(tmp_path / "m.yaml")
    assert time.process_time() - t0 < 2.0


def test_a_pgm_header_that_claims_a_huge_image_is_refused(tmp_path: Path) -> None:
    (tmp_path / "m.pgm").write_bytes(b"P5\n1000000 1000000\n255\n" + bytes(16))
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(InputError, match=r"m\.pgm: header: a grid of 1e\+06 x 1e\+06 cells"):
        load_map(tmp_path / "m.yaml")


def test_facts_of_the_wrong_shape_are_input_errors() -> None:
    smap = parse_map_text("room.hall\t0 0 3 3\n")
    with pytest.raises(InputError, match=r"people: expected a list, got int 5"):
        world_from_semantic(smap, {"people": 5})


def test_a_domain_atom_nested_500_deep_is_one_line() -> None:
    text = "domain t\naction a()\n  pre " + "f(" * 500 + "x" + ")" * 500 + "\nend\n"
    with pytest.raises(InputError, match=r"deep\.hbd:3:\d+: brackets nested deeper than 32"):
        parse_domain(text, "deep.hbd")


def test_domain_check_finds_type_cycles_and_pddl_export_refuses_them(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = "domain t\ntype object < thing\ntype thing < object\ntype loop < loop\n"
    problems = [str(p) for p in check_domain(parse_domain(text, "c.hbd"))]
    assert any("type cycle object < thing < object" in p for p in problems)
    assert any("type cycle loop < loop" in p for p in problems)
    f = tmp_path / "c.hbd"
    f.write_text(text)
    t0 = time.monotonic()
    assert "type cycle" in _one_line(capsys, ["domain", "pddl", str(f)])
    assert time.monotonic() - t0 < 10.0


def test_domain_check_finds_unbound_effect_variables() -> None:
    text = (
        "domain t\ntype thing\nfluent p(thing)\nfluent q(thing)\n"
        "action a(X: thing)\n  pre p(X)\n  add q(Y)\nend\n"
    )
    problems = [str(p) for p in check_domain(parse_domain(text, "u.hbd"))]
    assert problems == [
        "u.hbd:7:7: variable 'Y' in a is not bound "
        "(add it to the parameters or to a positive condition)"
    ]


def test_a_count_no_home_holds_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    t0 = time.monotonic()
    line = _one_line(capsys, ["run", "bring 99999999999999999999 beers to me"])
    # kejia_home has 12 surfaces, each may hold up to 4 assumed beers
    assert "only 48 beer(s) are known or could be assumed" in line
    assert time.monotonic() - t0 < 30.0  # (the language model loads in this time too)


def test_an_oversized_input_file_is_refused_before_it_is_read(tmp_path: Path) -> None:
    f = tmp_path / "huge.yaml"
    with open(f, "wb") as fh:
        fh.truncate(17 * 1024 * 1024)  # sparse: nothing is written
    with pytest.raises(InputError, match="more than the 16777216 homebot reads"):
        load_world(str(f))


def test_error_messages_are_one_bounded_line() -> None:
    e = InputError("f.yaml:1\nsecond line", "bad value " + "x" * 10_000, "hint\x00")
    assert "\n" not in str(e) and len(str(e)) <= MAX_MESSAGE
