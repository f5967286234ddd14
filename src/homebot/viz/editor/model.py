"""The editor's JSON ⇄ :class:`~homebot.maps.semantic.SemanticMap`, with strict checks.

The browser holds one flat list of entities, each a JSON object::

    {"type": "door", "name": "d1", "rect": [x1, y1, x2, y2],
     "rooms": ["kitchen", "hall"], "side": "left", "height": null}

(``rooms`` and ``side`` for doors only, ``height`` for furniture only).
:func:`entities_to_map` turns that list into a semantic map, raising
:class:`~homebot.errors.InputError` (``entities[3].rect: ...``) for a
malformed request; :func:`problems_json` reports the map's validation
problems with the index of the entity in the browser's list, so the page
can mark it. No FastAPI here: this is plain, tested code.
"""

from __future__ import annotations

import math
from typing import Any

from homebot.errors import InputError
from homebot.limits import MAX_COORD
from homebot.maps.semantic import (
    ENTITY_TYPES,
    MapDoor,
    MapFurniture,
    MapRoom,
    MapWay,
    Problem,
    SemanticMap,
)
from homebot.world.model import Rect

__all__ = ["MAX_ENTITIES", "entities_to_map", "map_to_entities", "problems_json"]

#: A request with more entities than this is refused (a malformed or hostile client).
MAX_ENTITIES = 5000

_MAX_NAME = 80

IndexMap = dict[tuple[str, int], int]


def entities_to_map(data: object) -> tuple[SemanticMap, IndexMap]:
    """Build a semantic map from the browser's entity list.

    Returns:
        The map and, for each ``(type, index within the type)``, the index in the list.

    Raises:
        InputError: a malformed list, naming ``entities[i].key``.
    """
    if not isinstance(data, list):
        raise InputError("entities", "expected a list of entities")
    if len(data) > MAX_ENTITIES:
        raise InputError("entities", f"too many entities ({len(data)} > {MAX_ENTITIES})")
    groups: dict[str, list[Any]] = {t: [] for t in ENTITY_TYPES}
    index: IndexMap = {}
    for i, raw in enumerate(data):
        where = f"entities[{i}]"
        if not isinstance(raw, dict):
            raise InputError(where, "expected an object")
        allowed = {"type", "name", "rect", "rooms", "side", "height"}
        extra = sorted(set(raw) - allowed)
        if extra:
            raise InputError(f"{where}.{extra[0]}", "unknown key", "keys: " + ", ".join(allowed))
        kind = raw.get("type")
        if kind not in ENTITY_TYPES:
            raise InputError(
                f"{where}.type", f"unknown type {kind!r}", "one of " + ", ".join(ENTITY_TYPES)
            )
        name = raw.get("name", "")
        if not isinstance(name, str) or len(name) > _MAX_NAME:
            raise InputError(f"{where}.name", f"expected a text of at most {_MAX_NAME} characters")
        rect = _rect(raw.get("rect"), f"{where}.rect")
        entity: MapRoom | MapDoor | MapFurniture | MapWay
        if kind == "room":
            entity = MapRoom(name, rect)
        elif kind == "way":
            entity = MapWay(name, rect)
        elif kind == "furniture":
            h = raw.get("height")
            if h is not None:
                h = _number(h, f"{where}.height")
            entity = MapFurniture(name, rect, h)
        else:
            rooms = raw.get("rooms", ["", ""])
            if (
                not isinstance(rooms, list)
                or len(rooms) != 2
                or not all(isinstance(r, str) and len(r) <= _MAX_NAME for r in rooms)
            ):
                raise InputError(f"{where}.rooms", "expected two room names (maybe empty)")
            side = raw.get("side", "")
            if not isinstance(side, str):
                raise InputError(f"{where}.side", "expected a text")
            entity = MapDoor(name, rect, (rooms[0], rooms[1]), side)
        index[(str(kind), len(groups[str(kind)]))] = i
        groups[str(kind)].append(entity)
    smap = SemanticMap(
        rooms=tuple(groups["room"]),
        doors=tuple(groups["door"]),
        furniture=tuple(groups["furniture"]),
        ways=tuple(groups["way"]),
    )
    return smap, index


def _number(value: object, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(where, f"expected a number, got {type(value).__name__}")
    try:
        v = float(value)
    except OverflowError:
        v = math.inf
    if not math.isfinite(v) or abs(v) > MAX_COORD:
        raise InputError(where, "expected a finite number", f"at most {MAX_COORD:g} in size")
    return v


def _rect(value: object, where: str) -> Rect:
    if not isinstance(value, list) or len(value) != 4:
        raise InputError(where, "expected [x1, y1, x2, y2]")
    x1, y1, x2, y2 = (_number(v, f"{where}[{k}]") for k, v in enumerate(value))
    return Rect(round(x1, 3), round(y1, 3), round(x2, 3), round(y2, 3))


def map_to_entities(smap: SemanticMap) -> list[dict[str, Any]]:
    """The browser's entity list for a semantic map (file order)."""
    out: list[dict[str, Any]] = []
    for kind, _, e in smap.entities():
        item: dict[str, Any] = {"type": kind, "name": e.name, "rect": list(e.rect.as_tuple())}
        if isinstance(e, MapDoor):
            item["rooms"] = list(e.rooms)
            item["side"] = e.side
        if isinstance(e, MapFurniture):
            item["height"] = e.height
        out.append(item)
    return out


def problems_json(problems: list[Problem], index: IndexMap) -> list[dict[str, Any]]:
    """Problems as JSON, each with the index of its entity in the browser's list."""
    return [
        {
            "entity": index.get((p.kind, p.index), -1),
            "type": p.kind,
            "name": p.name,
            "message": p.message,
            "hint": p.hint,
        }
        for p in problems
    ]
