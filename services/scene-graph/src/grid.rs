//! Label spreading over the free-space grid (the mapping service's occupancy map, a
//! [`grapheqa_core::FreeSpaceGrid`]), shared by the places and rooms stages.

use grapheqa_core::FreeSpaceGrid;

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
