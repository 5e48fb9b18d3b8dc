"""A line that only sends the robot back to a place it knows, however it is decorated.

"no, actually go to the front door again", "wait no, I meant the printer room. go back
there", "take my coat back to the entrance, where you started", "Where did you start
from? Go back there", "Go to the corner" (a place the person named "the corner"). The
parser reads such lines word by word and may find a step in "again", "back" or "front";
a person hears one destination. The line qualifies only when, once the known places it
mentions are set aside, nothing of a route is left in it (no side, count, end, distance):
then the destination is the known place said with the verb of going, or the start, or
the place a "there" in it points back to.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.dialog.readers.shape.pauses import without_pauses
from nlnav_cli.dialog.readers.shape.places import (
    PLACE_COMMANDS,
    places_gone_to,
    places_said,
    places_saved,
)
from nlnav_cli.dialog.readers.shape.route_free import is_route_free, lead_off
from nlnav_cli.dialog.readers.shape.sentences import clauses_of, symbols_of
from nlnav_cli.dialog.wordsets import GoingWords, NamingWords
from nlnav_cli.language.clauses.blocks import Sym, symbolize
from nlnav_cli.language.names import LEAD_FILLERS
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize

# What a line of going may hold besides the place: the verb, "back", "again", the start.
_STEP_CLASSES = frozenset({"SIDE", "ORD", "NEXT", "LAST", "END", "UNIT", "NUM", "BADNUM"})
_STEP_CLASSES |= {"PAST", "MULT", "JUNC", "BEND", "DIR", "CARD"}
_END = frozenset({".", "!", "?", ";"})


def mentions_of(
    syms: list[Sym], resolve: Callable[[str], str | None], gw: GoingWords
) -> list[tuple[int, int, str]]:
    """(first, last, known name) for each run of words that names a known place."""
    out: list[tuple[int, int, str]] = []
    k = 0
    while k < len(syms):
        hit = None
        before = syms[k - 1] if k > 0 else None
        if before is not None and before.cls == "OTHER":
            k += 1  # inside a longer name ("the art room"): not the known "room" of another
            continue
        for n in (4, 3, 2, 1):
            words = [s.text for s in syms[k : k + n] if s.cls != "SEP"]
            if len(words) < n or words[0] in gw.articles:
                continue
            if syms[k].cls in ("ENTR", "PATH") and not _sent_to(syms, k, gw):
                continue  # "the door" is no known "door", but "back to the entrance" is
            name = resolve(" ".join(words)) if words[-1] not in gw.articles else None
            if n == 1 and syms[k].cls in _STEP_CLASSES and name != words[0]:
                continue  # "go back to ...": a step word alone names no "back bedroom"
            if name is not None and name != "start":
                hit = (k, k + n - 1, name)
                break
        if hit is not None:
            out.append(hit)
            k = hit[1] + 1
        else:
            k += 1
    return out


def _sent_to(syms: list[Sym], k: int, gw: GoingWords) -> bool:
    """The word at ``k`` follows "to the" ("back to the entrance"): a place's noun said
    as where to go may be the name of a known place."""
    before = [s.text for s in syms[max(0, k - 2) : k]]
    return len(before) == 2 and before[0] in gw.toward and before[1] in gw.articles


def says_started(s: Sym, gw: GoingWords) -> bool:
    """ "where you started", "where did we begin": the start, however it is said."""
    return s.cls == "START" or s.text in gw.began


def _said_to(syms: list[Sym], mentions: list[tuple[int, int, str]], gw: GoingWords) -> str | None:
    """The one known place said after "to" in a line with no verb ("now to the lab",
    "and again to Jorge"): the going is understood; a question ("to the lab?") is not."""
    if len(mentions) != 1 or any(s.text == "?" for s in syms):
        return None
    first, _, name = mentions[0]
    before = [s.text for s in syms[max(0, first - 2) : first]]
    if before[-1:] and before[-1] in gw.articles:
        before = before[:-1]
    return name if before[-1:] and before[-1] in gw.toward else None


def _unknown_verb_to(
    syms: list[Sym], inside: set[int], mentions: list[tuple[int, int, str]], gw: GoingWords
) -> str | None:
    """The known place (or the start) of "steer for the den", "respawn at the start": one
    word the robot does not know leads the line, then a word of where to (``goal_words``)
    and the place, with nothing else but filler, "again" and stops. A person hears a verb
    of going they had not heard before; a question ("fancy the den?") sends nowhere."""
    if any(s.text == "?" for s in syms):
        return None
    said = [
        (j, s) for j, s in enumerate(syms) if j not in inside and s.cls not in ("SEP", "REPEAT")
    ]
    unknown = [j for j, s in said if s.cls == "OTHER"]
    if len(unknown) != 1 or any(s.cls not in ("OTHER", "FILL", "CTX", "START") for _, s in said):
        return None
    verb = unknown[0]
    if any(s.cls != "FILL" or s.text not in LEAD_FILLERS for j, s in said if j < verb):
        return None  # only "now", "please" before the verb
    after = [s for j, s in said if j > verb]
    if not after or after[0].text not in gw.toward | gw.goal_words:
        return None
    place = [s for s in after[1:] if s.text not in LEAD_FILLERS]  # "... the start please"
    if place and place[0].text in gw.articles:
        place = place[1:]
    starts = [s for s in place if says_started(s, gw)]
    if len(mentions) == 1 and not place and mentions[0][0] > verb:
        return mentions[0][2]  # the known place's words are set aside as a mention
    if not mentions and len(starts) == 1 and place == starts:
        return "start"
    return None


def without_going_leads(text: str, gw: GoingWords, parse_one: Callable[[str], ParseResult]) -> str:
    """The line without a lead word before a sentence that only goes somewhere ("That's
    the study. Right, back to the lounge please."): "right" there is no turn. A sentence
    whose rest is more than a going ("Right, then left.") keeps it."""
    out = []
    changed = False
    for sentence in _SENTENCE_END.split(text.strip()):
        head, sep, rest = sentence.partition(",")
        if not sep or head.strip().lower() not in gw.leads or not rest.strip():
            out.append(sentence)
            continue
        if [c.name for c in parse_one(rest).rcl] == ["go_to_location"]:
            out.append(rest.strip())
            changed = True
        else:
            out.append(sentence)
    return " ".join(out) if changed else text


def _without_lead(syms: list[Sym], gw: GoingWords) -> list[Sym]:
    """The line without a lead word said alone before a comma or a stop ("Right. Back
    where you started."): it says the person is getting on with it, not which way."""
    if len(syms) > 2 and syms[0].text in gw.leads and syms[1].cls == "SEP":
        return syms[2:]
    return syms


def going_to(
    text: str, lex: Lexicon, gw: GoingWords, resolve: Callable[[str], str | None]
) -> str | None:
    """The known place (or "start") a line only sends the robot to, else None. A going
    said with pauses ("go back... to where you started... please") is one going: the
    line is read again with its pauses joined when it is none as said."""
    said = _going_to(text, lex, gw, resolve)
    joined = without_pauses(text)
    if said is None and joined != text:
        return _going_to(joined, lex, gw, resolve)
    return said


def _going_to(
    text: str, lex: Lexicon, gw: GoingWords, resolve: Callable[[str], str | None]
) -> str | None:
    words = normalize(text, lex, stop_words(), real_words()).words
    if not words:
        return None
    syms = _without_lead(list(symbolize(analyse(tuple(words)), lex)), gw)
    mentions = mentions_of(syms, resolve, gw)
    inside = {j for first, last, _ in mentions for j in range(first, last + 1)}
    inside |= _negated(syms, gw)  # "back to the den, don't slow down": how, not a step
    rest = [(j, s) for j, s in enumerate(syms) if j not in inside]
    for j, s in rest:
        said_next = j + 1 in inside or (j + 2 in inside and syms[j + 1].text in gw.articles)
        texting_to = s.text == "2" and said_next  # "back 2 the front door"
        # "the front door": a name, when a known place or a noun follows "front"; "the
        # front, where you started": the start said by where it is
        after = syms[j + 1] if j + 1 < len(syms) else None
        noun = after is not None and (after.cls in ("ENTR", "PATH") or says_started(after, gw))
        front = s.text == "front" and (j + 1 in inside or noun)
        back = s.cls == "DIR" and s.value == "back"
        # "back down to the den", "over to the lab": how the going goes, not a step
        how = s.cls == "DIR" and after is not None and after.text in gw.toward
        # "back to the kitchen first, ...": an ordinal after the place, closing its
        # clause, says when; a count of doors comes before what it counts
        when = s.cls == "ORD" and j - 1 in inside and (after is None or after.cls == "SEP")
        if s.cls in _STEP_CLASSES and not (back or texting_to or front or how or when):
            return None
    verbs = [j for j, s in rest if s.cls == "VERB" or (s.cls == "DIR" and s.value == "back")]
    if not verbs and (toward := _said_to(syms, mentions, gw)) is not None:
        return toward  # "And again to Jorge, he forgot his phone.": no verb, one place
    if not verbs and (unheard := _unknown_verb_to(syms, inside, mentions, gw)) is not None:
        return unheard  # "Steer for the lower deck again.": a verb of going it never heard
    if not verbs:
        # "and finally where you started": the start said alone, nothing else but filler
        alone = all(s.cls in ("FILL", "SEP", "START") or says_started(s, gw) for _, s in rest)
        started = any(says_started(s, gw) for _, s in rest)
        asked = any(s.text == "?" for s in syms)  # "where you started?" is asked, not sent
        return "start" if alone and started and not mentions and not asked else None
    sentence_of = []
    n = 0
    for s in syms:
        sentence_of.append(n)
        if s.cls == "SEP" and s.text in _END:
            n += 1
    said = sentence_of[verbs[-1]]
    first_verb = min(j for j in verbs if sentence_of[j] == said)
    # the place gone to follows the verb: "Lily wants you to go ..." is not sent to Lily
    here = [
        m
        for m in mentions
        if sentence_of[m[0]] == said and m[0] > first_verb and not _carried(syms, m, lex, gw)
    ]
    if here:
        return here[-1][2]  # "go to the front door again"
    if any(says_started(s, gw) and sentence_of[j] == said for j, s in rest):
        return "start"  # "take my coat back to the entrance, where you started"
    if any(s.text in gw.back_to and sentence_of[j] == said for j, s in rest):
        before = [m for m in mentions if sentence_of[m[0]] < said]
        if before:
            return before[-1][2]  # "I meant the printer room. go back there"
        if any(says_started(s, gw) and sentence_of[j] < said for j, s in rest):
            return "start"  # "Where did you start from? Go back there."
    return None


def _negated(syms: list[Sym], gw: GoingWords) -> set[int]:
    """Where a clause led by a negation is ("don't slow down", "never stop"): beside a
    going it says how to go, not a step of it."""
    out: set[int] = set()
    start = 0
    for j, s in enumerate([*syms, Sym("SEP", ",", ",", -1)]):
        if s.cls != "SEP":
            continue
        clause = syms[start:j]
        head = [c.text for c in clause[:2]]
        if any(w in gw.negations for w in head):
            out |= set(range(start, j))
        start = j + 1
    return out


def _carried(syms: list[Sym], mention: tuple[int, int, str], lex: Lexicon, gw: GoingWords) -> bool:
    """ "bring this lead to Marta" beside a known "lead corner": the words an errand verb
    carries "to" somewhere are the thing, not where to go (the place follows the "to")."""
    first, last, _ = mention
    verb = next((s for s in reversed(syms[:first]) if s.cls == "VERB"), None)
    after = syms[last + 1] if last + 1 < len(syms) else None
    return (
        verb is not None
        and verb.text in lex.errand_verbs
        and after is not None
        and after.text in gw.toward
    )


_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")


def going_sentence(
    text: str, lex: Lexicon, nw: NamingWords, parse_one: Callable[[str], ParseResult]
) -> ParseResult | None:
    """ "Please go to my room. Sorry to trouble you.": one sentence sends the robot to a
    place, and every other sentence says nothing of a route; that sentence's parse is the
    line's (the parser may read a step into an aside: "trouble" as "travel"). A sentence
    the parser finds nothing to do in ("Hello again.") is an aside too."""
    sentences = [s for s in _SENTENCE_END.split(text.strip()) if s.strip()]
    if len(sentences) < 2:
        return None
    found = None
    for sentence in sentences:
        clauses = clauses_of(sentence, lex)
        if all(is_route_free(c, lex, nw) for c in clauses):
            continue
        one = parse_one(sentence)
        if not one.rcl:
            continue  # "Hello again.": nothing to do in it either
        if found is not None or [c.name for c in one.rcl] != ["go_to_location"]:
            return None
        found = one
    return found


_CLAUSE_END = re.compile(r"([,;:.!?]+|\.\.\.|\s[-\u2013\u2014]\s)")


def without_statements(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    gw: GoingWords,
    nw: NamingWords,
    known: Callable[[str], str | None],
    parse_one: Callable[[str], ParseResult],
) -> ParseResult | None:
    """The going of a line that sends the robot to a known place and tells it why: "back
    to the lab, I left my keys there", "Take her cup back to her room, she left it in here
    again.", "Oh, he won't go without his ball. Go back to the den." A clause whose subject
    is the speaker or someone else ("I", "she", "they") and that does not speak to the
    robot says what happened, not what to do; the parser may still read a step in it
    ("left" as the side). The line without such clauses is read again; it is the line's
    when it goes to the same known places, keeps every place, and is understood in full."""
    goes = places_gone_to(parsed.rcl)
    if not goes or not all(known(p) for p in goes):
        return None
    if all(c.name in PLACE_COMMANDS for c in parsed.rcl):
        return None  # nothing but the going: nothing to set aside
    pieces = _CLAUSE_END.split(text)
    kept: list[str] = []
    dropped = False
    for k in range(0, len(pieces), 2):
        piece, mark = pieces[k], pieces[k + 1] if k + 1 < len(pieces) else ""
        if _tells(piece, lex, gw, nw):
            dropped = True
            if kept and mark.strip() in (".", "!", "?") and kept[-1].strip() == ",":
                kept[-1] = mark  # "back to the lab, I left it there." ends the sentence
            continue
        kept.extend([piece, mark])
    if not dropped:
        return None
    rest = "".join(kept).strip(" ,;:-")
    if not rest:
        return None
    again = parse_one(rest)
    if not again.rcl or again.unknown or not again.understood or again.notes:
        return None
    if places_said(again.rcl) != places_said(parsed.rcl):
        return None
    return again


def _tells(piece: str, lex: Lexicon, gw: GoingWords, nw: NamingWords) -> bool:
    """ "I left my keys there", "she left it in here again": said of the speaker or someone
    else, with nothing in it said to the robot."""
    syms = symbols_of(piece, lex)
    body = lead_off(syms, lex, nw) if syms else []
    if not body or body[0].text not in gw.tellers:
        return False
    return not any(s.text in gw.addressed for s in body)


_REASON = re.compile(r"\b([\w']+)\s+")
_OWNERS = frozenset({"the", "a", "an", "my", "our", "his", "her", "their", "your"})
_COUNTS = frozenset({"SIDE", "ORD", "NEXT", "LAST", "END", "UNIT", "NUM", "CARD", "BADNUM"})


def without_reasons(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    gw: GoingWords,
    known: Callable[[str], str | None],
    parse_one: Callable[[str], ParseResult],
) -> ParseResult | None:
    """The going of a line that sends the robot to a known place and says when or why,
    in a clause about someone else: "now get back to my room before the landlord sees
    you", "to the den please, because Mum wants it". The clause, from its "before" or
    "because" to the clause's end, is set aside; the line without it is read again and is
    the line's when it goes to as many places, all known, and is understood in full (the
    parser may read the clause into the name: "the den while the kettle boils")."""
    goes = places_gone_to(parsed.rcl)
    if not goes:
        return None
    if (
        all(known(p) for p in goes)
        and not parsed.unknown
        and parsed.understood
        and all(c.name in PLACE_COMMANDS for c in parsed.rcl)
    ):
        return None  # the going was read whole: nothing to set aside
    cut = _reason_clause(text, lex, gw)
    if cut is None:
        return None
    rest = (text[: cut[0]] + text[cut[1] :]).strip(" ,;:-")
    again = parse_one(rest) if rest else None
    if again is None or not again.rcl or again.unknown or not again.understood or again.notes:
        return None
    went = places_gone_to(again.rcl)
    saves = places_saved(again.rcl)
    if (
        len(went) != len(goes)
        or not all(known(p) for p in went)
        or len(went) + len(saves) != len(again.rcl)
        or saves != places_saved(parsed.rcl)
    ):
        return None  # "the den while the kettle boils" read as one name goes to the den
    return again


def _reason_clause(text: str, lex: Lexicon, gw: GoingWords) -> tuple[int, int] | None:
    """Where a clause of when or why starts and ends in ``text``: a word of ``reasons``
    after some other words, then a subject that is not the robot ("the landlord", "she",
    "Mum") and more words, with no side, count or end among them."""
    for m in _REASON.finditer(text):
        if m.group(1).lower() not in gw.reasons or not text[: m.start()].strip():
            continue
        end = _CLAUSE_END.search(text, m.end())
        stop = end.start() if end is not None else len(text)
        syms = symbols_of(text[m.end() : stop], lex)
        if _someone_does(syms, gw):
            return m.start(), stop
    return None


def _someone_does(syms: list[Sym], gw: GoingWords) -> bool:
    """ "the landlord sees you", "she wants it", "Mum gets home": a subject other than the
    robot, then what they do; nothing of a route in it."""
    if len(syms) < 2 or any(s.cls in _COUNTS for s in syms):
        return False
    k = 1 if syms[0].text in _OWNERS else 0
    head = syms[k] if k < len(syms) else None
    if head is None or head.text in gw.addressed:
        return False
    subject = head.text in gw.tellers or (
        head.cls == "OTHER" and head.value in ("NOUN", "PROPN", "PRON")
    )
    return subject and k + 1 < len(syms) and syms[k + 1].cls != "SEP"
