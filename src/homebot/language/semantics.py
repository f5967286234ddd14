"""Semantics: clauses → action frames (the second half of the paper's step 2).

Each clause's mentions are sorted into roles by their preposition and the
verb class (:func:`_roles`), then turned into frames with a little discourse
state: the last object (for ``it``/``them``, which also lends its source and
count), the last person (for ``him``/``her``), the last room (to tell three
tables apart) and a *pending take* — "take the cup from the kitchen table"
waits for the next clause to say where it goes ("and give it to alex"), so
the two clauses make one ``get`` frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from homebot.errors import InputError
from homebot.language.clauses import Clause, Mention, MentionKind, Where
from homebot.language.frames import Frame, FrameAction
from homebot.language.lexicon import EntryKind, Lexicon
from homebot.language.vocab import GOAL_PREPS, NEAR_PREPS, PLACE_PREPS, SOURCE_PREPS, VerbClass

__all__ = ["build_frames", "split_coordination"]


@dataclass(frozen=True)
class _Thing:
    """A resolved object: name, count, where it is said to be."""

    name: str
    number: int
    source: str | None
    is_person: bool = False
    to_speaker_at: int | None = None  # a pending get/bring: column of its verb


@dataclass
class _Roles:
    """The mentions of one clause, by role (before resolution)."""

    objects: list[Mention] = field(default_factory=list)
    recipients: list[Mention] = field(default_factory=list)
    sources: list[Mention] = field(default_factory=list)
    goals: list[Mention] = field(default_factory=list)
    person_places: dict[int, Mention] = field(default_factory=dict)


@dataclass
class _State:
    """Discourse state carried from clause to clause."""

    speaker: str | None
    last_thing: _Thing | None = None
    last_person: str | None = None
    last_room: str | None = None
    go_place: str | None = None  # where a go took the robot: the source of what follows
    person_rooms: dict[str, str] = field(default_factory=dict)  # "Alex is in the bedroom, ..."
    pending: list[_Thing] = field(default_factory=list)
    frames: list[Frame] = field(default_factory=list)


def build_frames(
    clauses: Sequence[Clause], lexicon: Lexicon, speaker: str | None, where: Where
) -> list[Frame]:
    """Turn clauses into frames, resolving pronouns, the speaker and ambiguous names.

    Raises:
        InputError: a role that cannot be filled (put without a place, go
            without a goal, ``it`` with nothing before it, an ambiguous name).
    """
    st = _State(speaker)
    for k, clause in enumerate(clauses):
        if _bare_go_before_verb(clause, clauses[k + 1 :]):
            continue  # "go find jules", "come get the cup": the go is the next verb's
        clause = _resolve_move(_take_fronted(clause, lexicon, st, where))
        for k, part in enumerate(split_coordination(clause)):
            _Clause(part, lexicon, st, where, continuation=k > 0).run()
    _flush(st, where)
    return st.frames


def _bare_go_before_verb(clause: Clause, rest: Sequence[Clause]) -> bool:
    """A go with nothing of its own, right before the next verb ("go find", "go and find")."""
    return (
        clause.verb_class is VerbClass.GO
        and not clause.mentions
        and not clause.fronted
        and bool(rest)
        and rest[0].verb.i - clause.verb.i <= 2
    )


def _resolve_move(clause: Clause) -> Clause:
    """A *move* verb carries when it has an object ("move the cup to the desk") and goes if not."""
    if clause.verb_class is not VerbClass.MOVE:
        return clause
    has_thing = any(_is_object(m) for m in clause.mentions)
    return replace(clause, verb_class=VerbClass.CARRY if has_thing else VerbClass.GO)


def _take_fronted(clause: Clause, lexicon: Lexicon, st: _State, where: Where) -> Clause:
    """Fold the phrases before the first verb into its clause.

    "The cup on the desk, bring it to me" / "there is a cup on the desk,
    bring it to me": a fronted thing (with the place said with it) is what
    ``it`` refers to. "From the fridge bring me a juice" / "in the kitchen,
    find the cup": fronted phrases are read as if said after the verb.
    """
    if not clause.fronted:
        return clause
    front = tuple(_person_statements(clause.fronted, lexicon, st))
    if not front:
        return replace(clause, fronted=())
    things = [m for m in front if _is_object(m)]
    pronoun = any(m.kind is MentionKind.THING_PRONOUN for m in clause.mentions)
    if things and pronoun:
        helper = _Clause(replace(clause, mentions=front, fronted=()), lexicon, st, where, False)
        places = [m for m in front if _is_place(m)]
        source = helper.most_specific(places) if places else None
        for m in things:
            st.last_thing = helper.resolve_object(m, source)
        return replace(clause, fronted=())
    n = len(front)
    shifted = [replace(m, modifies=None if m.modifies is None else m.modifies + n)
               for m in clause.mentions]  # fmt: skip
    return replace(clause, mentions=(*front, *shifted), fronted=())


def _person_statements(front: Sequence[Mention], lexicon: Lexicon, st: _State) -> list[Mention]:
    """Take the people out of the fronted phrases, noting where a statement puts them.

    "Alex is in the bedroom, bring him a beer": the person is who ``him``
    means, and the room is where the command says they are (the
    ``person_room`` of a frame that delivers to them). A fronted person
    takes no role of the clause ("Alex, bring me a coke"), nor does the place
    said with them. Returns the other fronted mentions, renumbered.
    """
    keep: list[Mention] = []
    for k, m in enumerate(front):
        if m.entity_kind is EntryKind.PERSON:
            places = [x for x in front if x.modifies == k and _is_place(x)]
            if m.kind is MentionKind.ENTITY and m.entry is not None:
                st.last_person = m.entry.name
                room = _room_of_place(places[-1], lexicon) if places else None
                if room is not None:
                    st.person_rooms[m.entry.name] = room
            continue
        if m.modifies is not None and front[m.modifies].entity_kind is EntryKind.PERSON:
            continue
        keep.append(m)
    index = {id(m): k for k, m in enumerate(keep)}
    return [
        replace(m, modifies=None if m.modifies is None else index.get(id(front[m.modifies])))
        for m in keep
    ]


def _room_of_place(m: Mention, lexicon: Lexicon) -> str | None:
    """The room a place mention is in (every reading of an ambiguous one agreeing), or None."""
    if m.entry is None:
        return None
    if m.entry.kind is EntryKind.ROOM:
        return m.entry.name
    rooms = {lexicon.location_rooms.get(n) for n in m.entry.names}
    return rooms.pop() if len(rooms) == 1 else None


def split_coordination(clause: Clause) -> list[Clause]:
    """Split "put the cup on the desk and the bowl on the sofa" into one clause per object.

    A new part starts at a coordinated object ("and the bowl") once the part
    before it has an object *and* a prepositional phrase after it; "bring me
    a coke and a beer" stays one clause, whose roles both objects share. A
    part that names no goal borrows the goal of the nearest part that does
    ("a coke from the kitchen and a beer from the cupboard *to alex*").
    """
    groups: list[list[Mention]] = [[]]
    for m in clause.mentions:
        cur = groups[-1]
        has_object = any(_is_object(x) for x in cur)
        has_prep_after = any(x.prep is not None for x in cur if has_object)
        if _is_object(m) and m.coordinated and has_object and has_prep_after:
            groups.append([])
        groups[-1].append(m)
    if len(groups) == 1:
        return [clause]
    parts = [_sub_clause(clause, g) for g in groups]
    goals = [_goal_mentions(p) for p in parts]
    out: list[Clause] = []
    for k, part in enumerate(parts):
        if not goals[k]:
            donor = next((goals[j] for j in [*range(k + 1, len(parts)), *range(k - 1, -1, -1)]
                          if goals[j]), [])  # fmt: skip
            part = _sub_clause(part, [*part.mentions, *donor])
        out.append(part)
    return out


def _is_object(m: Mention) -> bool:
    return m.prep is None and (
        m.kind is MentionKind.THING_PRONOUN
        or (m.entity_kind is not None and m.entity_kind.is_thing)
    )


def _sub_clause(clause: Clause, mentions: Sequence[Mention]) -> Clause:
    """A clause over some of the mentions, with ``modifies`` indices renumbered."""
    index = {id(m): k for k, m in enumerate(mentions)}
    fixed = []
    for m in mentions:
        head = clause.mentions[m.modifies] if m.modifies is not None else None
        new = index.get(id(head)) if head is not None else None
        fixed.append(replace(m, modifies=new))
    return replace(clause, mentions=tuple(fixed))


def _goal_mentions(clause: Clause) -> list[Mention]:
    r = _roles(clause)
    return [*r.goals, *r.recipients]


def _flush(st: _State, where: Where) -> None:
    """Takes that no clause delivered: held (goal ``None``) or, for get/bring, to the speaker."""
    for t in st.pending:
        goal = None
        if t.to_speaker_at is not None:
            if not st.speaker:
                raise InputError(
                    where.at(t.to_speaker_at),
                    f"no one to bring {t.name!r} to: the world names no speaker",
                    "say 'to NAME' or pass speaker='NAME'",
                )
            goal = st.speaker
        st.frames.append(Frame(FrameAction.GET, t.name, t.source, goal, t.number))
    st.pending.clear()


class _Clause:
    """Frames of one clause; a short-lived helper around the shared state."""

    def __init__(
        self, clause: Clause, lexicon: Lexicon, st: _State, where: Where, continuation: bool
    ) -> None:
        self.c = clause
        self.lex = lexicon
        self.st = st
        self.where = where
        self.continuation = continuation  # a later part of a coordinated clause
        self.roles = _roles(clause)
        rooms = [
            m for m in clause.mentions if m.entry is not None and m.entry.kind is EntryKind.ROOM
        ]
        self.rooms = [m.entry.name for m in rooms if m.entry is not None]

    def error(self, problem: str, hint: str = "", col: int | None = None) -> InputError:
        return InputError(self.where.at(self.c.verb.idx if col is None else col), problem, hint)

    # ---- dispatch ---------------------------------------------------------
    def run(self) -> None:
        vc = self.c.verb_class
        if vc in (VerbClass.FIND, VerbClass.GO):
            _flush(self.st, self.where)
            self.find() if vc is VerbClass.FIND else self.go()
            return
        goal = self.goal()
        holding = goal is None and vc in (VerbClass.TAKE, VerbClass.CARRY)
        consumes = self.consumes_pending() and not (self.continuation and holding)
        if not consumes and not (self.continuation and holding):
            _flush(self.st, self.where)
        things = self.things(use_pending=consumes)
        if consumes:
            self.st.pending.clear()
        if holding:
            # "take the cup ..." / "get the apple ...": a later clause may say where
            # it goes; if none does, a take is held and a carry goes to the speaker
            col = None if vc is VerbClass.TAKE else self.c.verb.idx
            self.st.pending.extend(replace(t, to_speaker_at=col) for t in things)
            return
        if goal is None:
            raise self.error(
                f"{self.c.lemma!r} needs a place to put things",
                f"say e.g. '{self.c.lemma} it on the {self._example_location()}'",
            )
        name, kind = goal
        action = FrameAction.GET if kind is EntryKind.PERSON else FrameAction.PUT
        room = None
        if kind is EntryKind.PERSON:
            room = self.person_room() or self.st.person_rooms.get(name)
        for t in things:
            self.st.frames.append(Frame(action, t.name, t.source, name, t.number, person_room=room))
        if kind is EntryKind.ROOM:
            self.st.last_room = name

    def consumes_pending(self) -> bool:
        """Whether this clause delivers what an earlier take picked up ("... and give it to")."""
        objs = [m for m in self.roles.objects if m.entity_kind is not EntryKind.PERSON]
        return bool(self.st.pending) and all(m.kind is MentionKind.THING_PRONOUN for m in objs)

    def find(self) -> None:
        source = self.source()
        if any(_is_object(m) for m in self.roles.objects):  # "find me a snack"
            self.roles.objects = [
                m for m in self.roles.objects if m.kind is not MentionKind.SPEAKER
            ]
        if not self.roles.objects:
            bare = [m for m in self.c.mentions if m.prep is None and _is_place(m)]
            if bare:
                raise self.error(
                    f"cannot {self.c.lemma} a place ({bare[0].text!r})",
                    f"say 'go to the {bare[0].text}'",
                    bare[0].col,
                )
            raise self.error(f"{self.c.lemma!r} needs an object or a person to look for")
        for m in self.roles.objects:
            if m.entity_kind is not None and m.entity_kind.is_place:
                raise self.error(
                    f"cannot {self.c.lemma} a place ({m.text!r})", "say 'go to ...'", m.col
                )
            t = self.resolve_object(m, source)
            if not t.is_person and t.source is None:
                t = replace(t, source=self.st.go_place)
            if t.is_person and t.source is None and t.name in self.st.person_rooms:
                t = replace(t, source=self.st.person_rooms[t.name])  # "Alex is in the bedroom"
            if t.is_person and source is None and self.st.go_place is not None:
                t = replace(
                    t, source=self.lex.location_rooms.get(self.st.go_place, self.st.go_place)
                )
            self.st.frames.append(
                Frame(
                    FrameAction.FIND,
                    t.name,
                    source or t.source,
                    None,
                    t.number,
                    "robot",
                    t.is_person,
                )
            )
            if not t.is_person:
                self.st.last_thing = _Thing(t.name, t.number, source or t.source)
            else:
                self.st.go_place = None  # the go was to meet someone, not to fetch there

    def go(self) -> None:
        person: str | None = None
        for m in self.roles.objects + self.roles.goals:
            if m.entity_kind is EntryKind.PERSON:
                person = self.person(m)
                break
            if (
                m.entity_kind is not None
                and m.entity_kind.is_thing
                or m.kind is MentionKind.THING_PRONOUN
            ):
                raise self.error(
                    f"cannot {self.c.lemma} to an object ({m.text!r})",
                    "say 'find ...' or 'bring ...'",
                    m.col,
                )
        places = [m for m in self.roles.goals + self.roles.objects if _is_place(m)]
        places += list(self.roles.person_places.values())
        goal = self.most_specific(places) if places else None
        if person is None and goal is None:
            raise self.error(f"{self.c.lemma!r} needs a room, a location or a person to go to")
        if person is not None:
            # the person is the object and where they are its source ("alex in the bedroom")
            self.st.frames.append(Frame(FrameAction.GO, person, goal, None, 1, "robot", True))
            self.st.go_place = None
        else:
            self.st.frames.append(Frame(FrameAction.GO, None, None, goal))
            self.st.go_place = self.lent_place(goal) if goal is not None else None
        if goal in self.lex.by_kind[EntryKind.ROOM]:
            self.st.last_room = goal

    def lent_place(self, place: str) -> str:
        """What a go to ``place`` lends as the source of the next frames.

        The place itself, except a location that holds nothing (an armchair,
        a wardrobe): then the room it stands in.
        """
        if place in self.lex.location_rooms and place in self.lex.no_placement:
            return self.lex.location_rooms[place]
        return place

    def person_room(self) -> str | None:
        """The room a place phrase puts the goal person in ("to alex *in the bedroom*")."""
        for k, m in enumerate(self.c.mentions):
            if m.entity_kind is not EntryKind.PERSON or k not in self.roles.person_places:
                continue
            if m not in self.roles.goals and m not in self.roles.recipients:
                continue
            place = self.most_specific([self.roles.person_places[k]])
            return self.lex.location_rooms.get(place, place)
        return None

    # ---- roles ------------------------------------------------------------
    def things(self, use_pending: bool) -> list[_Thing]:
        """The objects of a carry/take/put clause (a pending take when none are named)."""
        source = self.source()
        objs = [m for m in self.roles.objects if m.entity_kind is not EntryKind.PERSON]
        for m in objs:
            if m.entity_kind is not None and m.entity_kind.is_place:
                raise self.error(
                    f"{self.c.lemma!r} needs an object, not a place ({m.text!r})", col=m.col
                )
        if use_pending:
            return [_Thing(t.name, t.number, source or t.source) for t in self.st.pending]
        if not objs:
            raise self.error(f"{self.c.lemma!r} needs an object", "say e.g. 'bring me a coke'")
        out = [self.resolve_object(m, source) for m in objs]
        out = [replace(t, source=t.source or self.st.go_place) for t in out]
        for t in out:
            self.st.last_thing = t
        return out

    def resolve_object(self, m: Mention, source: str | None) -> _Thing:
        """A thing mention (or a person for find) → name, count, source."""
        if m.kind is MentionKind.THING_PRONOUN:
            ante = self.st.last_thing
            if ante is None:
                raise self.error(f"{m.text!r} refers to nothing said before", col=m.col)
            return _Thing(ante.name, ante.number, source or ante.source)
        if m.entity_kind is EntryKind.PERSON:
            return _Thing(self.person(m), 1, source, is_person=True)
        assert m.entry is not None
        name = m.entry.name
        number = m.number if m.number is not None else (2 if m.plural else 1)
        if m.entry.kind is EntryKind.INSTANCE and number != 1:
            raise self.error(
                f"{name!r} is one object, it cannot be counted ({number})",
                f"say '{number} {self._category_hint(name)}s'",
                m.col,
            )
        if number < 1:
            raise self.error(f"cannot fetch {number} of {name!r}", col=m.col)
        return _Thing(name, number, source)

    def source(self) -> str | None:
        places = [m for m in self.roles.sources if _is_place(m)]
        for m in self.roles.sources:
            if not _is_place(m):
                raise self.error(
                    f"{m.text!r} is not a room or a location", "say where the object is", m.col
                )
        return self.most_specific(places) if places else None

    def goal(self) -> tuple[str, EntryKind] | None:
        """The person or place a carry/take/put clause delivers to."""
        cands = self.roles.goals + self.roles.recipients
        for m in cands:
            if m.entity_kind is EntryKind.PERSON:
                return self.person(m), EntryKind.PERSON
        places = [m for m in cands if _is_place(m)]
        for m in cands:
            if not _is_place(m):
                raise self.error(f"cannot deliver to {m.text!r}", "name a person or a place", m.col)
        if not places:
            return None
        name = self.most_specific(places)
        kind = EntryKind.ROOM if name in self.lex.by_kind[EntryKind.ROOM] else EntryKind.LOCATION
        return name, kind

    def person(self, m: Mention) -> str:
        if m.kind is MentionKind.SPEAKER:
            name = self.speaker(m.col)
        elif m.kind is MentionKind.PERSON_PRONOUN:
            if self.st.last_person is None:
                raise self.error(f"{m.text!r} refers to no person said before", col=m.col)
            name = self.st.last_person
        else:
            assert m.entry is not None
            name = m.entry.name
        if m.kind is not MentionKind.SPEAKER:
            self.st.last_person = name
        return name

    def speaker(self, col: int) -> str:
        if not self.st.speaker:
            raise self.error("'me' but the world names no speaker", "pass speaker='NAME'", col)
        return self.st.speaker

    def most_specific(self, places: Sequence[Mention]) -> str:
        """A location beats a room; an ambiguous head word is told apart by a room."""
        locs = [m for m in places if m.entry is not None and m.entry.kind is EntryKind.LOCATION]
        if locs:
            return self.ground_location(locs[-1])
        assert places[-1].entry is not None
        return places[-1].entry.name

    def ground_location(self, m: Mention) -> str:
        assert m.entry is not None
        if not m.entry.ambiguous:
            return m.entry.name
        rooms = [*self.modifier_rooms(m), *self.rooms]
        rooms += [self.st.last_room] if self.st.last_room else []
        for room in rooms:
            hits = [n for n in m.entry.names if self.lex.location_rooms.get(n) == room]
            if len(hits) == 1:
                return hits[0]
        raise self.error(
            f"{m.text!r} is ambiguous: it may be " + ", ".join(m.entry.names),
            f"say e.g. '{m.entry.names[0].replace('_', ' ')}'",
            m.col,
        )

    def modifier_rooms(self, m: Mention) -> list[str]:
        """Rooms that phrases modifying ``m`` point to ("the table next to the sofa")."""
        k = next((j for j, x in enumerate(self.c.mentions) if x is m), None)
        out: list[str] = []
        for x in self.c.mentions:
            if k is None or x.modifies != k or x.entry is None or x.entry.ambiguous:
                continue
            if x.entry.kind is EntryKind.ROOM:
                out.append(x.entry.name)
            elif x.entry.kind is EntryKind.LOCATION and x.entry.name in self.lex.location_rooms:
                out.append(self.lex.location_rooms[x.entry.name])
        return out

    def _example_location(self) -> str:
        locs = self.lex.by_kind[EntryKind.LOCATION]
        return locs[0].replace("_", " ") if locs else "table"

    def _category_hint(self, instance: str) -> str:
        return instance.rstrip("0123456789") or instance


def _is_place(m: Mention) -> bool:
    return m.entity_kind is not None and m.entity_kind.is_place


def _roles(clause: Clause) -> _Roles:
    """Sort a clause's mentions into roles by preposition and verb class."""
    vc = clause.verb_class
    r = _Roles()
    ms = clause.mentions
    put_places: list[Mention] = []
    for m in ms:
        kind = m.entity_kind
        if m.modifies is not None:
            head = ms[m.modifies]
            if head.entity_kind is EntryKind.PERSON and kind is not None and kind.is_place:
                if vc is VerbClass.FIND:
                    r.sources.append(m)  # "find alex in the bedroom": where to look
                else:
                    r.person_places[m.modifies] = m  # "give it to alex in the bedroom"
                continue
            if head.entity_kind is not None and head.entity_kind.is_place:
                if kind is EntryKind.ROOM or m.prep in NEAR_PREPS:
                    continue  # "the table in the kitchen", "the nightstand next to the bed"
        p = m.prep
        is_person = kind is EntryKind.PERSON
        if p is None or p == "for":
            if kind is not None and kind.is_place:
                if vc is VerbClass.FIND:
                    r.sources.append(m)
                elif vc in (VerbClass.GO, VerbClass.PUT):
                    r.goals.append(m)
                else:
                    r.objects.append(m)
            elif is_person and vc not in (VerbClass.FIND, VerbClass.GO):
                r.recipients.append(m)
            else:
                r.objects.append(m)
        elif p in SOURCE_PREPS:
            r.sources.append(m)
        elif p in GOAL_PREPS:
            r.goals.append(m)
        elif p in PLACE_PREPS:
            if vc is VerbClass.PUT:
                put_places.append(m)
            elif vc is VerbClass.GO:
                r.goals.append(m)
            else:
                r.sources.append(m)
    if put_places:
        if r.goals:
            r.sources.extend(put_places)
        else:
            r.goals.append(put_places[-1])
            r.sources.extend(put_places[:-1])
    return r
