"""The simulated world: pybullet physics, the Turtlebot3, its lidar and wheel odometry.

Only ``interfaces`` is visible to the control layer; the rest (world files,
regions, the true pose) serves the simulator, the evaluation and the display.
"""
