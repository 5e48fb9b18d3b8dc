"""The shape of a line every reader judges: sentences, clauses, route words, pauses, leads."""
