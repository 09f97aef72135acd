//! Sensor frames whose content a test controls: views along a straight corridor, for the
//! tests of every crate that takes frames (memory, mapping, the cross-service tests). Behind
//! the `testsuite` feature, off in production.

use grapheqa_proto::v1::{
    InstanceLabel, Pose, Quaternion, RgbImage, SegmentationImage, SensorFrame, Vec3,
};

/// Width of [`flat`] frames, pixels.
pub const FLAT_WIDTH: u32 = 64;
/// Height of [`flat`] frames, pixels.
pub const FLAT_HEIGHT: u32 = 48;

/// A frame `x_m` metres along a corridor, 1.5 m up with the identity rotation, showing `rgb`
/// and nothing else.
pub fn along_corridor(index: u64, x_m: f64, rgb: RgbImage) -> SensorFrame {
    SensorFrame {
        index,
        world_from_camera: Some(Pose {
            translation: Some(Vec3 {
                x: x_m,
                y: 0.0,
                z: 1.5,
            }),
            rotation: Some(Quaternion {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0,
            }),
        }),
        rgb: Some(rgb),
        ..Default::default()
    }
}

/// A [`FLAT_WIDTH`] × [`FLAT_HEIGHT`] frame along the corridor filled with one object (instance
/// 5, `label`) of one flat colour.
pub fn flat(index: u64, x_m: f64, label: &str, colour: [u8; 3]) -> SensorFrame {
    let pixels = (FLAT_WIDTH * FLAT_HEIGHT) as usize;
    let rgb = RgbImage {
        width: FLAT_WIDTH,
        height: FLAT_HEIGHT,
        data: colour.repeat(pixels).into(),
    };
    SensorFrame {
        segmentation: Some(SegmentationImage {
            width: FLAT_WIDTH,
            height: FLAT_HEIGHT,
            data: 5u32.to_le_bytes().repeat(pixels).into(),
            labels: vec![InstanceLabel {
                instance_id: 5,
                label: label.into(),
                score: 0.0,
            }],
        }),
        ..along_corridor(index, x_m, rgb)
    }
}
