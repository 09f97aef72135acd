//! One session's keyframe buffer: sampling, black-frame and near-duplicate filters, the
//! candidate policy, and bounded memory (features for up to `max_frames` frames, pixels only
//! for the `pixel_budget_frames` best for the latest task, plus the current view).

use std::{collections::VecDeque, sync::Arc};

use glam::Affine3A;

use crate::{
    BufferConfig, BufferPolicy, ImageFormat, MemoryError,
    frame::{Frame, FramePixels, black_fraction},
    scorer::{FrameFeatures, QueryFeatures, Scorer},
    task::Query,
};

/// What happened to an offered frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Intake {
    Kept,
    DroppedBySampling,
    DroppedBlack,
    DroppedDuplicate,
}

/// A kept frame.
#[derive(Debug, Clone)]
struct Entry {
    frame_index: u64,
    trajectory: u64,
    world_from_camera: Affine3A,
    features: FrameFeatures,
    /// `None` once the frame fell out of the pixel budget.
    pixels: Option<Arc<FramePixels>>,
    /// Against the latest query, once one was asked.
    score: Option<f32>,
}

/// A frame in a [`TopK`] answer.
#[derive(Debug, Clone)]
pub(crate) struct RankedFrame {
    pub frame_index: u64,
    pub score: f32,
    pub world_from_camera: Affine3A,
    pub pixels: Arc<FramePixels>,
}

/// The answer to a top-K request.
#[derive(Debug, Clone)]
pub(crate) struct TopK {
    /// Best first; never the current view's frame.
    pub frames: Vec<RankedFrame>,
    pub current_view: RankedFrame,
}

/// One session's buffer.
#[derive(Debug)]
pub(crate) struct SessionBuffer {
    config: BufferConfig,
    trajectory: u64,
    frames_in_trajectory: u64,
    entries: VecDeque<Entry>,
    /// Kept frames waiting for a full batch of the scorer.
    pending: Vec<(Frame, u64)>,
    /// The latest frame received, whatever the filters said, and its features once computed.
    current: Option<(Frame, Option<FrameFeatures>)>,
    /// The latest query's text and features.
    query: Option<(String, QueryFeatures)>,
    /// Whether the latest `TopK` asked for separate images, so the next one will too.
    separate_images: bool,
}

impl SessionBuffer {
    pub(crate) fn new(config: BufferConfig) -> Self {
        Self {
            config,
            trajectory: 0,
            frames_in_trajectory: 0,
            entries: VecDeque::new(),
            pending: Vec::new(),
            current: None,
            query: None,
            separate_images: false,
        }
    }

    /// Frames whose features are kept (waiting ones included); the tests read it.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.entries.len() + self.pending.len()
    }

    /// Remembers the layout of the latest `TopK`: [`Self::encode_ahead`] follows it.
    pub(crate) fn set_separate_images(&mut self, separate: bool) {
        self.separate_images = separate;
    }

    /// At the end of a frame stream, encodes what the next `TopK` can send: the current view
    /// and, once a question ranks the frames, every frame still holding pixels (the best for
    /// it). Frames encoded before are skipped, so each is encoded once, while the map is still
    /// integrating the same frames rather than on the planning step's path. Nothing is done
    /// before a `TopK` asked for separate images (a composite is drawn from the pixels).
    pub(crate) fn encode_ahead(&self, format: ImageFormat, quality: u8) -> Result<(), MemoryError> {
        if !self.separate_images {
            return Ok(());
        }
        if let Some((frame, _)) = &self.current {
            frame.pixels.encoded(format, quality)?;
        }
        if self.query.is_some() {
            for pixels in self.entries.iter().filter_map(|e| e.pixels.as_ref()) {
                pixels.encoded(format, quality)?;
            }
        }
        Ok(())
    }

    /// Frames whose pixels are kept, not counting the current view; the tests read it.
    #[cfg(test)]
    pub(crate) fn frames_with_pixels(&self) -> usize {
        self.entries.iter().filter(|e| e.pixels.is_some()).count() + self.pending.len()
    }

    /// Runs the filters on `frame` and keeps it if it passes. The frame becomes the current
    /// view either way.
    pub(crate) fn offer(
        &mut self,
        frame: Frame,
        starts_trajectory: bool,
        scorer: &dyn Scorer,
    ) -> Result<Intake, MemoryError> {
        if starts_trajectory && self.current.is_some() {
            self.trajectory += 1;
            self.frames_in_trajectory = 0;
        }
        let position = self.frames_in_trajectory;
        self.frames_in_trajectory += 1;
        self.current = Some((frame.clone(), None));
        if !position.is_multiple_of(u64::from(self.config.sample_every_n_frames)) {
            return Ok(Intake::DroppedBySampling);
        }
        if black_fraction(&frame.pixels.rgb, self.config.black_max_intensity)
            >= self.config.black_fraction_max
        {
            return Ok(Intake::DroppedBlack);
        }
        if self.is_near_duplicate(&frame.world_from_camera) {
            return Ok(Intake::DroppedDuplicate);
        }
        self.pending.push((frame, self.trajectory));
        if self.pending.len() >= scorer.batch_size() {
            self.flush(scorer)?;
        }
        Ok(Intake::Kept)
    }

    fn in_scope(&self, trajectory: u64) -> bool {
        self.config.policy == BufferPolicy::Episode || trajectory == self.trajectory
    }

    fn is_near_duplicate(&self, world_from_camera: &Affine3A) -> bool {
        let (_, rotation, translation) = world_from_camera.to_scale_rotation_translation();
        let near = |pose: &Affine3A| {
            let (_, r, t) = pose.to_scale_rotation_translation();
            t.distance(translation) <= self.config.duplicate_distance_m
                && r.angle_between(rotation) <= self.config.duplicate_angle_rad
        };
        self.entries
            .iter()
            .filter(|e| self.in_scope(e.trajectory))
            .any(|e| near(&e.world_from_camera))
            || self
                .pending
                .iter()
                .filter(|(_, t)| self.in_scope(*t))
                .any(|(f, _)| near(&f.world_from_camera))
    }

    /// Computes features of the waiting frames, then applies the policy and the bounds. On a
    /// scorer error the waiting frames are dropped (they were never kept) and the buffer is
    /// otherwise unchanged.
    pub(crate) fn flush(&mut self, scorer: &dyn Scorer) -> Result<(), MemoryError> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let pending = std::mem::take(&mut self.pending);
        let frames: Vec<&Frame> = pending.iter().map(|(f, _)| f).collect();
        let features = scorer.embed_frames(&frames)?;
        let scores = match &self.query {
            Some((_, query)) => scorer
                .score(query, &features.iter().collect::<Vec<_>>())
                .into_iter()
                .map(Some)
                .collect(),
            None => vec![None; features.len()],
        };
        for (((frame, trajectory), features), score) in
            pending.into_iter().zip(features).zip(scores)
        {
            self.entries.push_back(Entry {
                frame_index: frame.index,
                trajectory,
                world_from_camera: frame.world_from_camera,
                features,
                pixels: Some(frame.pixels),
                score,
            });
        }
        if self.config.policy == BufferPolicy::Trajectory {
            let latest = self.trajectory;
            self.entries.retain(|e| e.trajectory == latest);
        }
        while self.entries.len() > self.config.max_frames {
            self.entries.pop_front();
        }
        self.prune_pixels();
        Ok(())
    }

    /// Keeps pixels for the best `pixel_budget_frames` frames for the latest query (the newest
    /// before any query), drops the rest.
    fn prune_pixels(&mut self) {
        let mut order: Vec<usize> = (0..self.entries.len()).collect();
        // Newest first; a stable sort by score then keeps newer frames ahead on ties.
        order.reverse();
        if self.query.is_some() {
            order.sort_by(|&a, &b| {
                let score = |i: usize| self.entries[i].score.unwrap_or(f32::NEG_INFINITY);
                score(b).total_cmp(&score(a))
            });
        }
        for &i in order.iter().skip(self.config.pixel_budget_frames) {
            self.entries[i].pixels = None;
        }
    }

    /// The `k` frames most relevant to `query` that still have pixels, best first, and the
    /// current view. Errors if no frame was received yet.
    pub(crate) fn top_k(
        &mut self,
        query: &Query,
        k: usize,
        scorer: &dyn Scorer,
    ) -> Result<TopK, MemoryError> {
        self.flush(scorer)?;
        if self.current.is_none() {
            return Err(MemoryError::NotReady(
                "the session has no frames yet".into(),
            ));
        }
        // A failing text model leaves the previous query (and so the pixel ranking) in place.
        let query_features = match &self.query {
            Some((text, features)) if *text == query.text => features.clone(),
            _ => scorer.embed_query(query)?,
        };
        let features: Vec<&FrameFeatures> = self.entries.iter().map(|e| &e.features).collect();
        let scores = scorer.score(&query_features, &features);
        for (entry, score) in self.entries.iter_mut().zip(scores) {
            entry.score = Some(score);
        }
        self.query = Some((query.text.clone(), query_features));
        self.prune_pixels();

        let current_view = self.current_view(scorer)?;
        let mut ranked: Vec<&Entry> = self
            .entries
            .iter()
            .filter(|e| e.pixels.is_some() && e.frame_index != current_view.frame_index)
            .collect();
        ranked.sort_by(|a, b| {
            let (sa, sb) = (a.score.unwrap_or(0.0), b.score.unwrap_or(0.0));
            sb.total_cmp(&sa).then(b.frame_index.cmp(&a.frame_index))
        });
        let frames = ranked
            .into_iter()
            .take(k)
            .filter_map(|e| {
                Some(RankedFrame {
                    frame_index: e.frame_index,
                    score: e.score.unwrap_or(0.0),
                    world_from_camera: e.world_from_camera,
                    pixels: e.pixels.clone()?,
                })
            })
            .collect();
        Ok(TopK {
            frames,
            current_view,
        })
    }

    /// The latest frame, scored against the latest query (its features computed once).
    fn current_view(&mut self, scorer: &dyn Scorer) -> Result<RankedFrame, MemoryError> {
        let Some((frame, features)) = self.current.as_mut() else {
            return Err(MemoryError::NotReady(
                "the session has no frames yet".into(),
            ));
        };
        let kept = self
            .entries
            .iter()
            .find(|e| e.frame_index == frame.index)
            .map(|e| e.features.clone());
        let features = match (features.take(), kept) {
            (Some(f), _) | (None, Some(f)) => f,
            (None, None) => scorer
                .embed_frames(&[&*frame])?
                .pop()
                .ok_or_else(|| MemoryError::Model("the scorer returned no features".into()))?,
        };
        let score = match &self.query {
            Some((_, query)) => scorer.score(query, &[&features])[0],
            None => 0.0,
        };
        let ranked = RankedFrame {
            frame_index: frame.index,
            score,
            world_from_camera: frame.world_from_camera,
            pixels: frame.pixels.clone(),
        };
        if let Some((_, slot)) = self.current.as_mut() {
            *slot = Some(features);
        }
        Ok(ranked)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{frame::tests::frame_message, scorer::label_overlap::LabelOverlap};

    fn frame(index: u64, x_m: f64, label: &str) -> Frame {
        Frame::from_proto(
            &frame_message(index, 4, 4, [120, 120, 120], x_m, 0.0, Some(label)),
            &grapheqa_core::WorldExtent::default(),
        )
        .unwrap()
    }

    fn zero_prefix(data: &mut tonic::codegen::Bytes, bytes: usize) {
        let mut v = data.to_vec();
        v[..bytes].fill(0);
        *data = v.into();
    }

    fn config() -> BufferConfig {
        BufferConfig {
            sample_every_n_frames: 1,
            ..BufferConfig::default()
        }
    }

    fn query(words: &[&str]) -> Query {
        let words: Vec<String> = words.iter().map(|w| (*w).to_owned()).collect();
        Query::from_task("", &[], &words).unwrap()
    }

    #[test]
    fn keeps_every_nth_frame_of_each_trajectory() {
        let mut buffer = SessionBuffer::new(BufferConfig {
            sample_every_n_frames: 3,
            ..BufferConfig::default()
        });
        let intakes: Vec<Intake> = (0..7)
            .map(|i| {
                let starts = i == 4;
                buffer
                    .offer(frame(i, i as f64, "chair"), starts, &LabelOverlap)
                    .unwrap()
            })
            .collect();
        use Intake::*;
        assert_eq!(
            intakes,
            [
                Kept,
                DroppedBySampling,
                DroppedBySampling,
                Kept,
                Kept,
                DroppedBySampling,
                DroppedBySampling
            ]
        );
        assert_eq!(buffer.len(), 3);
    }

    #[test]
    fn drops_black_frames_at_the_reference_threshold() {
        let mut buffer = SessionBuffer::new(config());
        let mut msg = frame_message(0, 10, 10, [200, 200, 200], 0.0, 0.0, Some("bed"));
        // 30 of 100 pixels black: dropped (>= 30%).
        zero_prefix(&mut msg.rgb.as_mut().unwrap().data, 90);
        let black = Frame::from_proto(&msg, &grapheqa_core::WorldExtent::default()).unwrap();
        assert_eq!(
            buffer.offer(black, false, &LabelOverlap).unwrap(),
            Intake::DroppedBlack
        );
        // 29 black pixels: kept.
        let mut msg = frame_message(1, 10, 10, [200, 200, 200], 0.0, 0.0, Some("bed"));
        zero_prefix(&mut msg.rgb.as_mut().unwrap().data, 87);
        let ok = Frame::from_proto(&msg, &grapheqa_core::WorldExtent::default()).unwrap();
        assert_eq!(
            buffer.offer(ok, false, &LabelOverlap).unwrap(),
            Intake::Kept
        );
    }

    #[test]
    fn drops_near_duplicates_by_distance_and_angle() {
        let mut buffer = SessionBuffer::new(config());
        let offer = |buffer: &mut SessionBuffer, i: u64, x: f64, yaw: f64| {
            let f = Frame::from_proto(
                &frame_message(i, 4, 4, [90, 90, 90], x, yaw, Some("bed")),
                &grapheqa_core::WorldExtent::default(),
            )
            .unwrap();
            buffer.offer(f, false, &LabelOverlap).unwrap()
        };
        assert_eq!(offer(&mut buffer, 0, 0.0, 0.0), Intake::Kept);
        assert_eq!(offer(&mut buffer, 1, 0.05, 0.05), Intake::DroppedDuplicate);
        // Same place, turned 30 degrees: a new view.
        assert_eq!(offer(&mut buffer, 2, 0.05, 0.5), Intake::Kept);
        // Moved 0.5 m: a new view.
        assert_eq!(offer(&mut buffer, 3, 0.5, 0.0), Intake::Kept);
    }

    #[test]
    fn top_k_orders_by_score_and_returns_the_current_view_separately() {
        let mut buffer = SessionBuffer::new(config());
        // Frame 1 is all sofa; frame 3 half sofa; the rest other things.
        let mut half = frame_message(3, 4, 4, [90, 90, 90], 3.0, 0.0, Some("sofa"));
        zero_prefix(&mut half.segmentation.as_mut().unwrap().data, 32);
        for f in [
            frame(0, 0.0, "bed"),
            frame(1, 1.0, "couch"),
            frame(2, 2.0, "sink"),
            Frame::from_proto(&half, &grapheqa_core::WorldExtent::default()).unwrap(),
            frame(4, 4.0, "sofa"),
        ] {
            assert_eq!(buffer.offer(f, false, &LabelOverlap).unwrap(), Intake::Kept);
        }
        let top = buffer.top_k(&query(&["sofa"]), 2, &LabelOverlap).unwrap();
        let got: Vec<(u64, f32)> = top
            .frames
            .iter()
            .map(|f| (f.frame_index, f.score))
            .collect();
        // Frame 4 is the current view, so not among the top K.
        assert_eq!(got, [(1, 1.0), (3, 0.5)]);
        assert_eq!(
            (top.current_view.frame_index, top.current_view.score),
            (4, 1.0)
        );
        // A new question re-ranks the cached features.
        let top = buffer.top_k(&query(&["sink"]), 1, &LabelOverlap).unwrap();
        assert_eq!(top.frames[0].frame_index, 2);
        assert_eq!(top.current_view.score, 0.0);
    }

    #[test]
    fn pixels_are_bounded_and_follow_the_latest_task() {
        let mut buffer = SessionBuffer::new(BufferConfig {
            pixel_budget_frames: 3,
            max_frames: 6,
            ..config()
        });
        for i in 0..10 {
            let label = if i == 1 { "sofa" } else { "wall" };
            buffer
                .offer(frame(i, i as f64, label), false, &LabelOverlap)
                .unwrap();
        }
        assert_eq!(buffer.len(), 6, "features kept for max_frames only");
        assert_eq!(buffer.frames_with_pixels(), 3);
        // Frame 1 was evicted (oldest beyond max_frames), so the sofa is gone for good.
        let top = buffer.top_k(&query(&["sofa"]), 3, &LabelOverlap).unwrap();
        assert!(top.frames.iter().all(|f| f.score == 0.0));

        let mut buffer = SessionBuffer::new(BufferConfig {
            pixel_budget_frames: 2,
            ..config()
        });
        buffer
            .offer(frame(0, 0.0, "sofa"), false, &LabelOverlap)
            .unwrap();
        buffer.top_k(&query(&["sofa"]), 1, &LabelOverlap).unwrap();
        for i in 1..6 {
            buffer
                .offer(frame(i, i as f64, "wall"), false, &LabelOverlap)
                .unwrap();
        }
        // The sofa frame keeps its pixels: it is the best for the latest task.
        assert_eq!(buffer.frames_with_pixels(), 2);
        let top = buffer.top_k(&query(&["sofa"]), 2, &LabelOverlap).unwrap();
        assert_eq!(top.frames[0].frame_index, 0);
        assert_eq!(
            top.frames.len(),
            1,
            "one other frame has pixels, but it is the current view"
        );
    }

    #[test]
    fn trajectory_policy_scores_only_the_latest_trajectory() {
        let run = |policy: BufferPolicy| {
            let mut buffer = SessionBuffer::new(BufferConfig { policy, ..config() });
            buffer
                .offer(frame(0, 0.0, "sofa"), false, &LabelOverlap)
                .unwrap();
            buffer
                .offer(frame(1, 1.0, "wall"), false, &LabelOverlap)
                .unwrap();
            buffer
                .offer(frame(2, 0.0, "wall"), true, &LabelOverlap)
                .unwrap();
            buffer
                .offer(frame(3, 3.0, "bed"), false, &LabelOverlap)
                .unwrap();
            let top = buffer.top_k(&query(&["sofa"]), 2, &LabelOverlap).unwrap();
            top.frames.iter().map(|f| f.frame_index).collect::<Vec<_>>()
        };
        // Episode: the sofa seen in the first trajectory is still the best frame.
        assert_eq!(run(BufferPolicy::Episode)[0], 0);
        // Trajectory: only frame 2 competes (3 is the current view); frame 2 is not a duplicate
        // of frame 0 because duplicates are only checked within the trajectory.
        assert_eq!(run(BufferPolicy::Trajectory), [2]);
    }

    #[test]
    fn the_end_of_a_stream_encodes_what_the_next_top_k_sends() {
        let mut buffer = SessionBuffer::new(config());
        let encoded = |buffer: &SessionBuffer| -> Vec<u64> {
            buffer
                .entries
                .iter()
                .filter(|e| e.pixels.as_ref().is_some_and(|p| p.is_encoded()))
                .map(|e| e.frame_index)
                .collect()
        };
        buffer
            .offer(frame(0, 0.0, "sofa"), false, &LabelOverlap)
            .unwrap();
        buffer
            .offer(frame(1, 1.0, "bed"), false, &LabelOverlap)
            .unwrap();
        // Before any separate-image `TopK`, nothing is encoded ahead (a composite may follow).
        buffer.encode_ahead(ImageFormat::Jpeg, 90).unwrap();
        assert!(encoded(&buffer).is_empty());
        buffer.set_separate_images(true);
        buffer.top_k(&query(&["sofa"]), 2, &LabelOverlap).unwrap();
        buffer
            .offer(frame(2, 2.0, "sofa"), true, &LabelOverlap)
            .unwrap();
        buffer.flush(&LabelOverlap).unwrap();
        buffer.encode_ahead(ImageFormat::Jpeg, 90).unwrap();
        // Every frame holding pixels for the question, and the current view (frame 2).
        assert_eq!(encoded(&buffer), [0, 1, 2]);
        assert!(buffer.current.as_ref().unwrap().0.pixels.is_encoded());
    }

    #[test]
    fn top_k_before_any_frame_is_not_ready() {
        let mut buffer = SessionBuffer::new(config());
        let err = buffer
            .top_k(&query(&["sofa"]), 2, &LabelOverlap)
            .unwrap_err();
        assert!(matches!(err, MemoryError::NotReady(_)));
    }
}
