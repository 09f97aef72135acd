//! `TopK` on simulator frames (640x480, the paper's camera), the memory share of a planning
//! step's overhead: a session holding the kept frames of a 10-room house's coverage route answers
//! the question with K = 2 frames plus the current view, each a separate JPEG as the
//! orchestrator asks.
//!
//! `cargo bench -p grapheqa-memory --bench top_k`. `step`: a trajectory's 4 new frames arrive
//! and their stream ends (not timed), then `TopK` — what each planning step waits for;
//! `stream_end`: the end of such a stream, where the frames `TopK` will send are encoded while
//! the map still integrates them; `repeat`: `TopK` again with nothing new; `encode_one_image`:
//! one JPEG (quality 90), the peer — `TopK` used to encode each of its K + 1 images per call.

#![allow(clippy::expect_used, reason = "benchmark setup fails loudly")]

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use grapheqa_memory::{ImageFormat, MemoryConfig, MemoryStore, composite};
use grapheqa_proto::Caller;
use grapheqa_proto::v1::{AddFramesResponse, ImageLayout, SensorFrame, Task, TopKRequest};
use grapheqa_sim::{CameraConfig, House, HouseConfig, Renderer, route_frames};

const SEED: u64 = 1;
const SESSION: &str = "bench";
/// Frames per simulated trajectory.
const TRAJECTORY_FRAMES: usize = 4;

fn simulator_frames() -> Vec<SensorFrame> {
    let house = House::generate_with(SEED, &HouseConfig::with_rooms(10));
    let renderer = Renderer::new(&house, CameraConfig::default()).expect("renderer");
    let poses = house.coverage_route().into_iter().step_by(4).take(160);
    route_frames(&renderer, poses, 0).collect()
}

fn request() -> TopKRequest {
    TopKRequest {
        session_id: SESSION.into(),
        task: Some(Task {
            question: "Is there a tv stand in the living room?".into(),
            choices: vec!["Yes".into(), "No".into()],
            keywords: Vec::new(),
        }),
        k: 2,
        layout: ImageLayout::Separate.into(),
    }
}

fn top_k(c: &mut Criterion) {
    let frames = simulator_frames();
    // Three quarters fill the session; the rest arrive one trajectory per step.
    let (kept, arriving) = frames.split_at(frames.len() * 3 / 4);
    let store = MemoryStore::new(MemoryConfig::default()).expect("label-overlap store");
    let mut summary = AddFramesResponse::default();
    for frame in kept {
        store
            .add_frame(
                &Caller::anonymous(),
                SESSION,
                std::time::Instant::now(),
                Some(frame),
                false,
                &mut summary,
            )
            .expect("valid frame");
    }
    store
        .finish_stream(&Caller::anonymous(), SESSION)
        .expect("session exists");
    let request = request();
    store.top_k(&Caller::anonymous(), &request).expect("top k");
    let mut next = arriving.iter().cycle();
    let mut index = frames.len() as u64;
    // One trajectory's frames, streamed under fresh indices.
    let mut stream = || {
        for i in 0..TRAJECTORY_FRAMES {
            let mut frame = next.next().expect("cycle").clone();
            frame.index = index;
            index += 1;
            store
                .add_frame(
                    &Caller::anonymous(),
                    SESSION,
                    std::time::Instant::now(),
                    Some(&frame),
                    i == 0,
                    &mut AddFramesResponse::default(),
                )
                .expect("valid frame");
        }
    };
    let mut group = c.benchmark_group("top_k");
    group.bench_function("step", |b| {
        b.iter_batched(
            || {
                stream();
                store
                    .finish_stream(&Caller::anonymous(), SESSION)
                    .expect("session exists");
            },
            |()| store.top_k(&Caller::anonymous(), &request).expect("top k"),
            BatchSize::PerIteration,
        );
    });
    group.bench_function("stream_end", |b| {
        b.iter_batched(
            &mut stream,
            |()| {
                store
                    .finish_stream(&Caller::anonymous(), SESSION)
                    .expect("session exists");
            },
            BatchSize::PerIteration,
        );
    });
    group.bench_function("repeat", |b| {
        b.iter(|| store.top_k(&Caller::anonymous(), &request).expect("top k"));
    });
    // The peer: what `TopK` paid per image when it encoded every image of every answer.
    let rgb = arriving[0].rgb.as_ref().expect("rgb");
    let image = image::RgbImage::from_raw(rgb.width, rgb.height, rgb.data.to_vec())
        .expect("simulator frames are RGB8");
    group.bench_function("encode_one_image", |b| {
        b.iter(|| composite::encode(&image, ImageFormat::Jpeg, 90).expect("encodes"));
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = top_k
}
criterion_main!(benches);
