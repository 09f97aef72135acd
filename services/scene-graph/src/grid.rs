//! The 2D free-space input of the places and rooms stages: the mapping service's occupancy
//! grid (proto `OccupancyGrid`), cell (0, 0) with its lower-left corner at `origin_m`.

use glam::Vec2;
use grapheqa_proto::v1::{self, CellState};

use crate::SceneGraphError;

/// What is known about one floor cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    Unexplored,
    Free,
    Occupied,
}

/// A row-major floor grid (row 0 at `origin_m.y`).
#[derive(Debug, Clone, PartialEq)]
pub struct FreeSpaceGrid {
    pub cell_size_m: f32,
    pub origin_m: Vec2,
    pub width: usize,
    pub height: usize,
    pub cells: Vec<Cell>,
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
        cells: Vec<Cell>,
        navigable: Vec<bool>,
    ) -> Result<Self, SceneGraphError> {
        if !(cell_size_m.is_finite() && cell_size_m > 0.0) {
            return Err(SceneGraphError::invalid(
                "grid.cell_size_m",
                format!("must be positive, got {cell_size_m}"),
            ));
        }
        if !origin_m.is_finite() {
            return Err(SceneGraphError::invalid("grid.origin", "not finite"));
        }
        if cells.len() != width * height {
            return Err(SceneGraphError::invalid(
                "grid.cells",
                format!("{} cells for {width}x{height}", cells.len()),
            ));
        }
        if navigable.len() != width * height {
            return Err(SceneGraphError::invalid(
                "grid.navigable",
                format!("{} cells for {width}x{height}", navigable.len()),
            ));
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

    /// Reads the wire grid.
    pub fn from_proto(grid: &v1::OccupancyGrid) -> Result<Self, SceneGraphError> {
        let origin = grid.origin.as_ref().ok_or(SceneGraphError::Missing {
            field: "grid.origin",
        })?;
        let cells = grid
            .cells
            .iter()
            .map(|&b| match CellState::try_from(i32::from(b)) {
                Ok(CellState::Free) => Ok(Cell::Free),
                Ok(CellState::Occupied) => Ok(Cell::Occupied),
                Ok(CellState::Unexplored) => Ok(Cell::Unexplored),
                _ => Err(SceneGraphError::invalid(
                    "grid.cells",
                    format!("{b} is not a cell state"),
                )),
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
    pub(crate) fn world_key(&self, cell: usize) -> (i32, i32) {
        let c = self.center_of(cell) / self.cell_size_m;
        (c.x.floor() as i32, c.y.floor() as i32)
    }

    /// Free cells, for the stages that work on explored free space.
    pub fn is_free(&self, cell: usize) -> bool {
        self.cells[cell] == Cell::Free
    }

    /// The 8-neighbours of a cell inside the grid.
    pub(crate) fn neighbours8(&self, cell: usize) -> impl Iterator<Item = usize> + '_ {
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
    pub(crate) fn neighbours4(&self, cell: usize) -> impl Iterator<Item = usize> + '_ {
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

/// Spreads labels breadth-first (8-connected) from `seeds` (already labelled) over unlabelled
/// cells that `passable` admits: a geodesic nearest-seed assignment. [`NONE`] marks unlabelled.
pub(crate) fn spread_labels(
    grid: &FreeSpaceGrid,
    labels: &mut [u32],
    seeds: impl IntoIterator<Item = usize>,
    passable: impl Fn(usize) -> bool,
) {
    let mut queue: std::collections::VecDeque<usize> = seeds.into_iter().collect();
    while let Some(cell) = queue.pop_front() {
        let label = labels[cell];
        for n in grid.neighbours8(cell) {
            if labels[n] == NONE && passable(n) {
                labels[n] = label;
                queue.push_back(n);
            }
        }
    }
}

/// Every labelled cell of `labels`, to seed [`spread_labels`] from.
pub(crate) fn labelled(labels: &[u32]) -> Vec<usize> {
    (0..labels.len()).filter(|&c| labels[c] != NONE).collect()
}

/// The label of a cell no stage has claimed.
pub(crate) const NONE: u32 = u32::MAX;
