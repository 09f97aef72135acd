"""The grapheqa client's request building, event decoding and security options (no server)."""

import math

import pytest

from grapheqa import Failed, Finished, MapUpdated, PlannerDecided, Security, StepStarted, TrajectoryExecuted
from grapheqa._proto.grapheqa.v1 import orchestrator_pb2, planner_pb2
from grapheqa.client import Client, build_request, event_from_proto
from grapheqa.security import parse_url
from grapheqa.__main__ import answer_text


def test_requests_carry_the_question_scene_and_overrides():
    r = build_request("Where is the sofa?", choices=["a", "b"], seed=7, answer_key="B", max_steps=3)
    assert r.question == "Where is the sofa?" and list(r.choices) == ["a", "b"]
    assert r.environment.scene.house_seed == 7 and r.environment.address == ""
    assert r.overrides.HasField("max_steps") and r.overrides.max_steps == 3
    assert not r.overrides.HasField("confidence_threshold")
    assert r.answer_key == "B"
    r = build_request("q", scene_id="00797-99ML7CGPqsQ", environment="http://robot:50054", start_pose=(1, 2, 0.5))
    assert r.environment.scene.scene_id == "00797-99ML7CGPqsQ"
    assert r.environment.address == "http://robot:50054"
    assert (r.environment.start_pose.x, r.environment.start_pose.yaw_rad) == (1.0, 0.5)
    assert not build_request("q").overrides.HasField("max_steps")


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"question": " "}, "question"),
        ({"choices": "a;b"}, "choices"),
        ({"seed": -1}, "seed"),
        ({"seed": 1, "scene_id": "x"}, "scene_id"),
        ({"max_steps": 0}, "max_steps"),
        ({"start_pose": (0, math.nan, 0)}, "start_pose"),
    ],
)
def test_bad_requests_name_the_argument(kwargs, field):
    kwargs = {"question": "q", **kwargs}
    with pytest.raises(ValueError, match=field):
        build_request(**kwargs)


def response(**event):
    return orchestrator_pb2.RunEpisodeResponse(episode_id="ep", timestamp_ns=5, **event)


def test_events_decode_into_typed_objects():
    assert event_from_proto(response(step_started=orchestrator_pb2.StepStarted(step=2))) == StepStarted("ep", 5, 2)
    m = event_from_proto(response(map_updated={"step": 1, "counts": {"objects": 9, "rooms": 3, "frontiers": 2}}))
    assert isinstance(m, MapUpdated) and (m.objects, m.rooms, m.frontiers) == (9, 3, 2)
    decision = planner_pb2.PlannerDecision(
        answer="C", confidence_level=0.7, steps=[planner_pb2.PlannerStep(goto_object={"room_id": "R1", "object_id": "O4"})]
    )
    d = event_from_proto(response(planner_decided={"step": 0, "decision": decision, "agent_room_id": "R2", "usage": {"prompt_tokens": 11}}))
    assert isinstance(d, PlannerDecided)
    assert (d.answer, d.next_step, d.agent_room_id, d.prompt_tokens) == ("C", ("object", "R1", "O4"), "R2", 11)
    t = event_from_proto(response(trajectory_executed={"step": 0, "target_id": "O4", "frames": 6, "length_m": 1.2}))
    assert t == TrajectoryExecuted("ep", 5, 0, "O4", 6, 1.2)
    f = event_from_proto(response(finished={"result": {"answer": "C", "confident": True, "planning_steps": 1, "success": False}}))
    assert isinstance(f, Finished) and f.result.success is False and f.result.confident
    unkeyed = event_from_proto(response(finished={"result": {"answer": "C"}}))
    assert unkeyed.result.success is None
    failed = event_from_proto(response(failed={"stage": "mapping", "message": "boom", "partial": {"planning_steps": 2}}))
    assert isinstance(failed, Failed) and failed.partial.planning_steps == 2
    with pytest.raises(ValueError, match="event"):
        event_from_proto(response())


def test_urls_and_security_options():
    assert parse_url("http://127.0.0.1:50050") == ("127.0.0.1:50050", False)
    assert parse_url("https://orchestrator:443") == ("orchestrator:443", True)
    assert parse_url("localhost:1") == ("localhost:1", False)
    assert parse_url("http://[::1]:5") == ("[::1]:5", False)
    for bad in ("ftp://x:1", "http://nohost", "https://:5"):
        with pytest.raises(ValueError, match="url"):
            parse_url(bad)
    assert Security(token=" t0k ").metadata() == [("authorization", "Bearer t0k")]
    assert Security().metadata() == []
    with pytest.raises(ValueError, match="cert and key"):
        Security(cert="c.pem")
    with pytest.raises(ValueError, match="plaintext"):
        Client("http://127.0.0.1:1", tls=Security(ca="ca.pem"))
    with pytest.raises(ValueError, match="ca: cannot read"):
        Client("https://127.0.0.1:1", tls=Security(ca="/nonexistent/ca.pem"))
    with pytest.raises(ValueError, match="timeout"):
        Client("http://127.0.0.1:1", timeout=0)


def test_letter_answers_name_their_choice():
    assert answer_text(["plant", "oven"], "B") == " — oven"
    assert answer_text(["plant"], "C") == "" and answer_text([], "three") == ""
