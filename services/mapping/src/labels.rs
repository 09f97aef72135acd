//! Semantic label vocabulary of one map: category names ("chair") interned as small ids so a
//! voxel's label vote costs two bytes.

use std::collections::HashMap;

use crate::frame::Frame;

/// An interned category label; [`LabelId::UNLABELLED`] is no label.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LabelId(pub u16);

impl LabelId {
    pub const UNLABELLED: Self = Self(0);
}

/// The category names seen by one map, in first-seen order.
#[derive(Debug, Clone, Default)]
pub struct LabelVocabulary {
    names: Vec<String>,
    ids: HashMap<String, LabelId>,
}

impl LabelVocabulary {
    /// The name of `id`, `None` for [`LabelId::UNLABELLED`] or an id this map never issued.
    pub fn name(&self, id: LabelId) -> Option<&str> {
        let index = usize::from(id.0).checked_sub(1)?;
        self.names.get(index).map(String::as_str)
    }

    /// The id of `name`, if this map has seen it.
    pub fn id(&self, name: &str) -> Option<LabelId> {
        self.ids.get(name).copied()
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// How many names of `frame` this vocabulary would have to add.
    pub fn new_names_in(&self, frame: &Frame) -> usize {
        let Some(segmentation) = &frame.segmentation else {
            return 0;
        };
        let mut new: Vec<&str> = segmentation
            .labels
            .values()
            .map(String::as_str)
            .filter(|name| !name.is_empty() && !self.ids.contains_key(*name))
            .collect();
        new.sort_unstable();
        new.dedup();
        new.len()
    }

    /// Room left for new names.
    pub fn capacity_left(&self) -> usize {
        usize::from(u16::MAX) - self.names.len()
    }

    /// Interns the frame's labels and returns the label of every pixel, or `None` when the
    /// frame has no segmentation. Callers check [`Self::capacity_left`] first.
    pub fn pixel_labels(&mut self, frame: &Frame) -> Option<Vec<LabelId>> {
        let segmentation = frame.segmentation.as_ref()?;
        let mut by_instance: HashMap<u32, LabelId> = HashMap::new();
        for (&instance, name) in &segmentation.labels {
            by_instance.insert(instance, self.intern(name));
        }
        Some(
            segmentation
                .instance_ids
                .iter()
                .map(|id| by_instance.get(id).copied().unwrap_or(LabelId::UNLABELLED))
                .collect(),
        )
    }

    fn intern(&mut self, name: &str) -> LabelId {
        if name.is_empty() {
            return LabelId::UNLABELLED;
        }
        if let Some(id) = self.ids.get(name) {
            return *id;
        }
        let id = LabelId(u16::try_from(self.names.len() + 1).unwrap_or(u16::MAX));
        self.names.push(name.to_owned());
        self.ids.insert(name.to_owned(), id);
        id
    }
}
