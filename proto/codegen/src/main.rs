//! Regenerates grapheqa-proto's `src/generated/` from `proto/grapheqa/v1/*.proto` with protox
//! (pure Rust, no `protoc`): the messages, servers and clients (tonic-prost-build), their
//! canonical protobuf JSON for records and other languages (pbjson-build), the encoded
//! descriptor set for server reflection, and the checksum of the inputs that grapheqa-proto's
//! tests compare. Run after editing a `.proto`:
//!
//!     cargo run -p grapheqa-proto-codegen --features generate

#![allow(
    clippy::print_stdout,
    reason = "a developer command says what it wrote"
)]

use std::{error::Error, fs, path::Path};

use grapheqa_proto_codegen::{checksum, proto_files};
use protox::prost::Message as _;

fn main() -> Result<(), Box<dyn Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("the codegen crate lies in grapheqa-proto's directory")?;
    let out = root.join("src/generated");
    let protos = proto_files(root)?;
    let descriptors = protox::compile(&protos, [root])?;
    let encoded = descriptors.encode_to_vec();
    fs::write(out.join("grapheqa_descriptor.bin"), &encoded)?;
    pbjson_build::Builder::new()
        .out_dir(&out)
        .register_descriptors(&encoded)?
        .build(&[".grapheqa"])?;
    // `bytes` fields become `bytes::Bytes`: the orchestrator fans each frame out to mapping and
    // memory, and a clone of a 3 MB frame must be a reference-count bump, not a copy.
    tonic_prost_build::configure()
        .bytes(".")
        .out_dir(&out)
        .compile_fds(descriptors)?;
    fs::write(out.join("proto.crc32"), checksum(&protos)? + "\n")?;
    println!("wrote {} from {} files", out.display(), protos.len());
    Ok(())
}
