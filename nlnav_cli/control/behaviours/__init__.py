"""Behaviours that find their way through a junction or round a bend (issue 10), from the scan."""
