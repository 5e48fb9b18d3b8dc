"""The loaded spaCy pipeline run on one line with the same arithmetic and less dispatch.

Why: a chat tags one short line at a time, and for 10 to 20 tokens spaCy's generic
machinery costs more than the model. thinc walks some 70 layer objects per call (list,
ragged and padded wrappers, dropout that is off at inference), and the attribute ruler
runs all 179 of its patterns over every token although 171 of them look at one token
only, whose outcome depends on nothing but that token's text, tag and label.

``LeanPipeline`` runs the *same model*: the weights, the thinc ops (``hash``,
``gather_add``, ``gemm``, ``maxout``, ``seq2col``) and the numpy reductions of the loaded
``en_core_web_sm``, in the order its layers call them, so the tensors are equal bit for
bit (tests/test_language_lean_pipe.py checks the tags, POS, morphology, lemmas and
tensors against ``nlp(doc)``). The tagger's and the attribute ruler's own
``set_annotations`` write the results. What depends on one token only is remembered
per process (at most ``_MAX_REMEMBERED`` entries each): a token's embedding row (by its
features), the ruler's one-token matches (found by the real Matcher, by text, tag and
label) and its lemma (found by the real lemmatizer, by text, POS and morphology). The
ruler's multi-token patterns run on every doc as before. The encoder's padding rows
that no later layer reads are not computed.

``build`` returns None, and the caller keeps ``nlp(doc)``, for any pipeline whose layout
is not exactly the one this file knows: another model version cannot change a result.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any

_PIPES = ("tok2vec", "tagger", "attribute_ruler", "lemmatizer")
_ONE_TOKEN_KEYS = frozenset({"ORTH", "TEXT", "LOWER", "IS_SPACE", "TAG", "DEP"})
_MAX_REMEMBERED = 20_000  # distinct tokens kept (7.7 MB of rows at most); a chat uses far fewer
_ENCODER = "expand_window>>maxout>>layernorm>>dropout"
# What the attribute ruler of en_core_web_sm 3.x writes (spacy.attrs ids, constants there):
# LEMMA, POS, TAG, DEP, MORPH, in that order after ORTH in ``_annotate``'s rows.
_LEMMA, _POS, _TAG, _DEP, _MORPH = 73, 74, 75, 76, 453
_ANNOTATED = (_LEMMA, _POS, _TAG, _DEP, _MORPH)


def _maxout(ops: Any, mo: Any) -> tuple[Any, Any, int, int]:
    n_o, n_p, n_i = mo.get_dim("nO"), mo.get_dim("nP"), mo.get_dim("nI")
    w = ops.reshape2f(mo.get_param("W"), n_o * n_p, n_i)
    return w, ops.reshape1f(mo.get_param("b"), n_o * n_p), n_o, n_p


def _moments(x: Any) -> tuple[Any, Any]:
    """``x.mean(axis=1, keepdims=True)`` and ``x.var(axis=1, keepdims=True)``: the ufuncs
    numpy's ``_mean`` and ``_var`` call, with the same arguments, without their Python
    checks (a fifth of a small layer's time). Sums in float32, divisions by an intp."""
    import numpy as np

    n = np.intp(x.shape[1])
    mu = np.add.reduce(x, 1, None, None, True)  # _var computes this same mean again
    mu = np.true_divide(mu, n, out=mu, casting="unsafe", subok=False)
    dev = np.subtract(x, mu, out=...)
    dev = np.square(dev, out=dev)
    var = np.add.reduce(dev, 1, None, None, keepdims=True, where=True)
    var = np.true_divide(var, np.maximum(n - 0, 0), out=var, casting="unsafe", subok=False)
    return mu, var


def _maxout_layernorm(ops: Any, x: Any, mo: tuple[Any, Any, int, int], g: Any, b: Any) -> Any:
    """thinc's ``maxout`` then ``layernorm`` forward, statement for statement."""
    w, bias, n_o, n_p = mo
    y = ops.gemm(x, w, trans2=True)
    y += bias
    best, _ = ops.maxout(ops.reshape3f(y, y.shape[0], n_o, n_p))
    mu, var = _moments(best)
    var = var + 1e-08
    out = (best - mu) * var ** (-1.0 / 2.0)
    out = out * g
    out += b
    return out


class _Rows:
    """A layer's output rows remembered by what each row depends on (its key)."""

    def __init__(self, size: int, width: int, dtype: Any) -> None:
        import numpy as np

        self.ids: dict[Hashable, int] = {}
        self.rows = np.empty((size, width), dtype=dtype)  # pages are touched only when used

    def through(
        self, keys: list[Hashable | None], compute: Callable[[list[int]], Any]
    ) -> tuple[Any, list[int | None]]:
        """The rows for ``keys`` and their ids; ``compute(positions)`` gives the rows not
        remembered (all at once, by the layer's own ops). A None key is never kept."""
        ids = [None if k is None else self.ids.get(k) for k in keys]
        new = [q for q, i in enumerate(ids) if i is None]
        if not new:
            return self.rows[ids], ids
        fresh = compute(new)
        out = self.rows[[0 if i is None else i for i in ids]]
        out[new] = fresh
        for j, q in enumerate(new):
            ids[q] = self._keep(keys[q], fresh[j])
        return out, ids

    def _keep(self, key: Hashable | None, row: Any) -> int | None:
        if key is None:
            return None
        if key not in self.ids:
            if len(self.ids) == len(self.rows):
                return None  # full: computed each time from now on
            self.ids[key] = len(self.ids)
            self.rows[self.ids[key]] = row
        return self.ids[key]


class LeanPipeline:
    """``nlp(doc)`` for ``en_core_web_sm`` 3.x with ner/parser/senter excluded."""

    def __init__(self, nlp: Any, remember: int = _MAX_REMEMBERED) -> None:
        t2v = nlp.get_pipe("tok2vec").model
        self._ops = ops = t2v.ops
        embed, encode = t2v.layers
        features, _, hashed, mix, _ = embed.layers
        self._columns = features.attrs["columns"]
        self._tables = []
        for getitem_hash in hashed.layers[0].layers:
            getitem, he = getitem_hash.layers
            table = he.get_param("E")
            self._tables.append((getitem.attrs["index"], table, table.shape[0], he.attrs["seed"]))
        mo, ln = mix.layers[0].layers[0].layers
        self._mix = (_maxout(ops, mo), ln.get_param("G"), ln.get_param("b"))
        self._pad = encode.attrs["pad"]
        self._encoder = []
        for res in encode.layers[0].layers:
            window, rest = res.layers[0].layers
            mo, ln = rest.layers[0].layers
            n_w = window.attrs["window_size"]
            self._encoder.append((n_w, _maxout(ops, mo), ln.get_param("G"), ln.get_param("b")))
        self._tagger = nlp.get_pipe("tagger")
        softmax = self._tagger.model.layers[1].layers[0]
        self._softmax = (softmax.get_param("W"), softmax.get_param("b"))
        self._lemmatizer = nlp.get_pipe("lemmatizer")
        self._ruler = nlp.get_pipe("attribute_ruler")
        self._one_token, self._multi, multi_patterns = self._split_ruler(nlp)
        self._starts = _first_tokens(nlp, multi_patterns)
        self._may_start: dict[int, bool] = {}  # LOWER -> does a multi-token pattern's REGEX match
        self._seen: dict[tuple[int, int, int], tuple[int, ...]] = {}
        self._lemmas: dict[tuple[int, int, int], int] = {}  # (orth, pos, morph) -> lemma
        self._columns_of = {attr: j for j, attr in enumerate(_ANNOTATED, start=1)}
        self._remember = remember
        width, dtype = self._mix[1].shape[0], self._mix[1].dtype
        self._embedded = _Rows(remember, width, dtype)

    def _split_ruler(self, nlp: Any) -> tuple[Any, Any, list[Any]]:
        """The ruler's one-token patterns and the others, as two Matchers; and the others'
        patterns themselves."""
        from spacy.matcher import Matcher

        # the ruler validated these patterns when it loaded them
        one, multi = Matcher(nlp.vocab, validate=False), Matcher(nlp.vocab, validate=False)
        multi_patterns: list[Any] = []
        for attr_id in range(len(self._ruler.attrs)):
            key = str(attr_id)
            _, patterns = self._ruler.matcher.get(key)
            alone = all(len(p) == 1 and set(p[0]) <= _ONE_TOKEN_KEYS for p in patterns)
            (one if alone else multi).add(key, patterns)
            if not alone:
                multi_patterns.extend(patterns)
        return one, multi, multi_patterns

    def _embed(self, feats: Any) -> Any:
        """The embedding and its mixing layer for some tokens' feature rows."""
        ops = self._ops
        feats = ops.flatten([ops.asarray2i(feats, dtype="uint64")])
        parts = []
        for index, table, rows, seed in self._tables:
            ids = ops.as_contig(feats[index], dtype="uint64")
            parts.append(ops.gather_add(table, ops.hash(ids, seed) % rows))
        return _maxout_layernorm(ops, ops.xp.hstack(parts), *self._mix)

    def tensor(self, doc: Any) -> Any:
        """The tok2vec output for ``doc`` (what ``Tok2Vec.predict([doc])[0]`` gives).

        Each op works row by row, so a token's embedding depends on its features only:
        it is remembered, and only new tokens are computed, together, by the same ops.
        An encoder row reads the n_w rows either side of it, so the padding rows that no
        later layer reads are not computed. Equal bit for bit to the full forward."""
        feats = doc.to_array(self._columns)
        keys: list[Hashable | None] = [tuple(row) for row in feats.tolist()]
        x, _ = self._embedded.through(keys, lambda new: self._embed(feats[new]))
        x = self._ops.flatten([x], pad=self._pad)
        for n_w, mo, g, b in self._encoder:
            y = _maxout_layernorm(self._ops, self._ops.seq2col(x, n_w)[n_w:-n_w], mo, g, b)
            x = x[n_w:-n_w] + y
        trim = (len(x) - len(doc)) // 2
        return x[trim : trim + len(doc)]

    def _ruler_matches(self, doc: Any) -> list[tuple[int, int, int, int]]:
        """What ``AttributeRuler.match`` returns, the one-token part from memory."""
        strings = doc.vocab.strings
        from spacy.attrs import DEP, ORTH, TAG

        keys = [tuple(k) for k in doc.to_array([ORTH, TAG, DEP]).tolist()]  # no Token objects
        seen = self._seen
        if any(k not in seen for k in keys):
            found: list[list[int]] = [[] for _ in keys]
            for m_id, start, _end in self._one_token(doc, allow_missing=True):
                found[start].append(m_id)
            here = {k: tuple(ids) for k, ids in zip(keys, found, strict=True)}
            if len(seen) + len(here) <= self._remember:
                seen.update(here)
            seen = here
        matches = [
            (int(strings[m_id]), m_id, i, i + 1) for i, k in enumerate(keys) for m_id in seen[k]
        ]
        if self._starts is None or self._could_start(doc):
            matches.extend(
                (int(strings[m_id]), m_id, s, e)
                for m_id, s, e in self._multi(doc, allow_missing=True)
            )
        matches.sort()
        return matches

    def _could_start(self, doc: Any) -> bool:
        """Whether some token meets what the first token of some multi-token pattern needs
        (``_first_tokens``): when none does, the Matcher would find nothing."""
        from spacy.attrs import DEP, LOWER

        lowers, regexes, deps = self._starts  # type: ignore[misc]
        strings, seen = doc.vocab.strings, self._may_start
        for lower, dep in doc.to_array([LOWER, DEP]).tolist():
            if lower in lowers or dep in deps:
                return True
            if regexes:
                got = seen.get(lower)
                if got is None:
                    got = any(r.search(strings[lower]) for r in regexes)
                    if len(seen) < self._remember:
                        seen[lower] = got
                if got:
                    return True
        return False

    def __call__(self, doc: Any) -> Any:
        if len(doc) == 0:
            raise ValueError("LeanPipeline needs at least one token")
        x = self.tensor(doc)
        doc.tensor = x
        w, b = self._softmax
        scores = self._ops.affine(self._ops.flatten([x]), w, b)
        self._tagger.set_annotations([doc], [scores.argmax(axis=1)])
        return self._annotate(doc, self._ruler_matches(doc))

    def _annotate(self, doc: Any, matches: list[tuple[int, int, int, int]]) -> Any:
        """The attribute ruler's ``set_annotations(doc, matches)`` and then the lemmatizer,
        written together by one ``doc.from_array``.

        The ruler itself makes a Span and two Tokens per match to set each token's
        attributes (``set_token_attrs``: the token's struct fields, the same ones
        ``from_array`` sets; these attributes are none of the lexeme's). Here each match's
        attributes go to its token in the same order, a later match over an earlier one, in
        plain lists; then the lemma of each token the ruler left without one, from memory
        (``_lemmatize``). A match whose token is outside it, or an attribute this does not
        know, goes to the ruler itself (for its error); a lemma not yet remembered, to the
        lemmatizer."""
        import numpy as np
        from spacy.attrs import LEMMA, ORTH

        attrs, indices = self._ruler.attrs, self._ruler.indices
        cols = self._columns_of
        rows = doc.to_array([ORTH, *_ANNOTATED]).tolist()  # ORTH, then the written columns
        for attr_id, _match_id, start, end in matches:
            index = indices[attr_id]
            i = (start if index >= 0 else end) + index
            if not start <= i < end or not attrs[attr_id].keys() <= cols.keys():
                self._ruler.set_annotations(doc, matches)
                return self._lemmatize(doc)
            row = rows[i]
            for attr, value in attrs[attr_id].items():
                row[cols[attr]] = value
        lemma_col, pos_col, morph_col = cols[LEMMA], cols[_POS], cols[_MORPH]
        lemmas, todo = self._lemmas, []
        for i, row in enumerate(rows):
            if row[lemma_col] == 0:
                got = lemmas.get((row[0], row[pos_col], row[morph_col]))
                if got is None:
                    todo.append(i)
                else:
                    row[lemma_col] = got
        doc.from_array(_ANNOTATED, np.array(rows, dtype=np.uint64)[:, 1:])
        if not todo:
            return doc
        doc = self._lemmatizer(doc)  # it fills only the lemmas still 0: those in todo
        done = doc.to_array([LEMMA]).tolist()
        if len(lemmas) < self._remember:
            for i in todo:
                row = rows[i]
                lemmas[(row[0], row[pos_col], row[morph_col])] = done[i]
        return doc

    def _lemmatize(self, doc: Any) -> Any:
        """What the rule lemmatizer does: the lemma of each token the ruler left without
        one, which depends on (text, POS, morphology) only (the lemmatizer's own cache
        key). Looked up in memory; a doc with a token not seen before goes through the
        lemmatizer itself, and its lemmas are remembered."""
        from spacy.attrs import LEMMA, MORPH, ORTH, POS

        arr = doc.to_array([ORTH, POS, MORPH, LEMMA])
        rows = arr.tolist()
        lemmas = self._lemmas
        todo = [i for i, r in enumerate(rows) if r[3] == 0]
        if any(tuple(rows[i][:3]) not in lemmas for i in todo):
            doc = self._lemmatizer(doc)
            done = doc.to_array([LEMMA]).tolist()
            if len(lemmas) < self._remember:
                for i in todo:
                    lemmas[tuple(rows[i][:3])] = done[i]
            return doc
        if todo:
            for i in todo:
                arr[i, 3] = lemmas[tuple(rows[i][:3])]
            doc.from_array([LEMMA], arr[:, 3])
        return doc


def _first_tokens(
    nlp: Any, patterns: list[Any]
) -> tuple[frozenset[int], tuple[Any, ...], frozenset[int]] | None:
    """What the first token of each of ``patterns`` (Matcher patterns) needs, at least: a
    LOWER among some hashes, a LOWER one of some regexes finds (``search``, as the Matcher
    does), or a DEP among some hashes. None when a pattern has an operator (its first spec
    might match no token) or a first spec with neither LOWER nor a plain DEP: then the
    Matcher runs on every doc."""
    import re

    strings = nlp.vocab.strings
    lowers: set[int] = set()
    regexes: list[Any] = []
    deps: set[int] = set()
    for pattern in patterns:
        if not pattern or any("OP" in spec for spec in pattern):
            return None
        first = pattern[0]
        lower, dep = first.get("LOWER"), first.get("DEP")
        if isinstance(lower, str):
            lowers.add(strings[lower])
        elif isinstance(lower, dict) and set(lower) == {"IN"}:
            lowers.update(strings[v] for v in lower["IN"])
        elif isinstance(lower, dict) and set(lower) == {"REGEX"}:
            regexes.append(re.compile(lower["REGEX"]))
        elif lower is None and isinstance(dep, str):
            deps.add(strings[dep])
        else:
            return None
    return frozenset(lowers), tuple(regexes), frozenset(deps)


def _layout_ok(nlp: Any) -> bool:
    """True when the pipeline is exactly the layout ``LeanPipeline`` reads."""
    from spacy import attrs

    if tuple(nlp.pipe_names) != _PIPES or nlp.disabled:
        return False
    if (attrs.LEMMA, attrs.POS, attrs.TAG, attrs.DEP, attrs.MORPH) != _ANNOTATED:
        return False
    t2v = nlp.get_pipe("tok2vec").model
    if any("staticvectors" in layer.name for layer in t2v.walk()):
        return False
    embed, encode = t2v.layers
    if embed.name.split(">>")[0] != "extract_features" or len(embed.layers) != 5:
        return False
    if [layer.name for layer in embed.layers[:2]] != ["extract_features", "list2ragged"]:
        return False
    if embed.layers[3].layers[0].name != "maxout>>layernorm>>dropout":
        return False
    if any(c.name != "ints-getitem>>hashembed" for c in embed.layers[2].layers[0].layers):
        return False
    if embed.layers[2].attrs.get("pad") != 0 or embed.layers[3].attrs.get("pad") != 0:
        return False
    residuals = encode.layers[0].layers
    if not encode.name.startswith("with_array(") or not residuals:
        return False
    if any(r.name != f"residual({_ENCODER})" for r in residuals):
        return False
    windows = sum(r.layers[0].layers[0].attrs["window_size"] for r in residuals)
    if windows > encode.attrs.get("pad", 0):  # the trimmed rows must all be padding
        return False
    tagger = nlp.get_pipe("tagger").model
    if tagger.name != "tok2vec-listener>>with_array(softmax)":
        return False
    softmax = tagger.layers[1].layers[0]
    if softmax.attrs.get("softmax_normalize") or tagger.layers[1].attrs.get("pad") != 0:
        return False
    lemmatizer = nlp.get_pipe("lemmatizer")
    if lemmatizer.mode != "rule" or lemmatizer.overwrite:
        return False
    return type(t2v.ops).__name__ == "NumpyOps"


def build(nlp: Any) -> LeanPipeline | None:
    """A ``LeanPipeline`` for ``nlp``, or None when its layout is not the known one."""
    try:
        return LeanPipeline(nlp) if _layout_ok(nlp) else None
    except (AttributeError, KeyError, ValueError, IndexError):
        return None
