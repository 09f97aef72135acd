//! The simulator's `EnvironmentService` on a real loopback server: look-around on Reset,
//! frames and ground-truth distance on Execute, collision refusal before moving, sessions
//! kept apart.

use grapheqa_proto::v1::{
    CloseEnvironmentSessionRequest, ExecuteRequest, ExecuteResponse, Pose2D, ResetRequest,
    ResetResponse, SceneSpec, environment_service_client::EnvironmentServiceClient, scene_spec,
};
use grapheqa_proto::{MessageLimits, ServiceError};
use grapheqa_runtime::ServiceSet;
use grapheqa_sim::{CameraConfig, House, SimConfig, SimGrpc, StructureKind};
use grapheqa_tests::TestServer;
use tokio_stream::StreamExt;
use tonic::{Code, transport::Channel};

fn config() -> SimConfig {
    SimConfig {
        // Small frames keep the debug-build test quick; the convention is the same.
        camera: CameraConfig {
            resolution: [96, 72],
            ..CameraConfig::default()
        },
        ..SimConfig::default()
    }
}

async fn start() -> (TestServer, EnvironmentServiceClient<Channel>) {
    let server = TestServer::start(ServiceSet::new().add_service(SimGrpc::server(&config()))).await;
    let client = EnvironmentServiceClient::new(server.channel().await)
        .with_message_limits(grapheqa_proto::MAX_MESSAGE_BYTES);
    (server, client)
}

fn reset(seed: u64, frames: u32) -> ResetRequest {
    ResetRequest {
        scene: Some(SceneSpec {
            scene: Some(scene_spec::Scene::HouseSeed(seed)),
            floor: 0,
        }),
        start_pose: None,
        look_around_frames: frames,
        session_id: String::new(),
    }
}

async fn reset_frames(
    client: &mut EnvironmentServiceClient<Channel>,
    request: ResetRequest,
) -> Result<Vec<ResetResponse>, tonic::Status> {
    let mut stream = client.reset(request).await?.into_inner();
    let mut out = Vec::new();
    while let Some(message) = stream.next().await {
        out.push(message?);
    }
    Ok(out)
}

async fn execute(
    client: &mut EnvironmentServiceClient<Channel>,
    session_id: &str,
    poses: Vec<Pose2D>,
) -> Result<Vec<ExecuteResponse>, tonic::Status> {
    let mut stream = client
        .execute(ExecuteRequest {
            session_id: session_id.into(),
            poses,
        })
        .await?
        .into_inner();
    let mut out = Vec::new();
    while let Some(message) = stream.next().await {
        out.push(message?);
    }
    Ok(out)
}

fn pose(x: f32, y: f32, yaw: f32) -> Pose2D {
    Pose2D {
        x: f64::from(x),
        y: f64::from(y),
        yaw_rad: f64::from(yaw),
    }
}

#[tokio::test]
async fn reset_streams_a_look_around_and_execute_reports_frames_and_distance() {
    let (server, mut client) = start().await;
    let house = House::generate_with(3, &config().house);
    let route = house.coverage_route();

    let frames = reset_frames(&mut client, reset(3, 4)).await.unwrap();
    assert_eq!(frames.len(), 4);
    let id = frames[0].session_id.clone();
    assert!(!id.is_empty());
    for (k, message) in frames.iter().enumerate() {
        assert_eq!(message.session_id, id);
        let frame = message.frame.as_ref().unwrap();
        assert_eq!(frame.index, k as u64);
        let agent = frame.agent_pose.unwrap();
        assert!(
            (agent.x - f64::from(route[0].x)).abs() < 1e-5,
            "starts at the first viewpoint"
        );
        assert_eq!(frame.rgb.as_ref().unwrap().data.len(), 96 * 72 * 3);
        let seg = frame.segmentation.as_ref().unwrap();
        assert!(
            seg.labels
                .iter()
                .any(|l| l.label == "floor" || l.label == "wall")
        );
        assert!(frame.world_from_camera.is_some() && frame.intrinsics.is_some());
    }
    // The turn: four distinct headings a quarter apart.
    let yaw = |m: &ResetResponse| m.frame.as_ref().unwrap().agent_pose.unwrap().yaw_rad;
    assert!((yaw(&frames[1]) - yaw(&frames[0])).abs() > 1.0);

    let walk: Vec<Pose2D> = route[1..8]
        .iter()
        .map(|p| pose(p.x, p.y, p.yaw_rad))
        .collect();
    let expected: f64 = route[0..8]
        .windows(2)
        .map(|w| f64::from(w[0].position().distance(w[1].position())))
        .sum();
    let moved = execute(&mut client, &id, walk).await.unwrap();
    assert_eq!(moved.len(), 7);
    assert_eq!(
        moved[0].frame.as_ref().unwrap().index,
        4,
        "indices continue per session"
    );
    for w in moved.windows(2) {
        assert!(w[1].distance_m >= w[0].distance_m);
    }
    let last = moved.last().unwrap().distance_m;
    assert!((last - expected).abs() < 1e-3, "{last} vs {expected}");
    assert!(last > 0.1);
    server.stop().await.unwrap();
}

#[tokio::test]
async fn colliding_or_outside_poses_are_refused_before_moving() {
    let (server, mut client) = start().await;
    let house = House::generate_with(3, &config().house);
    let route = house.coverage_route();
    let frames = reset_frames(&mut client, reset(3, 1)).await.unwrap();
    let id = frames[0].session_id.clone();

    let (lo, hi) = house.bounds_xy();
    let wall = house
        .structure
        .iter()
        .filter(|s| s.kind == StructureKind::Wall)
        .map(|s| s.part.bounds.centre())
        .find(|c| c.x > lo.x + 0.5 && c.x < hi.x - 0.5 && c.y > lo.y + 0.5 && c.y < hi.y - 0.5)
        .expect("an inside wall");
    let into_wall = vec![
        pose(route[1].x, route[1].y, 0.0),
        pose(route[2].x, route[2].y, 0.0),
        pose(wall.x, wall.y, 0.0),
    ];
    let error = execute(&mut client, &id, into_wall).await.unwrap_err();
    assert_eq!(error.code(), Code::InvalidArgument);
    assert!(error.message().contains("poses[2]"), "{}", error.message());
    assert!(error.message().contains("collides"), "{}", error.message());
    // The refused pose is a typed detail, so a caller walks the poses before it without
    // reading the message.
    assert_eq!(ServiceError::from(error).refused_pose(), Some(2));

    let outside = vec![pose(lo.x - 2.0, lo.y - 2.0, 0.0)];
    let error = execute(&mut client, &id, outside).await.unwrap_err();
    assert_eq!(error.code(), Code::InvalidArgument);
    assert!(error.message().contains("poses[0]") && error.message().contains("outside"));

    let nan = vec![Pose2D {
        x: f64::NAN,
        y: 0.0,
        yaw_rad: 0.0,
    }];
    let error = execute(&mut client, &id, nan).await.unwrap_err();
    assert!(
        error.message().contains("poses[0] is not finite"),
        "{}",
        error.message()
    );
    assert_eq!(ServiceError::from(error).refused_pose(), Some(0));

    // Nothing moved: staying put costs no distance and frames continue from index 1.
    let stay = execute(&mut client, &id, vec![pose(route[0].x, route[0].y, 1.0)])
        .await
        .unwrap();
    assert_eq!(stay[0].distance_m, 0.0);
    assert_eq!(stay[0].frame.as_ref().unwrap().index, 1);
    server.stop().await.unwrap();
}

#[tokio::test]
async fn sessions_are_independent_and_close_ends_them() {
    let (server, mut client) = start().await;
    let a = reset_frames(&mut client, reset(3, 1)).await.unwrap()[0]
        .session_id
        .clone();
    let json = House::generate(5).to_json();
    let b_request = ResetRequest {
        scene: Some(SceneSpec {
            scene: Some(scene_spec::Scene::HouseJson(json)),
            floor: 0,
        }),
        session_id: "mine".into(),
        look_around_frames: 2,
        start_pose: None,
    };
    let b = reset_frames(&mut client, b_request).await.unwrap();
    assert_eq!(b.len(), 2);
    assert_eq!(b[0].session_id, "mine");
    assert_ne!(a, "mine");

    // A pose valid in house 5 but refused in house 3 says the sessions keep their own houses.
    let route5 = House::generate(5).coverage_route();
    let house3 = House::generate_with(3, &config().house);
    let p = route5
        .iter()
        .find(|p| !house3.is_free(p.x, p.y))
        .expect("some pose of house 5 is blocked in house 3");
    let here = route5[0];
    let reach: Vec<Pose2D> = route5
        .iter()
        .take_while(|q| q.position() != p.position())
        .chain(std::iter::once(p))
        .skip(1)
        .map(|q| pose(q.x, q.y, q.yaw_rad))
        .collect();
    assert!(here.position() != p.position());
    assert!(execute(&mut client, "mine", reach.clone()).await.is_ok());
    assert!(
        execute(&mut client, &a, vec![pose(p.x, p.y, 0.0)])
            .await
            .is_err()
    );

    let scene_id = ResetRequest {
        scene: Some(SceneSpec {
            scene: Some(scene_spec::Scene::SceneId("00800-TEEsavR23oF".into())),
            floor: 0,
        }),
        ..reset(0, 1)
    };
    let error = reset_frames(&mut client, scene_id).await.unwrap_err();
    assert_eq!(error.code(), Code::InvalidArgument);
    assert!(error.message().contains("scene_id"));

    client
        .close_environment_session(CloseEnvironmentSessionRequest {
            session_id: "mine".into(),
        })
        .await
        .unwrap();
    let error = execute(&mut client, "mine", Vec::new()).await.unwrap_err();
    assert_eq!(error.code(), Code::NotFound);
    assert!(
        execute(&mut client, &a, Vec::new()).await.is_ok(),
        "the other session lives on"
    );
    server.stop().await.unwrap();
}
