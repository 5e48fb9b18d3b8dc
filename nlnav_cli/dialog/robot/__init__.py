"""The robot side of a session: the rig (world, simulator, executor), pacing, driving a plan,
and the lines typed while it drives."""
