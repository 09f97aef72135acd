//! Graph: the scene graph as mapping holds it, with rooms whose objects changed labelled by
//! the planner and the labels written back first, and the agent's state line X_t.

use std::collections::BTreeMap;

use grapheqa_proto::v1::{
    GetOccupancyRequest, GetSceneGraphRequest, GetSceneGraphResponse, LabelRoomsRequest,
    MapUpdated, RoomObjects, SceneGraph, SetRoomLabelsRequest, run_episode_response::Event,
};

use super::{Episode, EpisodeError, Stage};
use crate::record::frames;

/// X_t of the paper: where the agent is, in the graph's terms.
pub(super) fn agent_state_line(graph: &SceneGraph) -> String {
    let Some(agent) = &graph.agent else {
        return "The agent's position is not known yet.".into();
    };
    let position = agent
        .position
        .as_ref()
        .map(|p| format!("[{:.2}, {:.2}, {:.2}]", p.x, p.y, p.z))
        .unwrap_or_else(|| "unknown".into());
    let room = graph.rooms.iter().find(|room| room.id == agent.room_id);
    let room = match room {
        Some(room) if !room.label.is_empty() => format!("{} {}", room.id, room.label),
        Some(room) => room.id.clone(),
        None => "unknown".into(),
    };
    format!("The agent is currently at node agent at position {position} in room {room}")
}

/// X_t without the graph's terms, for a planner that is shown no scene graph (GraphEQA-Vis).
pub(super) fn agent_position_line(graph: &SceneGraph) -> String {
    match graph.agent.as_ref().and_then(|a| a.position.as_ref()) {
        Some(p) => format!(
            "The agent is currently at position [{:.2}, {:.2}, {:.2}]",
            p.x, p.y, p.z
        ),
        None => "The agent's position is not known yet.".into(),
    }
}

/// Rooms whose object set changed since they were last labelled, with their objects.
pub(super) fn rooms_to_label(
    graph: &SceneGraph,
    labelled: &BTreeMap<String, Vec<String>>,
) -> Vec<RoomObjects> {
    graph
        .rooms
        .iter()
        .filter_map(|room| {
            let mut labels: Vec<String> = graph
                .objects
                .iter()
                .filter(|object| object.room_id == room.id)
                .map(|object| object.label.clone())
                .collect();
            labels.sort();
            let unchanged = labelled.get(&room.id) == Some(&labels) && !room.label.is_empty();
            (!unchanged && !labels.is_empty()).then(|| RoomObjects {
                room_id: room.id.clone(),
                object_labels: labels,
            })
        })
        .collect()
}

impl Episode {
    /// The graph as mapping holds it; with its prompt form and Spark-DSG form when it is for a
    /// planning step (the prompt form only when the planner is shown the graph).
    pub(super) async fn get_scene_graph(
        &mut self,
        for_planning: bool,
    ) -> Result<GetSceneGraphResponse, EpisodeError> {
        let request = GetSceneGraphRequest {
            session_id: self.id.clone(),
            include_prompt_form: for_planning && self.inputs.scene_graph,
            include_spark_dsg: for_planning,
            omit_frontier_object_edges: !self.inputs.frontier_object_edges,
        };
        let mapping = &self.services.mapping;
        self.state
            .call(
                "mapping.scene_graph",
                Stage::Mapping,
                mapping.get_scene_graph(request),
            )
            .await
    }

    /// The scene graph for this step, with changed rooms labelled through the planner and the
    /// labels written back to mapping first (when the planner is shown the graph).
    pub(super) async fn scene_graph(
        &mut self,
        step: u32,
    ) -> Result<(SceneGraph, String), EpisodeError> {
        let mut response = self.get_scene_graph(true).await?;
        let graph = response.graph.clone().unwrap_or_default();
        let rooms = match self.inputs.scene_graph {
            true => rooms_to_label(&graph, &self.state.labelled_rooms),
            false => Vec::new(),
        };
        if !rooms.is_empty() {
            self.label_rooms(rooms).await?;
            response = self.get_scene_graph(true).await?;
        }
        let graph = response.graph.clone().unwrap_or_default();
        let mut counts = self.state.last_counts.unwrap_or_default();
        counts.objects = graph.objects.len() as u64;
        counts.regions = graph.regions.len() as u64;
        counts.rooms = graph.rooms.len() as u64;
        counts.frontiers = graph.frontiers.len() as u64;
        self.events
            .emit(Event::MapUpdated(MapUpdated {
                step,
                counts: Some(counts),
            }))
            .await;
        let dir = format!("steps/{step:02}");
        if !response.prompt_form_json.is_empty() {
            self.write(
                &format!("{dir}/scene_graph.prompt.json"),
                response.prompt_form_json.as_bytes(),
            )
            .await?;
        }
        self.write(
            &format!("{dir}/scene_graph.spark_dsg.json"),
            response.spark_dsg_json.as_bytes(),
        )
        .await?;
        self.record_occupancy(&dir).await?;
        Ok((graph, response.prompt_form_json))
    }

    /// The occupancy map the step is planned on, into `dir` of the record. The loop does not
    /// need it, so a mapping that cannot answer only leaves it out (logged).
    async fn record_occupancy(&mut self, dir: &str) -> Result<(), EpisodeError> {
        let request = GetOccupancyRequest {
            session_id: self.id.clone(),
        };
        let mapping = &self.services.mapping;
        let response = self
            .state
            .call(
                "mapping.occupancy",
                Stage::Mapping,
                mapping.get_occupancy(request),
            )
            .await;
        // PNG encoding is CPU work: off the async threads, as the frames' is.
        let encoded = match response {
            Ok(response) => {
                tokio::task::spawn_blocking(move || frames::encode_occupancy(&response))
                    .await
                    .map_err(|e| format!("occupancy encoder failed: {e}"))
                    .and_then(|encoded| encoded.map_err(|e| e.to_string()))
            }
            Err(error) => Err(error.message()),
        };
        match encoded {
            Ok((image, meta)) => {
                if !image.is_empty() {
                    self.write(&format!("{dir}/occupancy.png"), &image).await?;
                }
                self.write(&format!("{dir}/occupancy.json"), &meta).await
            }
            Err(error) => {
                tracing::warn!(episode = %self.id, %error, "no occupancy map in the record");
                Ok(())
            }
        }
    }

    /// Has the planner label `rooms` from their objects and writes the labels to mapping.
    async fn label_rooms(&mut self, rooms: Vec<RoomObjects>) -> Result<(), EpisodeError> {
        let request = LabelRoomsRequest {
            rooms: rooms.clone(),
            vocabulary: Vec::new(),
        };
        let planner = &self.services.planner;
        let labelled = self
            .state
            .call(
                "planner.label_rooms",
                Stage::Planner,
                planner.label_rooms(request),
            )
            .await?;
        self.count_usage(labelled.usage.as_ref());
        let request = SetRoomLabelsRequest {
            session_id: self.id.clone(),
            labels: labelled.labels,
        };
        let mapping = &self.services.mapping;
        self.state
            .call(
                "mapping.set_room_labels",
                Stage::Mapping,
                mapping.set_room_labels(request),
            )
            .await?;
        for room in rooms {
            self.state
                .labelled_rooms
                .insert(room.room_id, room.object_labels);
        }
        Ok(())
    }
}
