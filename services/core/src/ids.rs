//! Stable ids: frontiers, regions and rooms are re-derived from the map on every update, and
//! each new node takes the id of the old node it matches so the planner's history keeps
//! meaning (DESIGN.md: "a frontier keeps its id while it persists"). Each stage decides what
//! matches and in which order; [`StableIds`] does the one greedy assignment they share.

/// Hands out ids that are never reused, and carries ids over from matched predecessors.
#[derive(Debug, Clone)]
pub struct StableIds {
    next: u32,
}

/// The ids of one update.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Assignment {
    /// The id of every new node, by its index.
    pub ids: Vec<u32>,
    /// Indices of the new nodes that kept an old id, in the order they were matched.
    pub kept: Vec<usize>,
}

impl StableIds {
    /// An allocator whose first fresh id is `first`.
    pub fn starting_at(first: u32) -> Self {
        Self { next: first }
    }

    /// Ids for `count` new nodes. `candidates` are `(new index, old id)` pairs, best match
    /// first; each new node and each old id is taken at most once, by the first candidate
    /// that names both untaken. Unmatched nodes get fresh ids in index order.
    pub fn assign(
        &mut self,
        count: usize,
        candidates: impl IntoIterator<Item = (usize, u32)>,
    ) -> Assignment {
        let mut ids: Vec<Option<u32>> = vec![None; count];
        let mut used = std::collections::HashSet::new();
        let mut kept = Vec::new();
        for (index, old_id) in candidates {
            if ids[index].is_none() && !used.contains(&old_id) {
                used.insert(old_id);
                ids[index] = Some(old_id);
                kept.push(index);
            }
        }
        let ids = ids
            .into_iter()
            .map(|id| {
                id.unwrap_or_else(|| {
                    self.next += 1;
                    self.next - 1
                })
            })
            .collect();
        Assignment { ids, kept }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_candidate_wins_and_each_id_is_taken_once() {
        let mut ids = StableIds::starting_at(0);
        let first = ids.assign(3, []);
        assert_eq!(first.ids, [0, 1, 2]);
        assert!(first.kept.is_empty());
        // Node 1 would like id 0 too, but node 2 named it first; node 1 falls back to id 2.
        let second = ids.assign(4, [(2, 0), (1, 0), (1, 2), (0, 2)]);
        assert_eq!(second.ids, [3, 2, 0, 4]);
        assert_eq!(second.kept, [2, 1]);
    }

    #[test]
    fn fresh_ids_are_never_reused_even_after_their_node_is_gone() {
        let mut ids = StableIds::starting_at(1);
        assert_eq!(ids.assign(2, []).ids, [1, 2]);
        assert_eq!(ids.assign(1, [(0, 2)]).ids, [2]);
        assert_eq!(ids.assign(2, []).ids, [3, 4]);
    }
}
