//! The 2D floor types mapping produces and the scene graph consumes, so both read one
//! definition: cell states, the free-space grid, frontiers and the robot's base pose.

use std::fmt;

use glam::Vec2;
use grapheqa_proto::v1;

/// What is known about one floor cell; the values are the wire's `CellState`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum CellState {
    Unexplored = 1,
    Free = 2,
    Occupied = 3,
}

/// The robot base on the floor: position (metres) and heading (radians about +z, 0 faces +x).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasePose {
    pub position_m: Vec2,
    pub yaw_rad: f32,
}

/// A frontier's id; printed `frontier_<n>`, the form prompts and `PlanPath` use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FrontierId(pub u32);

impl fmt::Display for FrontierId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "frontier_{}", self.0)
    }
}

impl FrontierId {
    /// Parses `frontier_<n>`.
    pub fn parse(id: &str) -> Option<Self> {
        id.strip_prefix("frontier_")?.parse().ok().map(Self)
    }
}

/// One frontier: a reachable edge of explored space; `id` persists while the frontier does.
#[derive(Debug, Clone, PartialEq)]
pub struct Frontier {
    pub id: FrontierId,
    /// A navigable frontier cell's centre on the floor, metres.
    pub position_m: Vec2,
    /// Frontier cells in the cluster.
    pub cells: usize,
    /// Unexplored floor near the position, square metres.
    pub unexplored_area_m2: f32,
}

/// Why a [`FreeSpaceGrid`] was refused; the message starts with the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {reason}")]
pub struct GridError {
    pub field: &'static str,
    pub reason: String,
}

/// A row-major floor grid, cell (0, 0) with its lower-left corner at `origin_m` (row 0 at
/// `origin_m.y`): the occupancy map as the places and rooms stages read it.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeSpaceGrid {
    pub cell_size_m: f32,
    pub origin_m: Vec2,
    pub width: usize,
    pub height: usize,
    pub cells: Vec<CellState>,
    /// True where the cell is navigable from the agent with the robot's clearance.
    pub navigable: Vec<bool>,
}

impl FreeSpaceGrid {
    /// Checks the sizes agree.
    pub fn new(
        cell_size_m: f32,
        origin_m: Vec2,
        width: usize,
        height: usize,
        cells: Vec<CellState>,
        navigable: Vec<bool>,
    ) -> Result<Self, GridError> {
        let invalid = |field, reason: String| Err(GridError { field, reason });
        if !(cell_size_m.is_finite() && cell_size_m > 0.0) {
            return invalid(
                "grid.cell_size_m",
                format!("must be positive, got {cell_size_m}"),
            );
        }
        if !origin_m.is_finite() {
            return invalid("grid.origin", "not finite".into());
        }
        if cells.len() != width * height {
            return invalid(
                "grid.cells",
                format!("{} cells for {width}x{height}", cells.len()),
            );
        }
        if navigable.len() != width * height {
            return invalid(
                "grid.navigable",
                format!("{} cells for {width}x{height}", navigable.len()),
            );
        }
        Ok(Self {
            cell_size_m,
            origin_m,
            width,
            height,
            cells,
            navigable,
        })
    }

    /// Reads the wire grid (mapping's `GetOccupancy` answer).
    pub fn from_proto(grid: &v1::OccupancyGrid) -> Result<Self, GridError> {
        let origin = grid.origin.as_ref().ok_or_else(|| GridError {
            field: "grid.origin",
            reason: "is missing".into(),
        })?;
        let cells = grid
            .cells
            .iter()
            .map(|&b| match v1::CellState::try_from(i32::from(b)) {
                Ok(v1::CellState::Free) => Ok(CellState::Free),
                Ok(v1::CellState::Occupied) => Ok(CellState::Occupied),
                Ok(v1::CellState::Unexplored) => Ok(CellState::Unexplored),
                _ => Err(GridError {
                    field: "grid.cells",
                    reason: format!("{b} is not a cell state"),
                }),
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::new(
            grid.cell_size_m as f32,
            Vec2::new(origin.x as f32, origin.y as f32),
            grid.width as usize,
            grid.height as usize,
            cells,
            grid.navigable.iter().map(|&b| b != 0).collect(),
        )
    }

    /// The cell holding a floor point, if inside the grid.
    pub fn cell_at(&self, point_m: Vec2) -> Option<usize> {
        let local = (point_m - self.origin_m) / self.cell_size_m;
        if local.x < 0.0 || local.y < 0.0 {
            return None;
        }
        let (x, y) = (local.x as usize, local.y as usize);
        (x < self.width && y < self.height).then_some(y * self.width + x)
    }

    /// The centre of a cell, floor metres.
    pub fn center_of(&self, cell: usize) -> Vec2 {
        let (x, y) = (cell % self.width, cell / self.width);
        self.origin_m + (Vec2::new(x as f32, y as f32) + 0.5) * self.cell_size_m
    }

    /// A cell's key that stays the same when the grid grows or moves its origin by whole cells.
    pub fn world_key(&self, cell: usize) -> (i32, i32) {
        let c = self.center_of(cell) / self.cell_size_m;
        (c.x.floor() as i32, c.y.floor() as i32)
    }

    /// Free cells, for the stages that work on explored free space.
    pub fn is_free(&self, cell: usize) -> bool {
        self.cells[cell] == CellState::Free
    }

    /// The 8-neighbours of a cell inside the grid.
    pub fn neighbours8(&self, cell: usize) -> impl Iterator<Item = usize> + '_ {
        let (x, y) = ((cell % self.width) as isize, (cell / self.width) as isize);
        let (w, h) = (self.width as isize, self.height as isize);
        (-1..=1)
            .flat_map(move |dy| (-1..=1).map(move |dx| (dx, dy)))
            .filter(|&(dx, dy)| dx != 0 || dy != 0)
            .filter_map(move |(dx, dy)| {
                let (nx, ny) = (x + dx, y + dy);
                (nx >= 0 && ny >= 0 && nx < w && ny < h).then_some((ny * w + nx) as usize)
            })
    }

    /// The 4-neighbours of a cell inside the grid.
    pub fn neighbours4(&self, cell: usize) -> impl Iterator<Item = usize> + '_ {
        let (x, y) = (cell % self.width, cell / self.width);
        let (w, h) = (self.width, self.height);
        [
            (x > 0).then(|| cell - 1),
            (x + 1 < w).then(|| cell + 1),
            (y > 0).then(|| cell - w),
            (y + 1 < h).then(|| cell + w),
        ]
        .into_iter()
        .flatten()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> FreeSpaceGrid {
        FreeSpaceGrid::new(
            0.5,
            Vec2::new(-1.0, 2.0),
            3,
            2,
            vec![CellState::Free; 6],
            vec![true; 6],
        )
        .unwrap()
    }

    #[test]
    fn cells_and_centres_agree_and_outside_points_have_no_cell() {
        let g = grid();
        assert_eq!(g.cell_at(Vec2::new(-0.9, 2.1)), Some(0));
        assert_eq!(g.cell_at(Vec2::new(0.4, 2.9)), Some(5));
        assert_eq!(g.cell_at(Vec2::new(-1.1, 2.1)), None);
        assert_eq!(g.cell_at(Vec2::new(0.6, 2.1)), None);
        assert_eq!(g.center_of(4), Vec2::new(-0.25, 2.75));
        assert_eq!(g.world_key(4), (-1, 5));
    }

    #[test]
    fn neighbours_stay_inside_the_grid() {
        let g = grid();
        assert_eq!(g.neighbours8(0).collect::<Vec<_>>(), [1, 3, 4]);
        assert_eq!(g.neighbours4(4).collect::<Vec<_>>(), [3, 5, 1]);
    }

    #[test]
    fn mismatched_sizes_name_the_field() {
        let error = FreeSpaceGrid::new(
            0.5,
            Vec2::ZERO,
            3,
            2,
            vec![CellState::Free; 5],
            vec![true; 6],
        )
        .unwrap_err();
        assert_eq!(error.to_string(), "grid.cells: 5 cells for 3x2");
        assert!(FreeSpaceGrid::new(0.0, Vec2::ZERO, 0, 0, vec![], vec![]).is_err());
    }

    #[test]
    fn the_wire_grid_reads_back_and_unknown_states_are_refused() {
        let mut wire = v1::OccupancyGrid {
            cell_size_m: 0.5,
            origin: Some(v1::Vec2 { x: -1.0, y: 2.0 }),
            width: 2,
            height: 1,
            cells: vec![CellState::Free as u8, CellState::Occupied as u8].into(),
            navigable: vec![1, 0].into(),
        };
        let grid = FreeSpaceGrid::from_proto(&wire).unwrap();
        assert_eq!(grid.cells, [CellState::Free, CellState::Occupied]);
        assert_eq!(grid.navigable, [true, false]);
        assert_eq!(grid.origin_m, Vec2::new(-1.0, 2.0));
        wire.cells = vec![9, 2].into();
        assert_eq!(
            FreeSpaceGrid::from_proto(&wire).unwrap_err().to_string(),
            "grid.cells: 9 is not a cell state"
        );
    }

    #[test]
    fn frontier_ids_print_and_parse_as_prompts_write_them() {
        assert_eq!(FrontierId(7).to_string(), "frontier_7");
        assert_eq!(FrontierId::parse("frontier_7"), Some(FrontierId(7)));
        assert_eq!(FrontierId::parse("object_7"), None);
    }

    proptest::proptest! {
        /// Issue 17: any wire grid (sizes, cell bytes, origin) is read or refused naming a
        /// field, never a panic; a grid that is read holds width x height cells.
        #[test]
        fn any_wire_grid_is_read_or_refused_by_name(
            width in 0u32..12,
            height in 0u32..12,
            cells in proptest::collection::vec(0u8..5, 0..150),
            navigable in proptest::collection::vec(proptest::num::u8::ANY, 0..150),
            cell_size_m in proptest::num::f64::ANY,
            origin in proptest::array::uniform2(proptest::num::f64::ANY),
        ) {
            let wire = v1::OccupancyGrid {
                cell_size_m,
                origin: Some(v1::Vec2 { x: origin[0], y: origin[1] }),
                width,
                height,
                cells: cells.into(),
                navigable: navigable.into(),
            };
            match FreeSpaceGrid::from_proto(&wire) {
                Ok(grid) => proptest::prop_assert_eq!(grid.cells.len(), grid.width * grid.height),
                Err(error) => proptest::prop_assert!(error.field.starts_with("grid.")),
            }
        }
    }
}
