"""Command-line options shared by nlnav, nlnav rcl, nlnav eval and nlnav bench."""

from __future__ import annotations

import argparse

from nlnav_cli.sim.faults import Faults

ROBOT_MODELS = ("waffle_pi", "burger")


def add_robot_arguments(p: argparse.ArgumentParser, *, world: bool = True) -> None:
    if world:
        p.add_argument("--world", default="house", help="a world name from worlds/ or a world file")
        p.add_argument("--start", default="start", help="a named start pose of the world")
    p.add_argument("--robot", default="waffle_pi", choices=ROBOT_MODELS, help="Turtlebot3 model")
    p.add_argument("--seed", type=int, default=0, help="seed for every random draw")


def _obstacle(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError("--obstacle takes X,Y in metres, e.g. 0.6,4.0") from None
    return (x, y)


def add_fault_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("faults")
    g.add_argument(
        "--lidar-noise",
        type=float,
        default=0.0,
        metavar="SIGMA",
        help="Gaussian lidar noise, metres (the official simulation uses 0.01)",
    )
    g.add_argument(
        "--lidar-dropout",
        type=float,
        default=0.0,
        metavar="P",
        help="probability that a beam returns nothing",
    )
    g.add_argument(
        "--odom-noise",
        type=float,
        default=0.0,
        metavar="F",
        help="wheel encoder error as a fraction of each step",
    )
    g.add_argument(
        "--odom-bias",
        type=float,
        default=0.0,
        metavar="F",
        help="per-run wheel radius and separation error, up to this fraction (a real robot: 0.02)",
    )
    g.add_argument(
        "--wheel-slip",
        type=float,
        default=0.0,
        metavar="F",
        help="extra rotation the encoders count on turns, up to this fraction (real: 0.02)",
    )
    g.add_argument(
        "--clutter",
        type=int,
        default=0,
        metavar="N",
        help="N static obstacles placed by the seed along the walls",
    )
    g.add_argument(
        "--obstacle",
        type=_obstacle,
        default=None,
        metavar="X,Y",
        help="one cylinder at X,Y that blocks a hallway",
    )


def faults_from_args(args: argparse.Namespace) -> Faults:
    """Raises ValueError with a message a person can act on."""
    return Faults(
        lidar_noise_m=args.lidar_noise,
        lidar_dropout=args.lidar_dropout,
        odom_noise=args.odom_noise,
        odom_bias=args.odom_bias,
        wheel_slip=args.wheel_slip,
        clutter=args.clutter,
        obstacle_xy=args.obstacle,
    )
