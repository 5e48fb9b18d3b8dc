"""The pybullet scene: floor, walls, obstacles and the robot's body, with their contact physics.

The episode logic (stepping, sensors, truth) lives in ``simulator.py``; this
module only builds bodies and keeps their ids.
"""

from __future__ import annotations

from nlnav_cli.sim.bullet import p
from nlnav_cli.sim.clutter import Obstacle
from nlnav_cli.sim.raycast import PrismCaster
from nlnav_cli.sim.robots import RobotSpec
from nlnav_cli.sim.world import WALL_HEIGHT_M, World

# Collision groups. A ray belongs to group 1 (pybullet's default) and masks for WORLD_GROUP,
# so the lidar sees walls and obstacles, never the robot; statics never collide with each other
# (no wall-on-floor contacts to compute).
RAY_GROUP = 1
ROBOT_GROUP = 2
WORLD_GROUP = 4
STATIC_MASK = ROBOT_GROUP | RAY_GROUP
WHEEL_FRICTION = 1.2
CASTER_FRICTION = 0.0
GROUND_FRICTION = 1.0
# measured at 120 Hz: 10 iterations leave a yaw drift of 0.15 deg/m, 30 of 0.02; 50 cost 30 %
# more. With the contact settings below, 15 leave 0.19 deg/m; 30 at 60 Hz leave 0.10.
SOLVER_ITERATIONS = 30
# A contact point is dropped once its bodies are this far apart. Bullet's default (2 cm) keeps
# the points a rolling wheel has left behind: eight contact rows instead of four, each solved
# 30 times a step, for nothing (points apart carry no force). A millimetre keeps the point
# under each wheel and caster; at 40 Hz half a millimetre loses a wheel's point when the wheels
# reverse (0.6 deg of slip in such a turn). (pybullet holds this one value for the process.)
CONTACT_BREAKING_M = 0.001
CASTER_STIFFNESS = 3000.0  # N/m: soft casters share the load evenly, so the robot tracks straight
CASTER_DAMPING = 80.0
COMPOUND_MAX = 16  # pybullet's limit on shapes in one collision-shape array
BOX_HEIGHT_M = 0.6  # furniture and clutter boxes
CYLINDER_HEIGHT_M = 1.7  # person-sized


class Scene:
    """One DIRECT physics client with a world's static bodies and one robot.

    Every static body is also registered, with its footprint, in ``prisms``: the
    lidar casts against that (see ``raycast.py``)."""

    def __init__(self, world: World, spec: RobotSpec, physics_hz: int) -> None:
        self.prisms = PrismCaster()
        self.client = p.connect(p.DIRECT)
        try:
            self._setup(physics_hz)
            self.plane = self._floor()
            self._add_walls(world)
            self.robot, self.wheels = self._load_robot(spec)
        except BaseException:
            self.close()
            raise

    def add_obstacle(self, ob: Obstacle) -> int:
        """A static box or cylinder standing on the floor; returns its body id."""
        cid = self.client
        if ob.kind == "box":
            h = BOX_HEIGHT_M
            shape = p.createCollisionShape(
                p.GEOM_BOX, halfExtents=[ob.size / 2, ob.size / 2, h / 2], physicsClientId=cid
            )
            body = self._static(shape, [ob.x, ob.y, h / 2])
            half = ob.size / 2
            self.prisms.add_box(body, ob.x - half, ob.y - half, ob.x + half, ob.y + half, h)
        else:
            h = CYLINDER_HEIGHT_M
            shape = p.createCollisionShape(
                p.GEOM_CYLINDER, radius=ob.size / 2, height=h, physicsClientId=cid
            )
            body = self._static(shape, [ob.x, ob.y, h / 2])
            self.prisms.add_cylinder(body, ob.x, ob.y, ob.size / 2, h)
        return body

    def remove(self, body: int) -> None:
        p.removeBody(body, physicsClientId=self.client)
        self.prisms.remove(body)

    def close(self) -> None:
        if self.client >= 0:
            p.disconnect(self.client)
            self.client = -1

    def _setup(self, physics_hz: int) -> None:
        cid = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=cid)
        p.setPhysicsEngineParameter(
            fixedTimeStep=1.0 / physics_hz,
            numSubSteps=0,
            deterministicOverlappingPairs=1,
            numSolverIterations=SOLVER_ITERATIONS,
            # the pyramid friction model: as exact here (turns match odometry within 0.01 deg)
            # and a quarter cheaper than the implicit cone
            enableConeFriction=0,
            contactBreakingThreshold=CONTACT_BREAKING_M,
            physicsClientId=cid,
        )

    def _static(self, shape: int, position: list[float]) -> int:
        # Static rigid bodies (maximal coordinates) step a third faster than fixed multibodies.
        cid = self.client
        body = p.createMultiBody(
            0, shape, basePosition=position, useMaximalCoordinates=True, physicsClientId=cid
        )
        p.setCollisionFilterGroupMask(body, -1, WORLD_GROUP, STATIC_MASK, physicsClientId=cid)
        return body

    def _floor(self) -> int:
        shape = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=self.client)
        plane = self._static(shape, [0.0, 0.0, 0.0])
        p.changeDynamics(plane, -1, lateralFriction=GROUND_FRICTION, physicsClientId=self.client)
        return plane

    def _add_walls(self, world: World) -> None:
        """The walls as a few compound bodies (pybullet takes 16 boxes per compound)."""
        boxes = world.wall_boxes
        h = WALL_HEIGHT_M / 2
        for k in range(0, len(boxes), COMPOUND_MAX):
            chunk = boxes[k : k + COMPOUND_MAX]
            shape = p.createCollisionShapeArray(
                [p.GEOM_BOX] * len(chunk),
                halfExtents=[[(b[2] - b[0]) / 2, (b[3] - b[1]) / 2, h] for b in chunk],
                collisionFramePositions=[[(b[0] + b[2]) / 2, (b[1] + b[3]) / 2, h] for b in chunk],
                physicsClientId=self.client,
            )
            body = self._static(shape, [0.0, 0.0, 0.0])
            for i, b in enumerate(chunk):
                self.prisms.add_box((body, i), *b, WALL_HEIGHT_M)

    def _load_robot(self, spec: RobotSpec) -> tuple[int, list[int]]:
        cid = self.client
        robot = p.loadURDF(
            str(spec.urdf_path),
            [0, 0, 0],
            flags=p.URDF_USE_INERTIA_FROM_FILE | p.URDF_USE_IMPLICIT_CYLINDER,
            physicsClientId=cid,
        )
        names = {
            p.getJointInfo(robot, j, physicsClientId=cid)[1].decode(): j
            for j in range(p.getNumJoints(robot, physicsClientId=cid))
        }
        wheels = [names["wheel_left_joint"], names["wheel_right_joint"]]
        for link in [-1, *names.values()]:
            p.setCollisionFilterGroupMask(
                robot, link, ROBOT_GROUP, WORLD_GROUP, physicsClientId=cid
            )
        for j in wheels:
            p.changeDynamics(
                robot,
                j,
                lateralFriction=WHEEL_FRICTION,
                spinningFriction=0.0,
                rollingFriction=0.0,
                physicsClientId=cid,
            )
        for j in (j for n, j in names.items() if n.startswith("caster")):
            p.changeDynamics(
                robot,
                j,
                lateralFriction=CASTER_FRICTION,
                spinningFriction=0.0,
                rollingFriction=0.0,
                contactStiffness=CASTER_STIFFNESS,
                contactDamping=CASTER_DAMPING,
                physicsClientId=cid,
            )
        return robot, wheels
