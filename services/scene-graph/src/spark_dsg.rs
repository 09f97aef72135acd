//! The full form: Spark-DSG 1.1 JSON (Hydra's scene-graph format, `spark_dsg` on PyPI,
//! `DynamicSceneGraph.load(path)`). Layers 2 (objects; the agent in partition 1), 3 (places:
//! regions, and frontiers as non-real places with `active_frontier`), 4 (rooms), 5 (building);
//! ids are `NodeSymbol`s (category character in the top byte, index below): objects `O`,
//! regions `p`, frontiers `f`, rooms `R`, building `B`, agent `a`. Attributes are the typed
//! attribute records the package writes; what Spark-DSG has no field for (our string ids,
//! colour name, observation count, closest view, room outline, frontier area) rides in each
//! node's `metadata`.

use std::collections::BTreeMap;

use grapheqa_proto::v1::{self, SceneGraph};
use serde_json::{Value, json};

use crate::ids;

/// The Spark-DSG version whose layout this writes.
const VERSION: (u32, u32, u32) = (1, 1, 3);

/// `NodeSymbol(category, index)` as its 64-bit key.
pub fn node_symbol(category: char, index: u64) -> u64 {
    ((category as u64) << 56) | (index & ((1 << 56) - 1))
}

fn vec3(v: Option<&v1::Vec3>) -> Value {
    let v = v.copied().unwrap_or_default();
    json!([v.x, v.y, v.z])
}

fn identity() -> Value {
    json!({"w": 1.0, "x": 0.0, "y": 0.0, "z": 0.0})
}

fn no_box() -> Value {
    json!({"dimensions": [0.0, 0.0, 0.0], "type": "INVALID", "world_P_center": [0.0, 0.0, 0.0],
           "world_R_center": identity()})
}

fn aabb(min: [f64; 3], max: [f64; 3]) -> Value {
    json!({
        "dimensions": [max[0] - min[0], max[1] - min[1], max[2] - min[2]],
        "type": "AABB",
        "world_P_center": [(min[0] + max[0]) / 2.0, (min[1] + max[1]) / 2.0, (min[2] + max[2]) / 2.0],
        "world_R_center": identity(),
    })
}

fn color(r: u32, g: u32, b: u32) -> Value {
    json!({"a": 255, "b": b.min(255), "g": g.min(255), "r": r.min(255)})
}

fn no_feature() -> Value {
    json!({"cols": 0, "data": null, "rows": 0})
}

/// Fields every semantic node record has.
fn semantic(
    kind: &str,
    position: Value,
    name: &str,
    label: u32,
    bbox: Value,
    metadata: Value,
) -> serde_json::Map<String, Value> {
    let mut map = serde_json::Map::new();
    for (k, v) in [
        ("bounding_box", bbox),
        ("color", color(0, 0, 0)),
        ("is_active", Value::Bool(false)),
        ("is_predicted", Value::Bool(false)),
        ("last_update_time_ns", json!(0)),
        ("metadata", metadata),
        ("name", json!(name)),
        ("position", position),
        ("semantic_feature", no_feature()),
        ("semantic_label", json!(label)),
        ("type", json!(kind)),
    ] {
        map.insert(k.into(), v);
    }
    map
}

fn place(position: Value, name: &str, distance_m: f64, frontier: bool, metadata: Value) -> Value {
    let mut attrs = semantic(
        "PlaceNodeAttributes",
        position,
        name,
        u32::MAX,
        no_box(),
        metadata,
    );
    for (k, v) in [
        ("active_frontier", json!(frontier)),
        ("anti_frontier", json!(false)),
        ("deformation_connections", json!([])),
        ("distance", json!(distance_m)),
        ("frontier_scale", json!([0.0, 0.0, 0.0])),
        ("mesh_vertex_labels", json!([])),
        ("need_cleanup", json!(false)),
        ("num_basis_points", json!(0)),
        ("num_frontier_voxels", json!(0)),
        ("orientation", identity()),
        ("pcl_mesh_connections", json!([])),
        ("real_place", json!(!frontier)),
        ("voxblox_mesh_connections", json!([])),
    ] {
        attrs.insert(k.into(), v);
    }
    Value::Object(attrs)
}

fn node(id: u64, layer: u32, partition: u32, attributes: Value) -> Value {
    let mut map = serde_json::Map::new();
    map.insert("attributes".into(), attributes);
    map.insert("id".into(), json!(id));
    map.insert("layer".into(), json!(layer));
    map.insert("partition".into(), json!(partition));
    Value::Object(map)
}

/// The Spark-DSG JSON of `graph`.
pub fn to_json(graph: &SceneGraph) -> String {
    // Object labels as a small label space, indices in sorted order.
    let labels: BTreeMap<&str, u32> = {
        let mut l: Vec<&str> = graph.objects.iter().map(|o| o.label.as_str()).collect();
        l.sort_unstable();
        l.dedup();
        l.into_iter().zip(0..).collect()
    };
    let mut dsg = Dsg::default();
    dsg.objects(graph, &labels);
    dsg.agent(graph);
    dsg.places(graph);
    dsg.rooms(graph);
    dsg.building(graph);

    let key = |layer: u32, partition: u32| json!({"layer": layer, "partition": partition});
    let (major, minor, patch) = VERSION;
    json!({
        "SPARK_DSG_header": {"project_name": "grapheqa",
                             "version": {"major": major, "minor": minor, "patch": patch}},
        "directed": false,
        "edges": dsg.edges,
        "layer_keys": [key(2, 0), key(2, 1), key(3, 0), key(4, 0), key(5, 0)],
        "layer_names": {"AGENTS": key(2, 0), "BUILDINGS": key(5, 0), "OBJECTS": key(2, 0),
                        "PLACES": key(3, 0), "ROOMS": key(4, 0)},
        "metadata": {"grapheqa": {"version": graph.version, "semantic_labels": labels}},
        "multigraph": false,
        "nodes": dsg.nodes,
    })
    .to_string()
}

/// The spark_dsg symbol of one of our node ids; `None` for ids of no known layer.
fn symbol(id: &str) -> Option<u64> {
    if id == ids::AGENT {
        return Some(node_symbol('a', 0));
    }
    let (prefix, category) = [
        ("object_", 'O'),
        ("region_", 'p'),
        ("frontier_", 'f'),
        ("room_", 'R'),
        ("building_", 'B'),
    ]
    .into_iter()
    .find(|(p, _)| id.starts_with(p))?;
    Some(node_symbol(category, u64::from(ids::number(id, prefix)?)))
}

/// The nodes and edges written so far, one layer at a time in spark_dsg's order.
#[derive(Default)]
struct Dsg {
    nodes: Vec<Value>,
    edges: Vec<Value>,
}

impl Dsg {
    /// An undirected edge; dropped when either end has no symbol.
    fn edge(&mut self, a: &str, b: &str) {
        if let (Some(source), Some(target)) = (symbol(a), symbol(b)) {
            self.edges.push(json!({
                "info": {"metadata": {}, "type": "EdgeAttributes", "weight": 1.0, "weighted": false},
                "source": source,
                "target": target,
            }));
        }
    }

    fn objects(&mut self, graph: &SceneGraph, labels: &BTreeMap<&str, u32>) {
        for o in &graph.objects {
            let Some(id) = symbol(&o.id) else { continue };
            let b = o.bounding_box.unwrap_or_default();
            let (min, max) = (b.min.unwrap_or_default(), b.max.unwrap_or_default());
            let mut attrs = semantic(
                "ObjectNodeAttributes",
                vec3(o.centroid.as_ref()),
                &o.label,
                labels.get(o.label.as_str()).copied().unwrap_or(u32::MAX),
                aabb([min.x, min.y, min.z], [max.x, max.y, max.z]),
                json!({"id": o.id, "color_name": o.color_name, "observation_count": o.observation_count,
                       "closest_view_m": o.closest_view_m}),
            );
            attrs.insert("color".into(), color(o.color_r, o.color_g, o.color_b));
            attrs.insert("mesh_connections".into(), json!([]));
            attrs.insert("registered".into(), json!(false));
            attrs.insert("world_R_object".into(), identity());
            self.nodes.push(node(id, 2, 0, Value::Object(attrs)));
            let parent = if o.region_id.is_empty() {
                &o.room_id
            } else {
                &o.region_id
            };
            self.edge(&o.id, parent);
        }
    }

    fn agent(&mut self, graph: &SceneGraph) {
        let Some(a) = &graph.agent else { return };
        let half = a.yaw_rad / 2.0;
        self.nodes.push(node(
            node_symbol('a', 0),
            2,
            1,
            json!({
                "dbow_ids": null, "dbow_values": null, "external_key": 0, "is_active": false,
                "is_predicted": false, "last_update_time_ns": 0,
                "metadata": {"id": ids::AGENT, "yaw_rad": a.yaw_rad},
                "position": vec3(a.position.as_ref()), "timestamp": 0,
                "type": "AgentNodeAttributes",
                "world_R_body": {"w": half.cos(), "x": 0.0, "y": 0.0, "z": half.sin()},
            }),
        ));
        self.edge(
            ids::AGENT,
            if a.region_id.is_empty() {
                &a.room_id
            } else {
                &a.region_id
            },
        );
    }

    /// Regions, then frontiers: both are places (layer 3), frontiers flagged active.
    fn places(&mut self, graph: &SceneGraph) {
        for r in &graph.regions {
            let Some(id) = symbol(&r.id) else { continue };
            self.nodes.push(node(
                id,
                3,
                0,
                place(
                    vec3(r.position.as_ref()),
                    &r.id,
                    r.clearance_m,
                    false,
                    json!({"id": r.id}),
                ),
            ));
            self.edge(&r.id, &r.room_id);
            for n in r.neighbour_ids.iter().filter(|n| **n > r.id) {
                self.edge(&r.id, n);
            }
        }
        for f in &graph.frontiers {
            let Some(id) = symbol(&f.id) else { continue };
            self.nodes.push(node(
                id,
                3,
                0,
                place(
                    vec3(f.position.as_ref()),
                    &f.id,
                    0.0,
                    true,
                    json!({"id": f.id, "unexplored_area_m2": f.unexplored_area_m2}),
                ),
            ));
            self.edge(&f.id, &f.room_id);
            for o in &f.object_ids {
                self.edge(&f.id, o);
            }
        }
    }

    fn rooms(&mut self, graph: &SceneGraph) {
        for r in &graph.rooms {
            let Some(id) = symbol(&r.id) else { continue };
            let polygon: Vec<Value> = r.polygon.iter().map(|p| json!([p.x, p.y])).collect();
            let mut attrs = semantic(
                "RoomNodeAttributes",
                vec3(r.centroid.as_ref()),
                &r.label,
                u32::MAX,
                polygon_box(&r.polygon),
                json!({"id": r.id, "polygon": polygon}),
            );
            attrs.insert("semantic_class_probabilities".into(), json!({}));
            self.nodes.push(node(id, 4, 0, Value::Object(attrs)));
            if let Some(b) = &graph.building {
                self.edge(&r.id, &b.id);
            }
            for n in r.neighbour_ids.iter().filter(|n| **n > r.id) {
                self.edge(&r.id, n);
            }
        }
    }

    fn building(&mut self, graph: &SceneGraph) {
        let Some(b) = &graph.building else { return };
        let Some(id) = symbol(&b.id) else { return };
        let attrs = semantic(
            "SemanticNodeAttributes",
            vec3(b.position.as_ref()),
            "building",
            u32::MAX,
            no_box(),
            json!({"id": b.id}),
        );
        self.nodes.push(node(id, 5, 0, Value::Object(attrs)));
    }
}

/// The floor-level box around a room polygon; spark_dsg's "no box" for an empty polygon.
fn polygon_box(polygon: &[v1::Vec2]) -> Value {
    if polygon.is_empty() {
        return no_box();
    }
    let fold = |f: fn(f64, f64) -> f64, init: f64, x: bool| {
        polygon
            .iter()
            .map(|p| if x { p.x } else { p.y })
            .fold(init, f)
    };
    aabb(
        [
            fold(f64::min, f64::INFINITY, true),
            fold(f64::min, f64::INFINITY, false),
            0.0,
        ],
        [
            fold(f64::max, f64::NEG_INFINITY, true),
            fold(f64::max, f64::NEG_INFINITY, false),
            0.0,
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SceneGraphConfig;
    use crate::synthetic::{GridHouse, intrinsics};

    #[test]
    fn node_symbols_match_spark_dsg() {
        // spark_dsg.NodeSymbol('O', 7) and ('p', 12), as the package prints them.
        assert_eq!(node_symbol('O', 7), 5_692_549_928_996_306_951);
        assert_eq!(node_symbol('p', 12), 8_070_450_532_247_928_844);
    }

    /// tests/python/test_spark_dsg.py loads this snapshot with the `spark_dsg` package.
    #[test]
    fn the_spark_dsg_form_of_a_small_house() {
        let graph = GridHouse::new(2, 1, 4.0, 0.1)
            .build(SceneGraphConfig::default(), intrinsics(128, 96))
            .unwrap()
            .snapshot();
        let value: Value = serde_json::from_str(&to_json(&graph)).unwrap();
        let nodes = value["nodes"].as_array().unwrap();
        let layer = |l: u64| nodes.iter().filter(|n| n["layer"] == l).count();
        assert_eq!(layer(2), graph.objects.len() + 1);
        assert_eq!(layer(3), graph.regions.len() + graph.frontiers.len());
        assert_eq!((layer(4), layer(5)), (graph.rooms.len(), 1));
        insta::assert_snapshot!(serde_json::to_string_pretty(&value).unwrap());
    }
}
