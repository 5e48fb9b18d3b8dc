"""What the language layer makes of a line, for tests that pin it: its RCL as JSON and
its normalised words (one place for the helpers the language test files share)."""

from __future__ import annotations

from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import real_words, stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.rcl import queue_to_json


def rcl_of(text: str) -> list:
    return queue_to_json(parse(text).rcl)


def words_of(text: str) -> str:
    return " ".join(normalize(text, load_lexicon(), stop_words(), real_words()).words)
