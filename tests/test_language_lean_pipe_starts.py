"""The lean runner skips the attribute ruler's multi-token Matcher on a doc where no token
meets what the first token of any of its patterns needs: on such a doc it finds nothing."""

from __future__ import annotations

from spacy.tokens import Doc

from nlnav_cli.language.text.lean_pipe import LeanPipeline, _first_tokens
from nlnav_cli.language.text.nlp import get_nlp

LINES = [
    ("gon", "na", "go", "left", "and", "let", "'s", "see"),
    ("you", "ai", "n't", "got", "ta", "turn", "right"),
    ("y'", "all", "go", "left"),
    ("y", "all", "c'm", "on"),
    ("there", "is", "a", "door", "on", "the", "left"),
    ("go", "down", "the", "hall", "and", "take", "the", "second", "left"),
    ("Let", "us", "go", "GON", "na"),
    ("turn", "right", "at", "the", "end"),
]


def test_a_pattern_with_an_operator_or_another_first_key_skips_nothing() -> None:
    nlp = get_nlp()
    assert _first_tokens(nlp, [[{"LOWER": "a", "OP": "?"}, {"LOWER": "b"}]]) is None
    assert _first_tokens(nlp, [[{"ORTH": "a"}, {"LOWER": "b"}]]) is None
    assert _first_tokens(nlp, [[{"LOWER": {"NOT_IN": ["a"]}}, {"LOWER": "b"}]]) is None
    got = _first_tokens(nlp, [[{"LOWER": "a"}, {"LOWER": "b"}], [{"DEP": "expl"}, {}]])
    assert got is not None and got[0] == {nlp.vocab.strings["a"]}


def test_a_skipped_doc_has_no_multi_token_match() -> None:
    nlp = get_nlp()
    lean = LeanPipeline(nlp)
    assert lean._starts is not None  # the installed model's patterns are all of that form
    starts = 0
    for words in LINES:
        doc = Doc(nlp.vocab, words=list(words))
        x = lean.tensor(doc)  # tagged as __call__ does, before the ruler matches
        w, b = lean._softmax
        lean._tagger.set_annotations([doc], [lean._ops.affine(x, w, b).argmax(axis=1)])
        found = list(lean._multi(doc, allow_missing=True))
        if lean._could_start(doc):
            starts += 1
        else:
            assert found == [], words
    assert 0 < starts < len(LINES)
