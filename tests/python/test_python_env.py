"""grapheqa.env without the orchestrator: frame encoding, the frame-record format (written by
`grapheqa sim render`) against the Rust simulator, the Habitat bridge's conversions (plain
numpy), and serve() over real gRPC."""

import json
import math
import os
import pathlib
import socket
import subprocess

import grpc
import numpy as np
import pytest
from google.rpc import error_details_pb2
from grpc_status import rpc_status

from grapheqa._proto.grapheqa.v1 import environment_pb2, environment_pb2_grpc, geometry_pb2
from grapheqa.env import (
    CameraEnvironment,
    Frame,
    FrameError,
    Intrinsics,
    InvalidArgument,
    Pose2D,
    ReplayEnvironment,
    read_frame,
    read_record,
    serve,
)
from grapheqa.env import habitat
from grapheqa.env.frame import pose_matrix, pose_to_proto, quaternion_to_rotation, rotation_to_quaternion

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("GRAPHEQA_BIN", str(ROOT / "target" / "debug" / "grapheqa"))
OPTIONS = [("grpc.max_receive_message_length", 16 << 20)]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def small_frame(pose=Pose2D(0.0, 0.0, 0.0), h=4, w=6) -> Frame:
    ids = np.zeros((h, w), dtype=np.uint32)
    ids[1:3, 2:4] = 7
    return Frame(
        rgb=np.full((h, w, 3), 100, dtype=np.uint8),
        depth_m=np.full((h, w), 2.5, dtype=np.float32),
        instance_ids=ids,
        labels={7: "chair", 9: "unused"},
        world_from_camera=pose_matrix(np.eye(3), [pose.x, pose.y, 1.5]),
        intrinsics=Intrinsics(fx=3.0, fy=3.0, cx=3.0, cy=2.0),
        agent_pose=pose,
    )


def random_rotation(rng) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return quaternion_to_rotation(*q)


# --- frames -----------------------------------------------------------------------------------


def test_rotations_survive_the_quaternion_round_trip():
    rng = np.random.default_rng(3)
    for _ in range(200):
        r = random_rotation(rng)
        w, x, y, z = rotation_to_quaternion(r)
        assert w >= 0 and math.isclose(w * w + x * x + y * y + z * z, 1.0, rel_tol=1e-12)
        assert np.allclose(quaternion_to_rotation(w, x, y, z), r, atol=1e-9)
    # 180-degree turns, where the trace branch does not apply.
    for r in (np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])):
        assert np.allclose(quaternion_to_rotation(*rotation_to_quaternion(r)), r)


def test_frames_encode_little_endian_with_only_present_labels():
    message = small_frame().to_proto(index=5, timestamp_ns=42)
    assert message.index == 5 and message.timestamp_ns == 42
    assert (message.rgb.width, message.rgb.height) == (6, 4) and len(message.rgb.data) == 72
    assert message.depth.encoding == 2  # DEPTH_ENCODING_F32_M
    assert np.frombuffer(message.depth.data, "<f4")[0] == np.float32(2.5)
    ids = np.frombuffer(message.segmentation.data, "<u4").reshape(4, 6)
    assert ids[1, 2] == 7 and ids[0, 0] == 0
    assert [(label.instance_id, label.label) for label in message.segmentation.labels] == [(7, "chair")]
    assert message.intrinsics.width == 6 and message.intrinsics.fx == 3.0
    assert message.world_from_camera.rotation.w == 1.0 and message.world_from_camera.translation.z == 1.5


@pytest.mark.parametrize(
    "field, change",
    [
        ("rgb", lambda f: setattr(f, "rgb", f.rgb[..., :2])),
        ("depth_m", lambda f: f.depth_m.__setitem__((0, 0), np.nan)),
        ("depth_m", lambda f: f.depth_m.__setitem__((0, 0), -1.0)),
        ("depth_m", lambda f: setattr(f, "depth_m", f.depth_m[:2])),
        ("labels", lambda f: setattr(f, "labels", {})),
        ("instance_ids", lambda f: setattr(f, "instance_ids", f.instance_ids.astype(np.float32))),
        ("world_from_camera", lambda f: f.world_from_camera.__setitem__((0, 0), 2.0)),
        ("world_from_camera", lambda f: setattr(f, "world_from_camera", np.diag([1.0, 1.0, -1.0, 1.0]))),
        ("intrinsics", lambda f: setattr(f, "intrinsics", Intrinsics(0.0, 1.0, 1.0, 1.0))),
        ("agent_pose", lambda f: setattr(f, "agent_pose", Pose2D(math.inf, 0.0, 0.0))),
    ],
)
def test_bad_frames_name_the_field(field, change):
    frame = small_frame()
    change(frame)
    with pytest.raises(FrameError, match=field):
        frame.to_proto(0, 0)


# --- the frame-record format, checked against the Rust simulator ------------------------------


@pytest.fixture(scope="module")
def sim_server():
    port = free_port()
    proc = subprocess.Popen([BIN, "serve", "sim", "--addr", f"127.0.0.1:{port}"], stderr=subprocess.PIPE)
    channel = grpc.insecure_channel(f"127.0.0.1:{port}", options=OPTIONS)
    try:
        grpc.channel_ready_future(channel).result(timeout=20)
        yield environment_pb2_grpc.EnvironmentServiceStub(channel)
    finally:
        channel.close()
        proc.terminate()
        assert proc.wait(timeout=10) == 0, proc.stderr.read().decode()


def render(out: pathlib.Path, *args: str) -> pathlib.Path:
    """A one-frame record of house 0 by `grapheqa sim render`."""
    subprocess.run([BIN, "sim", "render", "--seed", "0", "--out", str(out), *args], check=True, stdout=subprocess.DEVNULL)
    return out


def test_recorded_frames_decode_to_what_the_simulator_streams(tmp_path, sim_server):
    (kept,) = read_record(render(tmp_path / "f0"))
    assert (kept.sequence, kept.index, kept.planning_steps, kept.floor_z_m) == (0, 0, 0, 0.0)
    recorded = kept.frame
    p = recorded.agent_pose
    (response,) = sim_server.Reset(
        environment_pb2.ResetRequest(
            scene=environment_pb2.SceneSpec(house_seed=0),
            start_pose=geometry_pb2.Pose2D(x=p.x, y=p.y, yaw_rad=p.yaw_rad),
            look_around_frames=1,
        ),
        timeout=60,
    )
    live = response.frame
    h, w = live.rgb.height, live.rgb.width
    assert recorded.rgb.shape == (h, w, 3)
    assert np.array_equal(np.frombuffer(live.rgb.data, np.uint8).reshape(h, w, 3), recorded.rgb)
    live_ids = np.frombuffer(live.segmentation.data, "<u4").reshape(h, w)
    assert np.array_equal(live_ids, recorded.instance_ids)
    assert len(np.unique(live_ids)) > 3
    assert recorded.labels == {label.instance_id: label.label for label in live.segmentation.labels}
    live_depth = np.frombuffer(live.depth.data, "<f4").reshape(h, w)
    assert np.abs(live_depth - recorded.depth_m).max() <= 0.0005 + 1e-6  # millimetre rounding
    ours = pose_to_proto(recorded.world_from_camera)
    q_live = np.array([getattr(live.world_from_camera.rotation, c) for c in "wxyz"])
    q_ours = np.array([getattr(ours.rotation, c) for c in "wxyz"])
    assert min(np.abs(q_live - q_ours).max(), np.abs(q_live + q_ours).max()) < 1e-6
    k = live.intrinsics
    assert (k.fx, k.cx, k.cy) == pytest.approx((recorded.intrinsics.fx, recorded.intrinsics.cx, recorded.intrinsics.cy))


def test_a_rendered_record_replays_and_the_camera_serves_it_without_segmentation(tmp_path):
    record = render(tmp_path / "f", "--width", "32", "--height", "24")
    replay, camera = ReplayEnvironment(record), CameraEnvironment(record)
    assert replay.floor_z_m == camera.floor_z_m == 0.0
    (frame,) = replay.reset(None)
    (seen,) = camera.reset(None)
    assert frame.instance_ids is not None and seen.instance_ids is None and seen.labels == {}
    assert np.array_equal(frame.rgb, seen.rgb) and np.array_equal(frame.depth_m, seen.depth_m)
    assert not seen.to_proto(0, 1).HasField("segmentation")


def test_broken_recordings_name_the_file(tmp_path):
    record = render(tmp_path / "f", "--width", "32", "--height", "24")
    frame = record / "frames" / "00000"
    meta = json.loads((frame / "frame.json").read_text())
    meta["segmentation"]["labels"].pop()
    (frame / "frame.json").write_text(json.dumps(meta))
    with pytest.raises(FrameError, match="segmentation.png: pixel .* which no label names"):
        read_frame(frame)
    meta["rgb"] = "../rgb.png"
    (frame / "frame.json").write_text(json.dumps(meta))
    with pytest.raises(FrameError, match="not a file name"):
        read_frame(frame)
    meta["rgb"] = "rgb.png"
    (frame / "frame.json").write_text(json.dumps(meta))
    (frame / "depth.png").unlink()
    with pytest.raises(FrameError, match="depth.png: missing"):
        read_frame(frame)
    with pytest.raises(FrameError, match="no recorded frames"):
        ReplayEnvironment(tmp_path / "nothing")


# --- Habitat bridge conversions (no habitat-sim) ---------------------------------------------


def axis_angle(axis, angle):
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def test_habitat_start_poses_follow_the_rust_convention():
    # Habitat angle 0 faces -z, which is +y in the z-up world: yaw pi/2.
    pose = habitat.base_pose_from_habitat((1.0, 0.2, -3.0), 0.0)
    assert (pose.x, pose.y) == (1.0, 3.0) and math.isclose(pose.yaw_rad, math.pi / 2)
    rng = np.random.default_rng(1)
    for _ in range(50):
        p = Pose2D(*rng.uniform(-5, 5, 2), rng.uniform(-math.pi, math.pi))
        position, angle = habitat.habitat_from_base_pose(p, 0.3)
        assert position[1] == 0.3
        back = habitat.base_pose_from_habitat(position, angle)
        assert (back.x, back.y) == pytest.approx((p.x, p.y))
        assert math.isclose(math.remainder(back.yaw_rad - p.yaw_rad, math.tau), 0.0, abs_tol=1e-9)
        # The heading quaternion turns Habitat's forward (-z) onto our yaw direction.
        forward_h = quaternion_to_rotation(*habitat.habitat_yaw_quaternion(angle)) @ [0, 0, -1]
        forward = habitat.WORLD_FROM_HABITAT @ forward_h
        assert forward == pytest.approx([math.cos(p.yaw_rad), math.sin(p.yaw_rad), 0.0], abs=1e-9)


def test_habitat_sensor_pose_matches_the_rust_simulator_camera(tmp_path):
    # The same base pose and mount (1.5 m, -30 degree tilt) in both: the Rust simulator's
    # world_from_camera from `sim render`, and Habitat's sensor state converted here.
    (kept,) = read_record(render(tmp_path / "f", "--pose", "1.95,2.35,2.6", "--width", "32", "--height", "24"))
    recorded = kept.frame
    base = recorded.agent_pose
    position, angle = habitat.habitat_from_base_pose(base, 0.0)
    sensor_rotation = quat_mul(
        habitat.habitat_yaw_quaternion(angle),
        axis_angle((1.0, 0.0, 0.0), math.radians(habitat.CAMERA_TILT_DEG)),
    )
    sensor_position = position + [0.0, habitat.CAMERA_HEIGHT_M, 0.0]
    ours = habitat.world_from_camera(sensor_position, sensor_rotation)
    assert np.allclose(ours, recorded.world_from_camera, atol=1e-5)


def test_habitat_intrinsics_are_the_papers():
    k = Intrinsics.from_hfov(habitat.WIDTH_PX, habitat.HEIGHT_PX, math.radians(habitat.HFOV_DEG))
    assert (habitat.WIDTH_PX, habitat.HEIGHT_PX) == (640, 480)
    assert k.fx == pytest.approx(320 / math.tan(math.radians(60))) and (k.cx, k.cy) == (320, 240)


def test_hm3d_annotations_become_instance_ids_and_labels():
    labels = habitat.annotation_labels([(0, "wall"), (3, "Kitchen_Cabinet"), (4, "unknown"), (5, " Chair "), (6, "")])
    assert labels == {3: "kitchen cabinet", 5: "chair"}
    semantic = np.array([[[0], [3], [4]], [[5], [6], [99]]], dtype=np.int32)
    ids = habitat.instance_image(semantic, labels)
    assert ids.dtype == np.uint32 and ids.tolist() == [[0, 3, 0], [5, 0, 0]]


def test_hm_eqa_start_pose_csv(tmp_path):
    path = tmp_path / "scene_init_poses.csv"
    path.write_text("scene_floor,init_x,init_y,init_z,init_angle\n00797-99ML7CGPqsQ_0,1.5,0.1,-2.0,1.0\n")
    start = habitat.read_start_poses(path)["00797-99ML7CGPqsQ_0"]
    assert start.position == (1.5, 0.1, -2.0)
    assert start.base_pose == Pose2D(1.5, 2.0, habitat.wrap_angle(1.0 + math.pi / 2))
    path.write_text("scene_floor,init_x,init_y,init_z,init_angle\nx_0,1,2,nan,0\n")
    with pytest.raises(ValueError, match="line 2"):
        habitat.read_start_poses(path)


def test_habitat_bridge_refuses_requests_before_loading_habitat(tmp_path):
    env = habitat.HabitatEnvironment(tmp_path, tmp_path / "config.json")
    spec = environment_pb2.ResetRequest()
    from grapheqa.env.server import _reset_spec

    with pytest.raises(InvalidArgument, match="scene_id"):
        list(env.reset(_reset_spec(spec)))


# --- serve() over gRPC --------------------------------------------------------------------------


class Walker:
    """A test environment: frames at the poses it is sent; a wall at x > 10."""

    def reset(self, spec):
        start = spec.start_pose or Pose2D(0.0, 0.0, 0.0)
        for i in range(spec.look_around_frames or 2):
            yield small_frame(Pose2D(start.x, start.y, start.yaw_rad + i))

    def execute(self, poses):
        if any(p.x > 10 for p in poses):
            raise InvalidArgument("poses: x > 10 is inside the wall")
        for p in poses:
            frame = small_frame(p)
            if p.y < -100:
                frame.depth_m[0, 0] = np.nan
            yield frame


@pytest.fixture
def walker():
    server = serve(Walker, "127.0.0.1:0")
    channel = grpc.insecure_channel(f"127.0.0.1:{server.port}", options=OPTIONS)
    yield environment_pb2_grpc.EnvironmentServiceStub(channel)
    channel.close()
    server.stop()


def test_served_sessions_number_frames_and_sum_distances(walker):
    reset = list(walker.Reset(environment_pb2.ResetRequest(session_id="a", look_around_frames=3), timeout=10))
    assert [r.session_id for r in reset] == ["a"] * 3
    assert [r.frame.index for r in reset] == [0, 1, 2]
    poses = [geometry_pb2.Pose2D(x=3.0, y=4.0), geometry_pb2.Pose2D(x=3.0, y=5.0)]
    executed = list(walker.Execute(environment_pb2.ExecuteRequest(session_id="a", poses=poses), timeout=10))
    assert [e.frame.index for e in executed] == [3, 4]
    assert [e.distance_m for e in executed] == pytest.approx([5.0, 6.0])
    assert executed[1].frame.agent_pose.y == 5.0
    # A second session is independent of the first.
    other = list(walker.Reset(environment_pb2.ResetRequest(), timeout=10))
    assert other[0].session_id not in ("", "a") and other[0].frame.index == 0
    walker.CloseEnvironmentSession(environment_pb2.CloseEnvironmentSessionRequest(session_id="a"), timeout=10)
    with pytest.raises(grpc.RpcError) as gone:
        list(walker.Execute(environment_pb2.ExecuteRequest(session_id="a", poses=poses), timeout=10))
    assert gone.value.code() == grpc.StatusCode.NOT_FOUND


@pytest.mark.parametrize(
    "pose, code, words",
    [
        (geometry_pb2.Pose2D(x=math.nan), grpc.StatusCode.INVALID_ARGUMENT, "poses[0]"),
        (geometry_pb2.Pose2D(x=11.0), grpc.StatusCode.INVALID_ARGUMENT, "inside the wall"),
        (geometry_pb2.Pose2D(y=-200.0), grpc.StatusCode.INTERNAL, "depth_m"),
    ],
)
def test_served_errors_are_typed_and_leave_the_session_usable(walker, pose, code, words):
    list(walker.Reset(environment_pb2.ResetRequest(session_id="s"), timeout=10))
    with pytest.raises(grpc.RpcError) as refused:
        list(walker.Execute(environment_pb2.ExecuteRequest(session_id="s", poses=[pose]), timeout=10))
    assert refused.value.code() == code and words in refused.value.details()
    ok = list(walker.Execute(environment_pb2.ExecuteRequest(session_id="s", poses=[geometry_pb2.Pose2D(x=1.0)]), timeout=10))
    assert len(ok) == 1


def test_served_requests_are_validated(walker):
    with pytest.raises(grpc.RpcError) as empty:
        list(walker.Execute(environment_pb2.ExecuteRequest(), timeout=10))
    assert empty.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "session_id" in empty.value.details()
    list(walker.Reset(environment_pb2.ResetRequest(session_id="dup"), timeout=10))
    with pytest.raises(grpc.RpcError) as dup:
        list(walker.Reset(environment_pb2.ResetRequest(session_id="dup"), timeout=10))
    assert dup.value.code() == grpc.StatusCode.FAILED_PRECONDITION


class HabitatCorridor:
    """A test environment that refuses poses with the Habitat bridge's own step check: a
    corridor where Habitat's x (ours too) is within [0, 10]."""

    def reset(self, spec):
        yield small_frame()

    def execute(self, poses):
        def corridor(a, b):
            return np.array([min(max(b[0], 0.0), 10.0), a[1], b[2]]) if np.isfinite(b).all() else a

        habitat.walk([0.0, 0.0, 0.0], poses, corridor)
        for p in poses:
            yield small_frame(p)


def refusal(error: grpc.RpcError) -> error_details_pb2.ErrorInfo:
    """The one ErrorInfo of a failed call's status details, read by grpc's standard reader."""
    status = rpc_status.from_call(error)
    assert status is not None, "no grpc-status-details-bin"
    assert status.code == error.code().value[0] and status.message == error.details()
    assert len(status.details) == 1
    info = error_details_pb2.ErrorInfo()
    assert status.details[0].Unpack(info)
    return info


@pytest.mark.parametrize(
    "poses, index, words",
    [
        ([geometry_pb2.Pose2D(x=1.0), geometry_pb2.Pose2D(x=4.0), geometry_pb2.Pose2D(x=12.0)], 2, "leaves the navmesh"),
        ([geometry_pb2.Pose2D(x=1.0), geometry_pb2.Pose2D(x=math.inf)], 1, "not finite"),
    ],
)
def test_a_refused_pose_carries_its_index_as_a_typed_detail(poses, index, words):
    with serve(HabitatCorridor, "127.0.0.1:0") as server, grpc.insecure_channel(
        f"127.0.0.1:{server.port}", options=OPTIONS
    ) as channel:
        stub = environment_pb2_grpc.EnvironmentServiceStub(channel)
        list(stub.Reset(environment_pb2.ResetRequest(session_id="s"), timeout=10))
        with pytest.raises(grpc.RpcError) as refused:
            list(stub.Execute(environment_pb2.ExecuteRequest(session_id="s", poses=poses), timeout=10))
        assert refused.value.code() == grpc.StatusCode.INVALID_ARGUMENT
        assert refused.value.details().startswith(f"poses[{index}]: ") and words in refused.value.details()
        # What proto/src/error.rs reads as ErrorDetail::PoseRefused { index }.
        info = refusal(refused.value)
        assert (info.domain, info.reason, dict(info.metadata)) == ("grapheqa.v1", "POSE_REFUSED", {"index": str(index)})
        # Refused before moving: the next walk starts from the reset pose, frames go on from 1.
        ok = list(stub.Execute(environment_pb2.ExecuteRequest(session_id="s", poses=[geometry_pb2.Pose2D(x=3.0)]), timeout=10))
        assert [(e.frame.index, e.distance_m) for e in ok] == [(1, pytest.approx(3.0))]


def test_other_bad_requests_carry_no_pose_detail(walker):
    list(walker.Reset(environment_pb2.ResetRequest(session_id="s"), timeout=10))
    with pytest.raises(grpc.RpcError) as blocked:
        list(walker.Execute(environment_pb2.ExecuteRequest(session_id="s", poses=[geometry_pb2.Pose2D(x=11.0)]), timeout=10))
    assert blocked.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert rpc_status.from_call(blocked.value) is None
