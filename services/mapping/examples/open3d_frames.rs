//! Exports simulator frames for `bench/mapping_open3d.py` and times this crate's TSDF
//! integration on exactly those frames, so the script can print both and their ratio.
//!
//! `cargo run --release -p grapheqa-mapping --example open3d_frames -- OUT_DIR [SEED] [ROOMS]
//! [EVERY] [COUNT]` writes `OUT_DIR/frame_NNNN_{depth,rgb}.npy`, `OUT_DIR/frames.json` (pinhole
//! intrinsics, `camera_from_world` 4x4 row-major per frame, the TSDF parameters) and
//! `OUT_DIR/rust_times.json` (milliseconds per frame, band search + integration).

#![allow(clippy::expect_used, clippy::print_stdout, reason = "a benchmark tool")]

use std::path::{Path, PathBuf};
use std::time::Instant;

use grapheqa_mapping::{DepthView, Frame, MappingConfig, TsdfLayer};
use grapheqa_sim::{CameraConfig, House, HouseConfig, Renderer, route_frames};

/// Writes a C-order `.npy` array (format 1.0).
fn write_npy(path: &Path, descr: &str, shape: &[usize], data: &[u8]) {
    let shape = shape.iter().map(|d| format!("{d}, ")).collect::<String>();
    let mut header =
        format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': ({shape}), }}");
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    bytes.extend_from_slice(data);
    std::fs::write(path, bytes).expect("write npy");
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = PathBuf::from(
        args.first()
            .expect("usage: open3d_frames OUT_DIR [SEED] [ROOMS] [EVERY] [COUNT]"),
    );
    let number = |i: usize, default: usize| {
        args.get(i)
            .map_or(default, |a| a.parse().expect("a number"))
    };
    let (seed, rooms, every, count) = (
        number(1, 3) as u64,
        number(2, 10),
        number(3, 4),
        number(4, 60),
    );
    std::fs::create_dir_all(&out).expect("create output directory");

    let config = MappingConfig::default();
    let house = House::generate_with(seed, &HouseConfig::with_rooms(rooms));
    let renderer = Renderer::new(&house, CameraConfig::default()).expect("renderer");
    let poses = house
        .coverage_route()
        .into_iter()
        .step_by(every)
        .take(count);
    let frames: Vec<Frame> = route_frames(&renderer, poses, 0)
        .map(|proto| {
            Frame::from_proto(Some(&proto), &grapheqa_core::WorldExtent::default())
                .expect("valid frame")
        })
        .collect();

    let mut poses = Vec::new();
    for (index, frame) in frames.iter().enumerate() {
        let k = frame.intrinsics;
        let depth: Vec<u8> = frame.depth_m.iter().flat_map(|d| d.to_le_bytes()).collect();
        write_npy(
            &out.join(format!("frame_{index:04}_depth.npy")),
            "<f4",
            &[k.height, k.width],
            &depth,
        );
        let rgb = frame.rgb.as_deref().expect("simulator frames have colour");
        write_npy(
            &out.join(format!("frame_{index:04}_rgb.npy")),
            "|u1",
            &[k.height, k.width, 3],
            rgb,
        );
        let camera_from_world = glam::Mat4::from(frame.world_from_camera.inverse());
        poses.push(camera_from_world.transpose().to_cols_array().to_vec());
    }
    let k = frames[0].intrinsics;
    let meta = format!(
        "{{\"width\": {}, \"height\": {}, \"fx\": {}, \"fy\": {}, \"cx\": {}, \"cy\": {}, \"voxel_size_m\": {}, \"truncation_m\": {}, \"min_depth_m\": {}, \"max_depth_m\": {}, \"block_side\": 8, \"camera_from_world\": {:?}}}",
        k.width,
        k.height,
        k.fx,
        k.fy,
        k.cx,
        k.cy,
        config.tsdf.voxel_size_m,
        config.tsdf.truncation_m,
        config.depth_range_m[0],
        config.depth_range_m[1],
        poses
    );
    std::fs::write(out.join("frames.json"), meta).expect("write frames.json");

    // Two passes: the first warms caches and allocates the map, the second is timed on the
    // grown map (as in a long episode), the same protocol the script uses for Open3D.
    let mut tsdf = TsdfLayer::new(config.tsdf.voxel_size_m, config.tsdf.truncation_m);
    let mut times_ms = Vec::new();
    for pass in 0..2 {
        for frame in &frames {
            let view = DepthView {
                world_from_camera: frame.world_from_camera,
                intrinsics: frame.intrinsics,
                depth_m: &frame.depth_m,
                rgb: frame.rgb.as_deref(),
                labels: None,
            };
            let started = Instant::now();
            let band = tsdf.block_band(&view, config.depth_range_m);
            tsdf.integrate_frame(&view, &band, &config.tsdf, config.depth_range_m);
            if pass == 1 {
                times_ms.push(started.elapsed().as_secs_f64() * 1e3);
            }
        }
    }
    std::fs::write(out.join("rust_times.json"), format!("{times_ms:?}")).expect("write times");
    let mean = times_ms.iter().sum::<f64>() / times_ms.len() as f64;
    println!(
        "grapheqa-mapping: {} frames, {mean:.2} ms per frame, {} blocks",
        frames.len(),
        tsdf.block_count()
    );
}
