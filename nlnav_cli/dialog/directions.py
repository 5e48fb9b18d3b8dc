"""A line of directions: parse it, read it as the dialog hears it, then act or ask.

The parser gives frames and a queue. The dialog reads the line again as a person would:
a line that only names the place here (readers/namings/), or only sends the robot to a
known place (readers/goings/), an answer to its own question, chat, thanks. Then it asks
about a place it does not know, asks before a queue it only partly understood, or drives.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog import outcome
from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.pending import AwaitingConfirm, AwaitingPlace, pending_place
from nlnav_cli.dialog.places import aliases
from nlnav_cli.dialog.places.kb import KbNotice
from nlnav_cli.dialog.places.restated import restated
from nlnav_cli.dialog.places.taken_back import forget_here
from nlnav_cli.dialog.places.typed_names import as_typed, names_as_typed
from nlnav_cli.dialog.readers.goings.bare import bare_going
from nlnav_cli.dialog.readers.goings.going import (
    without_going_leads,
)
from nlnav_cli.dialog.readers.goings.there import only_going_there
from nlnav_cli.dialog.readers.namings.named_first import with_names_kept
from nlnav_cli.dialog.readers.namings.naming import naming_of, taken_back_of
from nlnav_cli.dialog.readers.namings.renaming import renamed_in
from nlnav_cli.dialog.readers.people.owners import owner_after
from nlnav_cli.dialog.readers.people.persons import (
    a_place,
    described,
    is_counted,
    person_asked,
    person_is_at,
    says_a_person,
    their_room,
)
from nlnav_cli.dialog.readers.shape.leads import without_first_lead
from nlnav_cli.dialog.readers.shape.pauses import heard
from nlnav_cli.dialog.readers.shape.route_free import is_route_free
from nlnav_cli.dialog.readers.shape.sentences import clauses_of, symbols_of
from nlnav_cli.dialog.readers.talk.chat import is_remark, is_thanks
from nlnav_cli.dialog.reading import START, read_as_said, without_asides_and_ways
from nlnav_cli.dialog.reply import Kind, Plan
from nlnav_cli.dialog.robot.driving import drive_plan, rcl_json
from nlnav_cli.dialog.words import answer_of, default_words, quote_words
from nlnav_cli.dialog.wordsets import AliasWords
from nlnav_cli.language.parser import parse, place_answer
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def directions(session: Session, line: str, text: str) -> Plan:
    """The plan for a line that is neither a meta-command nor a yes/no answer."""
    told: list[KbNotice] = []
    known = session.kb.names()
    text = heard(text, lambda s: parse(s, known_places=known))  # "can you... go to the... x"
    words = session.words  # "That's the study. Right, back to the lounge.": no turn right
    text = without_first_lead(  # "right mate, straight up the hall ...", "Hi! Right, ..."
        text, words.going, lambda s: parse(s, known_places=known)
    )
    text = without_going_leads(text, words.going, lambda s: parse(s, known_places=known))
    renamed, rest = _renamed(session, text, told)
    if renamed and _says_nothing_else(rest):  # "The den is going to be the music room now."
        session.kb.notices.extend(told)
        msg = " ".join(n.text() for n in session.kb.take_notices())
        return Plan(session.reply(line, Kind.ANSWER, msg, **_empty_base()))
    plan = _read(session, line, rest if renamed else text, told)
    session.kb.notices.extend(told)  # "I've forgotten the kitchen": said with the outcome
    return plan


def _read(session: Session, line: str, text: str, told: list[KbNotice]) -> Plan:
    lex = load_lexicon()
    words = session.words
    titles, aw = lex.person_words, words.aliases
    kb = session.kb

    def resolve(name: str) -> str | None:
        return aliases.resolve(name, kb.names(), titles, aw)

    def same(name: str, place: str) -> bool:
        return name == place or aliases.same_place(place, [name], titles, aw)

    parsed = parse(text, known_places=kb.names())
    asked_of = session.pending
    if isinstance(asked_of, AwaitingPlace) and says_a_person(text, lex, words.persons):
        session.persons.add(asked_of.place)  # "Where is the dev?" "She's in the last room."
    person = person_asked(session)
    located = described(text, person, lex, words.persons, titles) if person else None
    if (
        person is not None
        and located is not None
        and located[1].strip()
        and only_going_there(located[1], lex, words.going)
    ):  # "Karim is in the room where you started, go back there": where he is, no way
        return person_is_at(session, line, person, resolve(located[0]) or located[0], _empty_base())
    if located is not None and located[1].strip():
        # "He's in the back room. Up the hall, ...": the way there follows where he is. A
        # place said with a side or a count ("in the third room on the left") is a route
        # itself, kept unless the whole line is not understood.
        counted = is_counted(located[0], lex)
        if not counted or parsed.unknown or not parsed.understood:
            way = parse(located[1], known_places=kb.names())
            if way.rcl and way.understood and not way.unknown:
                parsed, text = way, located[1]
        if not counted and a_place(located[0], lex) and resolve(located[0]) is None:
            # "she's in the den, <the way>": if the way fails and the person then names
            # the den where the robot is, she is remembered there too (_with_saves)
            seen = session.found_at.setdefault(located[0], [])
            if person not in seen:
                seen.append(person)
    elif (
        person is not None
        and located is not None
        and (a_place(located[0], lex) or resolve(located[0]) is not None)
    ):  # a known place however it is said ("treatment room one": no count in it)
        # "She is sitting in the puja room.", "The navigator is in the torpedo room.": only
        # where the person asked about is, however it is said; the short answer's own
        # reading wins where it names the start or a known place ("in my bedroom")
        short = place_answer(text, person=person)
        known_short = short is not None and (short == "start" or resolve(short) is not None)
        where = short if known_short and short is not None else located[0]
        return person_is_at(session, line, person, resolve(where) or where, _empty_base())
    arrived, session.arrived = session.arrived, False
    naming = naming_of(
        text,
        lex,
        words.naming,
        bare_name_ok=arrived and session.pending is None,
        is_known=lambda name: resolve(name) is not None,
    )
    taken_back = taken_back_of(text, lex, words.naming)
    if taken_back:  # "sorry, that's not the kitchen, it's the pantry"
        told.extend(forget_here(session, taken_back, resolve))
        if naming is None:
            session.kb.notices.extend(told)
            told.clear()
            msg = say("chat.not_that_place", place=session.place_phrase(taken_back[0]))
            return Plan(session.reply(line, Kind.ANSWER, msg, **_empty_base()))
    as_read = parsed  # the parse of ``text`` itself, until a reader below rewrites it
    parsed = with_names_kept(as_read, read_as_said(session, text, parsed, naming, resolve, same))
    parsed, text = without_asides_and_ways(session, text, parsed, as_read, naming, resolve, same)
    parsed = names_as_typed(parsed, line, lambda name: resolve(name) is not None)
    queue = tuple(parsed.rcl)
    base = {
        "frames": frames_json(parsed),
        "rcl": rcl_json(queue),
        "understood": bool(parsed.understood),
        "unknown": tuple(parsed.unknown),
    }
    pending = session.pending
    asked = pending.place if isinstance(pending, AwaitingPlace) else None
    where = _answered(text, asked) if asked is not None else None
    known = resolve(where) if where else None
    if asked is not None and known is not None and known != asked:
        # "it's the room you started in", "she's in the kitchen": a short answer that
        # names a place the robot knows answers the question, whatever else it parsed as
        return person_is_at(session, line, asked, known, base)
    if person is not None and not queue:
        where = _answered(text, person)
        if where is not None and not is_thanks(text, lex, words.chat, words.naming):
            return person_is_at(session, line, person, where, base)
    alone = None
    if not queue and session.pending is None and naming is None:  # a known name as saved
        alone = bare_going(text, lex, words.naming, lambda name: name in kb)
    if alone is not None:  # "Conference room. Now.": go there, its verb left out
        queue = (Command("go_to_location", resolve(alone) or as_typed(alone, line)),)
        parsed = replace(parsed, understood=True, unknown=(), notes=())
        base.update(rcl=rcl_json(queue), understood=True, unknown=())
    if not queue:
        return _no_queue(session, line, text, parsed, base)
    queue = aliases.known_names(queue, kb, titles, aw)
    queue, learnt = restated(queue, text, resolve)  # "to Tom's den, the study": one place
    if learnt is not None:
        _learn_name(session, *learnt, told)
    base["rcl"] = rcl_json(queue)
    missing = [str(c.arg) for c in queue if c.name == "go_to_location" and str(c.arg) not in kb]
    if missing:
        who = owner_after(line, missing[0], titles)  # "the room of my boss, Señora Rivera"
        named = parse(f"take this to {who}").rcl if who else ()
        if len(named) == 1 and named[0].name == "go_to_location":
            seen = session.found_at.setdefault(missing[0], [])
            if str(named[0].arg) not in seen:
                seen.append(str(named[0].arg))
                session.persons.add(str(named[0].arg))
        named_here = _saves_before(queue, missing[0])
        if named_here:  # "This is my kitchen. Now to the dining room.": the kitchen is kept
            return _save_then_ask(session, line, named_here, missing[0], parsed, base)
        return _ask_where(session, line, missing[0], parsed, base)
    queue = their_room(session, queue)
    place = pending_place(session.pending)
    gone = all(c.name == "go_to_location" for c in queue)
    lost = isinstance(session.pending, AwaitingPlace) and session.pending.lost
    if place is not None and gone and (place not in session.persons or lost):
        # "go to the den" while asked where the kitchen is: the person has moved on, and
        # the den is no answer (the kitchen is not saved there); the question is dropped.
        # Asked where a person is, "she's in the lab" is gone to and answers it, but not
        # once the way to them failed: they were said to be where that way led.
        session.pending = None
        place = None
    queue = _with_saves(session, queue, place, titles, aw)
    base["rcl"] = rcl_json(queue)
    plan = describe_plan(queue, session.words)
    if parsed.unknown or not parsed.understood:
        session.pending = AwaitingConfirm(queue, place)
        said = outcome.confirm(session, parsed, plan)
        return Plan(session.reply(line, Kind.DIRECTIONS, **said, **base))
    if session.confirm:
        session.pending = AwaitingConfirm(queue, place)
        return Plan(session.reply(line, Kind.DIRECTIONS, **outcome.preview(plan), **base))
    aside = ""
    if parsed.landmarks:  # "past the plant": said back, the rest of the route decides
        quoted = quote_words(tuple(parsed.landmarks), words)
        aside = say("chat.landmarks_unused", words=quoted)
    return drive_plan(session, line, queue, place, plan=plan, aside=aside, **base)


def _renamed(session: Session, text: str, told: list[KbNotice]) -> tuple[bool, str]:
    """Give the known places the line renames their new names (the old ones are kept), and
    return whether it renamed any and the rest of the line (dialog/readers/namings/renaming.py)."""
    lex, words, kb = load_lexicon(), session.words, session.kb

    def resolve(name: str) -> str | None:
        return aliases.resolve(name, kb.names(), lex.person_words, words.aliases)

    low = text.lower()
    if not any(name in low for name in kb.names() if name != START):
        return False, text  # no known place said: nothing to rename (and no extra reading)
    found, rest = renamed_in(text, lex, words.naming, words.renaming, resolve)
    done = False
    for old, new in found:
        pose = kb.lookup(old)
        if pose is None or resolve(new) == old:
            continue
        kb.save(new, pose)
        done = True
        told.append(
            KbNotice(
                "chat.renamed",
                {"place": session.place_phrase(old), "name": session.place_phrase(new)},
            )
        )
    return done, rest


def _learn_name(session: Session, name: str, place: str, told: list[KbNotice]) -> None:
    """Learn ``name`` for the known ``place`` (said as the same place), and say so."""
    pose = session.kb.lookup(place)
    if pose is None:
        return
    session.kb.save(name, pose)
    told.append(
        KbNotice(
            "chat.renamed",
            {"place": session.place_phrase(place), "name": session.place_phrase(name)},
        )
    )


def _says_nothing_else(rest: str) -> bool:
    """The rest of a renaming line holds no route ("Actually, I've changed my mind.")."""
    lex, nw = load_lexicon(), default_words().naming
    return all(is_route_free(c, lex, nw) for c in clauses_of(rest, lex))


def _answered(text: str, asked: str) -> str | None:
    """The place a short answer names, if it names one: "Done? Good." names no place; a
    name with a question mark in it ("ready ?") is a question back, never a place's name."""
    where = place_answer(text, person=asked)
    if where is None or not any(ch.isalnum() for ch in where):
        return None
    if not all(ch.isalnum() or ch in " '-." for ch in where):
        return None
    if not _ends_as_a_name(where):
        return None  # "ngl ur pretty based": a remark, not where the place is
    return _said_once(where)


_NOT_A_NAME_END = frozenset({"VERB", "AUX", "ADV"})


def _ends_as_a_name(where: str) -> bool:
    """A name of more than one word ends in what it names, not in a verb or an adverb
    (read as a place is: "the ..."); one word alone is left to the reading that found it."""
    if len(where.split()) < 2:
        return True
    syms = symbols_of(f"the {where}", load_lexicon())
    last = syms[-1] if syms else None
    return last is None or not (last.cls == "OTHER" and last.value in _NOT_A_NAME_END)


_ARTICLES = frozenset({"the", "a", "an"})


def _said_once(name: str) -> str:
    """A name said twice over is said once: "She's in the kitchen. The kitchen." answers
    "kitchen", not "kitchen the kitchen" (people who repeat themselves, as for a listener
    hard of hearing)."""
    words = [w for w in name.split() if w not in _ARTICLES]
    half = len(words) // 2
    if half and len(words) % 2 == 0 and words[:half] == words[half:]:
        return " ".join(words[:half])
    return name


def _empty_base() -> dict[str, Any]:
    return {"frames": (), "rcl": (), "understood": True, "unknown": ()}


def _no_queue(session: Session, line: str, text: str, parsed: Any, base: dict[str, Any]) -> Plan:
    """Nothing to run: a yes/no with no question, chat, thanks, or words it did not get."""
    if session.pending is None and answer_of(text, session.words) is not None:
        return Plan(session.reply(line, Kind.ANSWER, say("chat.no_question"), **base))
    if parsed.small_talk:
        return Plan(session.reply(line, Kind.ANSWER, say("chat.small_talk"), **base))
    words = session.words
    if parsed.courtesy or is_thanks(text, load_lexicon(), words.chat, words.naming):
        return Plan(session.reply(line, Kind.ANSWER, say("chat.courtesy"), **base))
    if not isinstance(session.pending, AwaitingConfirm) and is_remark(
        text, load_lexicon(), words.naming, words.chat
    ):  # "Have you found it? Never mind.": nothing to ask about; a question waiting about
        # a place stays open for the next line (the remark does not answer it)
        return Plan(session.reply(line, Kind.ANSWER, say("chat.small_talk"), **base))
    said = outcome.not_understood(session, parsed)
    return Plan(session.reply(line, Kind.DIRECTIONS, **said, **base))


def _ask_where(session: Session, line: str, place: str, parsed: Any, base: dict[str, Any]) -> Plan:
    """ "I don't know where the study is", or "Where is Miguel?" for a person."""
    session.pending = AwaitingPlace(place)
    if place in parsed.persons:  # "take this pen to Miguel": "Where is Miguel?"
        session.persons.add(place)
        q = say("chat.where_is_person", person=place.title())
        return Plan(session.reply(line, Kind.DIRECTIONS, q, question=q, **base))
    q = say("chat.ask_how")
    msg = f"{say('chat.unknown_place', place=session.place_phrase(place))} {q}"
    return Plan(session.reply(line, Kind.DIRECTIONS, msg, question=q, **base))


def _saves_before(queue: tuple[Command, ...], missing: str) -> tuple[Command, ...]:
    """The names the line gives the place here before it sends the robot to a place it
    does not know: said first, they name where the robot stands now."""
    first = next(
        k for k, c in enumerate(queue) if c.name == "go_to_location" and str(c.arg) == missing
    )
    before = queue[:first]
    if not before or any(c.name != "save_location" for c in before):
        return ()
    return before


def _save_then_ask(
    session: Session,
    line: str,
    saves: tuple[Command, ...],
    place: str,
    parsed: Any,
    base: dict[str, Any],
) -> Plan:
    """Save the names said for the place here, then ask about the unknown place: a name
    the person taught is never lost to a question (outcome.after_run asks it)."""
    if place in parsed.persons:
        session.persons.add(place)
    base["rcl"] = rcl_json(saves)
    plan = describe_plan(saves, session.words)
    return drive_plan(session, line, saves, place, plan=plan, **base)


def _with_saves(
    session: Session,
    queue: tuple[Command, ...],
    place: str | None,
    titles: frozenset[str],
    aw: AliasWords,
) -> tuple[Command, ...]:
    """The queue with the saves it answers: the place asked about, saved at the end unless
    the person names a place themselves (that names that place, and the question stays:
    after_run asks again), and the people said to be at a place it saves."""
    saves = [str(c.arg) for c in queue if c.name == "save_location"]
    if place is not None and not saves:
        queue = (*queue, Command("save_location", place))
    elif place is not None and place not in saves and aliases.same_place(place, saves, titles, aw):
        queue = (*queue, Command("save_location", place))  # "the front entrance": "entrance"
    for saved in [str(c.arg) for c in queue if c.name == "save_location"]:
        said = aliases.name_words(saved, titles, aw)
        for where in [w for w in session.found_at if aliases.name_words(w, titles, aw) == said]:
            for who in session.found_at.pop(where):  # "Miguel is in the kitchen": there too
                queue = (*queue, Command("save_location", who))
    return queue


def frames_json(parsed: Any) -> tuple[dict[str, Any], ...]:
    """The frames as JSON, with ``repeat`` when a block is said more than once ('two rights')."""
    out = []
    for frame, obj in zip(parsed.to_json()["frames"], parsed.frames, strict=False):
        row = dict(frame)
        if int(getattr(obj, "repeat", 1) or 1) > 1:
            row["repeat"] = int(obj.repeat)
        out.append(row)
    return tuple(out)
