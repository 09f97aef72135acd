//! A bounded gRPC fuzz test (issue 17): seeded random mutations of valid requests, at the byte
//! level (then decoded as the server would) and at the field level (extreme numbers, wrong
//! sizes, odd ids), sent to mapping, memory and the simulator on one loopback server. After
//! every request the process still answers, no request costs more than a second of CPU time,
//! and a bystander session's map is byte-identical at the end.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::time::{Duration, Instant};

use grapheqa_core::WorldExtent;
use grapheqa_mapping::{MappingConfig, MappingGrpc};
use grapheqa_memory::{MemoryConfig, MemoryGrpc};
use grapheqa_proto::v1::{
    AddFramesRequest, ExecuteRequest, GetOccupancyRequest, IntegrateRequest, PlanPathRequest,
    Pose2D, ResetRequest, SceneSpec, SensorFrame, Vec3,
    environment_service_client::EnvironmentServiceClient,
    mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
    plan_path_request::Target, scene_spec,
};
use grapheqa_runtime::ServiceSet;
use grapheqa_sim::{CameraConfig, SimConfig, SimGrpc};
use grapheqa_tests::{TestServer, frames, requests};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tonic::transport::Channel;

/// Requests per service; `GRAPHEQA_FUZZ_CASES` raises it for a longer run by hand.
fn cases() -> usize {
    std::env::var("GRAPHEQA_FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(150)
}

/// The most CPU time any request may cost.
const MAX_ANSWER: Duration = Duration::from_secs(1);

/// The fuzzed services' world half extent, metres: small, so an accepted far frame grows a map
/// only as far as a debug build lays it out within [`MAX_ANSWER`] (at the default 500 m, a
/// frame at (499, 0) m makes a 5000 x 100 cell grid whose room layout takes about 2 s there).
const WORLD_M: f64 = 20.0;

const EXTREMES: [f64; 10] = [
    f64::NAN,
    f64::INFINITY,
    -1e300,
    1e300,
    1e9,
    -(WORLD_M + 1.0),
    0.0,
    1e-50,
    WORLD_M - 1.0,
    f64::MIN_POSITIVE,
];

/// `message` with up to 3 random bytes changed, some bytes cut or random bytes appended, then
/// decoded as a server would; `None` when the result no longer decodes (tonic refuses it
/// before any service code runs).
fn mutate_bytes<M: prost::Message + Default>(message: &M, rng: &mut ChaCha8Rng) -> Option<M> {
    let mut bytes = message.encode_to_vec();
    for _ in 0..rng.random_range(1..=3) {
        let at = rng.random_range(0..bytes.len().max(1));
        if let Some(byte) = bytes.get_mut(at) {
            *byte = rng.random();
        }
    }
    match rng.random_range(0..4) {
        0 => bytes.truncate(rng.random_range(0..=bytes.len())),
        1 => bytes.extend((0..rng.random_range(1..32)).map(|_| rng.random::<u8>())),
        _ => {}
    }
    M::decode(bytes.as_slice()).ok()
}

fn extreme(rng: &mut ChaCha8Rng) -> f64 {
    EXTREMES[rng.random_range(0..EXTREMES.len())]
}

/// `frame` with one field set to something hostile.
fn mutate_frame(frame: &SensorFrame, rng: &mut ChaCha8Rng) -> SensorFrame {
    let mut frame = frame.clone();
    match rng.random_range(0..8) {
        0 => {
            if let Some(t) = frame
                .world_from_camera
                .as_mut()
                .and_then(|p| p.translation.as_mut())
            {
                t.x = extreme(rng);
            }
        }
        1 => {
            frame.agent_pose = Some(Pose2D {
                x: extreme(rng),
                y: extreme(rng),
                yaw_rad: extreme(rng),
            });
        }
        2 => {
            if let Some(k) = frame.intrinsics.as_mut() {
                k.fx = extreme(rng);
                k.cx = extreme(rng);
            }
        }
        3 => {
            if let Some(k) = frame.intrinsics.as_mut() {
                k.width = rng.random_range(0..100_000);
            }
        }
        4 => {
            if let Some(depth) = frame.depth.as_mut() {
                let cut = rng.random_range(0..depth.data.len());
                depth.data.truncate(cut);
            }
        }
        5 => {
            if let Some(segmentation) = frame.segmentation.as_mut() {
                for label in &mut segmentation.labels {
                    label.label = "x".repeat(rng.random_range(0..400));
                }
            }
        }
        6 => frame.index = rng.random(),
        _ => {
            if let Some(q) = frame
                .world_from_camera
                .as_mut()
                .and_then(|p| p.rotation.as_mut())
            {
                q.w = extreme(rng);
            }
        }
    }
    frame
}

/// CPU time (user + system) this process has used, from `/proc/self/stat`. The services run
/// in this process, so a request's work is the CPU time it adds; unlike wall time it does not
/// stretch when a busy machine (a CI host, parallel builds) leaves the test waiting for a core.
fn process_cpu() -> Duration {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap();
    // After the command's closing parenthesis come fields 3, 4, ...; utime and stime are 14, 15.
    let fields = &stat[stat.rfind(')').unwrap() + 2..];
    let ticks: u64 = fields
        .split(' ')
        .skip(11)
        .take(2)
        .map(|field| field.parse::<u64>().unwrap())
        .sum();
    // Linux reports them in USER_HZ, 100 per second.
    Duration::from_millis(ticks * 10)
}

/// Awaits `call`, failing the test if it costs more than [`MAX_ANSWER`] of CPU time, or hangs
/// for ten times that.
async fn answered<T>(what: &str, call: impl Future<Output = T>) -> T {
    let (started, cpu) = (Instant::now(), process_cpu());
    let result = tokio::time::timeout(MAX_ANSWER * 10, call)
        .await
        .unwrap_or_else(|_| panic!("{what}: no answer in {:?}", MAX_ANSWER * 10));
    let work = process_cpu().saturating_sub(cpu);
    assert!(
        work <= MAX_ANSWER,
        "{what}: answered after {:?}, using {work:?} of CPU",
        started.elapsed()
    );
    result
}

async fn integrate(
    client: &mut MappingServiceClient<Channel>,
    request: IntegrateRequest,
) -> Result<(), tonic::Status> {
    requests::integrate(client, vec![request])
        .await
        .1
        .map_or(Ok(()), Err)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn random_mutations_of_valid_requests_leave_every_service_up_and_other_sessions_alone() {
    let camera = CameraConfig {
        resolution: [96, 72],
        ..CameraConfig::default()
    };
    let server = TestServer::start(
        ServiceSet::new()
            .add_service(MappingGrpc::server(&MappingConfig {
                world: WorldExtent {
                    half_extent_m: WORLD_M as f32,
                },
                ..MappingConfig::default()
            }))
            .add_service(
                MemoryGrpc::server(&MemoryConfig {
                    world: WorldExtent {
                        half_extent_m: WORLD_M as f32,
                    },
                    ..MemoryConfig::default()
                })
                .unwrap(),
            )
            .add_service(SimGrpc::server(&SimConfig {
                camera: camera.clone(),
                ..SimConfig::default()
            })),
    )
    .await;
    let channel = server.channel().await;
    let limit = grapheqa_proto::MAX_MESSAGE_BYTES;
    let mut mapping = MappingServiceClient::new(channel.clone())
        .max_decoding_message_size(limit)
        .max_encoding_message_size(limit);
    let mut memory = MemoryServiceClient::new(channel.clone()).max_encoding_message_size(limit);
    let mut sim = EnvironmentServiceClient::new(channel).max_decoding_message_size(limit);

    let valid = frames::simulated_with(9, 3, camera);
    for (index, frame) in valid.iter().enumerate() {
        let request = IntegrateRequest {
            session_id: "bystander".into(),
            frame: Some(frame.clone()),
            floor_z_m: None,
        };
        integrate(&mut mapping, request)
            .await
            .unwrap_or_else(|status| panic!("frame {index}: {status:?}"));
    }
    let occupancy = |mut client: MappingServiceClient<Channel>| async move {
        client
            .get_occupancy(GetOccupancyRequest {
                session_id: "bystander".into(),
            })
            .await
            .unwrap()
            .into_inner()
    };
    let before = occupancy(mapping.clone()).await;

    // Four live maps the mutated frames continue (so a frame that survives mutation fuses).
    const MAPS: usize = 4;
    let mut next_index = [1u64; MAPS];
    for map in 0..MAPS {
        let request = IntegrateRequest {
            session_id: format!("fuzz-{map}"),
            frame: Some(valid[0].clone()),
            floor_z_m: None,
        };
        integrate(&mut mapping, request).await.unwrap();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    // Integrate outcomes, so the test shows the mutations reach both answers.
    let (mut fused, mut refused) = (0, 0);
    for case in 0..cases() {
        let map = case % MAPS;
        let mut frame = valid[1 + case % (valid.len() - 1)].clone();
        frame.index = next_index[map];
        let hostile = if rng.random() {
            mutate_frame(&frame, &mut rng)
        } else {
            mutate_bytes(&frame, &mut rng).unwrap_or_default()
        };
        let session_id = format!("fuzz-{map}");

        let request = IntegrateRequest {
            session_id: session_id.clone(),
            frame: Some(hostile.clone()),
            floor_z_m: None,
        };
        let request = if rng.random_range(0..4) == 0 {
            mutate_bytes(&request, &mut rng).unwrap_or(request)
        } else {
            request
        };
        match answered(
            &format!("Integrate case {case}"),
            integrate(&mut mapping, request),
        )
        .await
        {
            Ok(()) => {
                fused += 1;
                next_index[map] += 1;
            }
            Err(_) => refused += 1,
        }

        let target = Target::Point(Vec3 {
            x: extreme(&mut rng),
            y: extreme(&mut rng),
            z: 0.0,
        });
        let _ = answered(
            &format!("PlanPath case {case}"),
            mapping.plan_path(PlanPathRequest {
                session_id: session_id.clone(),
                target: Some(target),
            }),
        )
        .await;

        let add = AddFramesRequest {
            session_id: session_id.clone(),
            frame: Some(hostile),
            starts_trajectory: false,
        };
        let _ = answered(
            &format!("AddFrames case {case}"),
            memory.add_frames(tokio_stream::iter([add])),
        )
        .await;

        let execute = ExecuteRequest {
            session_id: "no-such-session".into(),
            poses: vec![Pose2D {
                x: extreme(&mut rng),
                y: extreme(&mut rng),
                yaw_rad: extreme(&mut rng),
            }],
        };
        let _ = answered(&format!("Execute case {case}"), sim.execute(execute)).await;
        if case % 10 == 0 {
            let reset = ResetRequest {
                scene: Some(SceneSpec {
                    scene: Some(scene_spec::Scene::HouseSeed(rng.random())),
                    floor: 0,
                }),
                start_pose: Some(Pose2D {
                    x: extreme(&mut rng),
                    y: extreme(&mut rng),
                    yaw_rad: extreme(&mut rng),
                }),
                look_around_frames: 1,
                session_id: String::new(),
            };
            let reset = mutate_bytes(&reset, &mut rng).unwrap_or(reset);
            let _ = answered(&format!("Reset case {case}"), sim.reset(reset)).await;
        }
    }

    assert!(fused > 0 && refused > 0, "fused {fused}, refused {refused}");
    assert_eq!(occupancy(mapping.clone()).await, before);
    server.stop().await.unwrap();
}
