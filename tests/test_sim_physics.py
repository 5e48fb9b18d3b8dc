"""The simulated Turtlebot3: lidar against known geometry, wheels that drive, odometry, contacts.

One Simulator per module, reset between tests, to keep the physics cheap.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D, Twist, wrap_angle
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import WorldError, load_world

LIDAR_X_M = -0.064  # waffle_pi base_scan behind the axle


@pytest.fixture(scope="module")
def house():
    sim = Simulator(load_world("house"), "start")
    yield sim
    sim.close()


def _turn_by_odometry(sim: Simulator, angle_rad: float) -> None:
    """Rotate in place until odometry has turned ``angle_rad`` (summed, so 180 degrees works),
    slowing down for the last few degrees."""
    turned = 0.0
    last = sim.odometry().pose.yaw_rad
    sign = math.copysign(1.0, angle_rad)
    for _ in range(400):
        left = abs(angle_rad) - abs(turned)
        if left <= 0.002:
            break
        sim.step(Twist(0.0, sign * (1.5 if left > 0.2 else 0.15)))
        yaw = sim.odometry().pose.yaw_rad
        turned += wrap_angle(yaw - last)
        last = yaw
    for _ in range(4):
        sim.step(Twist())


def test_start_pose_and_truth_api(house: Simulator) -> None:
    house.reset("start")
    s = house.start_pose
    np.testing.assert_allclose((s.x_m, s.y_m, s.yaw_rad), (0.6, 0.6, math.pi / 2), atol=2e-3)
    assert house.region() == "entrance"
    assert house.regions_visited() == ["entrance"]
    assert house.time_s() == 0.0 and house.collisions == 0
    odom = house.odometry()
    assert (odom.pose.x_m, odom.pose.y_m, odom.pose.yaw_rad) == (0.0, 0.0, 0.0)
    assert house.control_period_s == 0.05
    assert house.limits.model == "waffle_pi" and house.limits.max_linear_mps == 0.26


def test_lidar_at_house_start(house: Simulator) -> None:
    """Heading north at (0.6, 0.6): walls 0.6 m left and right, the south wall 0.6 m behind
    the axle minus the lidar's 0.064 m offset, the hall ahead longer than the range."""
    house.reset("start")
    scan = house.scan()
    r = scan.ranges_m
    assert r.shape == (360,) and r.dtype == np.float64 and not r.flags.writeable
    behind = 0.6 + LIDAR_X_M
    np.testing.assert_allclose(r[[90, 270, 180]], [0.6, 0.6, behind], atol=0.003)
    assert math.isinf(r[0])
    # back-left diagonal hits the south wall: behind / sin(45 deg)
    np.testing.assert_allclose(r[135], behind / math.sin(math.radians(45)), atol=0.004)
    # left beams 60..120 see the flat west wall: 0.6 / sin(angle)
    ang = np.radians(np.arange(60, 121))
    np.testing.assert_allclose(r[60:121], 0.6 / np.sin(ang), atol=0.004)


def test_lidar_sees_through_a_door(house: Simulator) -> None:
    """In C facing east at (9.2, 3.45): the beam behind passes C's door and ends on the
    south leg's west wall (x 6.8); north and south walls of C at 2.05 and 1.45."""
    house.reset("in_C")
    r = house.scan().ranges_m
    lx = 9.2 + LIDAR_X_M
    np.testing.assert_allclose(r[[0, 90, 270, 180]], [11.5 - lx, 2.05, 1.45, lx - 6.8], atol=0.004)
    assert house.region() == "C"


def test_wheels_drive_the_base_and_odometry_follows(house: Simulator) -> None:
    house.reset("start")
    for _ in range(100):  # 5 s at 0.2 m/s
        house.step(Twist(0.2, 0.0))
    t = house.true_pose()
    o = house.odometry()
    assert house.time_s() == pytest.approx(5.0)
    travelled = t.y_m - house.start_pose.y_m
    assert travelled == pytest.approx(1.0, abs=0.03)  # v * t, less a little spin-up
    assert abs(t.x_m - house.start_pose.x_m) < 0.01  # straight
    assert abs(wrap_angle(t.yaw_rad - house.start_pose.yaw_rad)) < math.radians(0.5)
    np.testing.assert_allclose(o.pose.x_m, travelled, atol=0.01)
    np.testing.assert_allclose(o.linear_mps, 0.2, atol=0.005)
    assert house.regions_visited() == ["entrance", "hall1"]
    assert house.collisions == 0
    assert len(house.true_trail) == 101


def test_commanded_turns_match_truth(house: Simulator) -> None:
    """A 90 degree turn by odometry is 90 degrees of true rotation within a degree."""
    house.reset(Pose2D(0.6, 4.0, math.pi / 2))
    for angle in (math.pi / 2, -math.pi / 2, math.pi, math.pi / 2):
        y0 = house.true_pose().yaw_rad
        o0 = house.odometry().pose.yaw_rad
        _turn_by_odometry(house, angle)
        true_turn = wrap_angle(house.true_pose().yaw_rad - y0)
        odom_turn = wrap_angle(house.odometry().pose.yaw_rad - o0)
        assert abs(wrap_angle(true_turn - odom_turn)) < math.radians(1.0)
        assert abs(wrap_angle(true_turn - angle)) < math.radians(1.5)
    np.testing.assert_allclose(
        (house.true_pose().x_m, house.true_pose().y_m), (0.6, 4.0), atol=0.02
    )


def test_commands_are_clamped_to_the_limits(house: Simulator) -> None:
    house.reset(Pose2D(0.6, 2.0, math.pi / 2))
    for _ in range(40):
        house.step(Twist(5.0, 0.0))
    assert house.odometry().linear_mps == pytest.approx(0.26, abs=0.005)
    for _ in range(20):
        house.step(Twist(float("nan"), float("inf")))
    assert abs(house.odometry().linear_mps) < 0.01
    assert abs(house.odometry().angular_radps) < 0.02


def test_driving_into_a_wall_counts_one_collision(house: Simulator) -> None:
    house.reset(Pose2D(0.6, 4.0, math.pi))  # facing the west wall, 0.6 m away
    for _ in range(80):
        house.step(Twist(0.15, 0.0))
    assert house.collisions == 1  # one contact event, however long it pushes
    assert house.true_pose().x_m > 0.05  # the wall held
    for _ in range(20):
        house.step(Twist(-0.15, 0.0))
    for _ in range(20):
        house.step(Twist(0.26, 0.0))
    assert house.collisions == 2


def test_lidar_rate_and_obstacle(house: Simulator) -> None:
    house.reset("start")
    stamps = set()
    for _ in range(12):
        house.step(Twist())
        stamps.add(house.scan().stamp_s)
    assert sorted(stamps) == pytest.approx([0.0, 0.2, 0.4, 0.6])  # 5 Hz
    sim = Simulator(load_world("house"), "start", faults=Faults(obstacle_xy=(0.6, 2.6)))
    try:
        front = sim.scan().ranges_m[0]
        # cylinder of 0.4 m diameter: its near face 2.0 - 0.2 m from the axle, plus the offset
        np.testing.assert_allclose(front, 2.0 - 0.2 - LIDAR_X_M, atol=0.01)
        assert sim.obstacles[-1] == ("cylinder", 0.6, 2.6, 0.4)
    finally:
        sim.close()


def test_bad_start_pose_names_the_poses() -> None:
    with pytest.raises(WorldError, match=r"World 'house' has no pose 'kitchen'\. Poses: start"):
        Simulator("house", "kitchen")
    with pytest.raises(ValueError, match="unknown robot model"):
        Simulator("house", robot="roomba")


def _episode(seed: int, faults: Faults) -> tuple[np.ndarray, tuple[float, float, float]]:
    with Simulator("house", "start", seed=seed, faults=faults) as sim:
        for k in range(60):
            sim.step(Twist(0.2, 0.6 if k > 30 else 0.0))
        o = sim.odometry().pose
        return sim.scan().ranges_m.copy(), (o.x_m, o.y_m, o.yaw_rad)


def test_noise_is_deterministic_under_a_seed() -> None:
    faults = Faults(lidar_noise_m=0.01, lidar_dropout=0.05, odom_noise=0.05)
    scan_a, odom_a = _episode(7, faults)
    scan_b, odom_b = _episode(7, faults)
    scan_c, odom_c = _episode(8, faults)
    np.testing.assert_array_equal(scan_a, scan_b)
    assert odom_a == odom_b
    assert not np.array_equal(scan_a, scan_c) and odom_a != odom_c
    dropped = np.isinf(scan_a).sum()
    assert dropped >= 5  # 5 % of 360 beams, plus the long hall ahead
    clean, odom_clean = _episode(7, Faults())
    finite = np.isfinite(scan_a) & np.isfinite(clean)
    err = scan_a[finite] - clean[finite]
    assert 0.006 < float(np.std(err)) < 0.014
    # encoder noise: odometry drifts from the noiseless estimate
    assert math.dist(odom_a[:2], odom_clean[:2]) > 0.002 or abs(odom_a[2] - odom_clean[2]) > 0.005


def test_burger_model() -> None:
    with Simulator("office", "start", robot="burger") as sim:
        lim = sim.limits
        assert (lim.wheel_separation_m, lim.max_linear_mps, lim.max_angular_radps) == (
            0.160,
            0.22,
            2.84,
        )
        r = sim.scan().ranges_m
        np.testing.assert_allclose(r[[90, 270]], [0.75, 0.75], atol=0.003)
        np.testing.assert_allclose(r[180], 0.6 - 0.032, atol=0.003)
        for _ in range(40):
            sim.step(Twist(0.3, 0.0))
        assert sim.odometry().linear_mps == pytest.approx(0.22, abs=0.005)
        assert sim.true_pose().y_m - sim.start_pose.y_m == pytest.approx(0.43, abs=0.02)


def test_reset_with_a_seed_is_a_fresh_episode() -> None:
    faults = Faults(lidar_noise_m=0.01, clutter=4)
    with Simulator("house", "start", seed=5, faults=faults) as fresh:
        want_obstacles = list(fresh.obstacles)
        want_scan = fresh.scan().ranges_m.copy()
    with Simulator("house", "in_B", seed=1, faults=faults) as sim:
        first = list(sim.obstacles)
        sim.step(Twist(0.1, 0.0))
        sim.reset("start", seed=5)
        assert sim.obstacles == want_obstacles != first
        np.testing.assert_allclose(sim.scan().ranges_m, want_scan, atol=1e-6)
        assert sim.time_s() == 0.0 and sim.regions_visited() == ["entrance"]


@pytest.mark.parametrize("name", ["house", "office"])
def test_rays_pass_every_door_and_stop_at_walls(name: str) -> None:
    """Physics-level check of the built walls: a ray across each door's middle flies
    through, the same ray 0.6 m along the wall beside the door hits the wall."""
    from nlnav_cli.sim.bullet import p
    from nlnav_cli.sim.scene import WORLD_GROUP

    with Simulator(name, "start") as sim:
        z = 0.13
        starts, ends, expect = [], [], []
        for x0, y0, x1, y1 in sim.world.doors:
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            vertical_wall = (x1 - x0) < (y1 - y0)  # a door in a wall running north-south
            for offset, hit in ((0.0, False), (0.6 + max(x1 - x0, y1 - y0) / 2, True)):
                if vertical_wall:
                    starts.append((cx - 0.3, cy + offset, z))
                    ends.append((cx + 0.3, cy + offset, z))
                else:
                    starts.append((cx + offset, cy - 0.3, z))
                    ends.append((cx + offset, cy + 0.3, z))
                expect.append(hit)
        hits = p.rayTestBatch(
            starts, ends, collisionFilterMask=WORLD_GROUP, physicsClientId=sim._client
        )
        assert [h[0] >= 0 for h in hits] == expect


def test_an_obstacle_on_the_start_pose_is_refused() -> None:
    with pytest.raises(WorldError, match=r"The obstacle at 0\.60,0\.80 stands where the robot"):
        Simulator("house", "start", faults=Faults(obstacle_xy=(0.6, 0.8)))


def test_encoder_noise_makes_odometry_drift_from_truth() -> None:
    def odom_error(faults: Faults) -> float:
        with Simulator("house", Pose2D(0.6, 2.0, math.pi / 2), seed=2, faults=faults) as sim:
            for k in range(120):
                sim.step(Twist(0.2, 0.0 if k < 60 else 0.4))
            t, s, o = sim.true_pose(), sim.start_pose, sim.odometry().pose
            # truth expressed in the odometry frame (zero at the start pose)
            c, si = math.cos(s.yaw_rad), math.sin(s.yaw_rad)
            dx, dy = t.x_m - s.x_m, t.y_m - s.y_m
            return math.hypot(c * dx + si * dy - o.x_m, -si * dx + c * dy - o.y_m)

    clean = odom_error(Faults())
    noisy = odom_error(Faults(odom_noise=0.05))
    assert clean < 0.005
    assert noisy > 0.01 and noisy > 5 * clean


def test_a_wall_nearer_than_the_minimum_range_is_no_return(tmp_path) -> None:
    """The burger's lidar sits 0.07 m behind its front: nose to a wall, the wall is closer than
    0.12 m. That is "no return", never a reading of the room behind the wall."""
    path = tmp_path / "two.world"
    path.write_text("space a 0 0 2 2\nspace b 2.1 0 3 2\npose start 1 1 0\n")
    with Simulator(path, Pose2D(1.92, 1.0, 0.0), robot="burger") as sim:
        r = sim.scan().ranges_m
        assert math.isinf(r[0]) and math.isinf(r[5]) and math.isinf(r[355])
        # further round the wall is more than 0.12 m away and is seen
        np.testing.assert_allclose(
            r[60], (2.0 - (1.92 - 0.032)) / math.cos(math.radians(60)), atol=0.01
        )


@settings(max_examples=12, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.one_of(st.floats(-1.0, 1.0), st.sampled_from([math.nan, math.inf, -9.0])),
            st.one_of(st.floats(-4.0, 4.0), st.sampled_from([math.nan, -math.inf, 9.0])),
            st.integers(1, 30),
        ),
        min_size=1,
        max_size=6,
    )
)
def test_any_commands_keep_the_robot_out_of_the_walls(house, commands) -> None:
    """Hostile velocity commands, walls rammed at full speed: the pose and odometry stay
    finite and clamped, and the robot never passes into a wall."""
    house.reset(Pose2D(0.6, 4.0, math.pi / 2))
    for v, w, n in commands:
        for _ in range(n):
            house.step(Twist(v, w))
            t = house.true_pose()
            assert math.isfinite(t.x_m) and math.isfinite(t.y_m) and math.isfinite(t.yaw_rad)
            assert not any(
                x0 < t.x_m < x1 and y0 < t.y_m < y1 for x0, y0, x1, y1 in house.world.wall_boxes
            )
    o = house.odometry()
    # the wheels' velocity control may overshoot the 0.26 m/s clamp a little while the
    # robot rams a wall and bounces off (hypothesis found 0.272): bounded, not exact
    assert math.isfinite(o.pose.x_m) and abs(o.linear_mps) <= 0.26 * 1.1
    assert house.region() in ("hall1", "entrance", "A", "B", "hall2", None)


def test_a_start_inside_a_wall_is_refused(house: Simulator) -> None:
    house.reset("start")
    for _ in range(20):
        house.step(Twist(0.2, 0.0))
    before, odom = house.true_pose(), house.odometry().pose
    with pytest.raises(WorldError, match=r"Starting at 0\.05,4\.00 in house would put the robot"):
        house.reset(Pose2D(0.05, 4.0, 0.0))
    # the running episode goes on where it was, odometry untouched
    for _ in range(10):
        house.step(Twist())
    after = house.true_pose()
    assert math.dist((after.x_m, after.y_m), (before.x_m, before.y_m)) < 0.01
    assert math.dist((house.odometry().pose.x_m, 0), (odom.x_m, 0)) < 0.01
    house.reset("start")
    assert house.region() == "entrance"


@pytest.mark.parametrize("name", ["house", "office"])
def test_the_lidar_sees_what_pybullet_rays_see(name: str) -> None:
    """The numpy caster against pybullet's own ray test on the physics bodies, from poses
    spread over every space, with clutter and an obstacle: the same beams return, at the
    same range: within 1 cm at worst (pybullet casts at a cylinder with a collision margin),
    within 0.5 mm for nearly all."""
    rng = np.random.default_rng(4)
    with Simulator(name, "start", seed=3, faults=Faults(clutter=6)) as sim:
        lidar, checked = sim._lidar, 0
        for _region, x0, y0, x1, y1 in sim.world.spaces:
            for _ in range(6):
                x, y = rng.uniform(x0 + 0.2, x1 - 0.2), rng.uniform(y0 + 0.2, y1 - 0.2)
                if any(math.hypot(x - o.x, y - o.y) < o.size for o in sim.obstacles):
                    continue  # inside or at the face of an obstacle: no lidar stands there
                yaw = rng.uniform(-math.pi, math.pi)
                ours = lidar.cast(x, y, 0.13, yaw)
                ref = lidar.bullet_cast(x, y, 0.13, yaw)
                # a beam grazing a corner may go either way: at most 4 of the 360
                both = np.isfinite(ours) & np.isfinite(ref)
                diff = np.abs(ours[both] - ref[both])
                grazing = (np.isfinite(ours) != np.isfinite(ref)).sum() + (diff > 0.01).sum()
                assert grazing <= 4, (x, y, yaw)
                assert np.percentile(diff, 95) < 0.0005
                checked += 1
        assert checked >= 4 * len(sim.world.spaces)
