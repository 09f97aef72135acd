"""Standard gRPC clients (Python grpcio) against `grapheqa serve`: health and reflection.

This is what Kubernetes probes, grpcurl and other-language clients rely on, checked from a
language other than Rust. The binary comes from GRAPHEQA_BIN (default: target/debug/grapheqa).
"""

import os
import pathlib
import socket
import subprocess
import time

import grpc
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection_pb2, reflection_pb2_grpc

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("GRAPHEQA_BIN", str(ROOT / "target" / "debug" / "grapheqa"))

SERVICES = {
    "mapping": "grapheqa.v1.MappingService",
    "memory": "grapheqa.v1.MemoryService",
    "planner": "grapheqa.v1.PlannerService",
    "orchestrator": "grapheqa.v1.OrchestratorService",
    "sim": "grapheqa.v1.EnvironmentService",
}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(params=sorted(SERVICES))
def server(request):
    port = free_port()
    proc = subprocess.Popen(
        [BIN, "serve", request.param, "--addr", f"127.0.0.1:{port}"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    channel = grpc.insecure_channel(f"127.0.0.1:{port}")
    try:
        grpc.channel_ready_future(channel).result(timeout=20)
        yield request.param, channel
    finally:
        channel.close()
        proc.terminate()
        assert proc.wait(timeout=10) == 0, proc.stderr.read().decode()


def test_health_reports_serving(server):
    name, channel = server
    stub = health_pb2_grpc.HealthStub(channel)
    overall = stub.Check(health_pb2.HealthCheckRequest(service=""), timeout=5)
    assert overall.status == health_pb2.HealthCheckResponse.SERVING
    own = stub.Check(health_pb2.HealthCheckRequest(service=SERVICES[name]), timeout=5)
    assert own.status == health_pb2.HealthCheckResponse.SERVING
    with pytest.raises(grpc.RpcError) as missing:
        stub.Check(health_pb2.HealthCheckRequest(service="grapheqa.v1.Nope"), timeout=5)
    assert missing.value.code() == grpc.StatusCode.NOT_FOUND


def test_reflection_lists_the_service(server):
    name, channel = server
    stub = reflection_pb2_grpc.ServerReflectionStub(channel)
    request = reflection_pb2.ServerReflectionRequest(list_services="")
    (response,) = list(stub.ServerReflectionInfo(iter([request]), timeout=5))
    listed = {s.name for s in response.list_services_response.service}
    assert SERVICES[name] in listed
    assert "grpc.health.v1.Health" in listed
