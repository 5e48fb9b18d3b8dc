"""Readers: a line read again as a person hears it (a naming, a go-to, an errand, a person,
chat), and the parse rewritten to say only what the reader found."""
