//! The gRPC contracts of GraphEQA-rs: package `grapheqa.v1`, generated from `proto/grapheqa/v1`
//! into the committed `src/generated/` by `cargo run -p grapheqa-proto-codegen --features generate`.
//!
//! Entry points: the message and service types in [`v1`] (with serde in the canonical protobuf
//! JSON mapping), the one error model [`ServiceError`] (a code, a message and a typed
//! [`ErrorDetail`] carried as gRPC status details), the wire ↔ glam conversions in
//! [`geometry`], the encoded [`FILE_DESCRIPTOR_SET`] for server reflection, and
//! [`MessageLimits`] to give every generated server and client the project's message size
//! limit ([`MAX_MESSAGE_BYTES`]), [`AcceptGzip`] for gzip on every server, and the
//! [`Caller`] a server's auth layer identified.
//! [`service`] holds one trait per service the orchestrator calls (`Mapping`, `Memory`,
//! `Planner`, `Environment`, `Perception`).

pub mod geometry;

mod caller;
mod error;
pub mod service;

pub use caller::Caller;
pub use error::{ERROR_DOMAIN, ErrorCode, ErrorDetail, ServiceError, quoted};

/// Generated messages, servers (`*_server`) and clients (`*_client`) of `grapheqa.v1`.
#[allow(
    missing_debug_implementations,
    unreachable_pub,
    unused_qualifications,
    clippy::all,
    clippy::pedantic
)]
pub mod v1 {
    include!("generated/grapheqa.v1.rs");
    include!("generated/grapheqa.v1.serde.rs");
}

/// The encoded `FileDescriptorSet` of every `grapheqa.v1` file, for server reflection.
pub const FILE_DESCRIPTOR_SET: &[u8] = include_bytes!("generated/grapheqa_descriptor.bin");

/// Largest encoded message a server or client accepts or sends: 16 MiB, so full-resolution
/// RGB-D-semantic frames (640×480 RGB + f32 depth + u32 ids ≈ 3.4 MB) and scene-graph
/// snapshots pass, where tonic's default is 4 MiB.
pub const MAX_MESSAGE_BYTES: usize = 16 * 1024 * 1024;

/// Sets the decode and encode size limits on a generated server or client.
pub trait MessageLimits {
    /// Returns `self` accepting and sending messages up to `max_bytes`.
    #[must_use]
    fn with_message_limits(self, max_bytes: usize) -> Self;
}

/// Makes a generated server take gzip-compressed requests and gzip its responses to clients
/// that accept gzip (a 640×480 frame is ~3.3 MB raw, a fraction of that compressed); a client
/// that does not ask for gzip is answered uncompressed.
pub trait AcceptGzip {
    #[must_use]
    fn accepting_gzip(self) -> Self;
}

macro_rules! impl_message_limits {
    (servers: $($server:ident :: $sty:ident),+ ; clients: $($client:ident :: $cty:ident),+ $(,)?) => {
        $(
            impl<T> MessageLimits for v1::$server::$sty<T> {
                fn with_message_limits(self, max_bytes: usize) -> Self {
                    self.max_decoding_message_size(max_bytes)
                        .max_encoding_message_size(max_bytes)
                }
            }

            impl<T> AcceptGzip for v1::$server::$sty<T> {
                fn accepting_gzip(self) -> Self {
                    use tonic::codec::CompressionEncoding::Gzip;
                    self.accept_compressed(Gzip).send_compressed(Gzip)
                }
            }
        )+
        $(
            impl MessageLimits for v1::$client::$cty<tonic::transport::Channel> {
                fn with_message_limits(self, max_bytes: usize) -> Self {
                    self.max_decoding_message_size(max_bytes)
                        .max_encoding_message_size(max_bytes)
                }
            }
        )+
    };
}

impl_message_limits!(
    servers:
    environment_service_server::EnvironmentServiceServer,
    mapping_service_server::MappingServiceServer,
    memory_service_server::MemoryServiceServer,
    perception_service_server::PerceptionServiceServer,
    planner_service_server::PlannerServiceServer,
    orchestrator_service_server::OrchestratorServiceServer;
    clients:
    environment_service_client::EnvironmentServiceClient,
    mapping_service_client::MappingServiceClient,
    memory_service_client::MemoryServiceClient,
    perception_service_client::PerceptionServiceClient,
    planner_service_client::PlannerServiceClient,
    orchestrator_service_client::OrchestratorServiceClient,
);

#[cfg(test)]
mod tests {
    use std::path::Path;

    use grapheqa_proto_codegen as codegen;

    use super::v1;

    #[test]
    fn the_generated_code_is_made_from_these_proto_files() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let files = codegen::proto_files(root).unwrap();
        assert!(files.len() >= 9, "{files:?}");
        assert_eq!(
            codegen::checksum(&files).unwrap(),
            include_str!("generated/proto.crc32").trim(),
            "a .proto changed since src/generated/ was made: \
             cargo run -p grapheqa-proto-codegen --features generate"
        );
    }

    #[test]
    fn messages_round_trip_through_canonical_json() {
        let frame = v1::SensorFrame {
            index: 3,
            rgb: Some(v1::RgbImage {
                width: 1,
                height: 1,
                data: vec![1, 2, 3].into(),
            }),
            ..Default::default()
        };
        let json = serde_json::to_string(&frame).unwrap();
        // Protobuf JSON: camelCase names, u64 as a string, bytes as base64.
        assert!(json.contains(r#""index":"3""#), "{json}");
        assert!(json.contains(r#""data":"AQID""#), "{json}");
        let back: v1::SensorFrame = serde_json::from_str(&json).unwrap();
        assert_eq!(back, frame);
    }
}
