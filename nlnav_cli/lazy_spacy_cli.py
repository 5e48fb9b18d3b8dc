"""spaCy's own command line (``spacy.cli``), loaded only when something uses it.

Why: ``import spacy`` runs ``from .cli.info import info``, and ``spacy/cli/__init__.py``
imports every spaCy command (train, package, project, download...) with typer, weasel,
requests and urllib3: some 290 modules and about a third of the import, more than the
model's load. nlnav never runs a spaCy command, and loading the model does not read
``spacy.cli``.

``defer()`` (called by ``nlnav``'s ``main`` before anything imports spaCy) adds a finder
that finds ``spacy.cli`` and ``spacy.cli.info`` where Python would and lets the import
system make and bind their module objects as usual, but leaves their code unexecuted.
The first attribute read that such a module lacks executes spaCy's own file into it
(``spacy.cli`` runs ``spacy.cli.info`` first, in spaCy's order) and returns the real
attribute; ``spacy.info`` is a forwarder that does the same on its first call. A
submodule (``import spacy.cli.download``) loads as usual from the package's real
``__path__``. Nothing in the model, the tagger or the lemmatizer changes. If spaCy is
already imported, it does nothing.
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys
import threading
from collections.abc import Sequence
from types import ModuleType
from typing import Any

DEFERRED = ("spacy.cli", "spacy.cli.info")
_LOCK = threading.RLock()


def _execute(module: ModuleType) -> None:
    """Run the module's own file into it, once (the first use of a deferred module)."""
    with _LOCK:
        real = module.__dict__.pop("_nlnav_real_loader", None)
        if real is None:
            return
        del module.__dict__["__getattr__"]
        module.__loader__ = real
        if module.__spec__ is not None:
            module.__spec__.loader = real
        real.exec_module(module)


class _DeferredLoader(importlib.abc.Loader):
    """Makes the module as the real loader would, and leaves its code for the first use."""

    def __init__(self, real: importlib.abc.Loader) -> None:
        self.real = real

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType | None:
        return self.real.create_module(spec)

    def exec_module(self, module: ModuleType) -> None:
        def __getattr__(name: str) -> Any:
            if name.startswith("__") and name.endswith("__") and name != "__all__":
                # the import system asks for '__path__' and the like; neither file sets one
                raise AttributeError(name)
            if module.__name__ == "spacy.cli" and "spacy.cli.info" in sys.modules:
                _execute(sys.modules["spacy.cli.info"])  # its __init__ imports .info first
            _execute(module)
            try:
                return module.__dict__[name]
            except KeyError:
                msg = f"module {module.__name__!r} has no attribute {name!r}"
                raise AttributeError(msg) from None

        module.__dict__["_nlnav_real_loader"] = self.real
        module.__dict__["__getattr__"] = __getattr__
        if module.__name__ == "spacy.cli.info":

            def info(*args: Any, **kwargs: Any) -> Any:
                """spaCy's ``info`` (``spacy.info``), loaded on its first call."""
                _execute(module)
                return module.__dict__["info"](*args, **kwargs)

            module.__dict__["info"] = info


class _DeferringFinder(importlib.abc.MetaPathFinder):
    """Finds ``spacy.cli`` and ``spacy.cli.info`` where Python would, deferring their code."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname not in DEFERRED:
            return None
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        if spec is None or spec.loader is None or not spec.origin:
            return None
        spec.loader = _DeferredLoader(spec.loader)
        return spec


def defer() -> bool:
    """Defer ``spacy.cli`` for this process; True when it is (spaCy not imported yet)."""
    if "spacy" in sys.modules:
        return False
    if not any(isinstance(f, _DeferringFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _DeferringFinder())
    return True
