//! The sessions: one [`SessionBuffer`] per session id behind its own lock, so a slow or
//! failing request on one session never blocks or touches another. Wire messages in, wire
//! messages out; [`crate::LocalMemory`] runs them off the async threads.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use grapheqa_core::SessionStore;
use grapheqa_proto::Caller;

use grapheqa_proto::v1::{
    AddFramesResponse, ImageLayout, ScoredFrame, SensorFrame, TopKRequest, TopKResponse,
};

use crate::{
    MemoryConfig, MemoryError,
    buffer::{Intake, RankedFrame, SessionBuffer},
    composite,
    frame::Frame,
    scorer::{Scorer, build_scorer},
    task::Query,
};

type Session = Arc<Mutex<SessionBuffer>>;

/// Every session of one memory service.
#[derive(Debug)]
pub struct MemoryStore {
    config: MemoryConfig,
    scorer: Arc<dyn Scorer>,
    sessions: SessionStore<SessionBuffer>,
}

/// Counts of one `AddFrames` stream.
pub type AddFramesSummary = AddFramesResponse;

impl MemoryStore {
    /// A store with the scorer `config` asks for (loading a SigLIP model can fail here).
    pub fn new(config: MemoryConfig) -> Result<Self, MemoryError> {
        let scorer = build_scorer(&config)?;
        let limits = config.sessions.limits();
        Ok(Self {
            config,
            scorer,
            sessions: SessionStore::new("memory", limits),
        })
    }

    /// The scorer's config name.
    pub fn scorer_name(&self) -> &'static str {
        self.scorer.name()
    }

    fn session(&self, caller: &Caller, session_id: &str) -> Result<Session, MemoryError> {
        Ok(self.sessions.get(caller, session_id)?)
    }

    /// Offers one streamed frame to its session (created by its first valid frame) and counts
    /// the outcome in `summary`. `requested_at` is when the frame's stream began: a session
    /// deleted since is not reopened by the rest of that stream (a cancelled episode's frames
    /// still in flight when its sessions are freed), only by a later stream.
    pub fn add_frame(
        &self,
        caller: &Caller,
        session_id: &str,
        requested_at: Instant,
        frame: Option<&SensorFrame>,
        starts_trajectory: bool,
        summary: &mut AddFramesSummary,
    ) -> Result<(), MemoryError> {
        let frame = Frame::from_proto(
            frame.ok_or_else(|| MemoryError::invalid("frame", "is missing"))?,
            &self.config.world,
        )?;
        self.scorer.check_frame(&frame)?;
        let (session, created) =
            self.sessions
                .get_or_create(caller, session_id, requested_at, || {
                    Ok::<_, MemoryError>(SessionBuffer::new(self.config.buffer.clone()))
                })?;
        let intake = self
            .sessions
            .lock(session_id, &session)
            .map_err(MemoryError::from)
            .and_then(|mut buffer| buffer.offer(frame, starts_trajectory, &*self.scorer));
        let intake = match intake {
            Ok(intake) => intake,
            // A refused first frame opens no session.
            Err(error) => {
                if created {
                    self.sessions.discard(caller, session_id, &session);
                }
                return Err(error);
            }
        };
        summary.received += 1;
        match intake {
            Intake::Kept => summary.kept += 1,
            Intake::DroppedBySampling => summary.dropped_by_sampling += 1,
            Intake::DroppedBlack => summary.dropped_black += 1,
            Intake::DroppedDuplicate => summary.dropped_duplicate += 1,
        }
        Ok(())
    }

    /// Computes features of the frames a stream left waiting for a full batch, and encodes
    /// ahead what the next `TopK` will send.
    pub fn finish_stream(&self, caller: &Caller, session_id: &str) -> Result<(), MemoryError> {
        let session = self.session(caller, session_id)?;
        let mut buffer = self.sessions.lock(session_id, &session)?;
        buffer.flush(&*self.scorer)?;
        buffer.encode_ahead(self.config.image_format, self.config.jpeg_quality)
    }

    /// The K most relevant frames and the current view, encoded as the request asks.
    pub fn top_k(
        &self,
        caller: &Caller,
        request: &TopKRequest,
    ) -> Result<TopKResponse, MemoryError> {
        let task = request
            .task
            .as_ref()
            .ok_or_else(|| MemoryError::invalid("task", "is missing"))?;
        let query = Query::from_task(&task.question, &task.choices, &task.keywords)?;
        let budget = self.config.buffer.pixel_budget_frames;
        let k = match request.k {
            0 => crate::config::PAPER_TOP_K.min(budget),
            k if k as usize > budget => {
                return Err(MemoryError::invalid(
                    "k",
                    format!(
                        "is {k}, but pixels are kept for at most buffer.pixel_budget_frames = {budget} frames"
                    ),
                ));
            }
            k => k as usize,
        };
        let layout = ImageLayout::try_from(request.layout).map_err(|_| {
            MemoryError::invalid("layout", format!("unknown value {}", request.layout))
        })?;
        let separate = layout != ImageLayout::Composite;
        let session = self.session(caller, &request.session_id)?;
        let top = {
            let mut buffer = self.sessions.lock(&request.session_id, &session)?;
            buffer.set_separate_images(separate);
            buffer.top_k(&query, k, &*self.scorer)?
        };

        let (format, quality) = (self.config.image_format, self.config.jpeg_quality);
        let scored = |f: &RankedFrame| -> Result<ScoredFrame, MemoryError> {
            Ok(ScoredFrame {
                frame_index: f.frame_index,
                score: f64::from(f.score),
                world_from_camera: Some(f.world_from_camera.into()),
                image: if separate {
                    Some(f.pixels.encoded(format, quality)?)
                } else {
                    None
                },
            })
        };
        let composite = if separate {
            None
        } else {
            let images: Vec<_> = top
                .frames
                .iter()
                .chain(std::iter::once(&top.current_view))
                .map(|f| &f.pixels.rgb)
                .collect();
            Some(composite::encode(
                &composite::compose(&images)?,
                format,
                quality,
            )?)
        };
        Ok(TopKResponse {
            frames: top.frames.iter().map(scored).collect::<Result<_, _>>()?,
            current_view: Some(scored(&top.current_view)?),
            composite,
            query: query.text,
        })
    }

    /// `caller`'s live session ids, sorted.
    pub fn list(&self, caller: &Caller) -> Vec<String> {
        self.sessions.ids(caller)
    }

    /// Forgets `caller`'s session.
    pub fn delete(&self, caller: &Caller, session_id: &str) -> Result<(), MemoryError> {
        Ok(self.sessions.remove(caller, session_id)?)
    }
}

#[cfg(test)]
mod tests {
    fn me() -> Caller {
        Caller::anonymous()
    }

    use grapheqa_core::SessionError;
    use grapheqa_proto::v1::Task;

    use super::*;
    use crate::{BufferConfig, frame::tests::frame_message};

    fn store() -> MemoryStore {
        MemoryStore::new(MemoryConfig {
            buffer: BufferConfig {
                sample_every_n_frames: 1,
                ..BufferConfig::default()
            },
            sessions: grapheqa_core::SessionSettings::with_max_sessions(2),
            ..MemoryConfig::default()
        })
        .unwrap()
    }

    fn add(store: &MemoryStore, session: &str, index: u64, label: &str) -> Result<(), MemoryError> {
        add_in_stream(store, session, Instant::now(), index, label)
    }

    /// One frame of a stream begun at `began`.
    fn add_in_stream(
        store: &MemoryStore,
        session: &str,
        began: Instant,
        index: u64,
        label: &str,
    ) -> Result<(), MemoryError> {
        let msg = frame_message(index, 8, 6, [100, 100, 100], index as f64, 0.0, Some(label));
        store.add_frame(
            &me(),
            session,
            began,
            Some(&msg),
            false,
            &mut AddFramesSummary::default(),
        )
    }

    /// A cancelled episode's frames still arriving when its session is deleted (the CI flake of
    /// `hardening::episodes_cancelled_at_any_instant_leave_no_session`): the rest of that stream
    /// opens nothing, and a stream begun after the delete opens the session again.
    #[test]
    fn the_rest_of_a_stream_begun_before_a_delete_does_not_reopen_the_session() {
        let store = store();
        let began = Instant::now();
        add_in_stream(&store, "a", began, 0, "chair").unwrap();
        store.delete(&me(), "a").unwrap();
        let error = add_in_stream(&store, "a", began, 1, "chair").unwrap_err();
        assert!(
            error
                .to_string()
                .contains("closed while this request was in flight"),
            "{error}"
        );
        assert!(store.list(&me()).is_empty(), "{:?}", store.list(&me()));
        add(&store, "a", 2, "chair").unwrap();
        assert_eq!(store.list(&me()), ["a"]);
    }

    fn request(session: &str, question: &str, layout: ImageLayout) -> TopKRequest {
        TopKRequest {
            session_id: session.into(),
            task: Some(Task {
                question: question.into(),
                ..Task::default()
            }),
            k: 0,
            layout: layout as i32,
        }
    }

    #[test]
    fn sessions_are_separate_and_bad_input_touches_nothing() {
        let store = store();
        add(&store, "a", 0, "sofa").unwrap();
        add(&store, "a", 1, "bed").unwrap();
        add(&store, "a", 2, "sink").unwrap();
        add(&store, "b", 0, "bed").unwrap();
        // A bad frame for session a: refused, a still answers as before.
        let mut bad = frame_message(3, 8, 6, [1, 1, 1], 0.0, 0.0, Some("sofa"));
        bad.rgb.as_mut().unwrap().height = 7;
        let err = store
            .add_frame(
                &me(),
                "a",
                Instant::now(),
                Some(&bad),
                false,
                &mut AddFramesSummary::default(),
            )
            .unwrap_err();
        assert!(
            matches!(err, MemoryError::InvalidField { ref field, .. } if field == "frame.rgb.data")
        );
        let top = store
            .top_k(
                &me(),
                &request("a", "Where is the couch?", ImageLayout::Separate),
            )
            .unwrap();
        assert_eq!(top.query, "couch");
        assert_eq!(top.frames[0].frame_index, 0);
        assert_eq!(top.frames[0].score, 1.0);
        assert_eq!(top.frames.len(), 2);
        assert_eq!(top.current_view.as_ref().unwrap().frame_index, 2);
        assert!(
            top.frames
                .iter()
                .all(|f| f.image.as_ref().is_some_and(|i| i.width == 8))
        );
        assert!(top.composite.is_none());
        // Session b only has its one frame, the current view.
        let top = store
            .top_k(
                &me(),
                &request("b", "Where is the couch?", ImageLayout::Composite),
            )
            .unwrap();
        assert!(top.frames.is_empty());
        assert_eq!(store.list(&me()), ["a", "b"]);
        // A third session exceeds max_sessions = 2.
        assert!(matches!(
            add(&store, "c", 0, "bed"),
            Err(MemoryError::Session(SessionError::TooMany { max: 2, .. }))
        ));
        store.delete(&me(), "b").unwrap();
        assert_eq!(store.list(&me()), ["a"]);
        assert!(matches!(
            store.delete(&me(), "b"),
            Err(MemoryError::Session(SessionError::Unknown { .. }))
        ));
    }

    #[test]
    fn composite_holds_k_plus_one_tiles() {
        let store = store();
        for (i, label) in ["sofa", "bed", "sofa", "sink"].into_iter().enumerate() {
            add(&store, "a", i as u64, label).unwrap();
        }
        let top = store
            .top_k(
                &me(),
                &request("a", "Is the sofa grey?", ImageLayout::Composite),
            )
            .unwrap();
        let composite = top.composite.unwrap();
        assert_eq!(composite.mime_type, "image/jpeg");
        assert_eq!(composite.width, 3 * 8 + 2 * composite::TILE_GAP_PX);
        assert!(top.frames.iter().all(|f| f.image.is_none()));
        let indices: Vec<u64> = top.frames.iter().map(|f| f.frame_index).collect();
        assert_eq!(indices, [2, 0], "ties go to the newer frame");
    }

    #[test]
    fn each_frame_is_encoded_once_across_answers() {
        let store = store();
        for (i, label) in ["sofa", "bed", "sink"].into_iter().enumerate() {
            add(&store, "a", i as u64, label).unwrap();
        }
        let ask = || {
            store
                .top_k(
                    &me(),
                    &request("a", "Where is the couch?", ImageLayout::Separate),
                )
                .unwrap()
        };
        let bytes = |top: &TopKResponse| -> Vec<(u64, usize)> {
            top.frames
                .iter()
                .chain(&top.current_view)
                .map(|f| {
                    (
                        f.frame_index,
                        f.image.as_ref().unwrap().data.as_ptr() as usize,
                    )
                })
                .collect()
        };
        let first = ask();
        // The same buffers come back: nothing was encoded a second time.
        assert_eq!(bytes(&ask()), bytes(&first));
        // A new current view is encoded; the frames answered before keep their bytes.
        add(&store, "a", 3, "sofa").unwrap();
        let third = ask();
        let current = third.current_view.as_ref().unwrap();
        assert_eq!(current.frame_index, 3);
        for (index, ptr) in bytes(&third) {
            if let Some((_, before)) = bytes(&first).into_iter().find(|(i, _)| *i == index) {
                assert_eq!(ptr, before, "frame {index} was encoded again");
            }
        }
        assert!(
            image::load_from_memory(&current.image.as_ref().unwrap().data).is_ok(),
            "the cached bytes are a decodable image"
        );
    }

    #[test]
    fn requests_name_what_is_wrong() {
        let store = store();
        add(&store, "a", 0, "sofa").unwrap();
        let mut empty = request("a", "Is it?", ImageLayout::Separate);
        assert!(
            store
                .top_k(&me(), &empty)
                .unwrap_err()
                .to_string()
                .starts_with("task:")
        );
        empty.task = None;
        assert_eq!(
            store.top_k(&me(), &empty).unwrap_err().to_string(),
            "task: is missing"
        );
        let mut big = request("a", "sofa", ImageLayout::Separate);
        big.k = 99;
        assert!(
            store
                .top_k(&me(), &big)
                .unwrap_err()
                .to_string()
                .starts_with("k: is 99")
        );
        big.k = 1;
        big.layout = 42;
        assert!(
            store
                .top_k(&me(), &big)
                .unwrap_err()
                .to_string()
                .starts_with("layout:")
        );
        assert!(matches!(
            store.top_k(&me(), &request("zz", "sofa", ImageLayout::Separate)),
            Err(MemoryError::Session(SessionError::Unknown { .. }))
        ));
        assert!(matches!(
            store.top_k(&me(), &request(" ", "sofa", ImageLayout::Separate)),
            Err(MemoryError::Session(SessionError::EmptyId))
        ));
        // A frame without segmentation under label overlap: refused, and it creates no session.
        let rgb_only = frame_message(0, 8, 6, [100, 100, 100], 0.0, 0.0, None);
        let err = store
            .add_frame(
                &me(),
                "new",
                Instant::now(),
                Some(&rgb_only),
                false,
                &mut AddFramesSummary::default(),
            )
            .unwrap_err();
        assert!(err.to_string().contains("frame.segmentation"), "{err}");
        assert_eq!(store.list(&me()), ["a"]);
    }
}
