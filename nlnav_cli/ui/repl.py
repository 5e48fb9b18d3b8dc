"""The interactive chat: prompt-toolkit with history, suggestions, completion and a toolbar.

Directions run in a worker thread so the prompt stays responsive. Each line is
planned first and what it understood (frames, queue) is shown before the robot
moves; the toolbar is the live line; then the outcome. While it drives, "stop"
or Ctrl-C stops it and drops the queue, read-only meta-commands answer from a
snapshot, and new directions wait their turn. Replies are rendered with rich and
printed above the prompt.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import os
import signal
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

from prompt_toolkit import PromptSession
from prompt_toolkit.application import run_in_terminal
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.shortcuts import print_formatted_text
from rich.text import Text

from nlnav_cli.dialog import meta
from nlnav_cli.dialog.pending import AwaitingConfirm
from nlnav_cli.dialog.reply import Reply
from nlnav_cli.dialog.session import Session
from nlnav_cli.messages import say
from nlnav_cli.paths import user_data_dir
from nlnav_cli.ui.complete import ChatCompleter, lexicon_words
from nlnav_cli.ui.map_view import legend, render, scene_of
from nlnav_cli.ui.render import (
    live_pose_line,
    render_ansi,
    rich_reply,
    toolbar_line,
    visible,
)

WriteFn = Callable[[str], None]

class Repl:
    def __init__(
        self,
        session: Session,
        *,
        history: History | None = None,
        write: WriteFn | None = None,
        pace: float | None = 4.0,
        color: bool = True,
        width: int | None = None,
        height: int | None = None,
        warmup: Any = None,
        **prompt_kwargs: Any,
    ) -> None:
        self.session = session
        self.warmup = warmup  # has start() and wait(): the language model, loaded in a thread
        self.pace = pace
        self.color = color
        self.width = width
        self.height = height
        self._write = write
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="nlnav-robot")
        self._worker: Future[Reply] | None = None
        self.waiting: deque[str] = deque()  # directions typed while driving, run in turn
        self.submitted = 0  # lines read from the prompt and handed on so far
        self.prompt = PromptSession(
            history=history or InMemoryHistory(),
            auto_suggest=AutoSuggestFromHistory(),
            completer=ChatCompleter(session, lexicon_words()),
            complete_while_typing=False,
            bottom_toolbar=self.toolbar,
            refresh_interval=0.25,
            **prompt_kwargs,
        )

    # -- what the person sees -------------------------------------------------------
    @property
    def running(self) -> bool:
        return self._worker is not None and not self._worker.done()

    def toolbar(self) -> str:
        """The live line while driving; else the state, pose and place. The simulator's region
        is marked 'sim:' (the robot itself knows only the places it was told)."""
        s = self.session
        region = s.truth_snapshot.get("region", "") if s.truth_snapshot else None
        p = s.last_progress
        if self.running and p is not None:
            return live_pose_line(p, self._to_go_m(p), region)
        pose = s.pose()
        near = meta.nearest_place(s, pose)
        at = s.place_phrase(near[1]) if near and near[0] <= s.words.at_place_m else None
        return toolbar_line(
            str(s.state), s.current, pose.x_m, pose.y_m, pose.yaw_rad, at_place=at, region=region
        )

    def _to_go_m(self, p: Any) -> float | None:
        """Straight-line metres to the place a go-to is heading for."""
        if p.command.name != "go_to_location":
            return None
        goal = self.session.kb.lookup(str(p.command.arg))
        if goal is None:
            return None
        return math.hypot(goal.x_m - p.pose.x_m, goal.y_m - p.pose.y_m)

    def message(self) -> str:
        if self.running:
            waiting = f"; {len(self.waiting)} waiting" if self.waiting else ""
            if self.session.driving:
                return f"(driving{waiting}; type stop) > "
            return f"{say('chat.thinking')} > "
        if isinstance(self.session.pending, AwaitingConfirm):
            return "(yes/no/:step) > "
        return "> "

    def show(self, text: str) -> None:
        if self._write is not None:
            self._write(text)
            return
        print_formatted_text(ANSI(text), end="")

    def _size(self) -> tuple[int, int]:
        size = self.prompt.output.get_size()
        width = self.width or size.columns or 100
        height = self.height or size.rows or 40
        return max(40, width), max(12, height)

    def show_reply(self, reply: Reply, *, outcome_only: bool = False) -> None:
        width, height = self._size()
        shown = rich_reply(reply, outcome_only=outcome_only)
        text = render_ansi(shown, width=width, color=self.color)
        if reply.view == "map":
            text += self._map(width, height)
        self.show(text)

    def _map(self, width: int, height: int) -> str:
        """The robot's map in colour, fitted to the terminal (room left for the prompt)."""
        scene = scene_of(self.session)
        if scene is None:
            return say("chat.map_unavailable") + "\n"
        picture = render(scene, width - 2, max(6, height - 6))
        shown = render_ansi(picture, width=width, color=self.color)
        return shown + render_ansi(Text(legend(), style="dim"), width=width, color=self.color)

    def say_plain(self, key: str, **fields: Any) -> None:
        width, _ = self._size()
        self.show(render_ansi(Text(say(key, **fields)), width=width, color=False))

    def post(self, reply: Reply, *, outcome_only: bool = False) -> None:
        """Show a reply from the worker thread, above the prompt, in order."""
        app = self.prompt.app
        if app.is_running and app.loop is not None:
            app.loop.call_soon_threadsafe(
                lambda: run_in_terminal(lambda: self.show_reply(reply, outcome_only=outcome_only))
            )
        else:
            self.show_reply(reply, outcome_only=outcome_only)

    # -- running lines ------------------------------------------------------------------
    def submit(self, line: str) -> bool:
        """Handle one typed line; False when the person wants to leave."""
        try:
            return self._submit(line)
        finally:  # counted once handled, so "read and idle" never sees a line not yet started
            self.submitted += 1

    def _submit(self, line: str) -> bool:
        s = self.session
        if self.running:
            reply = s.during_run(line)
            if reply.queued:
                self.waiting.append(line)
            elif s.stopping:
                self._drop_waiting()
            self.show_reply(reply)
            return not reply.quit
        name = s.meta_name(line)
        if name is not None and name != "step":  # no robot, no parser: answered at once
            reply = s.handle(line)
            self.show_reply(reply)
            return not reply.quit
        self._worker = self._pool.submit(self._work, line)
        self._worker.add_done_callback(self._crashed)
        return True

    def _crashed(self, fut: Future[Reply]) -> None:
        exc = fut.exception()
        if exc is not None:  # the session never raises; this is a last guard
            self.show(f"{type(exc).__name__}: {exc}\n")

    def _work(self, line: str) -> Reply:
        """The worker: each line (and each one typed meanwhile) planned, shown, then run."""
        while True:
            reply = self._one(line)
            if not self.waiting:
                return reply
            ended_well = reply.question is None and (
                reply.result is None or (reply.status == "Ready" and not reply.result.cancelled)
            )
            if not ended_well:
                self._drop_waiting()
                return reply
            line = self.waiting.popleft()

    def _one(self, line: str) -> Reply:
        if self.warmup is not None:
            self.warmup.wait()
        plan = self.session.plan(line)
        if not plan.drives:
            self.post(plan.reply)
            return plan.reply
        self.post(plan.reply)  # what it understood, before it moves
        reply = self.session.run(plan)
        self.post(reply, outcome_only=True)
        return reply

    def _drop_waiting(self) -> None:
        dropped = []
        while self.waiting:
            dropped.append(self.waiting.popleft())
        if dropped:
            shown = say("chat.words_join").join(f"'{visible(d, 60)}'" for d in dropped)
            self.show(say("chat.queue_dropped", lines=shown) + "\n")

    async def run_async(self) -> int:
        self.session.pace = self.pace
        width, _ = self._size()
        welcome = say(
            "chat.welcome", world=self.session.world.name, example=say("chat.welcome_example")
        )
        self.show(render_ansi(Text(welcome), width=width, color=False))
        memory = self.session.memory_notice()
        if memory:
            self.show(render_ansi(Text(memory), width=width, color=False))
        for notice in self.session.startup_notices():
            self.show(notice + "\n")
        if self.warmup is not None:  # load the model once the first prompt is on the screen
            asyncio.get_running_loop().call_later(0.1, self.warmup.start)
        while True:
            try:
                line = await self.prompt.prompt_async(self.message)
            except KeyboardInterrupt:
                if self.running:
                    self.session.stop()
                    self._drop_waiting()
                else:
                    self.say_plain("chat.ctrl_c")
                continue
            except EOFError:
                break
            if not self.submit(line):
                break
        await self.finish()
        return 0

    async def finish(self) -> None:
        """Stop a running queue, wait for it (its replies still shown), shut the worker down."""
        if self._worker is not None and not self._worker.done():
            self.session.stop()
            with contextlib.suppress(Exception):
                await asyncio.wait_for(asyncio.wrap_future(self._worker), timeout=30)
        await asyncio.sleep(0.05)  # let replies posted by the worker print
        self._pool.shutdown(wait=True)

    def terminate(self) -> None:
        """SIGTERM: leave the prompt as if Ctrl-D was pressed."""
        self.session.stop()
        app = self.prompt.app
        if app.is_running:
            app.exit(exception=EOFError())


def run_repl(session: Session, *, pace: float | None = 4.0, warmup: Any = None) -> int:
    """The interactive chat on the real terminal; history kept in the XDG data dir."""
    hist_path = user_data_dir() / "history"
    history: History
    try:
        hist_path.parent.mkdir(parents=True, exist_ok=True)
        history = FileHistory(str(hist_path))
    except OSError:
        history = InMemoryHistory()
    color = not os.environ.get("NO_COLOR")
    repl = Repl(session, history=history, pace=pace, warmup=warmup, color=color)

    async def main() -> int:
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):  # leave as Ctrl-D does
            loop.add_signal_handler(sig, repl.terminate)
        return await repl.run_async()

    try:
        return asyncio.run(main())
    finally:
        session.close()
