"""The dialog core driven directly: questions, answers, meta-commands, places (little driving)."""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from pathlib import Path

import pytest

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.dialog.pending import AwaitingPlace
from nlnav_cli.dialog.reply import Kind
from nlnav_cli.dialog.session import Session
from nlnav_cli.messages import say
from nlnav_cli.sim.interfaces import Pose2D


@pytest.fixture(scope="module")
def session() -> Iterator[Session]:
    s = Session("house", "start", seed=0, memory_only=True)
    yield s
    s.close()


@pytest.fixture
def fresh(session: Session) -> Session:
    """The module's session, back at the start with no question pending and no places."""
    session.reset()
    session.kb._places.clear()
    return session


def test_an_empty_line_gets_a_hint(fresh: Session) -> None:
    for line in ("", "   ", "\t\u200b\x00"):
        r = fresh.handle(line)
        assert r.kind is Kind.EMPTY and r.reply == say("chat.empty") and r.question is None
        assert r.status == "Ready" and r.truth["region"] == "entrance"


def test_not_understood_names_the_words(fresh: Session) -> None:
    r = fresh.handle("moonwalk")
    assert r.reply == "Sorry, I didn't understand 'moonwalk'. Could you say it another way?"
    assert r.question == "Could you say it another way?"
    assert r.rcl == () and r.result is None and r.truth["region"] == "entrance"


def test_a_yes_or_no_out_of_the_blue(fresh: Session) -> None:
    for line in ("yes", "ok", "nope"):
        assert fresh.handle(line).reply == say("chat.no_question")
    r = fresh.handle("stop")  # an answer word that is also a command stays a command
    assert r.rcl == (("stop",),) and r.status == "Ready" and r.reply == "Stopped."


def test_a_missing_part_is_asked_about_not_guessed(fresh: Session) -> None:
    for line in ("turn", "take the door", "take the 0th left"):
        r = fresh.handle(line)
        assert r.rcl == () and r.result is None and r.question, line
        assert f"'{line}'" in r.reply  # the parser's note names the words
        assert r.truth["region"] == "entrance"


def test_unknown_place_asks_and_no_drops_the_question(fresh: Session) -> None:
    r = fresh.handle("go to the kitchen")
    assert r.reply == "I don't know where the kitchen is. Can you tell me how to get there?"
    assert r.question == "Can you tell me how to get there?"
    assert r.rcl == (("go_to_location", "kitchen"),) and r.result is None
    assert fresh.pending == AwaitingPlace("kitchen")
    assert fresh.handle("").question == "Can you tell me how to get there?"
    assert fresh.handle(":places").kind is Kind.META
    assert fresh.pending == AwaitingPlace("kitchen")  # meta-commands keep the question
    r = fresh.handle("never mind")
    assert r.reply == "OK, I'll forget about the kitchen." and fresh.pending is None


def test_a_too_long_line_is_refused_plainly(fresh: Session) -> None:
    r = fresh.handle("go " * 5000)
    assert r.kind is Kind.INVALID and "2000" in r.reply and r.question
    assert fresh.internal_errors == []


def test_help_lists_every_meta_command(fresh: Session) -> None:
    r = fresh.handle(":help")
    for name in ("help", "where", "places", "save", "load", "reset", "world", "quit", "map"):
        assert f":{name}" in r.reply
    assert fresh.handle(":HELP").reply == r.reply


def test_unknown_meta_command_and_missing_argument(fresh: Session) -> None:
    assert fresh.handle(":dance").reply == "There is no command ':dance'. Type :help for the list."
    assert fresh.handle(":save").reply == "Usage: :save FILE"
    assert fresh.handle(":").reply.startswith("There is no command")


def test_where_at_the_start(fresh: Session) -> None:
    r = fresh.handle(":where")
    assert r.reply == (
        "I think I'm at about x=0.0 m, y=0.0 m, facing about 0 degrees (from where I started; "
        "left is positive). "
        "That is at start."
    )


def test_places_save_and_load(fresh: Session, tmp_path: Path) -> None:
    assert fresh.handle(":places").reply.startswith("I know 1 place:\n  start: about x=0.0 m")
    fresh.handle("this is the kitchen")
    assert "kitchen" in fresh.kb
    out = tmp_path / "places.json"
    r = fresh.handle(f":save {out}")
    assert r.reply == f"Saved 1 place to {out}."  # singular
    assert set(json.loads(out.read_text())["places"]) == {"kitchen"}
    fresh.kb._places.clear()
    r = fresh.handle(f":load {out}")
    assert r.reply == (
        f"Loaded 1 place from {out}: kitchen. I assume this session started where that one did."
    )
    assert "kitchen" in fresh.kb
    bad = tmp_path / "bad.json"
    bad.write_text("{oops")
    r = fresh.handle(f":load {bad}")
    assert r.reply.startswith(f"I could not load {bad}: it is not valid JSON")


def test_naming_a_place_with_a_number(fresh: Session) -> None:
    r = fresh.handle("this is room 101")
    assert r.rcl == (("save_location", "room 101"),)
    assert r.reply == "I'll remember this place as room 101." and r.status == "Ready"
    assert "room 101" in fresh.kb


def test_world_switch_and_a_bad_world(fresh: Session) -> None:
    r = fresh.handle(":world nowhere")
    assert r.reply.startswith("I could not switch worlds. There is no world")
    assert "nowhere" in r.reply
    assert fresh.world.name == "house"


def test_world_switch_to_office_and_back(fresh: Session) -> None:
    r = fresh.handle(":world office")
    # the count agrees with :places, which lists the start too
    assert r.reply == "Now in world office, at start. I know 1 place here: start."
    assert fresh.handle(":places").reply.startswith("I know 1 place:\n  start:")
    assert fresh.world.name == "office" and r.truth["region"] == "corridor"
    r = fresh.handle(":world house")
    assert fresh.world.name == "house" and r.truth["region"] == "entrance"


def test_where_rounds_to_the_decimetre_and_agrees_with_places(fresh: Session) -> None:
    fresh.kb.save("desk", Pose2D(1.36, -0.04, -math.pi / 2))
    row = next(r for r in fresh.handle(":places").reply.splitlines() if "desk" in r)
    assert row == "  desk: about x=1.4 m, y=0.0 m, facing about -90 degrees"  # not 1.5, not 270


def test_naming_another_place_while_waiting_names_that_place(fresh: Session) -> None:
    """While it waits for the kitchen, 'you are now in the cave' saves the cave; it asks again."""
    fresh.handle("go to the kitchen")
    r = fresh.handle("you are now in the cave")
    assert r.rcl == (("save_location", "cave"),)
    assert "cave" in fresh.kb and "kitchen" not in fresh.kb
    assert "the cave" in r.reply and "I still don't know where the kitchen is" in r.reply
    assert r.question == "Can you tell me how to get there?"
    r = fresh.handle("you are now in the kitchen")
    assert "kitchen" in fresh.kb and fresh.pending is None


def test_naming_the_persons_room_answers_where_they_are(fresh: Session) -> None:
    """ "Where is Tom?" and then "this is Tom's room": Tom is here, the question is answered."""
    assert fresh.handle("please take this cup to Mr. Lee").question == say(
        "chat.where_is_person", person="Lee"
    )
    r = fresh.handle("great, this is Mr. Lee's office")
    assert ("save_location", "lee") in r.rcl and "lee" in fresh.kb and fresh.pending is None
    assert fresh.handle("that's the one, thanks").kind == Kind.ANSWER  # an acknowledgement


def test_preview_mode_shows_the_queue_and_waits(fresh: Session) -> None:
    fresh.handle(":confirm on")
    try:
        r = fresh.handle("turn left then turn around")
        assert r.result is None and r.question == "Shall I go ahead?"
        assert r.rcl == (("turn_left",), ("turn_around",)) and fresh.moved is False
        r = fresh.handle(":step")
        assert r.rcl == (("turn_left",),) and r.result is not None
        assert "Next: turn around." in r.reply and r.result.completed == 1
        r = fresh.handle("take the second left")  # new words replace the waiting queue
        assert r.result is None and r.rcl == (("count_left", 2),)
        assert fresh.handle("no").reply.startswith("OK, I won't go.")
        assert fresh.handle(":step").reply.startswith("Nothing is waiting to run.")
    finally:
        fresh.handle(":confirm off")
    assert fresh.handle(":confirm maybe").reply == "Usage: :confirm on|off"


def test_a_landmark_the_route_does_not_need_is_said_back_not_asked(fresh: Session) -> None:
    plan = fresh.plan("take the second door on your right, just past the fern")
    assert plan.drives and plan.reply.question is None and fresh.moved is False
    assert "I don't know 'the fern' yet" in plan.reply.reply
    asked = fresh.plan("take the first door after the fern")
    assert not asked.drives and asked.reply.question and "fern" in asked.reply.reply
    fresh.handle("no")


def test_plan_comes_before_the_drive(fresh: Session) -> None:
    """Show before it moves: plan() moves nothing; run() drives and words the outcome."""
    plan = fresh.plan("turn left")
    assert plan.drives and plan.reply.reply == "I understood: turn left."
    assert plan.reply.rcl == (("turn_left",),) and plan.reply.result is None
    assert fresh.moved is False
    seen: list[float] = []
    reply = fresh.run(plan, on_progress=lambda p: seen.append(p.sim_time_s))
    assert reply.reply == "Done." and reply.rcl == (("turn_left",),) and seen
    assert fresh.plan(":where").drives is False


def test_while_driving_read_only_commands_answer_and_directions_wait(fresh: Session) -> None:
    fresh._driving = True  # as seen from the front end's thread during a run
    try:
        assert fresh.during_run(":where").reply.startswith("I think I'm at")
        assert fresh.during_run("where am I").reply.startswith("I think I'm at")
        assert fresh.during_run(":reset").reply.startswith("I can't do :reset while I drive")
        assert fresh.during_run("take the second left").queued
        assert fresh.during_run("quit").quit and fresh.stopping
    finally:
        fresh._driving = False


def test_the_live_distance_moves_during_a_go_to(fresh: Session) -> None:
    """go_to's planner drives on its own; the live line's metres still grow (not 0.0 m)."""
    fresh.handle("move forward 1 meter")
    seen: list[float] = []
    r = fresh.handle("go to the start", on_progress=lambda p: seen.append(p.distance_m))
    assert r.rcl == (("go_to_location", "start"),) and r.status == "Ready", r.reply
    assert seen and max(seen) > 0.6 and seen == sorted(seen)


def test_quit(fresh: Session) -> None:
    r = fresh.handle(":quit")
    assert r.quit and r.reply == "Bye."
    assert fresh.handle("bye").quit


def test_meta_commands_said_in_words_keep_the_question(fresh: Session) -> None:
    fresh.handle("go to the kitchen")
    r = fresh.handle("where are you?")
    assert r.kind is Kind.META and r.reply.startswith("I think I'm at about x=0.0 m")
    assert fresh.pending == AwaitingPlace("kitchen")


def test_a_bad_places_file_is_named_at_start_and_kept(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    path.write_text("not json at all")
    s = Session("house", "start", kb_path=path)
    try:
        (notice,) = s.startup_notices()
        assert str(path) in notice and "not valid JSON" in notice
        r = s.handle("this is the kitchen")
        assert r.reply.startswith("I'll remember this place as the kitchen.")
        assert str(path) in r.reply and ":save FILE" in r.reply
        assert path.read_text() == "not json at all"
    finally:
        s.close()


def test_the_map_is_saved_with_the_places_and_used_next_time(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    first = Session("house", "start", kb_path=path)
    try:
        fresh_cells = int(first.rig.grid().occupied().sum())  # one scan at power-on
        first.handle("turn around")
    finally:
        first.close()
    record = json.loads(path.read_text())["extra"]["map"]
    saved_cells = int(OccupancyGrid.from_json(record).occupied().sum())
    assert saved_cells > fresh_cells  # it saw the walls behind it too
    second = Session("house", "start", kb_path=path)
    try:
        # the saved map plus the power-on scan: all of it kept, give or take the few cells
        # one new scan can clear (a beam reaching a millimetre past a barely-marked cell)
        reloaded = int(second.rig.grid().occupied().sum())
        assert reloaded >= saved_cells - 3 and reloaded > fresh_cells + 0.5 * (
            saved_cells - fresh_cells
        )
        assert second.startup_notices() == []
    finally:
        second.close()
    data = json.loads(path.read_text())
    data["extra"]["map"]["logodds_int8_div16"] = "not base64!"
    path.write_text(json.dumps(data))
    third = Session("house", "start", kb_path=path)
    try:
        (notice,) = third.startup_notices()
        assert notice.startswith(f"The map saved in {path} is damaged")
        assert int(third.rig.grid().occupied().sum()) < saved_cells  # a new map
    finally:
        third.close()


def test_small_talk_is_answered_and_never_drives(fresh: Session) -> None:
    for line in ("how is your day going?", "who are you?", "what's your name?"):
        r = fresh.handle(line)
        assert r.reply == say("chat.small_talk") and r.rcl == () and r.question is None, line
        assert r.status == "Ready" and r.truth["region"] == "entrance"
