"""The interactive chat: prompt-toolkit with history, suggestions, completion and a toolbar.

Directions run in a worker thread so the prompt stays responsive: typing
"stop" or pressing Ctrl-C while the robot drives stops it and drops the queue.
Replies are rendered with rich and printed above the prompt.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import os
import signal
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

from prompt_toolkit import PromptSession
from prompt_toolkit.application import run_in_terminal
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.completion import Completer, Completion
from prompt_toolkit.document import Document
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.shortcuts import print_formatted_text

from nlnav_cli.dialog import meta
from nlnav_cli.dialog.reply import Reply
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import is_stop
from nlnav_cli.messages import say
from nlnav_cli.paths import DATA_DIR, user_data_dir
from nlnav_cli.ui.render import live_pose_line, render_ansi, rich_reply, toolbar_line

WriteFn = Callable[[str], None]


def lexicon_words(path: Path = DATA_DIR / "lexicon.json") -> list[str]:
    """Single words from the parser's lexicon file, for completion (empty if it is missing)."""
    found: set[str] = set()

    def walk(node: Any) -> None:
        if isinstance(node, str):
            for word in node.split():
                if word.isalpha() and 2 < len(word) <= 20:
                    found.add(word.lower())
        elif isinstance(node, dict):
            for key, value in node.items():
                if not str(key).startswith("_"):
                    walk(key)
                    walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    try:
        walk(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError):
        return []
    return sorted(found)


class ChatCompleter(Completer):
    """Meta-commands after ':', else lexicon words and the saved places."""

    def __init__(self, session: Session, words: Iterable[str]) -> None:
        self.session = session
        self.words = sorted(set(words))

    def get_completions(self, document: Document, complete_event: Any) -> Iterable[Completion]:
        text = document.text_before_cursor
        if text.startswith(":") and " " not in text:
            for cmd in meta.COMMANDS:
                if f":{cmd.name}".startswith(text):
                    yield Completion(f":{cmd.name}", -len(text), display_meta=cmd.description)
            return
        word = document.get_word_before_cursor(WORD=True).lower()
        if not word:
            return
        for name in self.session.kb.names():
            if name.lower().startswith(word) and name.lower() != word:
                yield Completion(name, -len(word), display_meta="place")
        for w in self.words:
            if w.startswith(word) and w != word:
                yield Completion(w, -len(word))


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
        warmup: Any = None,
        **prompt_kwargs: Any,
    ) -> None:
        self.session = session
        self.warmup = warmup  # has start() and wait(): the language model, loaded in a thread
        self.pace = pace
        self.color = color
        self.width = width
        self._write = write
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="nlnav-robot")
        self._worker: Future[Reply] | None = None
        self.submitted = 0  # lines read from the prompt so far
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
        s = self.session
        pose = s.pose()
        if self.running and s.last_progress is not None:
            return live_pose_line(s.last_progress)
        return toolbar_line(str(s.state), s.current, pose.x_m, pose.y_m, pose.yaw_rad)

    def message(self) -> str:
        return "(driving; type stop) > " if self.running else "> "

    def show(self, text: str) -> None:
        if self._write is not None:
            self._write(text)
            return
        print_formatted_text(ANSI(text), end="")

    def show_reply(self, reply: Reply) -> None:
        width = self.width or self.prompt.output.get_size().columns or 100
        width = max(40, width)
        text = render_ansi(rich_reply(reply), width=width, color=self.color)
        if reply.view == "map":
            text += self._map(width)
        self.show(text)

    def _map(self, width: int) -> str:
        """The robot's map in colour (engineer E's renderer), fitted to the terminal."""
        try:
            from nlnav_cli.ui.map_view import render, scene_of
        except ImportError:
            return say("chat.map_unavailable") + "\n"
        scene = scene_of(self.session)
        if scene is None:
            return say("chat.map_unavailable") + "\n"
        return render_ansi(render(scene, width - 2), width=width, color=self.color)

    def say_plain(self, key: str) -> None:
        self.show(say(key) + "\n")

    # -- running lines ------------------------------------------------------------------
    def _finished(self, fut: Future[Reply]) -> None:
        try:
            reply = fut.result()
        except Exception as exc:  # handle() never raises; this is a last guard
            self.show(f"{type(exc).__name__}: {exc}\n")
            return
        app = self.prompt.app
        if app.is_running and app.loop is not None:
            app.loop.call_soon_threadsafe(lambda: run_in_terminal(lambda: self.show_reply(reply)))
        else:
            self.show_reply(reply)

    def submit(self, line: str) -> bool:
        """Handle one typed line; False when the person wants to leave."""
        self.submitted += 1
        if self.running:
            stripped = line.strip().lower()
            if is_stop(line, self.session.words):
                self.session.stop()
            elif stripped in (":quit", ":exit", ":q"):
                self.session.stop()
                return False
            else:
                self.say_plain("chat.busy")
            return True
        if line.strip().startswith(":"):
            reply = self.session.handle(line)
            self.show_reply(reply)
            return not reply.quit
        self._worker = self._pool.submit(self._handle, line)
        self._worker.add_done_callback(self._finished)
        return True

    def _handle(self, line: str) -> Reply:
        if self.warmup is not None:
            self.warmup.wait()
        return self.session.handle(line)

    async def run_async(self) -> int:
        self.session.pace = self.pace
        for notice in self.session.startup_notices():
            self.show(notice + "\n")
        self.say_plain("chat.welcome")
        if self.warmup is not None:  # load the model once the first prompt is on the screen
            asyncio.get_running_loop().call_later(0.1, self.warmup.start)
        while True:
            try:
                line = await self.prompt.prompt_async(self.message)
            except KeyboardInterrupt:
                if self.running:
                    self.session.stop()
                else:
                    self.say_plain("chat.ctrl_c")
                continue
            except EOFError:
                break
            if not self.submit(line):
                break
        self.finish()
        return 0

    def finish(self) -> None:
        """Stop a running queue, wait for it, and shut the worker down."""
        if self._worker is not None and not self._worker.done():
            self.session.stop()
            with contextlib.suppress(Exception):
                self._worker.result(timeout=30)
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
