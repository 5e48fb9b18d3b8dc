"""Control: RCL commands -> behaviours -> velocity commands, seeing only lidar and odometry.

Imports from the sim layer are limited to ``nlnav_cli.sim.interfaces``.
"""
