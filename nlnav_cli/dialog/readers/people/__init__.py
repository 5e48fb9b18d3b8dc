"""People: a person the robot is asked to find, where they are, whose a place is."""
