"""The committed gRPC stubs of clients/python match proto/ (regenerated into a temp dir)."""

import filecmp
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "clients" / "python" / "src" / "grapheqa" / "_proto"


def files(root: pathlib.Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


def test_committed_stubs_are_fresh(tmp_path):
    subprocess.run(
        [sys.executable, str(ROOT / "clients/python/scripts/generate_stubs.py"), "--out", str(tmp_path)],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    assert files(tmp_path) == files(COMMITTED), "stub files added or removed: rerun generate_stubs.py"
    stale = [f for f in sorted(files(tmp_path)) if not filecmp.cmp(tmp_path / f, COMMITTED / f, shallow=False)]
    assert not stale, f"stale stubs {stale}: run python clients/python/scripts/generate_stubs.py"


def test_installed_package_imports_its_own_stubs():
    import grapheqa
    from grapheqa._proto.grapheqa.v1 import orchestrator_pb2

    assert orchestrator_pb2.DESCRIPTOR.name == "grapheqa/v1/orchestrator.proto"
    assert hasattr(grapheqa, "Client")
