"""A text summary of a world, for ``homebot world show NAME``."""

from __future__ import annotations

from homebot.world.model import Rect, World

__all__ = ["describe_world"]


def _rect(r: Rect) -> str:
    return f"[{r.x1:g}, {r.y1:g}, {r.x2:g}, {r.y2:g}]"


def describe_world(world: World) -> str:
    """A plain-text summary: rooms, doors, furniture with the objects on it, people, robot.

    Example (first lines for the bundled home)::

        world kejia_home: 7 rooms, 7 doors, 16 locations, 15 objects, 2 people
        rooms:
          kitchen [-8.5, -1.3, -5.5, 4.35] 3x5.65 m
    """
    lines = [
        f"world {world.name}: {len(world.rooms)} rooms, {len(world.doors)} doors, "
        f"{len(world.locations)} locations, {len(world.objects)} objects, "
        f"{len(world.people)} people"
    ]
    lines.append("rooms:")
    for room in world.rooms:
        r = room.rect
        lines.append(f"  {room.name} {_rect(r)} {r.width:g}x{r.depth:g} m")
    lines.append("doors:")
    for door in world.doors:
        a, b = door.rooms
        lines.append(f"  {door.name}: {a} <-> {b} ({door.state.value})")
    by_location: dict[str, list[str]] = {loc.name: [] for loc in world.locations}
    for obj in world.objects:
        by_location.setdefault(obj.location, []).append(f"{obj.name} ({obj.category})")
    lines.append("furniture:")
    for room in world.rooms:
        for loc in world.locations_in(room.name):
            flags = [f"h {loc.height:g} m"]
            if not loc.placement:
                flags.append("no placement")
            if not loc.beacon:
                flags.append("no beacon")
            on = by_location.get(loc.name, [])
            things = ": " + ", ".join(on) if on else ""
            lines.append(f"  {room.name}/{loc.name} ({loc.kind}, {', '.join(flags)}){things}")
    lines.append("people:")
    for person in world.people:
        p = person.pose
        me = " (speaker)" if person.name == world.speaker else ""
        lines.append(f"  {person.name}{me} in {person.room} at ({p.x:g}, {p.y:g})")
    rp = world.robot_pose
    lines.append(f"robot: in {world.robot_room} at ({rp.x:g}, {rp.y:g}, yaw {rp.yaw:g})")
    return "\n".join(lines)
