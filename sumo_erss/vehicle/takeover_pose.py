"""The ego's pose when it is taken over from SUMO.

SUMO moves a vehicle's front bumper along its lane and reports as its angle the chord
from the back to the front bumper: just after a junction (a ramp joining the
acceleration lane) the back is still on the previous lane, and that angle differs from
the direction the vehicle moves in by up to a few hundredths of a radian. A bicycle
state with that yaw and no yaw rate or sideslip moves along the chord, across its lane
(0.025 rad at 23 m/s is 0.6 m/s). The ego is taken over as it moves: along the road at
its front bumper, the front bumper where SUMO put it.
"""

from __future__ import annotations

import dataclasses
import math

from sumo_erss.road.frenet import ReferenceLine
from sumo_erss.vehicle.bicycle import BicycleParams, BicycleState


def along_the_road(state: BicycleState, ref: ReferenceLine, vehicle: BicycleParams) -> BicycleState:
    """``state`` turned about its front bumper to the heading of ``ref`` there (yaw
    rate, sideslip and steering 0: driving along the lane)."""
    bx, by = state.front_bumper(vehicle)
    s, _, _ = ref.project_one(bx, by)
    yaw = ref.heading_one(s)
    c = vehicle.cg_to_front_bumper_m
    return dataclasses.replace(
        state,
        x_m=bx - c * math.cos(yaw),
        y_m=by - c * math.sin(yaw),
        yaw_rad=yaw,
        vy_mps=0.0,
        yaw_rate_radps=0.0,
        steer_rad=0.0,
    )
