"""Mapping: pose tracking from odometry and scans, the occupancy grid and the scan matcher."""
