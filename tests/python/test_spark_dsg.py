"""The scene graph's full form loads in Hydra's own library, spark_dsg (1.1.x).

The exported file is the insta snapshot of
services/scene-graph/src/spark_dsg.rs::the_spark_dsg_form_of_a_small_house, which `cargo
nextest` keeps current: a two-room synthetic house (bedroom and kitchen, three objects each).
"""

from pathlib import Path

import spark_dsg as dsg

SNAPSHOT = (
    Path(__file__).resolve().parents[2]
    / "services/scene-graph/src/snapshots"
    / "grapheqa_scene_graph__spark_dsg__tests__the_spark_dsg_form_of_a_small_house.snap"
)


def load(tmp_path: Path) -> dsg.DynamicSceneGraph:
    # An insta snapshot is a YAML header between two "---" lines, then the content.
    text = SNAPSHOT.read_text()
    _, _, body = text.split("---\n", 2)
    path = tmp_path / "house.json"
    path.write_text(body)
    return dsg.DynamicSceneGraph.load(str(path))


def test_layers_and_node_symbols(tmp_path: Path) -> None:
    graph = load(tmp_path)
    objects = graph.get_layer(dsg.DsgLayers.OBJECTS)
    rooms = graph.get_layer(dsg.DsgLayers.ROOMS)
    places = graph.get_layer(dsg.DsgLayers.PLACES)
    buildings = graph.get_layer(dsg.DsgLayers.BUILDINGS)
    assert objects.num_nodes() == 6
    assert rooms.num_nodes() == 2
    assert buildings.num_nodes() == 1
    assert places.num_nodes() > 2
    assert sorted(n.attributes.name for n in rooms.nodes) == ["bedroom", "kitchen"]
    names = sorted(n.attributes.name for n in objects.nodes)
    assert names == sorted(["bed", "nightstand", "lamp", "refrigerator", "stove", "table"])
    for node in objects.nodes:
        symbol = dsg.NodeSymbol(node.id.value)
        assert symbol.category == "O"
        assert node.attributes.metadata.get()["id"] == f"object_{symbol.category_id}"
    assert graph.has_node(dsg.NodeSymbol("B", 0))
    assert graph.has_node(dsg.NodeSymbol("a", 0))


def test_hierarchy_edges(tmp_path: Path) -> None:
    graph = load(tmp_path)
    building = dsg.NodeSymbol("B", 0)
    for room in graph.get_layer(dsg.DsgLayers.ROOMS).nodes:
        assert graph.has_edge(room.id.value, building.value)
    regions = [
        n for n in graph.get_layer(dsg.DsgLayers.PLACES).nodes if n.attributes.real_place
    ]
    frontiers = [
        n for n in graph.get_layer(dsg.DsgLayers.PLACES).nodes if n.attributes.active_frontier
    ]
    assert regions and len(frontiers) == 2
    for region in regions:
        assert region.attributes.distance > 0.0
        assert any(dsg.NodeSymbol(p).category == "R" for p in region.parents())
    for obj in graph.get_layer(dsg.DsgLayers.OBJECTS).nodes:
        assert any(dsg.NodeSymbol(p).category == "p" for p in obj.parents())
