"""The simulated Turtlebot3 in a world: headless pybullet physics behind the RobotIO boundary.

The controller sees only ``RobotIO`` (limits, clock, scan, odometry, step). The
truth API below it (true pose, regions, collisions, trail) exists for the
evaluation and the display and must never feed back into control.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from nlnav_cli.messages import say
from nlnav_cli.sim.bullet import p
from nlnav_cli.sim.clutter import Obstacle, place_clutter
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotLimits, Scan, Twist
from nlnav_cli.sim.lidar import RANGE_MAX_M, RANGE_MIN_M, Lidar, corrupt
from nlnav_cli.sim.odometry import WheelOdometry
from nlnav_cli.sim.preflight import OBSTACLE_DIAMETER_M, check_obstacle_clear, resolve_start
from nlnav_cli.sim.robots import robot_spec
from nlnav_cli.sim.scene import WORLD_GROUP, Scene
from nlnav_cli.sim.world import World, WorldError, load_world

CONTROL_PERIOD_S = 0.05
# Two physics steps per control period. Measured with the contact settings of scene.py
# (python -m nlnav_cli.eval.physics_check): at 40 Hz turns match odometry within 0.04 deg
# and odometry ends the study paths within 1.1 cm of the truth (60 Hz: 0.03 deg, 0.5 cm,
# for half as much physics again); at 20 Hz wheels slip in turns (2 deg a turn).
PHYSICS_HZ = 40
SCAN_EVERY = 4  # control periods per lidar sweep: 0.2 s, the LDS-01's 5 Hz
MAX_TRAIL_POINTS = 20_000  # true trail for the display: ~2 MB at most, however long the session
SETTLE_STEPS = round(0.2 * PHYSICS_HZ)  # physics steps (0.2 s) to settle on the wheels at start
TOUCH_M = 0.001  # contact distance that counts as touching
# Contact is only asked of the physics when the robot could be touching something: its body
# lies within a centimetre of the footprint circle (a test pins that), so while the nearest
# wall or obstacle is farther than that circle and this slack, it cannot be.
CONTACT_SLACK_M = 0.03


class Simulator:
    """One pybullet DIRECT client holding a world, its obstacles and one robot."""

    def __init__(
        self,
        world: World | str | Path,
        start: str | Pose2D = "start",
        robot: str = "waffle_pi",
        seed: int = 0,
        faults: Faults | None = None,
    ) -> None:
        self.world = world if isinstance(world, World) else load_world(world)
        self._spec = robot_spec(robot)
        self._limits = self._spec.limits()
        self.faults = faults or Faults()
        self._rng = np.random.default_rng(seed)
        self._substeps = round(CONTROL_PERIOD_S * PHYSICS_HZ)
        self._resolve(start)  # check before connecting, so a bad name leaks nothing
        self._scene = Scene(self.world, self._spec, PHYSICS_HZ)
        self._client = self._scene.client
        self._robot = self._scene.robot
        self._wheels = self._scene.wheels
        try:
            self._obstacle_bodies: list[int] = []
            self.obstacles: list[Obstacle] = self._place_obstacles()
            self._lidar = Lidar(self._client, WORLD_GROUP, self._scene.prisms)
            self._odom = WheelOdometry(
                self._spec.wheel_radius_m,
                self._spec.wheel_separation_m,
                self.faults.odom_noise,
                self._rng,
                bias=self.faults.odom_bias,
                slip=self.faults.wheel_slip,
            )
            self.reset(start)
        except BaseException:
            self._scene.close()
            raise

    # ---- RobotIO -------------------------------------------------------------------------
    @property
    def limits(self) -> RobotLimits:
        return self._limits

    @property
    def control_period_s(self) -> float:
        return CONTROL_PERIOD_S

    def time_s(self) -> float:
        return self._steps * CONTROL_PERIOD_S

    def scan(self) -> Scan:
        return self._scan

    def odometry(self) -> Odometry:
        return self._odom.message

    def step(self, cmd: Twist) -> None:
        lim = self._limits
        v, w = cmd.linear_mps, cmd.angular_radps
        # clamped to the limits; a command that is not finite is zero
        v = max(-lim.max_linear_mps, min(lim.max_linear_mps, v)) if math.isfinite(v) else 0.0
        w = max(-lim.max_angular_radps, min(lim.max_angular_radps, w)) if math.isfinite(w) else 0.0
        # The firmware drives the wheels with its own calibration (off under --odom-bias).
        r_l, r_r, sep = self._odom.calibration
        target = ((v - w * sep / 2) / r_l, (v + w * sep / 2) / r_r)
        # The motor controller ramps the wheel speeds (an acceleration limit, as the
        # Dynamixel profile does); a step change would make the wheels slip and the base yaw.
        max_dw = self._spec.wheel_accel_radps2 / PHYSICS_HZ
        cid = self._client
        for _ in range(self._substeps):
            if self._wheel_cmd != target:
                self._wheel_cmd = (_ramp(self._wheel_cmd[0], target[0], max_dw),
                                   _ramp(self._wheel_cmd[1], target[1], max_dw))  # fmt: skip
                self._drive_wheels(self._wheel_cmd)
            p.stepSimulation(physicsClientId=cid)
        self._steps += 1
        self._after_step()

    def _drive_wheels(self, speeds_radps: tuple[float, ...]) -> None:
        torque = self._spec.wheel_max_torque_nm
        p.setJointMotorControlArray(
            self._robot,
            self._wheels,
            p.VELOCITY_CONTROL,
            targetVelocities=list(speeds_radps),
            forces=[torque, torque],
            physicsClientId=self._client,
        )

    # ---- truth API (display and evaluation only) -------------------------------------------
    def true_pose(self) -> Pose2D:
        return self._true

    @property
    def start_pose(self) -> Pose2D:
        return self._start

    def region(self) -> str | None:
        return self.world.region_at(self._true.x_m, self._true.y_m)

    def regions_visited(self) -> list[str]:
        return list(self._regions)

    @property
    def collisions(self) -> int:
        return self._collisions

    @property
    def true_trail(self) -> list[tuple[float, float]]:
        return list(self._trail)

    def reset(self, start: str | Pose2D = "start", seed: int | None = None) -> None:
        """A new episode in the same client: the robot placed at ``start``, odometry at zero.

        With ``seed`` the episode is drawn afresh from that seed, as a new
        ``Simulator(seed=seed)`` would be: the noise stream and the clutter layout.
        """
        pose = self._resolve(start)
        self._check_clear(pose, start)
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self._odom.reseed(self._rng)
            if self.faults.clutter:
                for body in self._obstacle_bodies:
                    self._scene.remove(body)
                self._obstacle_bodies = []
                self.obstacles = self._place_obstacles()
        cid = self._client
        before = (self._true, self._wheel_angles()) if hasattr(self, "_true") else None
        self._place(pose, (0.0, 0.0))
        try:
            self._check_free(start)
        except WorldError:
            if before is not None:  # leave the running episode as it was
                self._place(*before)
            raise
        for _ in range(SETTLE_STEPS):
            p.stepSimulation(physicsClientId=cid)
        self._steps = 0
        self._collisions = 0
        self._touching = False
        self._free_m = 0.0  # look at the surroundings afresh at the first step
        self._true = self._read_pose()
        self._start = self._true
        self._trail: list[tuple[float, float]] = []
        self._regions: list[str] = []
        left, right = self._wheel_angles()
        self._odom.reset(left, right, 0.0)
        self._record()
        self._scan = self._make_scan()

    def close(self) -> None:
        self._scene.close()

    def _place(self, pose: Pose2D, wheel_angles_rad: tuple[float, float]) -> None:
        """Put the robot down at rest: only ever at the start of an episode."""
        cid = self._client
        quat = p.getQuaternionFromEuler([0.0, 0.0, pose.yaw_rad])
        p.resetBasePositionAndOrientation(
            self._robot, [pose.x_m, pose.y_m, 0.0], quat, physicsClientId=cid
        )
        p.resetBaseVelocity(self._robot, [0, 0, 0], [0, 0, 0], physicsClientId=cid)
        for j, angle in zip(self._wheels, wheel_angles_rad, strict=True):
            p.resetJointState(self._robot, j, angle, 0.0, physicsClientId=cid)
        self._wheel_cmd: tuple[float, ...] = (0.0, 0.0)
        self._drive_wheels(self._wheel_cmd)

    def __enter__(self) -> Simulator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ---- internals -----------------------------------------------------------------------
    def _resolve(self, start: str | Pose2D) -> Pose2D:
        return resolve_start(self.world, start)

    def _check_free(self, start: str | Pose2D) -> None:
        """A start pose that puts the robot's body into a wall or an obstacle is refused."""
        cid = self._client
        p.performCollisionDetection(physicsClientId=cid)
        contacts = p.getContactPoints(bodyA=self._robot, physicsClientId=cid)
        if any(c[2] != self._scene.plane and c[8] < -TOUCH_M for c in contacts):
            pose = self._resolve(start)
            name = start if isinstance(start, str) else f"{pose.x_m:.2f},{pose.y_m:.2f}"
            raise WorldError(say("world.pose_in_wall", pose=name, world=self.world.name))

    def _check_clear(self, pose: Pose2D, start: str | Pose2D) -> None:
        check_obstacle_clear(self.faults, self._limits, pose, start)

    def _place_obstacles(self) -> list[Obstacle]:
        obstacles = [Obstacle(f.kind, f.x_m, f.y_m, f.size_m) for f in self.world.furniture]
        if self.faults.clutter:
            obstacles += place_clutter(self.world, self.faults.clutter, self._rng, obstacles)
        if self.faults.obstacle_xy is not None:
            x, y = self.faults.obstacle_xy
            obstacles.append(Obstacle("cylinder", x, y, OBSTACLE_DIAMETER_M))
        self._obstacle_bodies = [self._scene.add_obstacle(ob) for ob in obstacles]
        return obstacles

    def _read_pose(self) -> Pose2D:
        pos, q = p.getBasePositionAndOrientation(self._robot, physicsClientId=self._client)
        x, y, z, w = q
        yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        self._z = pos[2]
        return Pose2D(pos[0], pos[1], yaw)

    def _wheel_angles(self) -> tuple[float, float]:
        states = p.getJointStates(self._robot, self._wheels, physicsClientId=self._client)
        return states[0][0], states[1][0]

    def _after_step(self) -> None:
        before = self._true
        self._true = t = self._read_pose()
        left, right = self._wheel_angles()
        self._odom.update(left, right, self.time_s(), CONTROL_PERIOD_S)
        self._record()
        self._free_m -= math.hypot(t.x_m - before.x_m, t.y_m - before.y_m)
        if self._free_m <= 0.0:
            reach = self._limits.footprint_radius_m + 0.01 + CONTACT_SLACK_M
            self._free_m = self._scene.prisms.clearance(t.x_m, t.y_m) - reach
        if self._free_m > 0.0:
            touching = False  # nothing static within reach of the body
        else:
            contacts = p.getContactPoints(bodyA=self._robot, physicsClientId=self._client)
            # Bullet also reports points a little apart (within its contact threshold): only
            # points touching or pressed in are contact.
            touching = any(c[2] != self._scene.plane and c[8] <= TOUCH_M for c in contacts)
        if touching and not self._touching:
            self._collisions += 1
        self._touching = touching
        if self._steps % SCAN_EVERY == 0:
            self._scan = self._make_scan()

    def _record(self) -> None:
        t = self._true
        self._trail.append((t.x_m, t.y_m))
        if len(self._trail) > MAX_TRAIL_POINTS:  # a long session: thin the trail, keep its shape
            del self._trail[1::2]
        region = self.world.region_at(t.x_m, t.y_m)
        if region is not None and (not self._regions or self._regions[-1] != region):
            self._regions.append(region)

    def _make_scan(self) -> Scan:
        t = self._true
        sx = self._spec.scan_x_m
        c, s = math.cos(t.yaw_rad), math.sin(t.yaw_rad)
        ranges = self._lidar.cast(
            t.x_m + c * sx, t.y_m + s * sx, self._z + self._spec.scan_z_m, t.yaw_rad
        )
        f = self.faults
        if f.lidar_noise_m > 0.0 or f.lidar_dropout > 0.0:
            ranges = corrupt(ranges, f.lidar_noise_m, f.lidar_dropout, self._rng)
        ranges.setflags(write=False)
        return Scan(self.time_s(), ranges, range_min_m=RANGE_MIN_M, range_max_m=RANGE_MAX_M)


def _ramp(current: float, target: float, max_step: float) -> float:
    """One physics step of the motor controller's speed ramp toward ``target``."""
    if abs(target - current) <= max_step:
        return target
    return current + math.copysign(max_step, target - current)
