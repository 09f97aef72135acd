//! The world extent: the box every coordinate a service accepts must lie in, checked after the
//! conversion to the f32 it is computed in. Without it one frame far from the origin (a camera
//! at x = 1e9 m) grows a map's grids to the size of that box and takes the process down.

use serde::{Deserialize, Serialize};

/// The default half extent, metres: far larger than any house, small enough that f32 keeps
/// millimetres and a map's grids stay bounded.
pub(crate) const DEFAULT_HALF_EXTENT_M: f32 = 500.0;

/// The largest configurable half extent, metres (f32 still resolves 1 mm there).
pub(crate) const MAX_HALF_EXTENT_M: f32 = 10_000.0;

/// `[<service>.world]`: coordinates are accepted in `[-half_extent_m, half_extent_m]` on every
/// axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct WorldExtent {
    /// Half the side of the world box centred on the origin, metres. Default 500.
    pub half_extent_m: f32,
}

impl Default for WorldExtent {
    fn default() -> Self {
        Self {
            half_extent_m: DEFAULT_HALF_EXTENT_M,
        }
    }
}

impl WorldExtent {
    /// The largest extent a service may be configured with: for a reader that holds no bounds
    /// of its own (the orchestrator's episode record) and leaves refusing to mapping.
    pub fn largest() -> Self {
        Self {
            half_extent_m: MAX_HALF_EXTENT_M,
        }
    }

    /// Why the configured extent is unusable, if it is.
    pub fn validate(&self) -> Result<(), String> {
        let h = self.half_extent_m;
        if !(h.is_finite() && h > 0.0 && h <= MAX_HALF_EXTENT_M) {
            return Err(format!(
                "half_extent_m is {h}; it must be in (0, {MAX_HALF_EXTENT_M}] metres"
            ));
        }
        Ok(())
    }

    /// Whether every coordinate is inside the box.
    pub fn contains(&self, coordinates_m: &[f32]) -> bool {
        coordinates_m.iter().all(|c| c.abs() <= self.half_extent_m)
    }

    /// The refusal reason for a point outside the box (for messages naming the field).
    pub fn outside(&self, coordinates_m: &[f32]) -> String {
        format!(
            "{coordinates_m:?} m is outside the world extent of ±{} m (world.half_extent_m)",
            self.half_extent_m
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_holds_its_edges_and_refuses_beyond() {
        let world = WorldExtent::default();
        assert!(world.contains(&[500.0, -500.0, 0.0]));
        assert!(!world.contains(&[0.0, 500.1]));
        assert!(!world.contains(&[f32::INFINITY]));
        assert!(!world.contains(&[f32::NAN]));
        assert!(world.validate().is_ok());
        for bad in [0.0, -1.0, f32::NAN, 1e6] {
            assert!(
                WorldExtent { half_extent_m: bad }.validate().is_err(),
                "{bad}"
            );
        }
    }
}
