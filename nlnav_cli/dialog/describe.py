"""RCL back into English, so the person sees what the robot understood ("take the 2nd left")."""

from __future__ import annotations

from collections.abc import Iterable

from nlnav_cli.dialog.words import DialogWords, place_phrase
from nlnav_cli.messages import ordinal, say
from nlnav_cli.rcl import Command


def describe_command(cmd: Command, words: DialogWords) -> str:
    name, arg = cmd.name, cmd.arg
    if name == "move_forward":
        return say("chat.rcl_move_forward_m", metres=arg) if arg else say("chat.rcl_move_forward")
    if name in ("count_left", "count_right"):
        side = name.split("_")[1]
        if arg == 1:
            return say("chat.rcl_count_first", side=side)
        return say("chat.rcl_count", ordinal=ordinal(int(arg or 1)), side=side)
    if name.startswith(("count_doors_", "count_halls_", "count_wide_")):
        kind, side = name.split("_")[1:]
        if arg == 1:
            return say(f"chat.rcl_count_{kind}_first", side=side)
        return say(f"chat.rcl_count_{kind}", ordinal=ordinal(int(arg or 1)), side=side)
    if name in ("pass_left", "pass_right"):
        side = name.split("_")[1]
        if arg == 1:
            return say("chat.rcl_pass_first", side=side)
        return say("chat.rcl_pass", ordinal=ordinal(int(arg or 1)), side=side)
    if name in ("pass_things_left", "pass_things_right"):
        side = name.rsplit("_", 1)[1]
        if arg == 1:
            return say("chat.rcl_pass_things_first", side=side)
        return say("chat.rcl_pass_things", ordinal=ordinal(int(arg or 1)), side=side)
    if name in ("last_left", "last_right"):
        side = name.split("_")[1]
        if arg == 1:
            return say("chat.rcl_last", side=side)
        return say("chat.rcl_last_n", ordinal=ordinal(int(arg or 1)), side=side)
    if name == "down_hall_turn":
        return say("chat.rcl_down_hall_turn", side=arg)
    if name in ("save_location", "go_to_location"):
        return say(f"chat.rcl_{name}", place=place_phrase(str(arg), words))
    return say(f"chat.rcl_{name}")


def describe_plan(queue: Iterable[Command], words: DialogWords) -> str:
    """'turn around, then take the 2nd right, then take the first left'."""
    return say("chat.plan_join").join(describe_command(c, words) for c in queue)
