"""The lexicon as a frozen value, loaded once from ``data/lexicon.json``.

Every word class the parser knows lives in that file, so growing the
vocabulary never means touching code. Phrases are stored as token tuples so
they can be matched against the token stream directly.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from nlnav_cli.language.text.inflect import verb_forms
from nlnav_cli.paths import DATA_DIR

LEXICON_PATH = DATA_DIR / "lexicon.json"

Phrase = tuple[str, ...]


def _phrases(items: list[str]) -> tuple[Phrase, ...]:
    """Longest first, so "go back to" wins over "go to"."""
    return tuple(sorted((tuple(p.split()) for p in items), key=len, reverse=True))


@dataclass(frozen=True)
class RouteRules:
    """The route-level choices of ``to_rcl``, kept as data (see lexicon.json)."""

    in_place_turn_first: bool = True
    in_place_turn_after_measured_drive: bool = True
    in_place_turn_after_exit: bool = True
    final_drive_in_hall: str = "go_down_hall"  # or "move_forward"
    hall_then_loose_turn: str = "down_hall_turn"  # or "count"
    exit_room: str = "first"  # or "never"
    pass_other_side: bool = True
    cross_junction: str = "emit"  # or "absorb"
    count_kinds: bool = True


@dataclass(frozen=True)
class Lexicon:
    max_chars: int
    max_count: int
    max_commands: int
    rewrites: tuple[tuple[Phrase, Phrase], ...]
    contractions: dict[str, str]
    abbreviations: dict[str, str]
    verbs: dict[str, str]
    directions: dict[str, str]
    plural_sides: frozenset[str]
    ordinals: dict[str, int]
    cardinals: dict[str, int]
    indefinite: frozenset[str]
    next_words: frozenset[str]
    last_words: frozenset[str]
    multipliers: dict[str, int]
    repeat_words: frozenset[str]
    after_words: frozenset[str]
    entrance_nouns: frozenset[str]
    path_nouns: frozenset[str]
    end_words: frozenset[str]
    units: dict[str, float]
    separators: frozenset[str]
    context_words: frozenset[str]
    fillers: frozenset[str]
    arrival_prefixes: tuple[Phrase, ...]
    goto_prefixes: tuple[Phrase, ...]
    goto_open_prefixes: frozenset[Phrase]
    purpose_prefixes: tuple[Phrase, ...]
    narration_prefixes: tuple[Phrase, ...]
    mention_prefixes: tuple[Phrase, ...]
    reference_words: frozenset[str]
    correction_prefixes: tuple[Phrase, ...]
    start_names: frozenset[str]
    place_nouns: frozenset[str]
    goto_place_nouns: frozenset[str]
    name_stopwords: frozenset[str]
    typo_targets: tuple[str, ...]
    typo_protected: frozenset[str]
    route_rules: RouteRules
    condition_openers: tuple[Phrase, ...] = ()
    arrival_view_openers: tuple[Phrase, ...] = ()  # "once you're in, ...": the room seen
    item_labels: frozenset[str] = frozenset()  # "Step 1 (orientation): ...": no count
    time_units: frozenset[str] = frozenset()  # "drive about four seconds": no count
    unit_words: frozenset[str] = frozenset()  # the units and their short forms ("m", "ft")
    guard_phrases: tuple[Phrase, ...] = ()
    recovery_phrases: tuple[Phrase, ...] = ()
    check_phrases: tuple[Phrase, ...] = ()  # "... you're on track": a check, no step
    restatement_openers: tuple[Phrase, ...] = ()
    confirm_phrases: tuple[Phrase, ...] = ()
    bend_nouns: frozenset[str] = frozenset()
    bend_verbs: frozenset[str] = frozenset()
    junction_nouns: frozenset[str] = frozenset()
    door_nouns: frozenset[str] = frozenset()
    opening_nouns: frozenset[str] = frozenset()
    branch_words: frozenset[str] = frozenset()
    wide_words: frozenset[str] = frozenset()
    furniture_nouns: frozenset[str] = frozenset()
    errand_verbs: frozenset[str] = frozenset()
    person_words: frozenset[str] = frozenset()
    compass_words: frozenset[str] = frozenset()
    courtesy_words: frozenset[str] = frozenset()
    approach_words: frozenset[str] = frozenset()
    position_nouns: frozenset[str] = frozenset()
    wall_guides: frozenset[str] = frozenset()  # "keep your right hand on the wall": how to go
    let_pass: frozenset[str] = frozenset()  # "let the first door go by": pass it
    small_talk_openers: frozenset[str] = frozenset()  # "how is your day going?"
    titles: dict[str, str] = field(default_factory=dict)  # "Dr. Okafor": a person
    arriving_openers: frozenset[str] = frozenset()  # "upon reaching the hallway"
    arriving_verbs: frozenset[str] = frozenset()
    typo_slots: tuple[dict[str, frozenset[str]], ...] = ()
    sound_alikes: dict[str, str] = field(default_factory=dict)
    dialect_spellings: dict[str, str] = field(default_factory=dict)  # "de door": the door
    dialect_ones: dict[str, str] = field(default_factory=dict)  # "the next een": the next one
    r_less_endings: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "doah": door
    reduced_clusters: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "lef": left
    vowel_spellings: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "aht": out
    elided_articles: tuple[str, ...] = ()  # "t'end": the end
    personal_places: frozenset[str] = frozenset()
    affirmations: frozenset[str] = frozenset()
    summary_marks: tuple[str, ...] = ()  # "In short: ...": the route again, in short
    end_marks: tuple[str, ...] = ()  # "Details:", "Edit:": where a summary stops
    clock_hours: dict[str, str] = field(default_factory=dict)  # "at 9 o'clock": left
    symbol_words: dict[str, str] = field(default_factory=dict)  # "on ur ⬅️": left
    noun_forms: dict[str, str] = field(default_factory=dict)  # "to the cross": crossing
    watch_words: frozenset[str] = frozenset()  # "look at the right side": where to look
    hesitations: frozenset[str] = frozenset()  # "eh no sorry, left": sounds before a fix
    owner_before: frozenset[str] = frozenset()  # "on its right": "its" is "the", no "it is"

    def known_word(self, word: str) -> bool:
        """True when the word already has a meaning here (never typo-correct it)."""
        return (
            word in self.verbs
            or word in self.directions
            or word in self.ordinals
            or word in self.cardinals
            or word in self.indefinite
            or word in self.next_words
            or word in self.last_words
            or word in self.entrance_nouns
            or word in self.path_nouns
            or word in self.end_words
            or word in self.units
            or word in self.separators
            or word in self.context_words
            or word in self.fillers
            or word in self.multipliers
            or word in self.repeat_words
            or word in self.start_names
            or word in self.bend_nouns
            or word in self.junction_nouns
        )


def _inflected(
    rewrites: list[tuple[Phrase, Phrase]], verbs: dict[str, str], irregular: dict[str, list[str]]
) -> list[tuple[Phrase, Phrase]]:
    """The rewrites led by a verb, also under the verb's -ing and past forms ("going out of
    the kitchen" is "go out of"); a phrase the file spells out itself keeps its own rewrite."""
    past = {k: tuple(v) for k, v in irregular.items() if not k.startswith("_")}
    have = {src for src, _ in rewrites}
    extra = [
        ((form, *src[1:]), dst)
        for src, dst in rewrites
        if len(src) > 1 and src[0] in verbs
        for form in sorted(verb_forms(src[0], past))
        if (form, *src[1:]) not in have
    ]
    return sorted([*rewrites, *extra], key=lambda kv: len(kv[0]), reverse=True)


def load_lexicon_file(path: Path) -> Lexicon:
    raw = json.loads(path.read_text(encoding="utf-8"))
    rewrites = sorted(
        ((tuple(k.split()), tuple(v.split())) for k, v in raw["rewrites"].items() if k[0] != "_"),
        key=lambda kv: len(kv[0]),
        reverse=True,
    )
    verbs = {k: v for k, v in raw["verbs"].items() if not k.startswith("_")}
    rewrites = _inflected(rewrites, verbs, raw.get("irregular_past", {}))
    return Lexicon(
        max_chars=int(raw["max_chars"]),
        max_count=int(raw["max_count"]),
        max_commands=int(raw["max_commands"]),
        rewrites=tuple(rewrites),
        contractions=dict(raw["contractions"]),
        abbreviations=dict(raw["abbreviations"]),
        dialect_spellings=_entries(raw, "dialect_spellings"),
        dialect_ones=_entries(raw, "dialect_ones"),
        verbs=verbs,
        directions=dict(raw["directions"]),
        plural_sides=frozenset(raw["plural_sides"]),
        ordinals={k: int(v) for k, v in raw["ordinals"].items()},
        cardinals={k: int(v) for k, v in raw["cardinals"].items()},
        indefinite=frozenset(raw["indefinite"]),
        next_words=frozenset(raw["next_words"]),
        last_words=frozenset(raw["last_words"]),
        multipliers={k: int(v) for k, v in raw["multipliers"].items()},
        repeat_words=frozenset(raw["repeat_words"]),
        after_words=frozenset(raw["after_words"]),
        entrance_nouns=frozenset(raw["entrance_nouns"]),
        path_nouns=frozenset(raw["path_nouns"]),
        end_words=frozenset(raw["end_words"]),
        units={k: float(v) for k, v in raw["units"].items()},
        separators=frozenset(raw["separators"]),
        context_words=frozenset(raw["context_words"]),
        fillers=frozenset(raw["fillers"]),
        arrival_prefixes=_phrases(raw["arrival_prefixes"]),
        goto_prefixes=_phrases(raw["goto_prefixes"]),
        goto_open_prefixes=frozenset(tuple(p.split()) for p in raw["goto_open_prefixes"]),
        purpose_prefixes=_phrases(raw["purpose_prefixes"]),
        narration_prefixes=_phrases(raw["narration_prefixes"]),
        mention_prefixes=_phrases(raw["mention_prefixes"]),
        reference_words=frozenset(raw["reference_words"]),
        correction_prefixes=_phrases(raw["correction_prefixes"]),
        start_names=frozenset(raw["start_names"]),
        place_nouns=frozenset(raw.get("place_nouns", ())),
        goto_place_nouns=frozenset(raw.get("goto_place_nouns", ())),
        name_stopwords=frozenset(raw["name_stopwords"]),
        typo_targets=tuple(dict.fromkeys(raw["typo_targets"])),
        typo_protected=frozenset(raw["typo_protected"]),
        condition_openers=_phrases(raw.get("condition_openers", [])),
        arrival_view_openers=_phrases(raw.get("arrival_view_openers", [])),
        item_labels=frozenset(raw.get("item_labels", ())),
        time_units=frozenset(raw.get("time_units", ())),
        unit_words=frozenset(raw["units"]) | _short_units(raw["abbreviations"], raw["units"]),
        guard_phrases=_phrases(raw.get("guard_phrases", [])),
        recovery_phrases=_phrases(raw.get("recovery_phrases", [])),
        check_phrases=_phrases(raw.get("check_phrases", [])),
        restatement_openers=_phrases(raw.get("restatement_openers", [])),
        confirm_phrases=_phrases(raw.get("confirm_phrases", [])),
        bend_nouns=frozenset(raw.get("bend_nouns", ())),
        bend_verbs=frozenset(raw.get("bend_verbs", ())),
        junction_nouns=frozenset(raw.get("junction_nouns", ())),
        door_nouns=frozenset(raw.get("door_nouns", ())),
        opening_nouns=frozenset(raw.get("opening_nouns", ())),
        branch_words=frozenset(raw.get("branch_words", ())),
        wide_words=frozenset(raw.get("wide_words", ())),
        furniture_nouns=frozenset(raw.get("furniture_nouns", ())),
        errand_verbs=frozenset(raw.get("errand_verbs", ())),
        person_words=frozenset(raw.get("person_words", ())),
        compass_words=frozenset(raw.get("compass_words", ())),
        courtesy_words=frozenset(raw.get("courtesy_words", ())),
        approach_words=frozenset(raw.get("approach_words", ())),
        position_nouns=frozenset(raw.get("position_nouns", ())),
        wall_guides=frozenset(raw.get("wall_guides", ())),
        let_pass=frozenset(raw.get("let_pass", ())),
        small_talk_openers=frozenset(raw.get("small_talk_openers", ())),
        titles=dict(raw.get("titles", {})),
        arriving_openers=frozenset(raw.get("arriving_openers", ())),
        arriving_verbs=frozenset(raw.get("arriving_verbs", ())),
        personal_places=frozenset(raw.get("personal_places", ())),
        affirmations=frozenset(raw.get("affirmations", ())),
        summary_marks=tuple(raw.get("summary_marks", ())),
        end_marks=tuple(raw.get("end_marks", ())),
        clock_hours=_entries(raw, "clock_hours"),
        symbol_words=_entries(raw, "symbol_words"),
        noun_forms=_entries(raw, "noun_forms"),
        watch_words=frozenset(raw.get("watch_words", ())),
        hesitations=frozenset(raw.get("hesitations", ())),
        owner_before=frozenset(raw.get("owner_before", ())),
        sound_alikes=_entries(raw, "sound_alikes"),
        r_less_endings={k: tuple(v) for k, v in _entries(raw, "r_less_endings").items()},
        reduced_clusters={k: tuple(v) for k, v in _entries(raw, "reduced_clusters").items()},
        vowel_spellings={k: tuple(v) for k, v in _entries(raw, "vowel_spellings").items()},
        elided_articles=tuple(raw.get("elided_articles", ())),
        typo_slots=tuple(
            {k: frozenset(v) for k, v in slot.items() if not k.startswith("_")}
            for slot in raw.get("typo_slots", ())
        ),
        route_rules=RouteRules(
            **{k: v for k, v in raw.get("route_rules", {}).items() if not k.startswith("_")}
        ),
    )


def _short_units(abbreviations: dict[str, str], units: dict[str, float]) -> frozenset[str]:
    """ "m", "ft": the short forms typed for a unit ("approx. 2.5 m")."""
    return frozenset(a for a, w in abbreviations.items() if w in units)


def _entries(raw: dict, key: str) -> dict:
    """A section of word -> meaning, without its "_about" notes."""
    return {k: v for k, v in raw.get(key, {}).items() if not k.startswith("_")}


@lru_cache(maxsize=4)
def load_lexicon(path: Path = LEXICON_PATH) -> Lexicon:
    return load_lexicon_file(path)
