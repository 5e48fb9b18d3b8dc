"""Behaviours built on sensing and motion: counting openings and entering, leaving a room,
finding the way through a junction or round a bend (issue 10)."""
