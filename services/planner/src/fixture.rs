//! Hand-built scene graphs for tests, examples and the token report, independent of the mapping
//! service: [`small_house`] is a fully mapped five-room house (no frontiers, every object seen
//! from 1 m); [`large_house`] is a bigger, partly explored graph of the size the paper's prompts
//! carry.

use grapheqa_proto::v1::{
    AgentNode, BuildingNode, FrontierNode, ObjectNode, RegionNode, RoomNode, SceneGraph, Vec3,
};

fn v(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3 { x, y, z }
}

/// (room label, centre x, centre y, [(object label, colour)]).
type RoomSpec = (
    &'static str,
    f64,
    f64,
    &'static [(&'static str, &'static str)],
);

const SMALL_HOUSE: [RoomSpec; 5] = [
    (
        "kitchen",
        2.0,
        2.0,
        &[
            ("refrigerator", "white"),
            ("stove", "black"),
            ("sink", "gray"),
            ("microwave", "black"),
            ("kettle", "red"),
            ("cabinet", "brown"),
            ("cabinet", "brown"),
        ],
    ),
    (
        "living room",
        7.0,
        2.0,
        &[
            ("couch", "blue"),
            ("tv", "black"),
            ("coffee table", "brown"),
            ("armchair", "green"),
            ("plant", "green"),
            ("lamp", "yellow"),
        ],
    ),
    (
        "dining room",
        2.0,
        7.0,
        &[
            ("dining table", "brown"),
            ("chair", "brown"),
            ("chair", "brown"),
            ("chair", "white"),
            ("chair", "brown"),
            ("vase", "blue"),
        ],
    ),
    (
        "bedroom",
        7.0,
        7.0,
        &[
            ("bed", "white"),
            ("pillow", "white"),
            ("pillow", "white"),
            ("nightstand", "brown"),
            ("wardrobe", "brown"),
            ("lamp", "white"),
        ],
    ),
    (
        "bathroom",
        11.0,
        5.0,
        &[
            ("toilet", "white"),
            ("bathtub", "white"),
            ("sink", "white"),
            ("towel", "red"),
            ("mirror", "gray"),
        ],
    ),
];

/// Builds rooms with two regions each and their objects laid out around the room centre.
fn house(rooms: &[RoomSpec], closest_view_m: f64) -> SceneGraph {
    let mut graph = SceneGraph {
        version: 1,
        building: Some(BuildingNode {
            id: "building_0".into(),
            position: Some(v(6.0, 4.5, 0.0)),
        }),
        ..Default::default()
    };
    for (r, (label, cx, cy, objects)) in rooms.iter().enumerate() {
        let room_id = format!("room_{r}");
        let neighbours = [r.checked_sub(1), (r + 1 < rooms.len()).then_some(r + 1)];
        graph.rooms.push(RoomNode {
            id: room_id.clone(),
            label: (*label).into(),
            centroid: Some(v(*cx, *cy, 1.2)),
            polygon: Vec::new(),
            neighbour_ids: neighbours
                .iter()
                .flatten()
                .map(|n| format!("room_{n}"))
                .collect(),
        });
        for k in 0..2 {
            let id = 2 * r + k;
            graph.regions.push(RegionNode {
                id: format!("region_{id}"),
                position: Some(v(cx - 0.8 + 1.6 * k as f64, *cy, 0.0)),
                clearance_m: 0.8,
                room_id: room_id.clone(),
                neighbour_ids: [
                    id.checked_sub(1),
                    Some(id + 1).filter(|n| *n < 2 * rooms.len()),
                ]
                .iter()
                .flatten()
                .map(|n| format!("region_{n}"))
                .collect(),
            });
        }
        for (label, colour) in objects.iter() {
            let i = graph.objects.len();
            let angle = i as f64 * 2.399;
            let position = v(cx + 1.5 * angle.cos(), cy + 1.5 * angle.sin(), 0.5);
            graph.objects.push(ObjectNode {
                id: format!("object_{i}"),
                label: (*label).into(),
                centroid: Some(position),
                bounding_box: None,
                color_name: (*colour).into(),
                observation_count: 12,
                closest_view_m,
                region_id: format!("region_{}", 2 * r + usize::from(angle.cos() > 0.0)),
                room_id: room_id.clone(),
                ..Default::default()
            });
        }
    }
    graph.agent = Some(AgentNode {
        position: Some(v(7.0, 2.0, 0.0)),
        yaw_rad: 0.0,
        region_id: "region_2".into(),
        room_id: "room_1".into(),
    });
    graph
}

/// A fully mapped five-room house (kitchen, living room, dining room, bedroom, bathroom; 30
/// objects), no frontiers, every object seen from `closest_view_m`. The agent is in the
/// living room.
pub fn small_house_seen_from(closest_view_m: f64) -> SceneGraph {
    house(&SMALL_HOUSE, closest_view_m)
}

/// [`small_house_seen_from`] 1 m: everything verified from close by.
pub fn small_house() -> SceneGraph {
    small_house_seen_from(1.0)
}

/// [`small_house`] with one frontier (`frontier_0`, linked to `object_0`), so a reply may take
/// either kind of step: what the model-backend tests ask about.
pub fn small_house_with_frontier() -> SceneGraph {
    let mut graph = small_house();
    graph.frontiers = vec![FrontierNode {
        id: "frontier_0".into(),
        object_ids: vec!["object_0".into()],
        ..Default::default()
    }];
    graph
}

/// The options of the model-backend tests' counting question.
pub fn count_choices() -> Vec<String> {
    ["2", "3", "4", "5"].map(String::from).to_vec()
}

/// A ten-room house with 110 objects, 20 regions and 6 frontiers: the scale of an HM3D episode
/// midway through exploration, for prompt-size measurements.
pub fn large_house() -> SceneGraph {
    const EXTRA: [RoomSpec; 5] = [
        (
            "office",
            15.0,
            2.0,
            &[
                ("desk", "brown"),
                ("office chair", "black"),
                ("laptop", "gray"),
                ("monitor", "black"),
                ("shelf", "white"),
                ("book", "red"),
                ("book", "blue"),
                ("lamp", "black"),
                ("printer", "white"),
                ("trash can", "gray"),
            ],
        ),
        (
            "laundry room",
            15.0,
            7.0,
            &[
                ("washing machine", "white"),
                ("dryer", "white"),
                ("basket", "brown"),
                ("shelf", "white"),
                ("towel", "blue"),
                ("bottle", "green"),
            ],
        ),
        (
            "bedroom",
            19.0,
            2.0,
            &[
                ("bed", "blue"),
                ("pillow", "blue"),
                ("pillow", "white"),
                ("nightstand", "white"),
                ("lamp", "white"),
                ("dresser", "brown"),
                ("mirror", "gray"),
                ("picture", "yellow"),
                ("rug", "red"),
                ("backpack", "black"),
                ("clock", "white"),
            ],
        ),
        (
            "bathroom",
            19.0,
            7.0,
            &[
                ("toilet", "white"),
                ("shower", "white"),
                ("sink", "white"),
                ("towel", "white"),
                ("mirror", "gray"),
                ("trash can", "white"),
                ("bottle", "blue"),
            ],
        ),
        (
            "",
            23.0,
            4.5,
            &[
                ("door", "brown"),
                ("picture", "green"),
                ("plant", "green"),
                ("shoe", "black"),
                ("bench", "brown"),
                ("coat rack", "black"),
            ],
        ),
    ];
    let mut rooms: Vec<RoomSpec> = SMALL_HOUSE.to_vec();
    rooms.extend(EXTRA);
    let mut graph = house(&rooms, 2.5);
    // Double the object count with the small things a real segmenter reports everywhere.
    let clutter = [
        "cup", "bottle", "book", "picture", "box", "cushion", "pan", "bowl", "clock", "window",
    ];
    for (r, &(_, cx, cy, _)) in rooms.iter().enumerate() {
        for (k, label) in clutter.iter().enumerate().filter(|(k, _)| (k + r) % 2 == 0) {
            let i = graph.objects.len();
            graph.objects.push(ObjectNode {
                id: format!("object_{i}"),
                label: (*label).into(),
                centroid: Some(v(cx + 0.3 * k as f64 - 1.2, cy - 1.0, 0.9)),
                color_name: ["white", "red", "blue", "black", "green"][k % 5].into(),
                observation_count: 3,
                closest_view_m: 3.0,
                region_id: format!("region_{}", 2 * r),
                room_id: format!("room_{r}"),
                ..Default::default()
            });
        }
    }
    for f in 0..6 {
        let r = 4 + f;
        graph.frontiers.push(FrontierNode {
            id: format!("frontier_{f}"),
            position: Some(v(rooms[r].1 + 1.8, rooms[r].2 + 1.8, 0.0)),
            unexplored_area_m2: 4.0 + f as f64,
            room_id: format!("room_{r}"),
            object_ids: graph
                .objects
                .iter()
                .filter(|o| o.room_id == format!("room_{r}"))
                .take(3)
                .map(|o| o.id.clone())
                .collect(),
        });
    }
    graph
}
