"""The default pose tracker: wheel odometry as it is (map frame = odometry frame)."""

from __future__ import annotations

from nlnav_cli.sim.interfaces import Odometry, Pose2D, Scan


class OdometryTracker:
    """Trusts the wheel encoders; the mapping layer's tracker corrects them with scans."""

    def __init__(self) -> None:
        self._pose = Pose2D(0.0, 0.0, 0.0)

    def observe(self, odom: Odometry, scan: Scan | None) -> None:
        self._pose = odom.pose

    @property
    def pose(self) -> Pose2D:
        return self._pose
