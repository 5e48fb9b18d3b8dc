"""The route-graph oracle: the world file read as a person following directions reads it
(openings by side, ends, bends, ways out), and RCL run on it without physics."""
