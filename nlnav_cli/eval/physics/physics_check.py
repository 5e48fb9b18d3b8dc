"""How honest the physics is at its speed settings: ``-m nlnav_cli.eval.physics.physics_check``.

The step rate and the contact settings of ``sim/`` trade precision for speed; this
prints the figures the choice was made on, from the truth side: drift of a straight
4 m drive (equal wheel commands), true minus odometry heading over four turns made by
odometry, and how far odometry is from the truth after each study path.
"""

from __future__ import annotations

import argparse
import math

from nlnav_cli.eval.study import run_path, study_paths
from nlnav_cli.sim.interfaces import Pose2D, Twist, wrap_angle
from nlnav_cli.sim.simulator import Simulator


def straight(sim: Simulator, metres: float = 4.0) -> str:
    sim.reset("start")
    s = sim.start_pose
    for _ in range(round(metres / sim.limits.max_linear_mps / sim.control_period_s)):
        sim.step(Twist(sim.limits.max_linear_mps, 0.0))
    for _ in range(10):
        sim.step(Twist())
    t = sim.true_pose()
    dist = math.hypot(t.x_m - s.x_m, t.y_m - s.y_m)
    drift = math.degrees(wrap_angle(t.yaw_rad - s.yaw_rad)) / dist
    return f"straight {dist:.2f} m: yaw drift {drift:+.3f} deg/m"


def turns(sim: Simulator) -> str:
    sim.reset(Pose2D(0.6, 4.0, math.pi / 2))
    errs = []
    for angle in (math.pi / 2, -math.pi / 2, math.pi, math.pi / 2):
        y0, o0 = sim.true_pose().yaw_rad, sim.odometry().pose.yaw_rad
        turned, last = 0.0, o0
        for _ in range(400):
            left = abs(angle) - abs(turned)
            if left <= 0.002:
                break
            sim.step(Twist(0.0, math.copysign(1.5 if left > 0.2 else 0.15, angle)))
            yaw = sim.odometry().pose.yaw_rad
            turned += wrap_angle(yaw - last)
            last = yaw
        for _ in range(4):
            sim.step(Twist())
        true_turn = wrap_angle(sim.true_pose().yaw_rad - y0)
        odom_turn = wrap_angle(sim.odometry().pose.yaw_rad - o0)
        errs.append(math.degrees(wrap_angle(true_turn - odom_turn)))
    return "turns, true - odometry (deg): " + " ".join(f"{e:+.3f}" for e in errs)


def paths(sim: Simulator) -> list[str]:
    out = []
    for sp in study_paths():
        run = run_path(sim, sp)
        o, t, s = sim.odometry().pose, sim.true_pose(), sim.start_pose
        c, sn = math.cos(s.yaw_rad), math.sin(s.yaw_rad)
        dx, dy = t.x_m - s.x_m, t.y_m - s.y_m
        err_m = math.hypot(c * dx + sn * dy - o.x_m, -sn * dx + c * dy - o.y_m)
        err_deg = math.degrees(wrap_angle(t.yaw_rad - s.yaw_rad - o.yaw_rad))
        verdict = "ok" if run.ok else run.reason
        out.append(
            f"{sp.name}: {verdict}, {run.sim_time_s:.2f} s simulated, odometry off the truth by "
            f"{100 * err_m:.1f} cm and {err_deg:+.2f} deg, {sim.collisions} contacts"
        )
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="waffle_pi")
    args = ap.parse_args(argv)
    sim = Simulator("house", start="start", robot=args.robot)
    try:
        print(straight(sim))
        print(turns(sim))
        for line in paths(sim):
            print(line)
    finally:
        sim.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
