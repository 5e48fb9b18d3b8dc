"""Eval and bench: the thesis's user study as a command, and the speed figures."""
