"""A stand-in for habitat-sim on a multi-storey scene (see ../README.md).

The scene is the JSON in the `.navmesh` file next to the `.basis.glb` (which must exist, as
habitat-sim needs it): `{"floors": [{"y": 2.9, "x": [-5, 5], "z": [-4, 4],
"walls": [[x0, x1, z0, z1], ...]}, ...], "objects": [[semantic_id, "category"], ...]}`.
"""

from __future__ import annotations

import dataclasses
import enum
import json
import math
import pathlib

import numpy as np

from habitat_sim import agent
from habitat_sim.agent import AgentState, SixDOFPose

__all__ = [
    "AgentState",
    "CameraSensorSpec",
    "Configuration",
    "PathFinder",
    "SensorType",
    "Simulator",
    "SimulatorConfiguration",
    "SixDOFPose",
    "agent",
]

NAN3 = np.full(3, np.nan)
#: Habitat's default vertical tolerance of `is_navigable`.
MAX_Y_DELTA = 0.5
MARCH_M = 0.01


class SensorType(enum.Enum):
    COLOR = 1
    DEPTH = 2
    SEMANTIC = 3


@dataclasses.dataclass
class CameraSensorSpec:
    uuid: str = ""
    sensor_type: SensorType = SensorType.COLOR
    resolution: list = dataclasses.field(default_factory=lambda: [480, 640])
    hfov: float = 90.0
    position: list = dataclasses.field(default_factory=lambda: [0.0, 1.5, 0.0])
    orientation: list = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])


@dataclasses.dataclass
class SimulatorConfiguration:
    scene_id: str = ""
    scene_dataset_config_file: str = ""
    enable_physics: bool = False


@dataclasses.dataclass
class Configuration:
    sim_cfg: SimulatorConfiguration
    agents: list


@dataclasses.dataclass
class Floor:
    y: float
    x: tuple
    z: tuple
    walls: list

    def holds(self, x: float, z: float) -> bool:
        inside = self.x[0] <= x <= self.x[1] and self.z[0] <= z <= self.z[1]
        return inside and not any(
            x0 <= x <= x1 and z0 <= z <= z1 for x0, x1, z0, z1 in self.walls
        )


class PathFinder:
    def __init__(self) -> None:
        self.floors: list[Floor] = []
        self._rng = np.random.default_rng(0)

    def load_nav_mesh(self, path: str) -> bool:
        scene = json.loads(pathlib.Path(path).read_text())
        self.floors = [
            Floor(f["y"], tuple(f["x"]), tuple(f["z"]), [tuple(w) for w in f.get("walls", [])])
            for f in scene["floors"]
        ]
        return True

    @property
    def is_loaded(self) -> bool:
        return bool(self.floors)

    def _floor_at(self, p) -> Floor | None:
        near = [f for f in self.floors if abs(f.y - p[1]) <= MAX_Y_DELTA]
        return min(near, key=lambda f: abs(f.y - p[1])) if near else None

    def is_navigable(self, point, max_y_delta: float = MAX_Y_DELTA) -> bool:
        p = np.asarray(point, dtype=np.float64)
        return any(abs(f.y - p[1]) <= max_y_delta and f.holds(p[0], p[2]) for f in self.floors)

    def snap_point(self, point) -> np.ndarray:
        p = np.asarray(point, dtype=np.float64)
        best, best_d = NAN3, math.inf
        for f in self.floors:
            x, z = np.clip(p[0], *f.x), np.clip(p[2], *f.z)
            if not f.holds(x, z):
                continue
            d = math.dist(p, (x, f.y, z))
            if d < best_d:
                best, best_d = np.array([x, f.y, z]), d
        return best

    def try_step_no_sliding(self, start, end) -> np.ndarray:
        a, b = np.asarray(start, dtype=np.float64), np.asarray(end, dtype=np.float64)
        floor = self._floor_at(a)
        if floor is None or not floor.holds(a[0], a[2]):
            return a.copy()
        length = math.hypot(b[0] - a[0], b[2] - a[2])
        reached = np.array([a[0], floor.y, a[2]])
        for i in range(1, int(length / MARCH_M) + 2):
            t = min(1.0, i * MARCH_M / length) if length > 0 else 1.0
            x, z = a[0] + t * (b[0] - a[0]), a[2] + t * (b[2] - a[2])
            if not floor.holds(x, z):
                break
            reached = np.array([x, floor.y, z])
            if t >= 1.0:
                break
        return reached

    def seed(self, value: int) -> None:
        self._rng = np.random.default_rng(value)

    def get_random_navigable_point(self, max_tries: int = 10, island_index: int = -1):
        for _ in range(1000):
            f = self.floors[self._rng.integers(len(self.floors))]
            x, z = self._rng.uniform(*f.x), self._rng.uniform(*f.z)
            if f.holds(x, z):
                return np.array([x, f.y, z])
        return NAN3


@dataclasses.dataclass
class _Category:
    label: str

    def name(self) -> str:
        return self.label


@dataclasses.dataclass
class _Object:
    semantic_id: int
    category: _Category


@dataclasses.dataclass
class _SemanticScene:
    objects: list


class Simulator:
    def __init__(self, config: Configuration) -> None:
        glb = pathlib.Path(config.sim_cfg.scene_id)
        if not glb.is_file():
            raise RuntimeError(f"no scene {glb}")
        self.config = config
        self.pathfinder = PathFinder()
        navmesh = glb.with_suffix(".navmesh")
        scene = json.loads(navmesh.read_text()) if navmesh.is_file() else {}
        self.semantic_scene = _SemanticScene(
            [_Object(i, _Category(c)) for i, c in scene.get("objects", [])]
        )
        self._agent = agent.Agent(config.agents[0])
        self.closed = False

    def get_agent(self, index: int) -> agent.Agent:
        assert index == 0
        return self._agent

    def get_sensor_observations(self) -> dict:
        state = self._agent.get_state()
        floor = self.pathfinder._floor_at(state.position)
        observations = {}
        for spec in self._agent.config.sensor_specifications:
            h, w = spec.resolution
            if spec.sensor_type == SensorType.COLOR:
                observations[spec.uuid] = np.full((h, w, 4), 128, dtype=np.uint8)
            elif spec.sensor_type == SensorType.SEMANTIC:
                observations[spec.uuid] = np.zeros((h, w), dtype=np.uint32)
            else:
                sensor = state.sensor_states[spec.uuid]
                observations[spec.uuid] = self._floor_depth(sensor, spec, floor)
        return observations

    @staticmethod
    def _floor_depth(sensor: SixDOFPose, spec: CameraSensorSpec, floor: Floor | None):
        """Z-depth of the storey's floor plane, 0 where a ray misses it or goes past 10 m."""
        h, w = spec.resolution
        f = (w / 2) / math.tan(math.radians(spec.hfov) / 2)
        u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
        rays = np.stack([(u - w / 2) / f, -(v - h / 2) / f, -np.ones_like(u)], axis=-1)
        # A ray's height gain per metre of depth: row y of habitat_from_gl, applied to it.
        row_y = np.array([agent.agent.rotate(sensor.rotation, e)[1] for e in np.eye(3)])
        rise = rays @ row_y
        depth = np.zeros((h, w), dtype=np.float32)
        if floor is None:
            return depth
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (floor.y - sensor.position[1]) / rise
        hit = np.isfinite(t) & (t > 0) & (t <= 10.0)
        depth[hit] = t[hit]
        return depth

    def close(self) -> None:
        self.closed = True
