"""nlnav: steer a simulated Turtlebot3 through a house with plain English."""

from __future__ import annotations

__version__ = "0.1.0"
