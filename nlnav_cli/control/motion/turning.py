"""Turning in place by odometry heading (thesis 3.3): full rate, then slow near the target.

The target is taken from the hallway axis the driver keeps, not from the
current heading, so the small heading errors of driving do not add up over
a route; the axis then turns with the robot.
"""

from __future__ import annotations

import math

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.driver import CommandFailed, Driver
from nlnav_cli.sim.interfaces import Twist, wrap_angle


def turn_by(drv: Driver, delta_rad: float) -> None:
    """Rotate by ``delta_rad`` (positive = left) relative to the axis, then stop and settle."""
    p = drv.params
    lim = drv.limits
    yaw0 = drv.odom.pose.yaw_rad
    base = drv.axis_yaw_rad if abs(wrap_angle(yaw0 - drv.axis_yaw_rad)) < math.radians(20) else yaw0
    target = wrap_angle(base + delta_rad)
    drv.set_axis(target)
    w_max = lim.max_angular_radps
    t_end = drv.io.time_s() + 4.0 + abs(delta_rad) / w_max * 3.0
    settled_s = 0.0
    dt = drv.io.control_period_s
    while True:
        err = wrap_angle(target - drv.odom.pose.yaw_rad)
        if abs(err) <= p.turn_tolerance_rad:
            settled_s += dt
            w = 0.0
            if settled_s >= p.turn_settle_s and abs(drv.odom.angular_radps) < 0.02:
                return
        else:
            settled_s = 0.0
            # slow down linearly inside turn_slow_rad, never below turn_min_radps;
            # also never ask for more than can be stopped from within one step
            mag = w_max * min(1.0, abs(err) / p.turn_slow_rad)
            mag = max(p.turn_min_radps, min(mag, abs(err) / dt * 0.8 + p.turn_min_radps))
            w = math.copysign(min(mag, w_max), err)
        if drv.io.time_s() > t_end:
            drv.halt()
            raise CommandFailed(Failure("robot.turn_failed"))
        drv.step(Twist(0.0, w))
