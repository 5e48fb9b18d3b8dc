"""Readers: a line read again as a person hears it, and the parse rewritten to say only
what the reader found (reparse.py).

shape/    what every reader judges: sentences and clauses of symbols, whether words say
          anything of a route, pauses said with dots, a lead word that is no step;
namings/  the place here named, a known place renamed;
goings/   a going to a known place however decorated, said vaguely, with its way, an errand;
people/   a person asked after and where they are, whose a place is;
talk/     chat and thanks, asides beside the way.

Imports go one way: every subpackage may use shape/, none uses another (reparse.py, for
all of them, uses namings/ for what a naming says).
"""
