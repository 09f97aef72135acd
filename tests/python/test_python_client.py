"""The grapheqa Python package against the real services: the Rust `grapheqa serve` binaries on
loopback (sim, mapping, memory, planner with its heuristic baseline, orchestrator), and Python
environments the orchestrator reaches over gRPC."""

import json
import math
import os
import pathlib
import socket
import subprocess
import sys

import grpc
import pytest

from grapheqa import (
    Client,
    EpisodeError,
    Failed,
    Finished,
    MapUpdated,
    PlannerDecided,
    Security,
    StepStarted,
    TrajectoryExecuted,
)
from grapheqa.env import InvalidArgument, Pose2D, PoseRefused, ReplayEnvironment, serve
from grapheqa.env.record import read_record

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("GRAPHEQA_BIN", str(ROOT / "target" / "debug" / "grapheqa"))
QUESTION = "What is next to the couch?"
CHOICES = ["plant", "bathtub", "oven", "bed"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def record_dir(tmp_path_factory):
    """Where the stack's orchestrator writes its episode records."""
    return tmp_path_factory.mktemp("episodes")


@pytest.fixture(scope="module")
def stack(record_dir):
    """Every service on a free loopback port; yields the orchestrator's URL."""
    ports = {name: free_port() for name in ("sim", "mapping", "memory", "planner", "orchestrator")}
    url = {name: f"http://127.0.0.1:{port}" for name, port in ports.items()}
    env = dict(
        os.environ,
        GRAPHEQA_ORCHESTRATOR__SERVICES__ENVIRONMENT=url["sim"],
        GRAPHEQA_ORCHESTRATOR__SERVICES__MAPPING=url["mapping"],
        GRAPHEQA_ORCHESTRATOR__SERVICES__MEMORY=url["memory"],
        GRAPHEQA_ORCHESTRATOR__SERVICES__PLANNER=url["planner"],
        GRAPHEQA_ORCHESTRATOR__RECORD_DIR=str(record_dir),
    )
    procs = {}
    try:
        for name, port in ports.items():
            procs[name] = subprocess.Popen(
                [BIN, "serve", name, "--addr", f"127.0.0.1:{port}"],
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
            )
        for name, port in ports.items():
            with grpc.insecure_channel(f"127.0.0.1:{port}") as channel:
                grpc.channel_ready_future(channel).result(timeout=30)
        yield url["orchestrator"]
    finally:
        for name, proc in procs.items():
            proc.terminate()
        for name, proc in procs.items():
            assert proc.wait(timeout=20) == 0, f"{name}: {proc.stderr.read().decode()[-4000:]}"


def assert_episode_grammar(events, last=Finished):
    """Per step k: StepStarted(k), MapUpdated(k), PlannerDecided(k), at most one
    TrajectoryExecuted(k); the stream ends with exactly one `last`."""
    assert events, "no events"
    assert isinstance(events[-1], last), f"ends with {events[-1]!r}, expected {last.__name__}"
    assert not any(isinstance(e, (Finished, Failed)) for e in events[:-1])
    assert len({e.episode_id for e in events}) == 1 and events[0].episode_id
    stamps = [e.timestamp_ns for e in events]
    assert stamps == sorted(stamps) and stamps[0] > 0
    expected, step = [StepStarted, MapUpdated, PlannerDecided], -1
    kinds = [type(e) for e in events[:-1]]
    i = 0
    while i < len(kinds):
        step += 1
        run = kinds[i : i + 3]
        assert run == expected[: len(run)], f"step {step}: {kinds[i:i + 4]}"
        assert all(e.step == step for e in events[i : i + len(run)])
        i += len(run)
        if i < len(kinds) and kinds[i] is TrajectoryExecuted:
            assert events[i].step == step
            i += 1
    return step + 1


def test_ask_answers_a_simulator_question_with_the_heuristic_planner(stack):
    with Client(stack, timeout=300) as client:
        result = client.ask(QUESTION, choices=CHOICES, seed=0, answer_key="A", max_steps=4)
    steps = assert_episode_grammar(list(result.events))
    decisions = [e for e in result.events if isinstance(e, PlannerDecided)]
    walks = [e for e in result.events if isinstance(e, TrajectoryExecuted)]
    assert result.planning_steps == len(decisions) == steps >= 1
    assert result.answer == decisions[-1].answer and result.answer in ("A", "B", "C", "D")
    assert result.success == (result.answer == "A")
    assert result.trajectory_length_m == pytest.approx(sum(w.length_m for w in walks), abs=1e-6)
    assert all(w.frames > 0 and w.length_m > 0 for w in walks)
    maps = [e for e in result.events if isinstance(e, MapUpdated)]
    assert maps[0].objects > 0 and maps[0].rooms > 0
    assert result.episode_id == result.events[0].episode_id


def test_python_cli_mirrors_grapheqa_ask(stack):
    done = subprocess.run(
        [sys.executable, "-m", "grapheqa", "ask", QUESTION, "--choices", ";".join(CHOICES),
         "--seed", "0", "--max-steps", "2", "--answer-key", "A", "--url", stack],
        capture_output=True, text=True, timeout=300,
    )
    assert done.returncode in (0, 2), done.stderr
    assert "step  1 in " in done.stdout
    assert "answer: " in done.stdout and "planning steps" in done.stdout
    assert "correct: " in done.stdout


def test_python_watch_logs_the_streamed_episode_to_a_rerun_recording(stack, tmp_path):
    pytest.importorskip("rerun")
    from rerun.chunk import RrdReader

    out = tmp_path / "live.rrd"
    done = subprocess.run(
        [sys.executable, "-m", "grapheqa", "watch", QUESTION, "--choices", ";".join(CHOICES),
         "--seed", "0", "--max-steps", "2", "--url", stack, "-o", str(out)],
        capture_output=True, text=True, timeout=300,
    )
    assert done.returncode in (0, 2), done.stderr
    steps = int(done.stdout.split(" planning steps")[0].rsplit(" ", 1)[-1])
    chunks = RrdReader(out).stream().to_chunks()
    entities = {c.entity_path for c in chunks}
    assert {"/map/counts/objects", "/planner/decision", "/planner/confidence",
            "/events"} <= entities, entities
    decided = sorted(s for c in chunks if c.entity_path == "/planner/decision"
                     for s in c.to_record_batch().column("step").to_pylist())
    assert decided == list(range(steps))


def test_python_cli_reports_an_unreachable_orchestrator():
    done = subprocess.run(
        [sys.executable, "-m", "grapheqa", "ask", QUESTION, "--url", f"http://127.0.0.1:{free_port()}",
         "--connect-timeout", "2"],
        capture_output=True, text=True, timeout=60,
    )
    assert done.returncode == 1 and "connecting to the orchestrator" in done.stderr


class Refusing:
    def reset(self, spec):
        raise InvalidArgument("scene_id 'nowhere': not in this environment")

    def execute(self, poses):
        raise AssertionError("never reached")


def test_a_refusing_python_environment_fails_the_episode_at_the_environment_stage(stack):
    with serve(Refusing(), "127.0.0.1:0") as server, Client(stack, timeout=120) as client:
        with pytest.raises(EpisodeError) as failed:
            client.ask(QUESTION, choices=CHOICES, scene_id="nowhere", environment=server.address)
    assert_episode_grammar(list(failed.value.events), last=Failed)
    assert failed.value.failed.stage == "environment"
    assert "nowhere" in failed.value.failed.message


class CountingReplay(ReplayEnvironment):
    """Counts what Python served, to check every frame the episode saw came from here."""

    served_reset = 0
    served_execute = 0

    def reset(self, spec):
        for frame in super().reset(spec):
            self.served_reset += 1
            yield frame

    def execute(self, poses):
        for frame in super().execute(poses):
            self.served_execute += 1
            yield frame


@pytest.fixture(scope="module")
def recording(stack, record_dir):
    """The episode record of a real simulator episode: every frame it kept (at half the
    simulator's resolution), in the project's frame-record format."""
    with Client(stack, timeout=300) as client:
        result = client.ask(QUESTION, choices=CHOICES, seed=0, max_steps=2)
    return record_dir / result.episode_id


def test_an_episode_record_replays_through_the_loop(stack, recording):
    kept = json.loads((recording / "frames.json").read_text())["kept"]
    replay = CountingReplay(recording)
    assert len(replay.frames) == len(kept) > 8
    assert replay.frames[0].rgb.shape == (240, 320, 3)
    with serve(replay, "127.0.0.1:0") as server, Client(stack, timeout=300) as client:
        result = client.ask(QUESTION, choices=CHOICES, scene_id="recording", environment=server.address, max_steps=3)
    assert_episode_grammar(list(result.events))
    assert replay.served_reset == len(replay.frames)
    walks = [e for e in result.events if isinstance(e, TrajectoryExecuted)]
    assert sum(w.frames for w in walks) == replay.served_execute
    maps = [e for e in result.events if isinstance(e, MapUpdated)]
    assert maps[0].objects > 0
    assert math.isfinite(result.trajectory_length_m)


def test_a_replay_answers_poses_with_the_nearest_recorded_frame(recording):
    replay = ReplayEnvironment(recording)
    for recorded in replay.frames[:: max(1, len(replay.frames) // 5)]:
        p = recorded.agent_pose
        (frame,) = replay.execute([Pose2D(p.x + 0.01, p.y - 0.01, p.yaw_rad)])
        # The route may pass one place twice: any frame taken there.
        assert math.hypot(frame.agent_pose.x - p.x, frame.agent_pose.y - p.y) <= 0.03
        assert abs(math.remainder(frame.agent_pose.yaw_rad - p.yaw_rad, math.tau)) < 0.05


def test_a_sim_render_record_replays_through_the_loop(stack, tmp_path):
    out = tmp_path / "render"
    subprocess.run([BIN, "sim", "render", "--seed", "0", "--view", "2", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    replay = CountingReplay(out)
    with serve(replay, "127.0.0.1:0") as server, Client(stack, timeout=300) as client:
        result = client.ask(QUESTION, choices=CHOICES, scene_id="render", environment=server.address, max_steps=2)
    assert_episode_grammar(list(result.events))
    assert replay.served_reset == 1
    # Objects enter the graph on their second observation (mapping's object_min_observations),
    # so the one recorded frame shows them once it is served again for a walk.
    assert max(e.objects for e in result.events if isinstance(e, MapUpdated)) > 0


def look_around_only(replay, recording):
    """Keeps the record's frames from before its first plan (the look-around), so an episode
    on them has to walk: the whole record can answer the question from the reset alone."""
    replay.frames = replay.frames[: sum(r.planning_steps == 0 for r in read_record(recording))]
    return replay


class StopsShort(CountingReplay):
    """Refuses every pose after the second of a walk, as an obstacle the map does not show."""

    refusals = 0

    def execute(self, poses):
        if len(poses) > 2:
            self.refusals += 1
            raise PoseRefused(2, "an obstacle the map does not show")
        yield from super().execute(poses)


def test_the_orchestrator_walks_up_to_a_pose_python_refuses(stack, recording):
    # The refusal reaches Rust as a typed detail (not text), so the episode walks the poses
    # before it instead of failing at the environment stage.
    replay = look_around_only(StopsShort(recording), recording)
    with serve(replay, "127.0.0.1:0") as server, Client(stack, timeout=300) as client:
        result = client.ask(QUESTION, choices=CHOICES, scene_id="recording", environment=server.address, max_steps=3)
    assert_episode_grammar(list(result.events))
    walks = [e for e in result.events if isinstance(e, TrajectoryExecuted)]
    assert replay.refusals > 0 and walks
    assert all(w.frames <= 2 for w in walks)
    assert sum(w.frames for w in walks) == replay.served_execute


class RefusesEveryWalk(CountingReplay):
    """Refuses the first pose of every walk: nothing can be walked."""

    def execute(self, poses):
        raise PoseRefused(0, "the robot's bumper is pressed")


def test_a_refused_first_pose_fails_the_episode_with_the_typed_refusal(stack, recording):
    replay = look_around_only(RefusesEveryWalk(recording), recording)
    with serve(replay, "127.0.0.1:0") as server, Client(stack, timeout=300) as client:
        with pytest.raises(EpisodeError) as raised:
            client.ask(QUESTION, choices=CHOICES, scene_id="recording", environment=server.address, max_steps=3)
    assert_episode_grammar(list(raised.value.events), last=Failed)
    failed = raised.value.failed
    # The environment's code and detail as values: nothing here reads the message.
    assert (failed.stage, failed.code, failed.reason) == ("environment", grpc.StatusCode.INVALID_ARGUMENT, "POSE_REFUSED")
    assert failed.metadata == {"index": "0"}
    assert (raised.value.stage, raised.value.code, raised.value.reason) == (failed.stage, failed.code, failed.reason)
    assert raised.value.metadata == {"index": "0"}
    assert failed.partial.planning_steps >= 1


def make_certificates(out: pathlib.Path) -> dict[str, pathlib.Path]:
    """A CA, a server certificate for 127.0.0.1/localhost and a client certificate (openssl)."""

    def run(*args):
        subprocess.run(["openssl", *args], check=True, capture_output=True)

    ca, ca_key = out / "ca.pem", out / "ca.key"
    run("req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
        "-keyout", str(ca_key), "-out", str(ca), "-days", "2", "-subj", "/CN=grapheqa test CA",
        "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign")
    paths = {"ca": ca}
    for name, ext in (("server", "subjectAltName=DNS:localhost,IP:127.0.0.1\nextendedKeyUsage=serverAuth"),
                      ("client", "extendedKeyUsage=clientAuth")):
        key, csr, cert, conf = (out / f"{name}.{s}" for s in ("key", "csr", "pem", "ext"))
        conf.write_text(ext + "\nbasicConstraints=CA:FALSE\n")
        run("req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
            "-keyout", str(key), "-out", str(csr), "-subj", f"/CN={name}")
        run("x509", "-req", "-in", str(csr), "-CA", str(ca), "-CAkey", str(ca_key), "-CAcreateserial",
            "-out", str(cert), "-days", "2", "-extfile", str(conf))
        paths[name], paths[f"{name}_key"] = cert, key
    return paths


def test_mutual_tls_and_a_bearer_token_reach_the_orchestrator(tmp_path):
    pki = make_certificates(tmp_path)
    port = free_port()
    tls = Security(ca=pki["ca"], cert=pki["client"], key=pki["client_key"])
    url = f"https://127.0.0.1:{port}"
    with serve(Refusing(), "127.0.0.1:0") as environment:
        # An orchestrator that requires a token dials only the environments it lists.
        (tmp_path / "grapheqa.toml").write_text(
            "[orchestrator.server.tls]\n"
            f'identity = ["{pki["server"]}", "{pki["server_key"]}"]\nclient_ca_path = "{pki["ca"]}"\n'
            '[orchestrator.server.auth]\ntokens = [{ env = "GRAPHEQA_TEST_TOKEN" }]\n'
            f'[orchestrator.external_environments]\nallowed_addresses = ["{environment.address}"]\n'
        )
        env = dict(os.environ, GRAPHEQA_TEST_TOKEN="s3cret", GRAPHEQA_ORCHESTRATOR__RECORD_DIR=str(tmp_path / "ep"))
        proc = subprocess.Popen(
            [BIN, "serve", "orchestrator", "--config", str(tmp_path / "grapheqa.toml"), "--addr", f"127.0.0.1:{port}"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
        )
        try:
            with Client(url, tls=tls, token="s3cret", timeout=60, connect_timeout=30) as client:
                with pytest.raises(EpisodeError) as failed:
                    client.ask(QUESTION, scene_id="nowhere", environment=environment.address)
            # Through TLS and the token check into the episode, which the environment refused.
            assert failed.value.failed.stage == "environment"
            with Client(url, tls=tls, token="s3cret", timeout=60, connect_timeout=30) as client:
                with pytest.raises(grpc.RpcError) as unlisted:
                    client.ask(QUESTION, scene_id="nowhere", environment="http://127.0.0.1:9")
            assert unlisted.value.code() == grpc.StatusCode.INVALID_ARGUMENT
            assert "allowed_addresses" in unlisted.value.details()
            with Client(url, tls=tls, token="wrong", timeout=60, connect_timeout=30) as client:
                with pytest.raises(grpc.RpcError) as refused:
                    client.ask(QUESTION, scene_id="nowhere", environment=environment.address)
            assert refused.value.code() == grpc.StatusCode.UNAUTHENTICATED
        finally:
            proc.terminate()
            assert proc.wait(timeout=20) == 0, proc.stderr.read().decode()[-4000:]


def test_mapping_integrates_every_frame_python_replays(stack, recording):
    # Holds whether the episode then finishes or fails later: the reset frames all came from
    # Python and the mapping service integrated each of them.
    replay = look_around_only(CountingReplay(recording), recording)
    with serve(replay, "127.0.0.1:0") as server, Client(stack, timeout=300) as client:
        events = list(client.episodes(QUESTION, CHOICES, scene_id="recording", environment=server.address, max_steps=1))
    last = events[-1]
    result = last.result if isinstance(last, Finished) else last.partial
    integrate = {s.stage: s.calls for s in result.latencies}["mapping.integrate"]
    assert replay.served_reset == 8
    assert integrate == replay.served_reset + replay.served_execute
