"""The Habitat bridge against a stand-in habitat-sim (tests/python/stub_habitat, see its
README: the real habitat-sim cannot be installed here) on a two-storey scene: HM-EQA starts
keep their height, frames stream at the start storey's height, steps are checked as straight
segments, OpenEQA episode names resolve to HM3D scenes, OpenEQA starts come from the episode
history or a seeded navigable point, and `grapheqa eval --environment` runs a floor-1 HM-EQA
question through the served bridge and the real services."""

import json
import math
import os
import pathlib
import pickle
import subprocess
import sys

import grpc
import numpy as np
import pytest

from grapheqa._proto.grapheqa.v1 import environment_pb2, environment_pb2_grpc, geometry_pb2
from grapheqa.env import InvalidArgument, NotFound, Pose2D, PoseRefused, serve
from grapheqa.env import habitat
from grapheqa.env.server import ResetSpec

STUB = pathlib.Path(__file__).resolve().parent / "stub_habitat"
ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("GRAPHEQA_BIN", str(ROOT / "target" / "debug" / "grapheqa"))
OPEN_EQA = pathlib.Path("/work/shared/datasets/open-eqa/open-eqa-v0.json")
HM_EQA_POSES = pathlib.Path("/work/shared/datasets/hm-eqa/scene_init_poses.csv")
#: The mapping service's floor band, relative to the session's floor (services/mapping).
FLOOR_BAND_M = (-0.1, 0.1)

SCENE = "00800-TEEsavR23oF"
#: Ground floor at 0.1 m, first floor at 2.9 m with a wall at x in [1.0, 1.2] (a door at z > 2).
STOREYS = {
    "floors": [
        {"y": 0.1, "x": [-5, 5], "z": [-4, 4]},
        {"y": 2.9, "x": [-5, 5], "z": [-4, 4], "walls": [[1.0, 1.2, -4.0, 2.0]]},
    ]
}


@pytest.fixture(autouse=True)
def stub_habitat(monkeypatch):
    monkeypatch.syspath_prepend(str(STUB))
    for name in [m for m in sys.modules if m.split(".")[0] in ("habitat_sim", "quaternion")]:
        monkeypatch.delitem(sys.modules, name)


def hm3d_scene(root: pathlib.Path, name: str, storeys=STOREYS) -> pathlib.Path:
    digest = name.split("-")[-1]
    directory = root / name
    directory.mkdir(parents=True)
    (directory / f"{digest}.basis.glb").write_bytes(b"glTF")
    (directory / f"{digest}.basis.navmesh").write_text(json.dumps(storeys))
    return directory


def bridge(tmp_path, csv_rows="", **kwargs) -> habitat.HabitatEnvironment:
    hm3d_scene(tmp_path / "hm3d", SCENE)
    poses = tmp_path / "scene_init_poses.csv"
    poses.write_text("scene_floor,init_x,init_y,init_z,init_angle\n" + csv_rows)
    return habitat.HabitatEnvironment(
        tmp_path / "hm3d", tmp_path / "config.json", poses, look_around_frames=4, **kwargs
    )


def spec(scene=SCENE, floor=0, start=None) -> ResetSpec:
    return ResetSpec(None, None, scene, floor, start, 0)


def floor_points_z(frame) -> np.ndarray:
    """World z of every pixel with depth: the frame unprojected as mapping does it."""
    depth = frame.depth_m
    v, u = np.nonzero(depth)
    d = depth[v, u]
    k = frame.intrinsics
    camera = np.stack([(u + 0.5 - k.cx) / k.fx * d, (v + 0.5 - k.cy) / k.fy * d, d, np.ones_like(d)])
    return (frame.world_from_camera @ camera)[2]


def test_a_start_on_floor_1_streams_frames_at_that_floors_height(tmp_path):
    env = bridge(tmp_path, f"{SCENE}_0,-2.0,0.1,1.0,0.0\n{SCENE}_1,-2.0,2.9,1.0,0.3\n")
    frames = list(env.reset(spec(floor=1)))
    assert env.floor_z_m == pytest.approx(2.9)
    assert env.start_source == f"HM-EQA start pose {SCENE}_1"
    assert len(frames) == 4
    for frame in frames:
        # The camera stands 1.5 m over floor 1 (not over floor 0, where a snap from 0 lands).
        assert frame.world_from_camera[2, 3] == pytest.approx(2.9 + habitat.CAMERA_HEIGHT_M)
        assert (frame.agent_pose.x, frame.agent_pose.y) == pytest.approx((-2.0, -1.0))
        # Every floor pixel lies in mapping's floor band around the session's floor.
        z = floor_points_z(frame) - env.floor_z_m
        assert z.size > 0.3 * frame.depth_m.size
        assert FLOOR_BAND_M[0] <= z.min() and z.max() < FLOOR_BAND_M[1], (z.min(), z.max())
    assert frames[0].agent_pose.yaw_rad == pytest.approx(habitat.wrap_angle(0.3 + math.pi / 2))
    # The stub snaps like Habitat: from height 0 the same x, z lands on the ground floor.
    assert env._sim.pathfinder.snap_point([-2.0, 0.0, 1.0])[1] == pytest.approx(0.1)
    ground = list(env.reset(spec(floor=0)))
    assert env.floor_z_m == pytest.approx(0.1)
    assert ground[0].world_from_camera[2, 3] == pytest.approx(0.1 + habitat.CAMERA_HEIGHT_M)


def test_a_request_pose_takes_the_height_of_its_floor(tmp_path):
    env = bridge(tmp_path, f"{SCENE}_1,-2.0,2.9,1.0,0.3\n")
    frames = list(env.reset(spec(floor=1, start=Pose2D(3.0, 2.5, 0.0))))
    assert env.floor_z_m == pytest.approx(2.9)
    assert frames[0].world_from_camera[2, 3] == pytest.approx(4.4)
    assert (frames[0].agent_pose.x, frames[0].agent_pose.y) == pytest.approx((3.0, 2.5))
    assert "request pose at the height of the HM-EQA start pose" in env.start_source
    # The dataset's own start sent back by the orchestrator (as f32) is that start.
    start = habitat.read_start_poses(tmp_path / "scene_init_poses.csv")[f"{SCENE}_1"].base_pose
    as_f32 = Pose2D(*(float(np.float32(v)) for v in (start.x, start.y, start.yaw_rad)))
    list(env.reset(spec(floor=1, start=as_f32)))
    assert env.start_source == f"HM-EQA start pose {SCENE}_1"
    with pytest.raises(InvalidArgument, match="start_pose: no start height for scene .* floor 0"):
        list(env.reset(spec(floor=0, start=Pose2D(3.0, 2.5, 0.0))))


def test_a_start_that_snaps_to_another_floor_is_refused(tmp_path):
    # A start row at 1.6 m, between the storeys: the nearest navmesh is floor 1's, 1.3 m up.
    env = bridge(tmp_path, f"{SCENE}_0,-2.0,1.6,1.0,0.0\n")
    with pytest.raises(InvalidArgument, match="another floor"):
        list(env.reset(spec(floor=0)))


def test_each_step_is_a_straight_navigable_segment(tmp_path):
    env = bridge(tmp_path, f"{SCENE}_1,0.0,2.9,0.0,0.0\n")
    list(env.reset(spec(floor=1)))
    # x = 2 is navigable, but the straight step from x = 0 crosses the wall at x = 1.0..1.2.
    assert env._sim.pathfinder.is_navigable([2.0, 2.9, 0.0])
    with pytest.raises(PoseRefused) as refused:
        list(env.execute([Pose2D(0.5, 0.0, 0.0), Pose2D(2.0, 0.0, 0.0)]))
    assert refused.value.index == 1 and "leaves the navmesh after 0.49 m" in str(refused.value)
    # Refused before moving: the agent is still at the start, and walks round through the door.
    around = [Pose2D(0.0, -3.0, 0.0), Pose2D(2.0, -3.0, 0.0), Pose2D(2.0, 0.0, 0.0)]
    frames = list(env.execute(around))
    assert [(f.agent_pose.x, f.agent_pose.y) for f in frames] == [(0.0, -3.0), (2.0, -3.0), (2.0, 0.0)]
    assert all(f.world_from_camera[2, 3] == pytest.approx(4.4) for f in frames)
    with pytest.raises(PoseRefused, match=r"poses\[0\]"):
        list(env.execute([Pose2D(2.0, 6.0, 0.0)]))


def test_walk_refuses_the_first_blocked_step_with_any_pathfinder():
    def corridor(a, b):  # navigable where x is in [0, 10]
        return np.array([min(max(b[0], 0.0), 10.0), a[1], b[2]])

    positions = habitat.walk([1.0, -0.6, 0.0], [Pose2D(4.0, 0.0, 0.0)], corridor)
    assert positions[0] == pytest.approx([4.0, -0.6, 0.0])
    with pytest.raises(PoseRefused) as refused:
        habitat.walk([1.0, -0.6, 0.0], [Pose2D(4.0, 0.0, 0.0), Pose2D(12.0, 0.0, 0.0)], corridor)
    assert refused.value.index == 1


def test_served_frames_carry_the_start_floor_height(tmp_path):
    env = bridge(tmp_path, f"{SCENE}_1,-2.0,2.9,1.0,0.3\n")
    with serve(env, "127.0.0.1:0") as server, grpc.insecure_channel(
        f"127.0.0.1:{server.port}", options=[("grpc.max_receive_message_length", 16 << 20)]
    ) as channel:
        stub = environment_pb2_grpc.EnvironmentServiceStub(channel)
        request = environment_pb2.ResetRequest(session_id="s")
        request.scene.scene_id, request.scene.floor = SCENE, 1
        reset = list(stub.Reset(request, timeout=30))
        assert len(reset) == 4
        assert all(r.frame.world_from_camera.translation.z == pytest.approx(4.4) for r in reset)
        # Every response tells mapping the start floor's height, and whence the start.
        assert all(r.HasField("floor_z_m") and r.floor_z_m == pytest.approx(2.9) for r in reset)
        assert {r.start_source for r in reset} == {f"HM-EQA start pose {SCENE}_1"}
        moved = list(
            stub.Execute(
                environment_pb2.ExecuteRequest(session_id="s", poses=[geometry_pb2.Pose2D(x=-2.0, y=0.0)]),
                timeout=30,
            )
        )
        assert moved[0].frame.world_from_camera.translation.z == pytest.approx(4.4)


# --- OpenEQA --------------------------------------------------------------------------------


def open_eqa_episodes() -> list[str]:
    if not OPEN_EQA.is_file():
        pytest.skip(f"{OPEN_EQA} is not on this machine")
    rows = json.loads(OPEN_EQA.read_text())
    return sorted({r["episode_history"].split("/")[-1] for r in rows if r["episode_history"].startswith("hm3d-v0/")})


def test_every_open_eqa_episode_resolves_to_its_hm3d_scene(tmp_path):
    episodes = open_eqa_episodes()
    assert len(episodes) == 63
    # HM3D val numbers its scenes 00800..00899 on its own: OpenEQA's index is not HM3D's.
    for i, episode in enumerate(episodes):
        hm3d_scene(tmp_path, f"{899 - i:05d}-{episode.split('-')[-1]}")
    for i, episode in enumerate(episodes):
        digest = episode.split("-")[-1]
        assert habitat.resolve_scene(tmp_path, episode) == tmp_path / f"{899 - i:05d}-{digest}" / f"{digest}.basis.glb"
    # HM-EQA's names (HM3D's own) resolve the same way.
    assert habitat.resolve_scene(tmp_path, f"00899-{episodes[0].split('-')[-1]}").is_file()
    with pytest.raises(NotFound, match="no .*-BFRyYbPCCPX"):
        habitat.resolve_scene(tmp_path, "000-hm3d-BFRyYbPCCPX")
    hm3d_scene(tmp_path, f"00001-{episodes[0].split('-')[-1]}")
    with pytest.raises(NotFound, match="2 scenes"):
        habitat.resolve_scene(tmp_path, episodes[0])
    for bad in ("3d-BFRyYbPCCPE", "hm3d-v0/000-hm3d-BFRyYbPCCPE", "000-scannet-scene0709_00"):
        with pytest.raises(InvalidArgument, match="scene_id"):
            habitat.resolve_scene(tmp_path, bad)


def test_hm_eqa_start_rows_keep_their_heights():
    if not HM_EQA_POSES.is_file():
        pytest.skip(f"{HM_EQA_POSES} is not on this machine")
    starts = habitat.read_start_poses(HM_EQA_POSES)
    row = starts["00001-UVdNNRcVyV1_1"]
    assert row.position == pytest.approx((-3.2650898, 4.1223164, 2.0571687))
    assert row.base_pose.y == pytest.approx(-2.0571687)
    assert sum(1 for s in starts.values() if not -0.1 <= s.position[1] <= 0.15) > 200


def episode_state(directory: pathlib.Path, name: str, position, angle: float) -> None:
    import habitat_sim
    import quaternion

    directory.mkdir(parents=True, exist_ok=True)
    state = habitat_sim.AgentState(np.array(position), quaternion.quaternion(*habitat.habitat_yaw_quaternion(angle)))
    with open(directory / name, "wb") as f:
        pickle.dump({"scene_id": "hm3d/val/00826-BFRyYbPCCPE/BFRyYbPCCPE.basis.glb", "agent_state": state}, f)


def test_an_open_eqa_start_is_the_episode_historys_first_pose(tmp_path):
    episode = "000-hm3d-BFRyYbPCCPE"
    hm3d_scene(tmp_path / "hm3d", "00826-BFRyYbPCCPE")
    episodes = tmp_path / "frames" / "hm3d-v0"
    episode_state(episodes / episode, "00001.pkl", [3.0, 2.9, -1.0], 1.0)
    episode_state(episodes / episode, "00000.pkl", [-3.0, 2.9, 2.5], -0.5)
    env = habitat.HabitatEnvironment(tmp_path / "hm3d", tmp_path / "c.json", open_eqa_episodes_dir=episodes)
    frames = list(env.reset(spec(scene=episode)))
    assert env.start_source == f"OpenEQA episode history {episode}/00000.pkl"
    assert env.floor_z_m == pytest.approx(2.9)
    assert (frames[0].agent_pose.x, frames[0].agent_pose.y) == pytest.approx((-3.0, -2.5))
    assert frames[0].agent_pose.yaw_rad == pytest.approx(-0.5 + math.pi / 2)
    # Pointed at the data, a missing episode is an error, not a silent other start.
    with pytest.raises(NotFound, match="OpenEQA's episode states"):
        list(env.reset(spec(scene="001-hm3d-BFRyYbPCCPE")))


def test_without_episode_data_an_open_eqa_start_is_a_seeded_navigable_point(tmp_path):
    hm3d_scene(tmp_path / "hm3d", "00826-BFRyYbPCCPE")
    env = habitat.HabitatEnvironment(tmp_path / "hm3d", tmp_path / "c.json", look_around_frames=1)
    first = list(env.reset(spec(scene="000-hm3d-BFRyYbPCCPE")))[0]
    source, floor = env.start_source, env.floor_z_m
    assert source.startswith("seeded navigable point (seed ")
    assert floor in (pytest.approx(0.1), pytest.approx(2.9))
    assert first.world_from_camera[2, 3] == pytest.approx(floor + 1.5)
    again = list(env.reset(spec(scene="000-hm3d-BFRyYbPCCPE")))[0]
    assert env.start_source == source and again.agent_pose == first.agent_pose
    other = habitat.HabitatEnvironment(tmp_path / "hm3d", tmp_path / "c.json", look_around_frames=1, start_seed=1)
    moved = list(other.reset(spec(scene="000-hm3d-BFRyYbPCCPE")))[0]
    assert moved.agent_pose != first.agent_pose


def test_eval_runs_an_hm_eqa_question_on_floor_1_through_the_bridge(tmp_path, monkeypatch):
    # Small frames keep a debug build's episode short; the sensor is otherwise the paper's.
    monkeypatch.setattr(habitat, "WIDTH_PX", 160)
    monkeypatch.setattr(habitat, "HEIGHT_PX", 120)
    row = f"{SCENE}_1,-2.0,2.9,1.0,0.3\n"
    env = bridge(tmp_path, row)
    data = tmp_path / "hm-eqa"
    data.mkdir()
    (data / "scene_init_poses.csv").write_text("scene_floor,init_x,init_y,init_z,init_angle\n" + row)
    (data / "questions.csv").write_text(
        "scene,floor,question,choices,question_formatted,answer,label\n"
        f"{SCENE},1,Is there a sofa upstairs?,\"['Yes', 'No']\","
        "Is there a sofa upstairs? A) Yes B) No. Answer:,B,existence\n"
    )
    results = tmp_path / "results"
    with serve(env, "127.0.0.1:0") as server:
        run = subprocess.run(
            [BIN, "eval", "--dataset", f"hm-eqa:{data}", "--environment", server.address,
             "--max-steps", "2", "--out", str(results)],
            capture_output=True, text=True, timeout=900,
        )
    assert run.returncode == 0, run.stderr[-4000:]
    (line,) = [json.loads(l) for l in (results / "episodes.jsonl").read_text().splitlines()]
    assert line["id"] == "hm-eqa-000" and line["failure"] is None, line
    assert env.floor_z_m == pytest.approx(2.9)
    # Mapping mapped floor 1 (its floor from the bridge), so the agent found somewhere to walk.
    assert line["trajectory_length_m"] > 0, "the agent walked on floor 1"
    assert line["start_source"] == f"HM-EQA start pose {SCENE}_1"
