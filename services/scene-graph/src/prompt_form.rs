//! The prompt form: the scene graph as the planner reads it, compact JSON nested by the
//! hierarchy (building → rooms → regions → objects; frontiers under their room) so membership
//! is carried by position in the tree instead of repeated parent ids. Keys are DESIGN.md's node
//! ids, in id order; floor nodes (rooms, regions, frontiers) have x, y only; positions are
//! rounded to 0.1 m (the occupancy grid's resolution). [`node_link_json`] is the reference
//! code's networkx form of the same graph, the baseline the prompt form is measured against.

use std::collections::BTreeMap;

use grapheqa_proto::v1::{self, SceneGraph};
use serde::Serialize;
use serde::ser::SerializeMap;
use serde_json::{Value, json};

use crate::ids;

/// A JSON object whose keys keep their insertion order.
#[derive(Debug, Default)]
struct Ordered(Vec<(String, Value)>);

impl Serialize for Ordered {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl Ordered {
    fn put(&mut self, key: &str, value: impl Into<Value>) {
        self.0.push((key.to_string(), value.into()));
    }

    fn value(self) -> Value {
        serde_json::to_value(self).unwrap_or(Value::Null)
    }
}

fn round_tenth(v: f64) -> f64 {
    (v * 10.0).round() / 10.0 + 0.0
}

fn xy(v: Option<&v1::Vec3>) -> Value {
    let v = v.copied().unwrap_or_default();
    json!([round_tenth(v.x), round_tenth(v.y)])
}

fn xyz(v: Option<&v1::Vec3>) -> Value {
    let v = v.copied().unwrap_or_default();
    json!([round_tenth(v.x), round_tenth(v.y), round_tenth(v.z)])
}

/// Sorts node ids by their number (`room_2` before `room_10`).
fn by_number<'a, T>(items: impl Iterator<Item = &'a T>, id: impl Fn(&T) -> &str) -> Vec<&'a T>
where
    T: 'a,
{
    let mut v: Vec<&T> = items.collect();
    v.sort_by_key(|t| {
        let id = id(t);
        let n = id.rsplit('_').next().and_then(|n| n.parse::<u64>().ok());
        (n, id.to_string())
    });
    v
}

/// The compact prompt form of `graph`.
pub fn to_json(graph: &SceneGraph) -> String {
    // Children grouped by parent id ("" = no parent known).
    let mut objects_in: BTreeMap<(&str, &str), Vec<&v1::ObjectNode>> = BTreeMap::new();
    for o in &graph.objects {
        objects_in
            .entry((o.room_id.as_str(), o.region_id.as_str()))
            .or_default()
            .push(o);
    }
    let mut regions_in: BTreeMap<&str, Vec<&v1::RegionNode>> = BTreeMap::new();
    for r in &graph.regions {
        regions_in.entry(r.room_id.as_str()).or_default().push(r);
    }
    let mut frontiers_in: BTreeMap<&str, Vec<&v1::FrontierNode>> = BTreeMap::new();
    for f in &graph.frontiers {
        frontiers_in.entry(f.room_id.as_str()).or_default().push(f);
    }

    let objects_value = |list: &[&v1::ObjectNode]| -> Value {
        let mut out = Ordered::default();
        for o in by_number(list.iter().copied(), |o| &o.id) {
            let name = if o.color_name.is_empty() {
                o.label.clone()
            } else {
                format!("{} {}", o.color_name, o.label)
            };
            out.put(
                &o.id,
                json!({"name": name, "pos": xyz(o.centroid.as_ref())}),
            );
        }
        out.value()
    };
    // Regions of one room, each with its objects; objects of the room outside any region last.
    let room_body = |room_id: &str, body: &mut Ordered| {
        let mut regions = Ordered::default();
        for r in by_number(
            regions_in.get(room_id).into_iter().flatten().copied(),
            |r| &r.id,
        ) {
            let mut node = Ordered::default();
            node.put("pos", xy(r.position.as_ref()));
            if !r.neighbour_ids.is_empty() {
                node.put("connects", json!(r.neighbour_ids));
            }
            if let Some(objects) = objects_in.get(&(room_id, r.id.as_str())) {
                node.put("objects", objects_value(objects));
            }
            regions.put(&r.id, node.value());
        }
        if !regions.0.is_empty() {
            body.put("regions", regions.value());
        }
        let known: Vec<&str> = regions_in
            .get(room_id)
            .into_iter()
            .flatten()
            .map(|r| r.id.as_str())
            .collect();
        let loose: Vec<&v1::ObjectNode> = objects_in
            .iter()
            .filter(|((room, region), _)| *room == room_id && !known.contains(region))
            .flat_map(|(_, list)| list.iter().copied())
            .collect();
        if !loose.is_empty() {
            body.put("objects", objects_value(&loose));
        }
        let mut frontiers = Ordered::default();
        for f in by_number(
            frontiers_in.get(room_id).into_iter().flatten().copied(),
            |f| &f.id,
        ) {
            let mut node = Ordered::default();
            node.put("pos", xy(f.position.as_ref()));
            if !f.object_ids.is_empty() {
                node.put("near", json!(f.object_ids));
            }
            frontiers.put(&f.id, node.value());
        }
        if !frontiers.0.is_empty() {
            body.put("frontiers", frontiers.value());
        }
    };

    let mut rooms = Ordered::default();
    for room in by_number(graph.rooms.iter(), |r| &r.id) {
        let mut body = Ordered::default();
        if !room.label.is_empty() {
            body.put("name", room.label.as_str());
        }
        body.put("pos", xy(room.centroid.as_ref()));
        if !room.neighbour_ids.is_empty() {
            body.put("connects", json!(room.neighbour_ids));
        }
        room_body(&room.id, &mut body);
        rooms.put(&room.id, body.value());
    }
    let mut top = Ordered::default();
    let building = graph
        .building
        .as_ref()
        .map_or(ids::BUILDING, |b| b.id.as_str());
    top.put(building, json!({ "rooms": rooms.value() }));
    let mut unassigned = Ordered::default();
    room_body("", &mut unassigned);
    if !unassigned.0.is_empty() {
        top.put("outside rooms", unassigned.value());
    }
    if let Some(agent) = &graph.agent {
        let mut node = Ordered::default();
        node.put("pos", xy(agent.position.as_ref()));
        if !agent.room_id.is_empty() {
            node.put("room", agent.room_id.as_str());
        }
        if !agent.region_id.is_empty() {
            node.put("region", agent.region_id.as_str());
        }
        top.put(ids::AGENT, node.value());
    }
    top.value().to_string()
}

/// The reference code's form of the same graph, as `json.dumps(nx.node_link_data(G))` prints
/// it: nodes with id, name, layer and full-precision position; one link per edge with source,
/// target and type. The baseline for the prompt form's token budget, not used by the planner.
pub fn node_link_json(graph: &SceneGraph) -> String {
    let pos = |v: Option<&v1::Vec3>| {
        let v = v.copied().unwrap_or_default();
        json!([v.x, v.y, v.z])
    };
    let mut nodes = Vec::new();
    let mut links = Vec::new();
    let mut link = |source: &str, target: &str, kind: &str| {
        if !source.is_empty() && !target.is_empty() {
            links.push(json!({"source": source, "target": target, "type": kind}));
        }
    };
    if let Some(b) = &graph.building {
        nodes.push(json!({"id": b.id, "name": "building", "layer": 5, "position": pos(b.position.as_ref())}));
    }
    let building = graph.building.as_ref().map_or("", |b| b.id.as_str());
    for r in &graph.rooms {
        nodes.push(
            json!({"id": r.id, "name": r.label, "layer": 4, "position": pos(r.centroid.as_ref())}),
        );
        link(building, &r.id, "building_room");
        for n in r.neighbour_ids.iter().filter(|n| **n > r.id) {
            link(&r.id, n, "room_room");
        }
    }
    for r in &graph.regions {
        nodes.push(
            json!({"id": r.id, "name": "region", "layer": 3, "position": pos(r.position.as_ref())}),
        );
        link(&r.room_id, &r.id, "room_region");
        for n in r.neighbour_ids.iter().filter(|n| **n > r.id) {
            link(&r.id, n, "region_region");
        }
    }
    for f in &graph.frontiers {
        nodes.push(json!({"id": f.id, "name": "frontier", "layer": 3, "position": pos(f.position.as_ref())}));
        link(&f.room_id, &f.id, "room_frontier");
        for o in &f.object_ids {
            link(&f.id, o, "frontier_object");
        }
    }
    for o in &graph.objects {
        let name = format!("{} {}", o.color_name, o.label);
        nodes.push(json!({"id": o.id, "name": name.trim(), "layer": 2, "position": pos(o.centroid.as_ref())}));
        link(&o.region_id, &o.id, "region_object");
        link(&o.room_id, &o.id, "room_object");
    }
    if let Some(a) = &graph.agent {
        nodes.push(json!({"id": ids::AGENT, "name": "agent", "layer": 2, "position": pos(a.position.as_ref())}));
        link(&a.region_id, ids::AGENT, "region_agent");
        link(&a.room_id, ids::AGENT, "room_agent");
    }
    let data = json!({"directed": false, "multigraph": false, "graph": {}, "nodes": nodes, "links": links});
    python_json(&data)
}

/// `json.dumps` layout: ", " between items and ": " after keys.
fn python_json(value: &Value) -> String {
    match value {
        Value::Array(items) => format!(
            "[{}]",
            items.iter().map(python_json).collect::<Vec<_>>().join(", ")
        ),
        Value::Object(map) => format!(
            "{{{}}}",
            map.iter()
                .map(|(k, v)| format!("{}: {}", Value::String(k.clone()), python_json(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SceneGraphConfig;
    use crate::synthetic::{GridHouse, intrinsics};

    fn tokens(text: &str) -> usize {
        tiktoken_rs::o200k_base_singleton()
            .encode_ordinary(text)
            .len()
    }

    fn graph(cols: usize, rows: usize) -> std::sync::Arc<SceneGraph> {
        GridHouse::new(cols, rows, 4.0, 0.1)
            .build(SceneGraphConfig::default(), intrinsics(128, 96))
            .unwrap()
            .snapshot()
    }

    #[test]
    fn the_prompt_form_of_a_small_house() {
        let graph = graph(2, 1);
        let value: Value = serde_json::from_str(&to_json(&graph)).unwrap();
        insta::assert_json_snapshot!(value);
    }

    #[test]
    fn the_prompt_form_of_a_ten_room_house_is_at_most_half_the_reference_tokens() {
        let graph = graph(5, 2);
        let (compact, reference) = (tokens(&to_json(&graph)), tokens(&node_link_json(&graph)));
        let ratio = compact as f64 / reference as f64;
        assert!(ratio <= 0.5, "{compact} vs {reference} tokens: {ratio:.2}");
    }

    #[test]
    fn the_prompt_form_keeps_every_node_and_link_the_planner_reads() {
        let graph = graph(2, 1);
        let text = to_json(&graph);
        let value: Value = serde_json::from_str(&text).unwrap();
        for o in &graph.objects {
            let node = &value["building_0"]["rooms"][&o.room_id]["regions"][&o.region_id]["objects"]
                [&o.id];
            assert_eq!(
                node["name"],
                format!("{} {}", o.color_name, o.label),
                "{}",
                o.id
            );
        }
        for r in &graph.regions {
            let node = &value["building_0"]["rooms"][&r.room_id]["regions"][&r.id];
            assert_eq!(node["connects"], json!(r.neighbour_ids));
        }
        for f in &graph.frontiers {
            let node = &value["building_0"]["rooms"][&f.room_id]["frontiers"][&f.id];
            assert_eq!(node["near"], json!(f.object_ids), "{}", f.id);
        }
        for r in &graph.rooms {
            let node = &value["building_0"]["rooms"][&r.id];
            assert_eq!(node["name"], json!(r.label));
            assert_eq!(node["connects"], json!(r.neighbour_ids));
        }
        let agent = graph.agent.clone().unwrap();
        assert_eq!(value["agent"]["room"], json!(agent.room_id));
        assert_eq!(value["agent"]["region"], json!(agent.region_id));
    }

    #[test]
    fn the_planner_prompt_describes_every_key_the_prompt_form_uses() {
        const PROMPT: &str = include_str!("../../../prompts/scene_graph.txt");
        let mut graph = (*graph(2, 1)).clone();
        // An object outside every room, so "outside rooms" appears too.
        let mut stray = graph.objects[0].clone();
        stray.id = "object_99".into();
        stray.room_id.clear();
        stray.region_id.clear();
        graph.objects.push(stray);
        let value: Value = serde_json::from_str(&to_json(&graph)).unwrap();
        let is_id = |key: &str| {
            ["object_", "region_", "room_", "frontier_"]
                .iter()
                .any(|p| ids::number(key, p).is_some())
        };
        let mut keys = std::collections::BTreeSet::new();
        let mut stack = vec![&value];
        while let Some(v) = stack.pop() {
            if let Value::Object(map) = v {
                for (key, child) in map {
                    if !is_id(key) {
                        keys.insert(key.clone());
                    }
                    stack.push(child);
                }
            }
        }
        assert!(
            keys.contains("outside rooms") && keys.contains("near"),
            "{keys:?}"
        );
        for key in keys {
            assert!(
                PROMPT.contains(&format!("\"{key}\"")),
                "{key:?} is not described"
            );
        }
    }
}
