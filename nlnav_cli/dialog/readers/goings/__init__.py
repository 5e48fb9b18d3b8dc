"""Goings: a line that sends the robot to a place, however it is said or decorated."""
