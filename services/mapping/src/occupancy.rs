//! Stage 2: the 2D occupancy map, derived from the TSDF, and the navigable island.
//!
//! One cell per voxel column. A cell is *occupied* when the TSDF has a surface (or observed
//! space just behind one) in the robot's height band, *free* when the floor under it was
//! observed (or the robot stood there) and nothing blocks the band, and *unexplored* otherwise,
//! so explored space follows what the camera frustum actually saw. The navigable island is the
//! free space connected to the agent that keeps the robot radius away from occupied cells.

use std::collections::VecDeque;

use glam::{IVec2, IVec3, Vec2};
pub use grapheqa_core::CellState;
use rustc_hash::FxHashSet;

use crate::OccupancyConfig;
use crate::tsdf::{BLOCK_SIDE, BlockIndex, TsdfLayer};

/// What one update changed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct OccupancyUpdate {
    /// Cells whose state changed.
    pub cells_changed: usize,
    /// Cells that became or stopped being navigable.
    pub navigable_changed: usize,
}

/// The occupancy grid of one map. Cell `(i, j)` of the grid is world cell `origin_cell + (i, j)`,
/// spanning `[c, c + 1) * cell_size_m`; the grid grows as the TSDF does.
#[derive(Debug, Clone)]
pub struct OccupancyGrid {
    cell_size_m: f32,
    origin_cell: IVec2,
    width: usize,
    height: usize,
    cells: Vec<CellState>,
    navigable: Vec<bool>,
    /// Cells the robot's footprint has covered: free even where the camera never saw the floor.
    traversed: FxHashSet<IVec2>,
}

impl OccupancyGrid {
    pub fn new(cell_size_m: f32) -> Self {
        Self {
            cell_size_m,
            origin_cell: IVec2::ZERO,
            width: 0,
            height: 0,
            cells: Vec::new(),
            navigable: Vec::new(),
            traversed: FxHashSet::default(),
        }
    }

    pub fn cell_size_m(&self) -> f32 {
        self.cell_size_m
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// World position of the lower-left corner of grid cell (0, 0).
    pub fn origin_m(&self) -> Vec2 {
        self.origin_cell.as_vec2() * self.cell_size_m
    }

    /// Row-major cell states, from the origin row.
    pub fn cells(&self) -> &[CellState] {
        &self.cells
    }

    /// Row-major navigability.
    pub fn navigable(&self) -> &[bool] {
        &self.navigable
    }

    /// The grid cell containing `position_m`, if inside the grid.
    pub fn cell_at(&self, position_m: Vec2) -> Option<IVec2> {
        let cell = self.world_cell(position_m) - self.origin_cell;
        self.contains(cell).then_some(cell)
    }

    /// The (possibly outside) grid coordinates of `position_m`.
    pub fn grid_coordinates(&self, position_m: Vec2) -> IVec2 {
        self.world_cell(position_m) - self.origin_cell
    }

    /// Centre of grid cell `cell`, metres.
    pub fn cell_centre_m(&self, cell: IVec2) -> Vec2 {
        ((self.origin_cell + cell).as_vec2() + 0.5) * self.cell_size_m
    }

    pub fn contains(&self, cell: IVec2) -> bool {
        cell.x >= 0
            && cell.y >= 0
            && (cell.x as usize) < self.width
            && (cell.y as usize) < self.height
    }

    /// State of `cell`; outside the grid is unexplored.
    pub fn state(&self, cell: IVec2) -> CellState {
        if self.contains(cell) {
            self.cells[self.offset(cell)]
        } else {
            CellState::Unexplored
        }
    }

    pub fn is_navigable(&self, cell: IVec2) -> bool {
        self.contains(cell) && self.navigable[self.offset(cell)]
    }

    fn offset(&self, cell: IVec2) -> usize {
        cell.y as usize * self.width + cell.x as usize
    }

    fn world_cell(&self, position_m: Vec2) -> IVec2 {
        (position_m / self.cell_size_m).floor().as_ivec2()
    }

    /// Re-derives the cells over the TSDF block columns in `blocks` (the blocks the last frame
    /// touched) with the height bands over the floor at `floor_z_m`, marks the robot's
    /// footprint at `agent_m` as traversed, and recomputes the
    /// navigable island around the agent.
    pub fn update_occupancy(
        &mut self,
        tsdf: &TsdfLayer,
        blocks: &[BlockIndex],
        agent_m: Vec2,
        floor_z_m: f32,
        config: &OccupancyConfig,
    ) -> OccupancyUpdate {
        let side = BLOCK_SIDE as i32;
        let columns = block_columns(blocks);
        let agent_cell = self.world_cell(agent_m);
        let (min, max) = self.cells_to_cover(&columns, agent_m, config);
        self.grow_to(min, max);

        let mut cells_changed = 0;
        let footprint = disc(config.robot_radius_m, self.cell_size_m);
        for offset in &footprint {
            let world = agent_cell + *offset;
            if self.traversed.insert(world) {
                let cell = world - self.origin_cell;
                let i = self.offset(cell);
                if self.cells[i] == CellState::Unexplored {
                    self.cells[i] = CellState::Free;
                    cells_changed += 1;
                }
            }
        }

        let band = HeightBand::new(tsdf, floor_z_m, config);
        for column in columns {
            let states = band.classify_block_column(tsdf, column);
            for y in 0..side {
                for x in 0..side {
                    let world = column * side + IVec2::new(x, y);
                    let mut state = states[(y * side + x) as usize];
                    if state == CellState::Unexplored && self.traversed.contains(&world) {
                        state = CellState::Free;
                    }
                    let i = self.offset(world - self.origin_cell);
                    if self.cells[i] != state {
                        self.cells[i] = state;
                        cells_changed += 1;
                    }
                }
            }
        }
        let navigable_changed = self.update_navigable(agent_m, config);
        OccupancyUpdate {
            cells_changed,
            navigable_changed,
        }
    }

    /// Flood-fills free cells clear of inflated obstacles from the agent's cell.
    fn update_navigable(&mut self, agent_m: Vec2, config: &OccupancyConfig) -> usize {
        let (width, height) = (self.width as i32, self.height as i32);
        let mut blocked = vec![false; self.cells.len()];
        let inflation = disc(config.robot_radius_m, self.cell_size_m);
        for y in 0..height {
            for x in 0..width {
                if self.cells[(y * width + x) as usize] != CellState::Occupied {
                    continue;
                }
                for offset in &inflation {
                    let cell = IVec2::new(x, y) + *offset;
                    if self.contains(cell) {
                        blocked[self.offset(cell)] = true;
                    }
                }
            }
        }
        let mut navigable = vec![false; self.cells.len()];
        let mut queue = VecDeque::new();
        // The robot may stand closer to obstacles than its clearance (a simulator or a person
        // put it there): it can always leave through free cells near it, so free cells within
        // twice its radius of the agent that connect to it are navigable regardless of clearance.
        let agent_cell = self.grid_coordinates(agent_m);
        let escape_cells = (2.0 * config.robot_radius_m / self.cell_size_m).ceil() as i32 + 1;
        if self.contains(agent_cell) && self.cells[self.offset(agent_cell)] == CellState::Free {
            let mut near = VecDeque::from([agent_cell]);
            navigable[self.offset(agent_cell)] = true;
            while let Some(cell) = near.pop_front() {
                queue.push_back(cell);
                for step in NEIGHBOURS_4 {
                    let next = cell + step;
                    if !self.contains(next)
                        || (next - agent_cell).abs().max_element() > escape_cells
                    {
                        continue;
                    }
                    let i = self.offset(next);
                    if !navigable[i] && self.cells[i] == CellState::Free {
                        navigable[i] = true;
                        if blocked[i] {
                            near.push_back(next);
                        } else {
                            queue.push_back(next);
                        }
                    }
                }
            }
        }
        while let Some(cell) = queue.pop_front() {
            for step in NEIGHBOURS_4 {
                let next = cell + step;
                if !self.contains(next) {
                    continue;
                }
                let i = self.offset(next);
                if !navigable[i] && !blocked[i] && self.cells[i] == CellState::Free {
                    navigable[i] = true;
                    queue.push_back(next);
                }
            }
        }
        let changed = navigable
            .iter()
            .zip(&self.navigable)
            .filter(|(a, b)| a != b)
            .count();
        self.navigable = navigable;
        changed
    }

    /// How many cells the grid will have after [`Self::update_occupancy`] with these
    /// arguments, computed without allocating (the session's memory bound is checked on it).
    pub fn cells_after_update(
        &self,
        blocks: &[BlockIndex],
        agent_m: Vec2,
        config: &OccupancyConfig,
    ) -> usize {
        let (min, max) = self.cells_to_cover(&block_columns(blocks), agent_m, config);
        match self.grown_bounds(min, max) {
            Some((new_min, new_max)) => cell_count(new_min, new_max),
            None => self.cells.len(),
        }
    }

    /// The world cells an update must cover: the block columns and the robot's footprint.
    fn cells_to_cover(
        &self,
        columns: &[IVec2],
        agent_m: Vec2,
        config: &OccupancyConfig,
    ) -> (IVec2, IVec2) {
        let side = BLOCK_SIDE as i32;
        let radius_cells = (config.robot_radius_m / self.cell_size_m).ceil() as i32;
        let agent_cell = self.world_cell(agent_m);
        let mut min = agent_cell - IVec2::splat(radius_cells + 1);
        let mut max = agent_cell + IVec2::splat(radius_cells + 1);
        for column in columns {
            min = min.min(*column * side);
            max = max.max(*column * side + IVec2::splat(side - 1));
        }
        (min, max)
    }

    /// The grid's new world-cell bounds once it covers `min..=max`, or `None` if it does.
    fn grown_bounds(&self, min: IVec2, max: IVec2) -> Option<(IVec2, IVec2)> {
        let (old_min, old_max) = if self.width == 0 {
            (min, max)
        } else {
            (
                self.origin_cell,
                self.origin_cell + IVec2::new(self.width as i32 - 1, self.height as i32 - 1),
            )
        };
        let new_min = old_min.min(min);
        let new_max = old_max.max(max);
        if self.width != 0 && new_min == old_min && new_max == old_max {
            return None;
        }
        // Grow with a margin so a moving agent does not re-allocate every frame.
        const MARGIN_CELLS: i32 = 16;
        let grow_low = (new_min - old_min).cmplt(IVec2::ZERO);
        let grow_high = (new_max - old_max).cmpgt(IVec2::ZERO);
        Some((
            IVec2::select(grow_low, new_min - MARGIN_CELLS, new_min),
            IVec2::select(grow_high, new_max + MARGIN_CELLS, new_max),
        ))
    }

    /// Re-allocates so the grid covers world cells `min..=max` as well.
    fn grow_to(&mut self, min: IVec2, max: IVec2) {
        let Some((new_min, new_max)) = self.grown_bounds(min, max) else {
            return;
        };
        let size = new_max - new_min + IVec2::ONE;
        let (width, height) = (size.x as usize, size.y as usize);
        let mut cells = vec![CellState::Unexplored; width * height];
        let mut navigable = vec![false; width * height];
        for y in 0..self.height {
            for x in 0..self.width {
                let world = self.origin_cell + IVec2::new(x as i32, y as i32);
                let to = world - new_min;
                let to = to.y as usize * width + to.x as usize;
                cells[to] = self.cells[y * self.width + x];
                navigable[to] = self.navigable[y * self.width + x];
            }
        }
        self.origin_cell = new_min;
        self.width = width;
        self.height = height;
        self.cells = cells;
        self.navigable = navigable;
    }
}

/// The distinct block columns of `blocks`, row by row.
fn block_columns(blocks: &[BlockIndex]) -> Vec<IVec2> {
    let mut columns: Vec<IVec2> = blocks.iter().map(|b| IVec2::new(b.x, b.y)).collect();
    columns.sort_unstable_by_key(|c| (c.y, c.x));
    columns.dedup();
    columns
}

/// Cells of the box `min..=max` (in i64: a far block must not overflow the count).
fn cell_count(min: IVec2, max: IVec2) -> usize {
    let side = |lo: i32, hi: i32| (i64::from(hi) - i64::from(lo) + 1).max(0) as u64;
    usize::try_from(side(min.x, max.x).saturating_mul(side(min.y, max.y))).unwrap_or(usize::MAX)
}

pub(crate) const NEIGHBOURS_4: [IVec2; 4] = [IVec2::X, IVec2::NEG_X, IVec2::Y, IVec2::NEG_Y];

pub(crate) const NEIGHBOURS_8: [IVec2; 8] = [
    IVec2::new(1, 0),
    IVec2::new(-1, 0),
    IVec2::new(0, 1),
    IVec2::new(0, -1),
    IVec2::new(1, 1),
    IVec2::new(1, -1),
    IVec2::new(-1, 1),
    IVec2::new(-1, -1),
];

/// Cell offsets whose centres lie within `radius_m` of a cell's centre.
pub(crate) fn disc(radius_m: f32, cell_size_m: f32) -> Vec<IVec2> {
    let r = (radius_m / cell_size_m).ceil() as i32;
    let limit = (radius_m / cell_size_m).powi(2) + 1e-3;
    let mut offsets = Vec::new();
    for y in -r..=r {
        for x in -r..=r {
            if (x * x + y * y) as f32 <= limit {
                offsets.push(IVec2::new(x, y));
            }
        }
    }
    offsets
}

/// The cells a straight segment between two cell centres passes through (supercover-ish DDA),
/// both ends included.
pub(crate) fn line_cells(from: IVec2, to: IVec2) -> impl Iterator<Item = IVec2> {
    let delta = (to - from).as_vec2();
    let steps = (delta.abs().max_element() * 2.0).ceil().max(1.0) as i32;
    (0..=steps).map(move |s| {
        let p = from.as_vec2() + 0.5 + delta * (s as f32 / steps as f32);
        p.floor().as_ivec2()
    })
}

/// The voxel rows of the floor and of the obstacle band, relative to the session's floor.
struct HeightBand {
    floor_z: std::ops::RangeInclusive<i32>,
    obstacle_z: std::ops::RangeInclusive<i32>,
    on_surface_m: f32,
}

impl HeightBand {
    fn new(tsdf: &TsdfLayer, floor_z_m: f32, config: &OccupancyConfig) -> Self {
        let voxel = tsdf.voxel_size_m();
        let row = |z_m: f32| (z_m / voxel).floor() as i32;
        // The floor's row is rounded, not floored, so a floor at 1.3 m (12.99999 voxels in f32)
        // gets the bands of a floor at 0 shifted by 13 rows, and a floor within half a voxel of
        // a row boundary still lies inside its two-row band.
        let floor = (floor_z_m / voxel).round() as i32;
        Self {
            floor_z: (floor - 1)..=floor,
            obstacle_z: floor + row(config.obstacle_height_range_m[0])
                ..=floor + row(config.obstacle_height_range_m[1]),
            // Clearly on a surface whichever side of it the voxel centre is.
            on_surface_m: voxel * 0.25,
        }
    }

    /// Whether the voxel at `global` holds a surface: it is on the surface, or it is the side
    /// of a zero crossing behind the surface. The crossing test holds whatever the viewing angle
    /// (projective distances grow at grazing angles, so a distance threshold alone leaves holes
    /// in slanted walls and loses the far floor), and it never marks the free side of a surface.
    fn is_surface(&self, tsdf: &TsdfLayer, global: IVec3, distance_m: f32) -> bool {
        if distance_m.abs() < self.on_surface_m {
            return true;
        }
        if distance_m > 0.0 || distance_m < -tsdf.truncation_m() * 0.99 {
            return false;
        }
        [
            IVec3::Z,
            IVec3::X,
            IVec3::NEG_X,
            IVec3::Y,
            IVec3::NEG_Y,
            IVec3::NEG_Z,
        ]
        .iter()
        .filter_map(|step| tsdf.voxel(global + *step))
        .any(|n| n.is_observed() && n.distance_m > 0.0)
    }

    /// The states of the `BLOCK_SIDE^2` cells of one block column, x fastest, reading each
    /// block of the column once.
    fn classify_block_column(&self, tsdf: &TsdfLayer, column: IVec2) -> Vec<CellState> {
        let side = BLOCK_SIDE as i32;
        let mut obstacle = vec![false; BLOCK_SIDE * BLOCK_SIDE];
        let mut floor = vec![false; BLOCK_SIDE * BLOCK_SIDE];
        let rows = [
            (&self.obstacle_z, &mut obstacle),
            (&self.floor_z, &mut floor),
        ];
        for (range, hits) in rows {
            let (low, high) = (*range.start(), *range.end());
            for block_z in low.div_euclid(side)..=high.div_euclid(side) {
                let Some(block) = tsdf.block(column.extend(block_z)) else {
                    continue;
                };
                let z_low = (low - block_z * side).max(0);
                let z_high = (high - block_z * side).min(side - 1);
                for z in z_low..=z_high {
                    let layer = z as usize * BLOCK_SIDE * BLOCK_SIDE;
                    let voxels = &block.voxels[layer..layer + BLOCK_SIDE * BLOCK_SIDE];
                    for (xy, (voxel, hit)) in voxels.iter().zip(hits.iter_mut()).enumerate() {
                        if *hit || !voxel.is_observed() {
                            continue;
                        }
                        let global = (column * side).extend(block_z * side + z)
                            + IVec3::new((xy % BLOCK_SIDE) as i32, (xy / BLOCK_SIDE) as i32, 0);
                        *hit = self.is_surface(tsdf, global, voxel.distance_m);
                    }
                }
            }
        }
        obstacle
            .iter()
            .zip(&floor)
            .map(|(&obstacle, &floor)| match (obstacle, floor) {
                (true, _) => CellState::Occupied,
                (false, true) => CellState::Free,
                (false, false) => CellState::Unexplored,
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MappingConfig;
    use crate::frame::Frame;
    use crate::session::MapSession;
    use crate::test_scene::{occupied_at, spin, two_rooms};

    #[test]
    fn occupancy_of_a_room_agrees_with_its_floor_plan() {
        let scene = two_rooms();
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        spin(&mut session, &scene, 1.5, 2.0, 8, 0);
        let grid = session.occupancy();
        let (mut agree, mut observed, mut occupied) = (0, 0, 0);
        for y in 0..grid.height() as i32 {
            for x in 0..grid.width() as i32 {
                let cell = IVec2::new(x, y);
                let state = grid.state(cell);
                if state == CellState::Unexplored {
                    continue;
                }
                let centre = grid.cell_centre_m(cell);
                // The plan is defined inside the house; walls are 0.1 m, one cell.
                observed += 1;
                let truth = occupied_at(&scene, centre);
                occupied += usize::from(state == CellState::Occupied);
                agree += usize::from(truth == (state == CellState::Occupied));
            }
        }
        assert!(observed > 1500, "only {observed} cells observed");
        assert!(occupied > 100, "only {occupied} occupied cells");
        let agreement = agree as f64 / observed as f64;
        assert!(
            agreement >= 0.95,
            "agreement {agreement:.3} over {observed} cells"
        );
        // The cabinet blocks navigation: its centre and the cells within the robot radius.
        let cabinet = grid.cell_at(Vec2::new(2.9, 0.8)).unwrap();
        assert_eq!(grid.state(cabinet), CellState::Occupied);
        let beside = grid.cell_at(Vec2::new(2.45, 0.8)).unwrap();
        assert!(
            !grid.is_navigable(beside),
            "0.15 m from the cabinet is navigable"
        );
        let open = grid.cell_at(Vec2::new(1.5, 1.0)).unwrap();
        assert!(grid.is_navigable(open));
    }

    /// The occupancy of `two_rooms` with its floor at `floor_z_m`, after two spins, through
    /// the session store: the floor given by the first request, or estimated from its frame.
    fn two_rooms_on_floor(floor_z_m: f32, given: bool) -> (OccupancyGrid, crate::Floor) {
        let scene = two_rooms().raised(floor_z_m);
        let store =
            crate::session::SessionStore::new(std::sync::Arc::new(MappingConfig::default()));
        let mut index = 0;
        for (x, y) in [(1.5, 2.0), (7.5, 2.0)] {
            for view in 0..8 {
                let yaw = view as f32 * std::f32::consts::TAU / 8.0;
                let wire = scene.render(index, scene.robot_camera(x, y, yaw));
                let frame =
                    Frame::from_proto(Some(&wire), &grapheqa_core::WorldExtent::default()).unwrap();
                let floor = (given && index == 0).then_some(floor_z_m);
                store
                    .integrate_frame(
                        &grapheqa_proto::Caller::anonymous(),
                        "s",
                        &frame,
                        floor,
                        std::time::Instant::now(),
                    )
                    .unwrap();
                index += 1;
            }
        }
        store
            .with_session(&grapheqa_proto::Caller::anonymous(), "s", |s, _| {
                Ok((s.occupancy().clone(), s.floor()))
            })
            .unwrap()
    }

    /// Issue 18: every height band is relative to the session's floor, so a storey at 1.3 m
    /// or -0.6 m (given, or estimated from the first frame) maps exactly as the same storey
    /// at 0. With the bands fixed at z = 0 the 1.3 m floor read as obstacles everywhere.
    #[test]
    fn a_raised_or_lowered_floor_maps_as_the_floor_at_zero() {
        let (reference, _) = two_rooms_on_floor(0.0, true);
        assert!(reference.navigable().iter().filter(|n| **n).count() > 1000);
        for floor_z_m in [1.3, -0.6] {
            for given in [true, false] {
                let (grid, floor) = two_rooms_on_floor(floor_z_m, given);
                let case = format!("floor {floor_z_m}, given {given}");
                let source = if given {
                    crate::FloorSource::Request
                } else {
                    crate::FloorSource::Estimated
                };
                assert_eq!(floor.source, source, "{case}");
                assert!((floor.z_m - floor_z_m).abs() < 0.03, "{case}: {floor:?}");
                assert_eq!(grid.origin_m(), reference.origin_m(), "{case}");
                let differ = grid
                    .cells()
                    .iter()
                    .zip(reference.cells())
                    .filter(|(a, b)| a != b)
                    .count();
                assert_eq!(differ, 0, "{case}: {differ} cells differ");
                assert_eq!(grid.navigable(), reference.navigable(), "{case}");
            }
        }
    }

    /// Regression: a simulator base (0.18 m) may stand closer to furniture than the 0.25 m
    /// clearance; the island used to shrink to the agent's own footprint.
    #[test]
    fn an_agent_closer_to_an_obstacle_than_its_radius_can_still_leave() {
        let scene = two_rooms();
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        spin(&mut session, &scene, 2.42, 0.8, 8, 0);
        let grid = session.occupancy();
        let open = grid.cell_at(Vec2::new(1.5, 2.5)).unwrap();
        assert!(
            grid.is_navigable(open),
            "open floor 1.8 m away is not navigable"
        );
        assert!(grid.navigable().iter().filter(|n| **n).count() > 1000);
    }

    #[test]
    fn unexplored_space_stays_unexplored_until_seen() {
        let scene = two_rooms();
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        spin(&mut session, &scene, 1.5, 2.0, 8, 0);
        let grid = session.occupancy();
        // The far corner of the second room is hidden behind the doorway wall.
        assert_eq!(
            grid.state(grid.grid_coordinates(Vec2::new(9.5, 0.5))),
            CellState::Unexplored
        );
        spin(&mut session, &scene, 7.5, 2.0, 8, 8);
        let grid = session.occupancy();
        assert_eq!(
            grid.state(grid.grid_coordinates(Vec2::new(9.5, 0.5))),
            CellState::Free
        );
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]

        /// Issue 17: the memory bound is checked on `cells_after_update` before a frame
        /// changes anything, so it must be exactly the grid's size after the update, whatever
        /// the blocks and agent positions.
        #[test]
        fn the_predicted_grid_size_is_the_size_after_the_update(
            moves in proptest::collection::vec(
                (
                    -15.0f32..15.0,
                    -15.0f32..15.0,
                    proptest::collection::vec((-3i32..3, -3i32..3, -1i32..2), 0..5),
                ),
                1..5,
            )
        ) {
            let config = MappingConfig::default();
            let tsdf = TsdfLayer::new(config.tsdf.voxel_size_m, config.tsdf.truncation_m);
            let mut grid = OccupancyGrid::new(config.tsdf.voxel_size_m);
            for (x, y, blocks) in moves {
                let blocks: Vec<BlockIndex> =
                    blocks.into_iter().map(|(a, b, c)| IVec3::new(a, b, c)).collect();
                let agent_m = Vec2::new(x, y);
                let predicted = grid.cells_after_update(&blocks, agent_m, &config.occupancy);
                grid.update_occupancy(&tsdf, &blocks, agent_m, 0.0, &config.occupancy);
                proptest::prop_assert_eq!(predicted, grid.cells().len());
            }
        }
    }
}
