//! Sense: the environment's frames go into mapping and memory concurrently, one stream each,
//! with bounded channels so a slow consumer slows the environment instead of queueing frames.
//! Frame payloads are `Bytes`, so the second copy of a frame is a reference count. The frames
//! the record keeps go to a third consumer that encodes and writes them (`record::frames`). A
//! frame the perception route takes (a camera without a semantic sensor) is segmented first, so
//! mapping, memory and the record receive it with segmentation, as from the simulator.

use std::{pin::pin, time::Instant};

use grapheqa_proto::{
    ServiceError,
    service::{Mapping, Memory},
    v1::{
        AddFramesRequest, AddFramesResponse, IntegrateRequest, MapCounts, ResetRequest,
        SegmentRequest, SensorFrame,
    },
};
use tokio::sync::mpsc;
use tokio_stream::{Stream, StreamExt as _, wrappers::ReceiverStream};

use super::{Episode, EpisodeError, PerceptionRoute, Stage};
use crate::record::frames::{FrameRecording, KeptFrame};

/// Frames in flight per consumer before the environment is made to wait.
const IN_FLIGHT_FRAMES: usize = 4;

/// What one frame stream did.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct FanoutSummary {
    pub(super) frames: u32,
    /// Ground-truth distance the environment reports for the stream, metres.
    pub(super) distance_m: f64,
    /// Map sizes after the last frame.
    pub(super) counts: Option<MapCounts>,
    /// Time mapping spent integrating and updating, summed over the frames, milliseconds.
    pub(super) integrate_ms: f64,
    pub(super) update_ms: f64,
    pub(super) memory: AddFramesResponse,
    /// The frames the record kept (moved into the episode's list by `take_frames`).
    pub(super) kept: Vec<KeptFrame>,
    /// Frames the perception service segmented, and the time its calls took, milliseconds.
    pub(super) segmented: u32,
    pub(super) perception_ms: f64,
}

/// One environment frame: the frame, the distance travelled so far in this stream, and the
/// start floor's height when the environment reports it (`Reset`), which mapping's session
/// takes as its floor.
pub(super) struct EnvironmentFrame {
    pub(super) frame: SensorFrame,
    pub(super) distance_m: f64,
    pub(super) floor_z_m: Option<f64>,
}

/// One environment item.
pub(super) type EnvironmentItem = Result<EnvironmentFrame, ServiceError>;

/// Streams every frame of `frames` into the `session_id` sessions of mapping and memory and
/// waits until both have taken all of them.
async fn fan_out(
    frames: impl Stream<Item = EnvironmentItem>,
    perception: Option<&PerceptionRoute>,
    mapping: &dyn Mapping,
    memory: &dyn Memory,
    session_id: &str,
    recording: FrameRecording<'_>,
) -> Result<FanoutSummary, EpisodeError> {
    let (to_mapping, mapping_frames) = mpsc::channel::<IntegrateRequest>(IN_FLIGHT_FRAMES);
    let (to_memory, memory_frames) = mpsc::channel::<AddFramesRequest>(IN_FLIGHT_FRAMES);
    let (to_record, record_frames) = mpsc::channel(IN_FLIGHT_FRAMES);
    let first_sequence = recording.first_sequence;
    let keeps = |sequence| recording.keeps(sequence);

    let feed = async move {
        let mut frames = pin!(frames);
        let mut summary = FanoutSummary::default();
        while let Some(item) = frames.next().await {
            let EnvironmentFrame {
                mut frame,
                distance_m,
                floor_z_m,
            } = item.map_err(|e| EpisodeError::new(Stage::Environment, e))?;
            if let Some(route) = perception
                && route.mode.segments(&frame)
            {
                let started = Instant::now();
                let answer = route
                    .service
                    .segment(SegmentRequest {
                        rgb: frame.rgb.clone(),
                        depth: frame.depth.clone(),
                    })
                    .await
                    .map_err(|e| EpisodeError::new(Stage::Perception, e))?;
                summary.perception_ms += started.elapsed().as_secs_f64() * 1e3;
                summary.segmented += 1;
                frame.segmentation = answer.segmentation;
            }
            let sequence = first_sequence + u64::from(summary.frames);
            summary.frames += 1;
            let to_record_ok =
                !keeps(sequence) || to_record.send((sequence, frame.clone())).await.is_ok();
            summary.distance_m = distance_m;
            let to_mapping_ok = to_mapping
                .send(IntegrateRequest {
                    session_id: session_id.to_owned(),
                    frame: Some(frame.clone()),
                    floor_z_m,
                })
                .await
                .is_ok();
            let to_memory_ok = to_memory
                .send(AddFramesRequest {
                    session_id: session_id.to_owned(),
                    frame: Some(frame),
                    starts_trajectory: summary.frames == 1,
                })
                .await
                .is_ok();
            // A consumer that hung up has failed; its own call reports why.
            if !(to_mapping_ok && to_memory_ok && to_record_ok) {
                break;
            }
        }
        Ok::<_, EpisodeError>(summary)
    };

    let integrate = async {
        let mapping_error = |e| EpisodeError::new(Stage::Mapping, e);
        let mut acks = mapping
            .integrate(Box::pin(ReceiverStream::new(mapping_frames)))
            .await
            .map_err(mapping_error)?;
        let mut totals = (None, 0.0, 0.0);
        while let Some(ack) = acks.next().await {
            let ack = ack.map_err(mapping_error)?;
            totals.0 = ack.counts;
            totals.1 += ack.integrate_ms;
            totals.2 += ack.update_ms;
        }
        Ok::<_, EpisodeError>(totals)
    };

    let remember = async {
        memory
            .add_frames(Box::pin(ReceiverStream::new(memory_frames)))
            .await
            .map_err(|e| EpisodeError::new(Stage::Memory, e))
    };

    let record = async {
        recording
            .keep(record_frames)
            .await
            .map_err(|e| EpisodeError::record(e.to_string()))
    };

    let (mut summary, (counts, integrate_ms, update_ms), memory, kept) =
        tokio::try_join!(feed, integrate, remember, record)?;
    summary.kept = kept;
    summary.counts = counts;
    summary.integrate_ms = integrate_ms;
    summary.update_ms = update_ms;
    summary.memory = memory;
    Ok(summary)
}

impl Episode {
    /// Opens the environment session and takes its look-around frames.
    pub(super) async fn reset(&mut self) -> Result<(), EpisodeError> {
        let started = Instant::now();
        let target = self.request.environment.clone().unwrap_or_default();
        let reset = ResetRequest {
            scene: target.scene,
            start_pose: target.start_pose,
            look_around_frames: self.params.look_around_frames,
            session_id: self.id.clone(),
        };
        // Recorded before the call: an episode cancelled while the session is being opened
        // still closes it (closing one that never opened is a harmless NOT_FOUND).
        self.state.environment_session = Some(self.id.clone());
        let frames = self
            .services
            .environment
            .reset(reset)
            .await
            .map_err(|e| EpisodeError::new(Stage::Environment, e))?;
        let mut reported_session = None;
        let mut start_source = String::new();
        let frames = frames.map(|item| {
            item.map(|response| {
                if !response.session_id.is_empty() {
                    reported_session = Some(response.session_id);
                }
                if !response.start_source.is_empty() {
                    start_source = response.start_source;
                }
                EnvironmentFrame {
                    frame: response.frame.unwrap_or_default(),
                    distance_m: 0.0,
                    floor_z_m: response.floor_z_m,
                }
            })
        });
        let taken = self.take_frames(frames, "reset", started).await;
        if reported_session.is_some() {
            self.state.environment_session = reported_session;
        }
        self.state.start_source = start_source;
        taken.map(|_| ())
    }

    /// Streams an environment's frames into mapping and memory and books what they did:
    /// map sizes, distance walked, integration time, and the stage's latency since `started`.
    pub(super) async fn take_frames(
        &mut self,
        frames: impl Stream<Item = EnvironmentItem>,
        latency: &'static str,
        started: Instant,
    ) -> Result<FanoutSummary, EpisodeError> {
        let mut summary = fan_out(
            frames,
            self.services.perception.as_ref(),
            self.services.mapping.as_ref(),
            self.services.memory.as_ref(),
            &self.id,
            FrameRecording {
                record: &self.record,
                first_sequence: self.state.frames_delivered,
                planning_steps: self.state.planning_steps,
            },
        )
        .await?;
        self.state.frames_delivered += u64::from(summary.frames);
        self.state.frames_kept.append(&mut summary.kept);
        if summary.counts.is_some() {
            self.state.last_counts = summary.counts;
        }
        self.state.trajectory_length_m += summary.distance_m;
        let integrate = self.state.latencies.entry("mapping.integrate").or_default();
        integrate.0 += summary.integrate_ms + summary.update_ms;
        integrate.1 += summary.frames;
        if summary.segmented > 0 {
            let segment = self
                .state
                .latencies
                .entry("perception.segment")
                .or_default();
            segment.0 += summary.perception_ms;
            segment.1 += summary.segmented;
        }
        self.state.time(latency, started);
        Ok(summary)
    }
}
