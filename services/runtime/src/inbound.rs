//! Client streams at a server edge. The service traits take the caller's messages as an
//! infallible [`MessageStream`]; a gRPC client stream can also break (a message over the size
//! limit, a reset connection). [`inbound_messages`] ends the messages there and keeps the
//! status, so the edge answers with it as the stream's error, as if it had read the stream
//! itself.

use std::sync::{Arc, Mutex, PoisonError};

use grapheqa_proto::service::MessageStream;
use tokio_stream::StreamExt as _;
use tonic::{Status, Streaming};

/// The transport error that ended a client stream early, once it has.
#[derive(Debug, Clone, Default)]
pub struct InboundFault(Arc<Mutex<Option<Status>>>);

impl InboundFault {
    /// The error that ended the stream, if one did (taken: later calls return `None`).
    pub fn take(&self) -> Option<Status> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner).take()
    }

    fn set(&self, status: Status) {
        *self.0.lock().unwrap_or_else(PoisonError::into_inner) = Some(status);
    }
}

/// The messages of `stream` up to its end or its first error, and where that error is kept.
pub fn inbound_messages<T: Send + 'static>(
    stream: Streaming<T>,
) -> (MessageStream<T>, InboundFault) {
    let fault = InboundFault::default();
    let keep = fault.clone();
    let messages = stream.map_while(move |item| match item {
        Ok(message) => Some(message),
        Err(status) => {
            keep.set(status);
            None
        }
    });
    (Box::pin(messages), fault)
}
