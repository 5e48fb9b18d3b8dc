"""Lines that are only chat, read as a person hears them.

"Thank you. Most efficient.", "Quiet night. Thanks, partner.", "Night night.": thanks or a
sign-off, and nothing of a route in any clause, is courtesy, whatever other words it holds
that the robot does not know. Asking "could you say it another way?" would be odd.

The line is read as typed: a word the typo corrector made a step of ("Thank you, young
fellow." -> "follow", "Takk!" -> "take") is not a step in a line of thanks, and "again"
beside thanks ("sorry again", "goodnight, again") repeats the thanks, not a route.
"""

from __future__ import annotations

from nlnav_cli.dialog.readers.shape.route_free import is_route_free, lead_off, says_a_step
from nlnav_cli.dialog.readers.shape.sentences import (
    sentences_of,
    split_clauses,
    typed_clauses_of,
    typed_symbols_of,
)
from nlnav_cli.dialog.wordsets import ChatWords, NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.text.lexicon import Lexicon

# What an unknown verb said to the robot is a remark with ("love you", "miss ya")
_ADDRESSED = frozenset({"you", "u", "ya", "yer", "yourself"})


def is_thanks(text: str, lex: Lexicon, cw: ChatWords, nw: NamingWords) -> bool:
    """Thanks or a sign-off, with no clause that says a step."""
    clauses = typed_clauses_of(text, lex)
    if not clauses:
        return False
    signed = [_signs_off(c, cw, nw) for c in clauses]  # "Good. Standing by."
    thanked = [
        off or any(s.text in cw.thanks_words for s in c)
        for c, off in zip(clauses, signed, strict=True)
    ]
    if not any(thanked):
        return False
    said = [  # "cheers, gotta dash", "end of the line": no step
        c for c, off in zip(clauses, signed, strict=True) if not off and not _leaving(c, cw)
    ]
    if not all(is_route_free(_unrepeated(c), lex, nw) or _states(c, lex, cw, nw) for c in said):
        return False
    return not any(
        _asks_to_do(c, nw) for c, thanks in zip(clauses, thanked, strict=True) if not thanks
    )


def _signs_off(clause: list[Sym], cw: ChatWords, nw: NamingWords) -> bool:
    """The clause, past its lead ("good", "ok"), is a sign-off of work done ("standing
    by", "job done", "end of the line")."""
    words = [s.text for s in clause]
    while words and words[0] in nw.lead:
        words = words[1:]
    return bool(words) and " ".join(words) in cw.sign_offs


def _states(clause: list[Sym], lex: Lexicon, cw: ChatWords, nw: NamingWords) -> bool:
    """ "all the lights worked", "smooth drive", "the tour went well": beside thanks, a
    clause led by what it is about (a noun, an adjective, a determiner), whose only route
    words are verbs, says how it went; an order leads with its verb ("drive on")."""
    body = lead_off(clause, lex, nw)
    if not body or any(s.text in cw.addressed for s in body):
        return False  # "you go ahead": said to the robot
    head = body[0]
    led = head.text in cw.statement_heads or (
        head.cls == "OTHER" and head.value in ("NOUN", "PROPN", "ADJ")
    )
    return led and not says_a_step([s for s in body if s.cls != "VERB"])


def _leaving(clause: list[Sym], cw: ChatWords) -> bool:
    """ "gotta dash", "must run now", "I have to head off": the speaker has to leave, said
    beside thanks; one verb of going after the obligation, nothing else but filler."""
    words = [s.text for s in clause]
    for lead in cw.leaving_leads:
        n = len(lead.split())
        if " ".join(words[:n]) != lead or n >= len(clause):
            continue
        verb, rest = clause[n], clause[n + 1 :]
        if (
            verb.cls == "VERB"
            and verb.value == "go"
            and all(s.text in cw.leaving_fillers for s in rest)
        ):
            return True
    return False


def _unrepeated(clause: list[Sym]) -> list[Sym]:
    """The clause without "again": in a line of thanks it says the thanks once more."""
    return [s for s in clause if s.cls != "REPEAT"]


def _asks_to_do(clause: list[Sym], nw: NamingWords) -> bool:
    """ "now moonwalk", "dance": a step the robot does not know, not a remark; an unknown
    verb said to the robot itself ("love you") is a remark."""
    first = clause[0]
    if first.text in nw.onward:
        return True
    said_to_you = len(clause) > 1 and clause[1].text in _ADDRESSED
    return first.cls == "OTHER" and first.value == "VERB" and not said_to_you


# What may be a place or a person's name in a remark: then it may be where to go ("Kitchen.")
_NAMING_CLASSES = frozenset({"ENTR", "PATH", "START"})


def is_remark(text: str, lex: Lexicon, nw: NamingWords, cw: ChatWords | None = None) -> bool:
    """A line that asks nothing of the robot and names nothing: "Have you found it? Oh,
    you cannot see, I suppose. Never mind." No clause holds a step, none starts with a
    verb the robot does not know (an order it cannot follow: "now moonwalk"), and no word
    could be a place's or a person's name ("Kitchen.", "Conference room. Now."), unless
    its clause states a fact (``cw``: "my cousin plays the cello"): a name with a verb
    after it is what the fact is about, not where to go. Asked about, its unknown words
    could not change a route, so it is answered, not asked."""
    sentences = sentences_of(typed_symbols_of(text, lex))
    if not sentences:
        return False
    asked = [body for body, end in sentences if end == "?" and _asks_after(body, lex, nw)]
    clauses = [c for body, _ in sentences if body not in asked for c in split_clauses(body)]
    for c in clauses:
        if cw is not None and states_a_fact(c, lex, cw, nw):
            continue
        if not is_route_free(c, lex, nw) or _asks_to_do(c, nw):
            return False
        if any(s.cls in _NAMING_CLASSES or (s.cls == "OTHER" and s.value in _NAMES) for s in c):
            return False
        if any(a.text in nw.whose and b.cls == "OTHER" for a, b in zip(c, c[1:], strict=False)):
            return False  # "the wibble": an article and a word, the shape of a name
    return True


_NAMES = frozenset({"NOUN", "PROPN"})
_ASKING = frozenset({"SCONJ", "ADV", "PRON", "ADP"})  # "how", "what", "hows"
_SUBJECT_MAX = 2  # "your day", "the new job"
_SUBJECTS = frozenset({"NOUN", "PROPN", "PRON", "ADJ"})


def _asks_after(body: list[Sym], lex: Lexicon, nw: NamingWords) -> bool:
    """ "How is your day going?", "is the party going well?", "how are things going?": a
    question about how something other than the robot goes, its subject after the
    question's link, its verb after the subject and at most a word of how after that.
    The going is the day's or the party's; it asks after them and sends the robot
    nowhere ("how do you go to the den?" is about the robot, and says where)."""
    said = lead_off(body, lex, nw)
    k = 1 if said and said[0].cls == "OTHER" and said[0].value in _ASKING else 0
    if k < len(said) and said[k].text in nw.links | nw.states:
        k += 1
    elif k == 0:
        return False  # neither a question word nor a link: no question's shape
    if k < len(said) and said[k].text in nw.whose:
        k += 1  # "your day", "the kids"
    start = k
    while (
        k < len(said)
        and k - start < _SUBJECT_MAX
        and said[k].text not in _ADDRESSED
        and (said[k].cls == "FILL" or (said[k].cls == "OTHER" and said[k].value in _SUBJECTS))
    ):
        k += 1
    if k == start or k >= len(said):
        return False
    verb = said[k]
    if not (verb.cls == "VERB" or (verb.cls == "OTHER" and verb.value == "VERB")):
        return False
    rest = said[k + 1 :]
    return len(rest) <= 1 and not says_a_step(rest)


_VERB_TAGS = frozenset({"VERB", "AUX"})
_SUBJECT_TAGS = frozenset({"NOUN", "PROPN", "PRON"})


def states_a_fact(clause: list[Sym], lex: Lexicon, cw: ChatWords, nw: NamingWords) -> bool:
    """ "she used to be a dancer", "the printer jammed": a clause led by its
    subject (a noun, a name, a pronoun, but not the robot's "you") with a verb after it,
    whose only route words are verbs. It says how things are; an order leads with its
    verb, and a place said as where to go has no verb ("Pantry. Now.")."""
    body = lead_off(clause, lex, nw)
    while (
        body
        and body[0].cls == "FILL"
        and not (body[0].text in cw.statement_heads or body[0].text in nw.subjects)
    ):
        body = body[1:]  # "honestly the kettle broke": a filler before the subject
    if len(body) < 2 or body[0].text in cw.addressed:
        return False
    head = body[0]
    if not (
        head.text in cw.statement_heads
        or head.text in nw.subjects - cw.addressed  # "she used to be a baker"
        or (head.cls == "OTHER" and head.value in _SUBJECT_TAGS)
    ):
        return False
    verbed = any(s.cls == "VERB" or (s.cls == "OTHER" and s.value in _VERB_TAGS) for s in body[1:])
    asked = any(
        b.cls == "VERB" and (a.text in nw.asks or a.text in cw.addressed)
        for a, b in zip(body, body[1:], strict=False)
    )  # "I've got a parcel, please take it there": an order said after the fact
    return verbed and not asked and not says_a_step([s for s in body if s.cls != "VERB"])
