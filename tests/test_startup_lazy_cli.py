"""spaCy's command line is deferred in `nlnav`'s processes, and the process ends by the
quick exit with all its output: each checked in a fresh interpreter."""

from __future__ import annotations

import subprocess
import sys
import textwrap

CHECK = textwrap.dedent(
    """
    import sys
    from nlnav_cli.lazy_spacy_cli import defer
    assert defer()
    import spacy
    assert "typer" not in sys.modules and "spacy.cli.download" not in sys.modules
    from nlnav_cli.language.text.nlp import analyse
    toks = analyse(("take", "the", "second", "left"))
    assert [t.pos for t in toks][:2] == ["VERB", "DET"], toks
    assert "typer" not in sys.modules  # loading and running the model never needed it
    assert callable(spacy.cli.train_cli)  # the first use runs spaCy's own code
    assert spacy.cli.info.__module__ == "spacy.cli.info"
    assert isinstance(spacy.info(silent=True), dict)
    print("ok")
    """
)


def test_spacy_cli_is_loaded_only_when_used() -> None:
    out = subprocess.run(
        [sys.executable, "-c", CHECK], capture_output=True, text=True, timeout=300, check=False
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_defer_does_nothing_once_spacy_is_imported() -> None:
    import spacy  # noqa: F401

    from nlnav_cli.lazy_spacy_cli import defer

    assert defer() is False


def test_piped_chat_ends_by_the_quick_exit_with_all_its_output() -> None:
    lines = "".join(f"moonwalk {n}\n" for n in range(200))
    out = subprocess.run(
        [sys.executable, "-m", "nlnav_cli"],
        input=lines,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    echoed = [line for line in out.stdout.splitlines() if line.startswith("> ")]
    assert echoed[-1] == "> moonwalk 199" and len(echoed) == 200
