//! `GetSceneGraph` through a real loopback server: with `omit_frontier_object_edges` (the
//! NoEnrich ablation) no form of the graph links a frontier to an object, and nothing else
//! in it changes.

#![allow(
    clippy::expect_used,
    clippy::unwrap_used,
    reason = "tests fail loudly on setup errors"
)]

use std::net::SocketAddr;

use grapheqa_mapping::{MappingConfig, MappingGrpc};
use grapheqa_proto::v1::{
    GetSceneGraphRequest, GetSceneGraphResponse, IntegrateRequest,
    mapping_service_client::MappingServiceClient,
};
use grapheqa_runtime::ServiceSet;
use grapheqa_sim::{CameraConfig, House, Renderer, route_frames};
use tokio::sync::oneshot;
use tonic::transport::Channel;

/// Spark-DSG edges between a frontier ('f') and an object ('O') node symbol.
fn spark_frontier_object_edges(json: &str) -> usize {
    let value: serde_json::Value = serde_json::from_str(json).unwrap();
    let category = |end: &serde_json::Value| (end.as_u64().unwrap() >> 56) as u8;
    value["edges"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| {
            let mut ends = [category(&e["source"]), category(&e["target"])];
            ends.sort_unstable();
            ends == [b'O', b'f']
        })
        .count()
}

async fn scene_graph(
    client: &mut MappingServiceClient<Channel>,
    omit_frontier_object_edges: bool,
) -> GetSceneGraphResponse {
    client
        .get_scene_graph(GetSceneGraphRequest {
            session_id: "episode".into(),
            include_prompt_form: true,
            include_spark_dsg: true,
            omit_frontier_object_edges,
        })
        .await
        .expect("GetSceneGraph")
        .into_inner()
}

#[tokio::test]
async fn omit_frontier_object_edges_strips_them_from_every_form_and_only_them() {
    let config = MappingConfig::default();
    let listener = grapheqa_runtime::bind(SocketAddr::from(([127, 0, 0, 1], 0)))
        .await
        .unwrap();
    let url = format!("http://{}", listener.local_addr().unwrap());
    let (stop, stopped) = oneshot::channel::<()>();
    let server = tokio::spawn(grapheqa_runtime::serve(
        listener,
        ServiceSet::new().add_service(MappingGrpc::server(&config)),
        async move {
            let _ = stopped.await;
        },
    ));
    let mut client =
        MappingServiceClient::new(Channel::from_shared(url).unwrap().connect().await.unwrap())
            .max_decoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES)
            .max_encoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);

    // The first room of a house and the look into the next: objects, with frontiers at the
    // doorways near some of them.
    let house = House::generate(2);
    let camera = CameraConfig {
        resolution: [320, 240],
        ..CameraConfig::default()
    };
    let renderer = Renderer::new(&house, camera).unwrap();
    let poses = house.coverage_route().into_iter().take(30);
    let requests: Vec<IntegrateRequest> = route_frames(&renderer, poses, 0)
        .map(|frame| IntegrateRequest {
            session_id: "episode".into(),
            frame: Some(frame),
            floor_z_m: None,
        })
        .collect();
    let mut acks = client
        .integrate(tokio_stream::iter(requests))
        .await
        .unwrap()
        .into_inner();
    while acks.message().await.unwrap().is_some() {}

    let full = scene_graph(&mut client, false).await;
    let graph = full.graph.clone().unwrap();
    assert!(
        graph.frontiers.iter().any(|f| !f.object_ids.is_empty()),
        "the test needs a frontier with objects near it: {:?}",
        graph.frontiers
    );
    assert!(full.prompt_form_json.contains("\"near\""));
    assert!(spark_frontier_object_edges(&full.spark_dsg_json) > 0);

    let bare = scene_graph(&mut client, true).await;
    let bare_graph = bare.graph.clone().unwrap();
    assert!(bare_graph.frontiers.iter().all(|f| f.object_ids.is_empty()));
    assert!(!bare.prompt_form_json.contains("\"near\""));
    assert_eq!(spark_frontier_object_edges(&bare.spark_dsg_json), 0);
    // The same snapshot otherwise, and the flag does not stick to the session.
    let mut relinked = bare_graph.clone();
    for (f, g) in relinked.frontiers.iter_mut().zip(&graph.frontiers) {
        f.object_ids.clone_from(&g.object_ids);
    }
    assert_eq!(relinked, graph);
    assert_eq!(scene_graph(&mut client, false).await.graph.unwrap(), graph);

    let _ = stop.send(());
    server.await.unwrap().unwrap();
}
