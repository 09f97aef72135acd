//! The memory service in this process: [`LocalMemory`] implements
//! [`grapheqa_proto::service::Memory`] over the [`MemoryStore`], running scoring and encoding
//! (CPU-bound) on blocking threads. The gRPC edge ([`crate::server`]) and in-process callers
//! both go through it, so each request is handled one way.

use std::sync::Arc;

use grapheqa_proto::service::{Memory, MessageStream, async_trait};
use grapheqa_proto::v1::{
    AddFramesRequest, AddFramesResponse, DeleteMemorySessionRequest, TopKRequest, TopKResponse,
};
use grapheqa_proto::{Caller, ErrorCode, ServiceError};
use tokio_stream::StreamExt as _;

use crate::{MemoryConfig, MemoryError, store::MemoryStore};

/// The memory service without gRPC, seen as one caller's (anonymous in-process; the gRPC
/// edge takes [`Self::for_caller`] per request). Cloning is cheap (the sessions are shared).
#[derive(Debug, Clone)]
pub struct LocalMemory {
    store: Arc<MemoryStore>,
    caller: Caller,
}

impl LocalMemory {
    /// The service for `config`. Fails when the configured SigLIP model or ONNX Runtime cannot
    /// be loaded.
    pub fn new(config: &MemoryConfig) -> Result<Self, MemoryError> {
        Ok(Self {
            store: Arc::new(MemoryStore::new(config.clone())?),
            caller: Caller::anonymous(),
        })
    }

    /// The same sessions as `caller` sees them: only its own, counted against its quota.
    pub fn for_caller(&self, caller: Caller) -> Self {
        Self {
            store: self.store.clone(),
            caller,
        }
    }

    /// The scorer's config name.
    pub fn scorer_name(&self) -> &'static str {
        self.store.scorer_name()
    }

    /// The caller's live session ids, sorted.
    pub fn list_sessions(&self) -> Vec<String> {
        self.store.list(&self.caller)
    }

    /// Runs `work` for this caller on the blocking pool.
    async fn blocking<T: Send + 'static>(
        &self,
        work: impl FnOnce(&MemoryStore, &Caller) -> Result<T, MemoryError> + Send + 'static,
    ) -> Result<T, ServiceError> {
        let (store, caller) = (self.store.clone(), self.caller.clone());
        tokio::task::spawn_blocking(move || work(&store, &caller))
            .await
            .map_err(|e| ServiceError::internal(format!("memory worker failed: {e}")))?
            .map_err(ServiceError::from)
    }
}

/// What a failed stream kept: the messages before the failing one stay applied (a stream is
/// one trajectory, applied as it arrives), so the error says how many, for the caller to resume
/// or start over.
fn applied_before(position: u32, summary: &AddFramesResponse) -> String {
    format!(
        "the {position} messages before it were applied ({} frames kept), the rest of the stream was not read",
        summary.kept
    )
}

#[async_trait]
impl Memory for LocalMemory {
    async fn add_frames(
        &self,
        mut frames: MessageStream<AddFramesRequest>,
    ) -> Result<AddFramesResponse, ServiceError> {
        // Every message of the stream counts as begun now, so a session deleted while the
        // stream is still arriving stays deleted.
        let began = std::time::Instant::now();
        let mut summary = AddFramesResponse::default();
        let mut session_id: Option<String> = None;
        let mut position = 0u32;
        while let Some(message) = frames.next().await {
            match &session_id {
                Some(id) if *id != message.session_id => {
                    return Err(ServiceError::new(
                        ErrorCode::InvalidArgument,
                        format!(
                            "session_id: message {position} of the stream names {:?}, but the \
                             stream started with {id:?}; one stream feeds one session; {}",
                            message.session_id,
                            applied_before(position, &summary)
                        ),
                    ));
                }
                Some(_) => {}
                None => session_id = Some(message.session_id.clone()),
            }
            let before = summary;
            summary = self
                .blocking(move |store, caller| {
                    let mut summary = before;
                    store
                        .add_frame(
                            caller,
                            &message.session_id,
                            began,
                            message.frame.as_ref(),
                            message.starts_trajectory,
                            &mut summary,
                        )
                        .map(|()| summary)
                })
                .await
                .map_err(|e| {
                    let message = format!(
                        "message {position}: {}; {}",
                        e.message(),
                        applied_before(position, &before)
                    );
                    e.with_message(message)
                })?;
            position += 1;
        }
        let Some(session_id) = session_id else {
            return Err(ServiceError::new(
                ErrorCode::InvalidArgument,
                "the AddFrames stream carried no messages",
            ));
        };
        self.blocking(move |store, caller| store.finish_stream(caller, &session_id))
            .await?;
        Ok(summary)
    }

    async fn top_k(&self, request: TopKRequest) -> Result<TopKResponse, ServiceError> {
        self.blocking(move |store, caller| store.top_k(caller, &request))
            .await
    }

    async fn delete_memory_session(
        &self,
        request: DeleteMemorySessionRequest,
    ) -> Result<(), ServiceError> {
        Ok(self.store.delete(&self.caller, &request.session_id)?)
    }

    async fn list_memory_sessions(&self) -> Result<Vec<String>, ServiceError> {
        Ok(self.list_sessions())
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::ErrorDetail;
    use grapheqa_proto::v1::{ImageLayout, Task};

    use super::*;
    use crate::BufferConfig;
    use crate::frame::tests::frame_message;

    fn memory() -> LocalMemory {
        LocalMemory::new(&MemoryConfig {
            buffer: BufferConfig {
                sample_every_n_frames: 1,
                ..BufferConfig::default()
            },
            ..MemoryConfig::default()
        })
        .unwrap()
    }

    /// One frame per label, a metre apart, in session `session_id`.
    fn frames(session_id: &str, labels: &[&str]) -> MessageStream<AddFramesRequest> {
        let messages: Vec<AddFramesRequest> = labels
            .iter()
            .enumerate()
            .map(|(index, label)| AddFramesRequest {
                session_id: session_id.into(),
                frame: Some(frame_message(
                    index as u64,
                    8,
                    6,
                    [100, 100, 100],
                    index as f64,
                    0.0,
                    Some(label),
                )),
                starts_trajectory: index == 0,
            })
            .collect();
        Box::pin(tokio_stream::iter(messages))
    }

    fn top_k_request(session_id: &str, question: &str) -> TopKRequest {
        TopKRequest {
            session_id: session_id.into(),
            task: Some(Task {
                question: question.into(),
                ..Task::default()
            }),
            k: 1,
            layout: ImageLayout::Separate as i32,
        }
    }

    #[tokio::test]
    async fn frames_added_through_the_trait_are_ranked_for_the_question() {
        let local = memory();
        let memory: &dyn Memory = &local;
        let summary = memory
            .add_frames(frames("ep", &["bed", "sofa", "sink"]))
            .await
            .unwrap();
        assert_eq!((summary.received, summary.kept), (3, 3));

        let top = memory
            .top_k(top_k_request("ep", "Where is the sofa?"))
            .await
            .unwrap();
        let ranked: Vec<u64> = top.frames.iter().map(|f| f.frame_index).collect();
        assert_eq!(ranked, [1], "the one frame that shows a sofa");
        assert_eq!(top.current_view.unwrap().frame_index, 2);

        memory
            .delete_memory_session(DeleteMemorySessionRequest {
                session_id: "ep".into(),
            })
            .await
            .unwrap();
        assert!(local.list_sessions().is_empty());
    }

    #[tokio::test]
    async fn an_unknown_session_is_not_found_and_a_stream_feeds_one_session() {
        let memory: &dyn Memory = &memory();
        let error = memory
            .top_k(top_k_request("nowhere", "Where is the sofa?"))
            .await
            .unwrap_err();
        assert_eq!(error.code(), ErrorCode::NotFound, "{error}");
        assert_eq!(
            error.detail(),
            Some(&ErrorDetail::SessionNotFound {
                session_id: "nowhere".into()
            })
        );

        let mixed = frames("a", &["bed"]).chain(frames("b", &["sofa"]));
        let error = memory.add_frames(Box::pin(mixed)).await.unwrap_err();
        assert_eq!(error.code(), ErrorCode::InvalidArgument);
        assert!(
            error.message().starts_with("session_id: message 1")
                && error.message().ends_with(
                    "the 1 messages before it were applied (1 frames kept), the rest of the stream was not read"
                ),
            "{error}"
        );
        // The message before the failing one stays applied, as the error said.
        let kept = memory
            .top_k(top_k_request("a", "Where is the bed?"))
            .await
            .unwrap();
        assert!(kept.current_view.is_some(), "{kept:?}");
        let error = memory
            .add_frames(Box::pin(tokio_stream::empty()))
            .await
            .unwrap_err();
        assert_eq!(error.message(), "the AddFrames stream carried no messages");
    }
}
