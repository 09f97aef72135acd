//! The memory service through a real loopback server: frames streamed in, top-K out as
//! separate images and as the labelled composite, sessions kept apart, bad input named.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_memory::{BufferConfig, MemoryConfig, MemoryGrpc};
use grapheqa_proto::v1::{
    AddFramesRequest, DeleteMemorySessionRequest, ImageLayout, ListMemorySessionsRequest,
    SensorFrame, Task, TopKRequest, memory_service_client::MemoryServiceClient,
};
use grapheqa_runtime::ServiceSet;
use grapheqa_tests::{TestServer, frames};
use tonic::{Code, transport::Channel};

fn message(session: &str, frame: SensorFrame) -> AddFramesRequest {
    AddFramesRequest {
        session_id: session.into(),
        frame: Some(frame),
        starts_trajectory: false,
    }
}

fn top_k(session: &str, question: &str, choices: &[&str], layout: ImageLayout) -> TopKRequest {
    TopKRequest {
        session_id: session.into(),
        task: Some(Task {
            question: question.into(),
            choices: choices.iter().map(|c| (*c).to_owned()).collect(),
            keywords: vec![],
        }),
        k: 0,
        layout: layout as i32,
    }
}

async fn client(server: &TestServer) -> MemoryServiceClient<Channel> {
    MemoryServiceClient::new(server.channel().await)
}

async fn start() -> TestServer {
    // The default config except every frame sampled, so the test controls what is kept.
    let config = MemoryConfig {
        buffer: BufferConfig {
            sample_every_n_frames: 1,
            ..BufferConfig::default()
        },
        ..MemoryConfig::default()
    };
    TestServer::start(ServiceSet::new().add_service(MemoryGrpc::server(&config).unwrap())).await
}

#[tokio::test]
async fn streams_frames_and_returns_the_most_relevant_with_the_current_view() {
    let server = start().await;
    let mut memory = client(&server).await;
    let frames = vec![
        message("ep-1", frames::flat(0, 0.0, "bed", [200, 10, 10])),
        message("ep-1", frames::flat(1, 0.02, "bed", [200, 10, 10])), // near-duplicate of 0
        message("ep-1", frames::flat(2, 1.0, "sofa", [10, 200, 10])),
        message("ep-1", frames::flat(3, 2.0, "black", [0, 0, 0])), // black
        message("ep-1", frames::flat(4, 3.0, "kitchen sink", [10, 10, 200])),
        message("ep-1", frames::flat(5, 4.0, "couch", [10, 200, 200])),
        message("ep-1", frames::flat(6, 5.0, "table", [90, 90, 90])),
    ];
    let summary = memory
        .add_frames(tokio_stream::iter(frames))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        (
            summary.received,
            summary.kept,
            summary.dropped_duplicate,
            summary.dropped_black
        ),
        (7, 5, 1, 1)
    );

    // A real HM-EQA question; its derived words meet the "sofa" and "couch" labels.
    let question = "Did I leave the blue decorative pillow on one of the living room sofas?";
    let choices = ["On the sofa closer to the clock", "On neither sofa"];
    let answer = memory
        .top_k(top_k("ep-1", question, &choices, ImageLayout::Separate))
        .await
        .unwrap()
        .into_inner();
    assert!(
        answer.query.contains("sofa") && answer.query.contains("pillow"),
        "{}",
        answer.query
    );
    let ranked: Vec<(u64, f64)> = answer
        .frames
        .iter()
        .map(|f| (f.frame_index, f.score))
        .collect();
    assert_eq!(
        ranked,
        [(5, 1.0), (2, 1.0)],
        "K = 2, best first, newer first on ties"
    );
    let current = answer.current_view.unwrap();
    assert_eq!((current.frame_index, current.score), (6, 0.0));
    for f in &answer.frames {
        let image = f.image.as_ref().unwrap();
        assert_eq!(image.mime_type, "image/jpeg");
        let decoded = image::load_from_memory(&image.data).unwrap().to_rgb8();
        assert_eq!(
            decoded.dimensions(),
            (frames::FLAT_WIDTH, frames::FLAT_HEIGHT)
        );
    }
    let sofa = answer.frames[1].image.as_ref().unwrap();
    let pixel = image::load_from_memory(&sofa.data)
        .unwrap()
        .to_rgb8()
        .get_pixel(30, 20)
        .0;
    assert!(
        pixel[1] > 150 && pixel[0] < 60,
        "frame 2 is the green sofa view: {pixel:?}"
    );

    // The same buffer as one composite: K + 1 tiles side by side under labelled bands.
    let answer = memory
        .top_k(top_k(
            "ep-1",
            "Where is the kitchen sink?",
            &[],
            ImageLayout::Composite,
        ))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(answer.frames[0].frame_index, 4);
    assert!(answer.frames.iter().all(|f| f.image.is_none()));
    let composite = answer.composite.unwrap();
    let strip = image::load_from_memory(&composite.data).unwrap().to_rgb8();
    assert_eq!(
        strip.width(),
        3 * frames::FLAT_WIDTH + 2 * grapheqa_memory::composite::TILE_GAP_PX
    );
    assert!(
        strip.height() > frames::FLAT_HEIGHT,
        "a label band sits over the tiles"
    );
    server.stop().await.unwrap();
}

#[tokio::test]
async fn bad_input_is_named_and_other_sessions_are_untouched() {
    let server = start().await;
    let mut memory = client(&server).await;
    memory
        .add_frames(tokio_stream::iter(vec![
            message("a", frames::flat(0, 0.0, "sofa", [10, 200, 10])),
            message("a", frames::flat(1, 1.0, "bed", [200, 10, 10])),
        ]))
        .await
        .unwrap();

    // Wrong image size in session b's stream: InvalidArgument naming the field and message.
    let mut bad = frames::flat(0, 0.0, "sofa", [1, 2, 3]);
    bad.rgb.as_mut().unwrap().width = frames::FLAT_WIDTH + 1;
    let status = memory
        .add_frames(tokio_stream::iter(vec![message("b", bad)]))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");
    assert!(
        status.message().contains("message 0: frame.rgb.data"),
        "{status:?}"
    );

    // One stream, two sessions: refused.
    let status = memory
        .add_frames(tokio_stream::iter(vec![
            message("a", frames::flat(2, 2.0, "sink", [9, 9, 9])),
            message("c", frames::flat(0, 0.0, "sink", [9, 9, 9])),
        ]))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument);
    assert!(status.message().contains("session_id"), "{status:?}");

    // Unknown session, empty task text.
    let status = memory
        .top_k(top_k(
            "nope",
            "Where is the sofa?",
            &[],
            ImageLayout::Separate,
        ))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::NotFound, "{status:?}");
    let status = memory
        .top_k(top_k("a", "Is it?", &["Yes", "No"], ImageLayout::Separate))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument);
    assert!(status.message().starts_with("task:"), "{status:?}");

    // Session a is as it was (plus the valid frame 2 of the refused stream's first message).
    let sessions = memory
        .list_memory_sessions(ListMemorySessionsRequest::default())
        .await
        .unwrap()
        .into_inner()
        .session_ids;
    assert_eq!(sessions, ["a"]);
    let answer = memory
        .top_k(top_k("a", "Where is the sofa?", &[], ImageLayout::Separate))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(answer.frames[0].frame_index, 0);
    assert_eq!(answer.frames[0].score, 1.0);

    memory
        .delete_memory_session(DeleteMemorySessionRequest {
            session_id: "a".into(),
        })
        .await
        .unwrap();
    let status = memory
        .delete_memory_session(DeleteMemorySessionRequest {
            session_id: "a".into(),
        })
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::NotFound);
    server.stop().await.unwrap();
}
