//! The planner service through a real gRPC server on a loopback port, heuristic backend: `Plan`
//! answers and acts on a hand-built house, `LabelRooms` labels rooms, bad requests get
//! `InvalidArgument` naming the field.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_planner::{PlannerConfig, PlannerGrpc, fixture};
use grapheqa_proto::{
    MAX_MESSAGE_BYTES, MessageLimits,
    v1::{
        EncodedImage, LabelRoomsRequest, PlanRequest, RoomObjects,
        planner_service_client::PlannerServiceClient, planner_step::Step,
    },
};
use grapheqa_runtime::ServiceSet;
use grapheqa_tests::TestServer;
use tonic::{Code, transport::Channel};

async fn start() -> (TestServer, PlannerServiceClient<Channel>) {
    let service = PlannerGrpc::server(&PlannerConfig::default()).expect("heuristic planner");
    let server = TestServer::start(ServiceSet::new().add_service(service)).await;
    let client =
        PlannerServiceClient::new(server.channel().await).with_message_limits(MAX_MESSAGE_BYTES);
    (server, client)
}

#[tokio::test]
async fn plan_answers_and_acts_over_grpc() {
    let (server, mut client) = start().await;
    let mut graph = fixture::small_house_seen_from(3.0);
    graph.frontiers.clear();
    let response = client
        .plan(PlanRequest {
            question: "How many chairs are in the dining room?".into(),
            choices: vec!["2".into(), "3".into(), "4".into(), "5".into()],
            scene_graph: Some(graph.clone()),
            images: vec![EncodedImage {
                mime_type: "image/png".into(),
                data: vec![1, 2, 3].into(),
                width: 1,
                height: 1,
            }],
            step: 1,
            ..Default::default()
        })
        .await
        .unwrap()
        .into_inner();
    let decision = response.decision.unwrap();
    assert_eq!(decision.answer, "C");
    // Chairs seen from 3 m only: not confident yet, and the next step is a chair, room first.
    assert!(!decision.is_confident);
    let Some(Step::GotoObject(step)) = &decision.steps[0].step else {
        panic!("expected an object step: {:?}", decision.steps);
    };
    let chair = graph
        .objects
        .iter()
        .find(|o| o.id == step.object_id)
        .unwrap();
    assert_eq!(chair.label, "chair");
    assert_eq!(chair.room_id, step.room_id);
    let usage = response.usage.unwrap();
    assert_eq!(
        (usage.model.as_str(), usage.attempts),
        ("heuristic-baseline", 1)
    );
    assert!(
        response
            .prompt
            .contains("QUESTION: How many chairs are in the dining room?")
    );
    assert!(
        response.prompt.contains("\"id\":\"object_0\""),
        "the graph is rendered into the prompt"
    );
    assert!(response.raw_response.contains("\"steps\""));
    server.stop().await.unwrap();
}

#[tokio::test]
async fn label_rooms_over_grpc() {
    let (server, mut client) = start().await;
    let response = client
        .label_rooms(LabelRoomsRequest {
            rooms: vec![
                RoomObjects {
                    room_id: "room_0".into(),
                    object_labels: vec!["stove".into(), "sink".into()],
                },
                RoomObjects {
                    room_id: "room_1".into(),
                    object_labels: vec!["toilet".into(), "sink".into()],
                },
                RoomObjects {
                    room_id: "room_2".into(),
                    object_labels: Vec::new(),
                },
            ],
            vocabulary: Vec::new(),
        })
        .await
        .unwrap()
        .into_inner();
    let labels: Vec<(&str, &str)> = response
        .labels
        .iter()
        .map(|l| (l.room_id.as_str(), l.label.as_str()))
        .collect();
    assert_eq!(labels, [("room_0", "kitchen"), ("room_1", "bathroom")]);
    server.stop().await.unwrap();
}

#[tokio::test]
async fn bad_requests_name_the_field() {
    let (server, mut client) = start().await;
    let graph = fixture::small_house();
    let cases = [
        (
            PlanRequest {
                question: "Where?".into(),
                ..Default::default()
            },
            "scene_graph",
        ),
        (
            PlanRequest {
                question: "Where?".into(),
                scene_graph: Some(graph.clone()),
                images: vec![EncodedImage {
                    mime_type: "image/gif".into(),
                    data: vec![1].into(),
                    ..Default::default()
                }],
                ..Default::default()
            },
            "images[0].mime_type",
        ),
        (
            PlanRequest {
                question: "Where?".into(),
                scene_graph: Some({
                    let mut g = graph.clone();
                    g.objects[3].id = g.objects[2].id.clone();
                    g
                }),
                ..Default::default()
            },
            "scene_graph.objects[3].id",
        ),
    ];
    for (request, field) in cases {
        let status = client.plan(request).await.unwrap_err();
        assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");
        assert!(status.message().contains(field), "{field}: {status:?}");
    }
    server.stop().await.unwrap();
}
