"""The quicker spaCy pipeline of :mod:`homebot.language.nlp` analyses as spaCy's whole one does.

Start-up (#13): the pipeline is loaded without the saved tokenizer, without the
saved string store, and with the tokenizer's special cases added only when a
text can use them. Each test compares with spaCy's own, untouched pipeline or
tokenizer, on texts that exercise what was left out (contractions,
abbreviations, emoticons, odd spacing, words the commands never use), and checks
that what was left out really is left out (so the test fails if the shortcut
goes away or stops giving spaCy's answer).
"""

from __future__ import annotations

import functools
import itertools
from pathlib import Path
from typing import Any

import pytest
import yaml

from homebot.language.nlp import (
    MODEL_NAME,
    LazySpecialCases,
    analyse,
    import_spacy,
    load_model,
    make_lazy_tokenizer,
)

DATA = Path(__file__).parent / "data" / "language"

TRICKY = [
    "I'd like a cola, don't you think? It's 5 p.m. and Mr. Smith's cup isn't here :)",
    "Can't you bring me the Rubik's cube? I'll wait... e.g. at 3 a.m.",
    '"Bring me the apple", she said -- now!!!',
    "go to the kitchen;bring me a beer.Thanks",
    "You're gonna grab the cup, ain't ya? y'all're great",
    "Please take the U.S. flag from the desk (the left one) & put it on the shelf.",
    "bring me 2 apples & 3 beers @ the kitchen, ok? thx :-) <3",
    "Dr. Jones' cat's toy is on the 2nd shelf; it's 12:30, isn't it?",
    "I'm hungry - could u get me sth to eat plz",
    "do n't  split   me ,please .  ca n't you ?",
    "Who's there? What's that? Let's go. Shan't we? O'clock. We'd've gone.",
    "DON'T DROP IT!! Don't. dont. Dont drop the vase at 10a.m. or 10 a.m.",
    "visit https://example.com/robot?id=3 or mail jane@example.org, then bring the mug",
    "the Kejia robot's 5-DOF arm picks up the bottle (see Fig. 3, Sec. 2.1)",
]
"""Texts around the special cases and affix rules; the rest comes from the development set."""


@functools.cache
def _dev_commands(step: int) -> list[str]:
    """Every ``step``-th command of the development set."""
    texts: list[str] = []
    for name in ("generated.yaml", "paraphrases.yaml"):
        rows = yaml.load((DATA / name).read_text(encoding="utf-8"), Loader=_LOADER)
        texts += [str(r["text"]) for r in rows]
    return texts[::step]


_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _tokens(doc: Any) -> list[tuple[str, str, int]]:
    return [(t.text, t.whitespace_, t.idx) for t in doc]


@pytest.fixture(scope="module")
def spacy_mod() -> Any:
    return import_spacy()


def test_lazy_special_cases_tokenise_as_spacys_tokenizer(spacy_mod: Any) -> None:
    whole = spacy_mod.blank("en")  # spaCy's English tokenizer with all its special cases
    lazy = make_lazy_tokenizer(whole)
    assert isinstance(lazy, LazySpecialCases)
    assert len(whole.tokenizer.rules) > 1000
    assert lazy.tokenizer.rules == {}  # nothing added before a text needs it
    texts = TRICKY + _dev_commands(30)
    for text in itertools.chain(texts, reversed(texts)):  # cases added earlier stay right
        assert _tokens(lazy(text)) == _tokens(whole.tokenizer(text)), text
    added = len(lazy.tokenizer.rules)
    assert 0 < added < len(whole.tokenizer.rules) // 4  # only the cases these texts could use
    assert [_tokens(d) for d in lazy.pipe(TRICKY[:3])] == [
        _tokens(whole.tokenizer(t)) for t in TRICKY[:3]
    ]


def test_pipeline_analyses_as_the_whole_saved_pipeline(spacy_mod: Any) -> None:
    nlp = load_model()
    assert isinstance(nlp.tokenizer, LazySpecialCases)
    full = spacy_mod.load(MODEL_NAME)  # tokenizer, strings and every component read from disk
    assert len(nlp.vocab.strings) < len(full.vocab.strings) // 10  # the saved strings were not read
    for text in TRICKY + _dev_commands(30):
        got = [(t.text, t.lemma, t.pos, t.tag, t.dep, t.head, t.idx) for t in analyse(text)]
        assert got == _as_analysed(full(text)), text


def _as_analysed(doc: Any) -> list[tuple[str, str, str, str, str, int, int]]:
    """What :func:`analyse` gives for ``doc``: non-space tokens, heads counted among them."""
    tokens = [t for t in doc if not t.is_space]
    index = {t.i: k for k, t in enumerate(tokens)}
    return [
        (t.text, t.lemma_.lower(), t.pos_, t.tag_, t.dep_, index.get(t.head.i, k), t.idx)
        for k, t in enumerate(tokens)
    ]
