"""``parse_command``: a spoken command → action frames, grounded in one world.

The pipeline follows the paper's NLP module (parse → semantic analysis);
goal generation is :mod:`homebot.tasks`' job:

1. mend crowd text (typos of the home's names, spaces, punctuation;
   :mod:`.normalise`) and strip the polite wrapper ("could you please");
2. tokenise, tag and dependency-parse with spaCy (:mod:`.nlp`);
3. find the world's names with the lexicon's phrase matcher and split the
   command into clauses at its verbs (:mod:`.clauses`);
4. sort mentions into roles and build frames (:mod:`.semantics`).

Every problem with the text is an :class:`~homebot.errors.InputError` that
names the column and, for an unknown word, offers a "did you mean".
"""

from __future__ import annotations

import weakref

from homebot.errors import InputError, UnknownNameError
from homebot.language.clauses import Where, split_clauses
from homebot.language.frames import Frame
from homebot.language.lexicon import EntryKind, Lexicon
from homebot.language.nlp import analyse
from homebot.language.normalise import corrector_words, normalise
from homebot.language.semantics import build_frames
from homebot.language.vocab import (
    CLOSED_WORDS,
    DESIRE_VERB,
    desire_opening,
    named_person_spans,
    strip_wrapper,
)
from homebot.world.model import World

__all__ = ["parse_command", "lexicon_for"]

_LEXICONS: weakref.WeakKeyDictionary[World, Lexicon] = weakref.WeakKeyDictionary()
_CORRECTORS: weakref.WeakKeyDictionary[World, tuple[frozenset[str], dict[str, str]]] = (
    weakref.WeakKeyDictionary()
)


def lexicon_for(world: World) -> Lexicon:
    """The lexicon of ``world``, built once per world object and cached weakly."""
    try:
        return _LEXICONS[world]
    except (KeyError, TypeError):
        pass
    lex = Lexicon.from_world(world)
    try:
        _LEXICONS[world] = lex
    except TypeError:  # pragma: no cover - an unhashable world
        pass
    return lex


def parse_command(text: str, world: World, *, speaker: str | None = None) -> list[Frame]:
    """Parse a command into action frames grounded in ``world``'s names.

    Args:
        text: the command, e.g. ``"Bring a beer from the kitchen for me"``.
        world: the world whose rooms, furniture, objects, categories and
            people the command may name.
        speaker: who "me" is; defaults to ``world.speaker``.

    Returns:
        The frames in the order the command gives them, e.g.
        ``[action(robot, get, beer, kitchen, jamie), number(1, beer)]``.

    Raises:
        InputError: empty text, no command verb, an unknown word (with a
            "did you mean"), an ambiguous name, or a role the command leaves
            unfillable ("put the cup" — where?).
    """
    if not isinstance(text, str):
        raise InputError("command", f"expected text, got {type(text).__name__}")
    where = Where(text)
    lexicon = lexicon_for(world)
    who = _speaker(speaker, world, lexicon)
    if not text.strip():
        raise InputError(where.at(0), "empty command", "say e.g. 'bring me a coke'")
    known, targets = _corrector(world, lexicon)
    norm = normalise(text, 0, lexicon, known, targets)
    offset = strip_wrapper(norm.text)
    body, cols = norm.text[offset:], norm.cols[offset:]
    wish = desire_opening(body)
    if wish and body[wish:].strip():  # "I'd like a cola": "bring me a cola", same columns
        body = DESIRE_VERB + body[wish:]
        cols = (cols[0],) * len(DESIRE_VERB) + cols[wish:]
    for a, b in reversed(named_person_spans(body)):  # "the person named Paris": Paris
        body, cols = body[:a] + body[b:], cols[:a] + cols[b:]
    if not body.strip():
        raise InputError(
            where.at(norm.cols[offset]), "no command after the polite words", "add a verb"
        )
    tokens = analyse(body, cols=cols)
    clauses = split_clauses(tokens, lexicon, where)
    return build_frames(clauses, lexicon, who, where)


def _corrector(world: World, lexicon: Lexicon) -> tuple[frozenset[str], dict[str, str]]:
    """The typo corrector's vocabulary of ``world``, built once per world object."""
    try:
        return _CORRECTORS[world]
    except (KeyError, TypeError):
        pass
    vocab = corrector_words(lexicon, CLOSED_WORDS)
    try:
        _CORRECTORS[world] = vocab
    except TypeError:  # pragma: no cover - an unhashable world
        pass
    return vocab


def _speaker(speaker: str | None, world: World, lexicon: Lexicon) -> str | None:
    name = speaker if speaker is not None else (world.speaker or None)
    if name is None:
        return None
    people = lexicon.names([EntryKind.PERSON])
    if name not in people:
        where = "speaker" if speaker is not None else f"world {world.name!r}: speaker"
        raise UnknownNameError(where, "person", name, people)
    return name
