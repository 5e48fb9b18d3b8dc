"""Sensing: what one lidar sweep says (points in the base frame, walls, gaps, openings)."""
