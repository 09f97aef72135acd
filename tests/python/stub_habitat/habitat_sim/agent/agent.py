"""Agent states and configuration, as habitat_sim.agent.agent has them (see README.md)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import quaternion


@dataclasses.dataclass
class SixDOFPose:
    position: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
    rotation: quaternion.quaternion = dataclasses.field(
        default_factory=lambda: quaternion.quaternion(1, 0, 0, 0)
    )


@dataclasses.dataclass
class AgentState:
    position: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
    rotation: quaternion.quaternion = dataclasses.field(
        default_factory=lambda: quaternion.quaternion(1, 0, 0, 0)
    )
    sensor_states: dict = dataclasses.field(default_factory=dict)


@dataclasses.dataclass
class AgentConfiguration:
    sensor_specifications: list = dataclasses.field(default_factory=list)


def rotate(q: quaternion.quaternion, v) -> np.ndarray:
    w, x, y, z = q.w, q.x, q.y, q.z
    m = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    return m @ np.asarray(v, dtype=np.float64)


class Agent:
    def __init__(self, config: AgentConfiguration) -> None:
        self.config = config
        self.state = AgentState()

    def set_state(self, state: AgentState) -> None:
        self.state = AgentState(np.asarray(state.position, dtype=np.float64), state.rotation)

    def get_state(self) -> AgentState:
        sensors = {}
        for spec in self.config.sensor_specifications:
            pitch, yaw, roll = spec.orientation
            assert yaw == 0 and roll == 0, "the stub mounts sensors with a pitch only"
            tilt = quaternion.quaternion(math.cos(pitch / 2), math.sin(pitch / 2), 0, 0)
            sensors[spec.uuid] = SixDOFPose(
                self.state.position + rotate(self.state.rotation, spec.position),
                self.state.rotation * tilt,
            )
        return AgentState(self.state.position.copy(), self.state.rotation, sensors)
