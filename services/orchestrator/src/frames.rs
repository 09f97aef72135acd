//! Fans an environment frame stream out to mapping and memory concurrently, one gRPC stream
//! each, with bounded channels so a slow consumer slows the environment instead of queueing
//! frames. Frame payloads are `Bytes`, so the second copy of a frame is a reference count.

use std::pin::pin;

use grapheqa_proto::v1::{
    AddFramesRequest, AddFramesResponse, IntegrateRequest, MapCounts, SensorFrame,
    mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
};
use tokio::sync::mpsc;
use tokio_stream::{Stream, StreamExt as _, wrappers::ReceiverStream};
use tonic::{Status, transport::Channel};

use crate::episode::{EpisodeError, Stage};

/// Frames in flight per consumer before the environment is made to wait.
const IN_FLIGHT_FRAMES: usize = 4;

/// What one frame stream did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FanoutSummary {
    pub frames: u32,
    /// Ground-truth distance the environment reports for the stream, metres.
    pub distance_m: f64,
    /// Map sizes after the last frame.
    pub counts: Option<MapCounts>,
    /// Time mapping spent integrating and updating, summed over the frames, milliseconds.
    pub integrate_ms: f64,
    pub update_ms: f64,
    pub memory: AddFramesResponse,
}

/// One environment item: a frame and the distance travelled so far in this stream.
pub type EnvironmentItem = Result<(SensorFrame, f64), Status>;

/// Streams every frame of `frames` into the `session_id` sessions of mapping and memory and
/// waits until both have taken all of them.
pub async fn fan_out(
    frames: impl Stream<Item = EnvironmentItem>,
    mut mapping: MappingServiceClient<Channel>,
    mut memory: MemoryServiceClient<Channel>,
    session_id: &str,
) -> Result<FanoutSummary, EpisodeError> {
    let (to_mapping, mapping_frames) = mpsc::channel::<IntegrateRequest>(IN_FLIGHT_FRAMES);
    let (to_memory, memory_frames) = mpsc::channel::<AddFramesRequest>(IN_FLIGHT_FRAMES);

    let feed = async move {
        let mut frames = pin!(frames);
        let mut summary = FanoutSummary::default();
        while let Some(item) = frames.next().await {
            let (frame, distance_m) = item.map_err(|s| EpisodeError::new(Stage::Environment, s))?;
            summary.frames += 1;
            summary.distance_m = distance_m;
            let to_mapping_ok = to_mapping
                .send(IntegrateRequest {
                    session_id: session_id.to_owned(),
                    frame: Some(frame.clone()),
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
            if !(to_mapping_ok && to_memory_ok) {
                break;
            }
        }
        Ok::<_, EpisodeError>(summary)
    };

    let integrate = async {
        let mut acks = mapping
            .integrate(ReceiverStream::new(mapping_frames))
            .await
            .map_err(|s| EpisodeError::new(Stage::Mapping, s))?
            .into_inner();
        let mut totals = (None, 0.0, 0.0);
        while let Some(ack) = acks
            .message()
            .await
            .map_err(|s| EpisodeError::new(Stage::Mapping, s))?
        {
            totals.0 = ack.counts;
            totals.1 += ack.integrate_ms;
            totals.2 += ack.update_ms;
        }
        Ok::<_, EpisodeError>(totals)
    };

    let remember = async {
        memory
            .add_frames(ReceiverStream::new(memory_frames))
            .await
            .map(tonic::Response::into_inner)
            .map_err(|s| EpisodeError::new(Stage::Memory, s))
    };

    let (mut summary, (counts, integrate_ms, update_ms), memory) =
        tokio::try_join!(feed, integrate, remember)?;
    summary.counts = counts;
    summary.integrate_ms = integrate_ms;
    summary.update_ms = update_ms;
    summary.memory = memory;
    Ok(summary)
}
