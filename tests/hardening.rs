//! Issue 17 over real loopback servers: one frame never takes a service down. Coordinates far
//! outside the world, values finite as f64 but not as f32, and implausible cameras are refused
//! naming the field; a frame that would grow a map's grids past its memory bound is
//! `RESOURCE_EXHAUSTED`; the server stays SERVING and another session's map is byte-identical.
//! Episodes cancelled at any instant leave no session in any service.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::time::Duration;

use grapheqa_mapping::{MappingConfig, MappingGrpc};
use grapheqa_memory::{MemoryConfig, MemoryGrpc};
use grapheqa_proto::v1::{
    AddFramesRequest, CloseEnvironmentSessionRequest, ExecuteRequest, GetOccupancyRequest,
    IntegrateRequest, ListMapSessionsRequest, ListMemorySessionsRequest, LoopOverrides, Pose2D,
    RenderTopDownRequest, ResetRequest, RunEpisodeRequest, SceneSpec, SensorFrame,
    environment_service_client::EnvironmentServiceClient,
    mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
    run_episode_response::Event, scene_spec,
};
use grapheqa_runtime::ServiceSet;
use grapheqa_sim::{CameraConfig, SimConfig, SimGrpc};
use grapheqa_stack::StackConfig;
use grapheqa_tests::{Stack, TestServer, frames, requests};
use tokio_stream::StreamExt as _;
use tonic::Code;
use tonic_health::pb::{
    HealthCheckRequest, health_check_response::ServingStatus, health_client::HealthClient,
};

async fn serving(server: &TestServer) -> ServingStatus {
    HealthClient::new(server.channel().await)
        .check(HealthCheckRequest {
            service: String::new(),
        })
        .await
        .expect("health answers")
        .into_inner()
        .status()
}

/// `frame` with its camera translation, agent pose or intrinsics changed.
fn edited(frame: &SensorFrame, change: impl Fn(&mut SensorFrame)) -> SensorFrame {
    let mut frame = frame.clone();
    change(&mut frame);
    frame
}

fn camera_x(x: f64) -> impl Fn(&mut SensorFrame) {
    move |f| {
        f.world_from_camera
            .as_mut()
            .and_then(|p| p.translation.as_mut())
            .expect("translation")
            .x = x;
    }
}

fn agent_at(x: f64, y: f64, yaw_rad: f64) -> impl Fn(&mut SensorFrame) {
    move |f| f.agent_pose = Some(Pose2D { x, y, yaw_rad })
}

/// The frames that once aborted or corrupted mapping, each with the code it must get now.
fn hostile_frames(frame: &SensorFrame) -> Vec<(&'static str, SensorFrame, Code)> {
    let intrinsics = |change: fn(&mut grapheqa_proto::v1::CameraIntrinsics)| {
        move |f: &mut SensorFrame| change(f.intrinsics.as_mut().expect("intrinsics"))
    };
    vec![
        (
            "translation 1e9 m",
            edited(frame, camera_x(1e9)),
            Code::InvalidArgument,
        ),
        (
            "translation 1e300",
            edited(frame, camera_x(1e300)),
            Code::InvalidArgument,
        ),
        (
            "agent pose (10000, 10000) m",
            edited(frame, agent_at(10_000.0, 10_000.0, 0.0)),
            Code::InvalidArgument,
        ),
        (
            "agent pose x 1e300",
            edited(frame, agent_at(1e300, 0.0, 0.0)),
            Code::InvalidArgument,
        ),
        (
            "agent yaw 1e300",
            edited(frame, agent_at(1.0, 1.0, 1e300)),
            Code::InvalidArgument,
        ),
        (
            "fx 1e-50",
            edited(frame, intrinsics(|k| k.fx = 1e-50)),
            Code::InvalidArgument,
        ),
        (
            "fx 1e300",
            edited(frame, intrinsics(|k| k.fx = 1e300)),
            Code::InvalidArgument,
        ),
        (
            "cx 1e300",
            edited(frame, intrinsics(|k| k.cx = 1e300)),
            Code::InvalidArgument,
        ),
        // Inside the ±500 m world, but the grid from the house to (499, 499) m is 25 M cells,
        // over the default 512 MiB bound.
        (
            "agent pose (499, 499) m",
            edited(frame, agent_at(499.0, 499.0, 0.0)),
            Code::ResourceExhausted,
        ),
    ]
}

async fn integrate_one(
    client: &mut MappingServiceClient<tonic::transport::Channel>,
    session_id: &str,
    frame: SensorFrame,
) -> Result<(), tonic::Status> {
    let request = IntegrateRequest {
        session_id: session_id.into(),
        frame: Some(frame),
        floor_z_m: None,
    };
    requests::integrate(client, vec![request])
        .await
        .1
        .map_or(Ok(()), Err)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hostile_frames_are_refused_and_no_other_map_changes() {
    let server = TestServer::start(
        ServiceSet::new().add_service(MappingGrpc::server(&MappingConfig::default())),
    )
    .await;
    let mut client = MappingServiceClient::new(server.channel().await)
        .max_decoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES)
        .max_encoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);
    let frames = frames::simulated(5, 3);
    for (index, frame) in frames[..2].iter().enumerate() {
        integrate_one(&mut client, "bystander", frame.clone())
            .await
            .unwrap_or_else(|status| panic!("frame {index}: {status:?}"));
    }
    integrate_one(&mut client, "victim", frames[0].clone())
        .await
        .unwrap();
    let occupancy = |client: &mut MappingServiceClient<_>, id: &str| {
        let mut client = client.clone();
        let request = GetOccupancyRequest {
            session_id: id.into(),
        };
        async move { client.get_occupancy(request).await.unwrap().into_inner() }
    };
    let before = occupancy(&mut client, "bystander").await;
    let victim_before = occupancy(&mut client, "victim").await;

    // Each hostile frame as the next frame of a live session, and as the first of a new one.
    let next = edited(&frames[2], |f| f.index = 1);
    for (case, frame, code) in hostile_frames(&next) {
        let status = integrate_one(&mut client, "victim", frame.clone())
            .await
            .expect_err(case);
        assert_eq!(status.code(), code, "{case}: {status:?}");
        assert!(status.message().contains("frame") || code == Code::ResourceExhausted);
        let first = edited(&frame, |f| f.index = 0);
        let status = integrate_one(&mut client, "newcomer", first)
            .await
            .expect_err(case);
        assert_eq!(status.code(), code, "{case} (new session): {status:?}");
        assert_eq!(serving(&server).await, ServingStatus::Serving, "{case}");
    }

    assert_eq!(occupancy(&mut client, "bystander").await, before);
    assert_eq!(occupancy(&mut client, "victim").await, victim_before);
    let sessions = client
        .list_map_sessions(ListMapSessionsRequest {})
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        sessions.session_ids,
        ["bystander", "victim"],
        "refused first frames open nothing"
    );
    // The maps still work: the next real frame fuses and the picture renders.
    integrate_one(&mut client, "victim", next).await.unwrap();
    let image = client
        .render_top_down(RenderTopDownRequest {
            session_id: "bystander".into(),
            pixels_per_m: 0.0,
        })
        .await
        .unwrap()
        .into_inner();
    assert!(image.image.is_some());
    server.stop().await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn memory_and_the_simulator_refuse_values_beyond_f32_and_the_world() {
    let server = TestServer::start(
        ServiceSet::new()
            .add_service(MemoryGrpc::server(&MemoryConfig::default()).unwrap())
            .add_service(SimGrpc::server(&SimConfig {
                camera: CameraConfig {
                    resolution: [64, 48],
                    ..CameraConfig::default()
                },
                ..SimConfig::default()
            })),
    )
    .await;
    let channel = server.channel().await;

    let mut memory = MemoryServiceClient::new(channel.clone())
        .max_encoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);
    let frame = frames::simulated(5, 1).remove(0);
    for (case, frame, code) in hostile_frames(&frame)
        .into_iter()
        .filter(|(_, _, code)| *code == Code::InvalidArgument)
    {
        let request = AddFramesRequest {
            session_id: "memory".into(),
            frame: Some(frame),
            starts_trajectory: false,
        };
        let status = memory
            .add_frames(tokio_stream::iter([request]))
            .await
            .expect_err(case);
        assert_eq!(status.code(), code, "{case}: {status:?}");
        assert!(status.message().contains("frame."), "{case}: {status:?}");
    }
    let sessions = memory
        .list_memory_sessions(ListMemorySessionsRequest {})
        .await
        .unwrap()
        .into_inner();
    assert!(sessions.session_ids.is_empty(), "{sessions:?}");

    let mut sim = EnvironmentServiceClient::new(channel)
        .max_decoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);
    let reset = |start_pose: Option<Pose2D>| ResetRequest {
        scene: Some(SceneSpec {
            scene: Some(scene_spec::Scene::HouseSeed(5)),
            floor: 0,
        }),
        start_pose,
        look_around_frames: 1,
        session_id: String::new(),
    };
    let far_yaw = Pose2D {
        x: 1.0,
        y: 1.0,
        yaw_rad: 1e300,
    };
    let status = sim
        .reset(reset(Some(far_yaw)))
        .await
        .expect_err("yaw 1e300");
    assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");
    assert!(status.message().contains("start_pose"), "{status:?}");

    let mut opened = sim.reset(reset(None)).await.unwrap().into_inner();
    let first = opened.next().await.expect("a frame").unwrap();
    while opened.next().await.is_some() {}
    let status = sim
        .execute(ExecuteRequest {
            session_id: first.session_id.clone(),
            poses: vec![far_yaw],
        })
        .await
        .expect_err("yaw 1e300");
    assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");
    assert!(status.message().contains("poses[0]"), "{status:?}");
    assert_eq!(serving(&server).await, ServingStatus::Serving);
    server.stop().await.unwrap();
}

/// The episodes the cancel test starts and abandons: the count (about 16 s here).
const CANCELLED_EPISODES: u64 = 200;

fn short_episode(seed: u64) -> RunEpisodeRequest {
    RunEpisodeRequest {
        overrides: Some(LoopOverrides {
            max_steps: Some(2),
            ..Default::default()
        }),
        ..requests::episode_in_house("Is there a kettle?", vec!["yes".into(), "no".into()], seed)
    }
}

/// Issue 17: 200 `RunEpisode` calls abandoned 0-50 ms in (during the reset, the first frames, the
/// first plan) leave no session behind in mapping, memory or the simulator, and a normal
/// episode still runs to the end.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn episodes_cancelled_at_any_instant_leave_no_session() {
    let records = tempfile::tempdir().unwrap();
    let mut config = StackConfig::default();
    config.orchestrator.record_dir = records.path().to_owned();
    config.orchestrator.max_running_episodes = 64;
    // Few simulator slots, so one leaked session shows as a refused reset below.
    config.sim.sessions.max_sessions = 8;
    config.sim.camera.resolution = [96, 72];
    config.orchestrator.record_frames.every_n = 0;
    let slots = config.sim.sessions.max_sessions;
    let stack = Stack::start(config, None).await;
    let mut client = stack.client().await;

    for i in 0..CANCELLED_EPISODES {
        // Spread over 0..=50 ms, a few milliseconds in included.
        let after = Duration::from_millis(i * 37 % 51);
        let mut client = client.clone();
        let run = async move {
            let mut events = client.run_episode(short_episode(i % 5)).await?.into_inner();
            while events.message().await?.is_some() {}
            Ok::<_, tonic::Status>(())
        };
        // Dropping the call on timeout cancels the episode.
        let _ = tokio::time::timeout(after, run).await;
    }

    let last = requests::last_event(&mut client, short_episode(1))
        .await
        .unwrap();
    assert!(matches!(last, Some(Event::Finished(_))), "{last:?}");
    stack.assert_sessions_freed().await;

    // Every simulator slot is free: a leaked session would make the last reset fail.
    let mut sim = EnvironmentServiceClient::new(stack.sim.channel().await)
        .max_decoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);
    for slot in 0..slots {
        let mut frames = sim
            .reset(ResetRequest {
                scene: Some(SceneSpec {
                    scene: Some(scene_spec::Scene::HouseSeed(1)),
                    floor: 0,
                }),
                look_around_frames: 1,
                session_id: format!("probe-{slot}"),
                ..Default::default()
            })
            .await
            .unwrap_or_else(|status| panic!("slot {slot} of {slots}: {status:?}"))
            .into_inner();
        while let Some(frame) = frames.next().await {
            frame.unwrap_or_else(|status| panic!("slot {slot} of {slots}: {status:?}"));
        }
    }
    for slot in 0..slots {
        sim.close_environment_session(CloseEnvironmentSessionRequest {
            session_id: format!("probe-{slot}"),
        })
        .await
        .unwrap();
    }
}

/// Passes request bytes through as they are, so a test can send what no typed client would.
#[derive(Debug, Clone, Copy)]
struct RawBytes;

impl tonic::codec::Codec for RawBytes {
    type Encode = Vec<u8>;
    type Decode = Vec<u8>;
    type Encoder = RawBytes;
    type Decoder = RawBytes;

    fn encoder(&mut self) -> Self::Encoder {
        RawBytes
    }

    fn decoder(&mut self) -> Self::Decoder {
        RawBytes
    }
}

impl tonic::codec::Encoder for RawBytes {
    type Item = Vec<u8>;
    type Error = tonic::Status;

    fn encode(
        &mut self,
        item: Vec<u8>,
        dst: &mut tonic::codec::EncodeBuf<'_>,
    ) -> Result<(), tonic::Status> {
        prost::bytes::BufMut::put_slice(dst, &item);
        Ok(())
    }
}

impl tonic::codec::Decoder for RawBytes {
    type Item = Vec<u8>;
    type Error = tonic::Status;

    fn decode(
        &mut self,
        src: &mut tonic::codec::DecodeBuf<'_>,
    ) -> Result<Option<Vec<u8>>, tonic::Status> {
        let len = prost::bytes::Buf::remaining(src);
        Ok(Some(prost::bytes::Buf::copy_to_bytes(src, len).to_vec()))
    }
}

/// Issue 17: the transport's own refusals of a request message carry the caller's codes: over
/// the size limit `RESOURCE_EXHAUSTED`, bytes that are not the RPC's message
/// `INVALID_ARGUMENT` (tonic says `OUT_OF_RANGE` and `INTERNAL`), for unary requests and in a
/// client stream alike; the server stays up and opens nothing.
#[tokio::test]
async fn oversize_and_undecodable_requests_have_the_callers_codes() {
    let mut config = MappingConfig::default();
    config.server.max_message_bytes = 64 * 1024;
    let server = TestServer::start(
        ServiceSet::for_server(&config.server)
            .unwrap()
            .add_service(MappingGrpc::server(&config)),
    )
    .await;
    let mut typed = MappingServiceClient::new(server.channel().await);
    let oversize = typed
        .get_occupancy(GetOccupancyRequest {
            session_id: "x".repeat(100 * 1024),
        })
        .await
        .unwrap_err();
    assert_eq!(oversize.code(), Code::ResourceExhausted, "{oversize:?}");
    assert!(
        oversize.message().contains("max_message_bytes"),
        "{oversize:?}"
    );
    // A 160×120 frame (about 210 KB) is over this server's 64 KiB.
    let streamed = integrate_one(&mut typed, "big", frames::simulated(1, 1).remove(0))
        .await
        .unwrap_err();
    assert_eq!(streamed.code(), Code::ResourceExhausted, "{streamed:?}");

    let mut raw = tonic::client::Grpc::new(server.channel().await);
    // Field 1 (session_id) as a length-delimited string of 200 bytes, with 3 bytes present.
    let garbage = vec![0x0a, 0xc8, 0x01, b'a', b'b', b'c'];
    raw.ready().await.unwrap();
    let unary = raw
        .unary(
            tonic::Request::new(garbage.clone()),
            tonic::codegen::http::uri::PathAndQuery::from_static(
                "/grapheqa.v1.MappingService/GetOccupancy",
            ),
            RawBytes,
        )
        .await
        .unwrap_err();
    assert_eq!(unary.code(), Code::InvalidArgument, "{unary:?}");
    raw.ready().await.unwrap();
    let stream = raw
        .streaming(
            tonic::Request::new(tokio_stream::iter([garbage])),
            tonic::codegen::http::uri::PathAndQuery::from_static(
                "/grapheqa.v1.MappingService/Integrate",
            ),
            RawBytes,
        )
        .await;
    let status = match stream {
        Ok(response) => response.into_inner().message().await.unwrap_err(),
        Err(status) => status,
    };
    assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");

    assert_eq!(serving(&server).await, ServingStatus::Serving);
    let sessions = typed
        .list_map_sessions(ListMapSessionsRequest {})
        .await
        .unwrap()
        .into_inner();
    assert!(sessions.session_ids.is_empty(), "{sessions:?}");
}
