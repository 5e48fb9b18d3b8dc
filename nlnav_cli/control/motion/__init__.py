"""Motion: the driver loop, straight drives, turns and hall following with the front guard."""
