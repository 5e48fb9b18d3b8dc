"""Navigation: planning on the occupancy grid and following the plan."""
