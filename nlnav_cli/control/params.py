"""Tuning of the controller, kept in one frozen record so tests and eval can vary it explicitly."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class ControlParams:
    # driving
    cruise_mps: float = 0.26  # clamped to the model's max_linear_mps
    approach_mps: float = 0.08  # speed for short precise moves (centring on a door)
    # drive_to_s (centring on a door): speed = gain x distance to go, within [min, max];
    # gain x control period (0.2) is well below 1, so the approach cannot overshoot, and
    # the floor moves 2.5 mm a control step against the 12 mm tolerance
    creep_gain_per_s: float = 4.0
    creep_min_mps: float = 0.05
    creep_max_mps: float = 0.22
    default_forward_m: float = 1.0  # move_forward without a distance
    max_forward_m: float = 45.0  # bound on any single drive (generated worlds: ~40 m straights)
    max_command_s: float = 360.0  # bound on any single command (simulated seconds; a ring of ~80 m)
    # turning
    # start slowing this far from the target: at the full 1.82 rad/s a control step turns
    # 5.2 degrees, and turn_by never asks for more than 0.8x the error a step
    turn_slow_rad: float = math.radians(12.0)
    turn_min_radps: float = 0.12
    turn_tolerance_rad: float = math.radians(0.4)
    turn_settle_s: float = 0.25  # within tolerance and still (< 0.02 rad/s) this long
    # front guard: the swept rectangle ahead of the bumper
    guard_margin_m: float = 0.06  # added to the half width on both sides
    stop_gap_m: float = 0.22  # stop when the nearest point ahead is this close to the bumper
    end_gap_m: float = 0.35  # go_down_hall ends this far from the end wall
    last_look_m: float = 1.6  # last_left/right stop this far from the end and read the rest
    slow_gap_m: float = 0.8  # start slowing down when the gap is below this
    # passive alignment
    lookahead_m: float = 1.2
    heading_gain: float = 2.5  # rad/s per rad of heading error
    lateral_gain: float = 1.2  # rad of heading per metre of lateral error
    max_steer_rad: float = math.radians(18.0)
    side_clearance_m: float = 0.12  # keep at least this between body and a side obstacle
    corridor_max_m: float = 2.4  # both sides closer than this: centre between them
    axis_filter: float = 0.25  # weight of a new wall-direction estimate
    align_max_m: float = 1.3  # only walls this close steer the axis (hallway walls, not clutter)
    axis_leash_rad: float = math.radians(6.0)  # the axis stays this close to the last turn's
    doorway_hall_max_m: float = 1.8  # a doorway ends the way only in a hallway this narrow
    # counting
    side_half_window_deg: float = 10.0  # beams averaged each side of 90 degrees
    far_side_m: float = 2.0  # side farther than this: no baseline yet, drive until a wall
    opening_ratio: float = 1.5  # thesis: an opening is 1.5x the baseline
    opening_depth_m: float = 0.5  # ...and at least this deeper than the wall
    rearm_ratio: float = 1.2  # the wall is back when the side is within this of the baseline
    confirm_scans: int = 2  # debounce: consecutive scans that must agree
    min_opening_m: float = 0.55  # narrower gaps are not openings the robot can use
    wall_band_m: float = 0.2  # points this close to the side wall line belong to the wall
    baseline_window_m: float = 1.5  # travel over which the wall line is estimated
    enter_extra_m: float = 0.75  # advance past the wall line by this much to be inside
    enter_max_m: float = 1.6  # ...0.9 m to this far in all, but always enter_past_m past it
    enter_past_m: float = 0.5  # (a robot across a 2.5 m hall is 1.85 m from the far wall)
    # leaving a room (exit_room) and passing openings (pass_left/right)
    door_min_m: float = 0.6  # a doorway's jambs are this far apart at least...
    door_max_m: float = 1.6  # ...and at most
    jamb_jump_m: float = 0.3  # a jamb: the next beam reaches this much further
    door_depth_m: float = 0.4  # beams through a doorway go on this far past its line
    exit_stage_m: float = 0.45  # line up square to the door this far inside it first
    pass_beyond_m: float = 0.15  # pass_left/right stop this far past the opening's far jamb
