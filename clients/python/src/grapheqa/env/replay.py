"""`ReplayEnvironment`: a recorded run served back through the system.

A recording is a frame record (`grapheqa.env.record`, docs/records.md): an episode record the
orchestrator wrote (simulated or from a robot), or what `grapheqa sim render --out DIR` writes.

`reset` streams the whole recording in sequence order (the log as it was recorded). A replay
cannot move, so `execute` answers each requested pose with the recorded frame taken nearest
to it; the `agent_pose` of each frame stays the recorded one, so distances are the recorded
ones too. When the record knows the floor height (`floorZM`), every `ResetResponse` carries it.
"""

from __future__ import annotations

import math
import pathlib
from collections.abc import Iterator

from grapheqa.env.frame import Frame, Pose2D
from grapheqa.env.record import read_record
from grapheqa.env.server import ResetSpec

#: Metres of position that weigh as much as one radian of heading when matching poses.
HEADING_WEIGHT_M_PER_RAD = 0.5


class ReplayEnvironment:
    """Serves a frame record; see the module doc.

    Use one instance per recording: it holds no session state, so `serve` can share it."""

    def __init__(self, directory: pathlib.Path | str) -> None:
        recorded = read_record(directory)
        #: Decoded once: a replay is served many times.
        self.frames: list[Frame] = [r.frame for r in recorded]
        #: The first known floor height of the record (world z, metres), or None.
        self.floor_z_m = next((r.floor_z_m for r in recorded if r.floor_z_m is not None), None)

    def reset(self, spec: ResetSpec) -> Iterator[Frame]:
        """The whole recording; the scene and start pose asked for are the recorded ones."""
        yield from self.frames

    def execute(self, poses: list[Pose2D]) -> Iterator[Frame]:
        for pose in poses:
            yield min(self.frames, key=lambda f: pose_distance(f.agent_pose, pose))


def pose_distance(a: Pose2D, b: Pose2D) -> float:
    """How far a recorded view is from a requested pose: metres plus weighted radians."""
    turn = math.remainder(a.yaw_rad - b.yaw_rad, math.tau)
    return math.hypot(a.x - b.x, a.y - b.y) + HEADING_WEIGHT_M_PER_RAD * abs(turn)
