//! Compiles `grapheqa/v1/*.proto` with protox (pure Rust, no `protoc`) and writes the encoded
//! file descriptor set next to the generated code, for server reflection.

use std::{env, error::Error, fs, path::PathBuf};

use protox::prost::Message as _;

fn main() -> Result<(), Box<dyn Error>> {
    let proto_dir = PathBuf::from("grapheqa/v1");
    println!("cargo:rerun-if-changed={}", proto_dir.display());
    let mut protos: Vec<PathBuf> = fs::read_dir(&proto_dir)?
        .map(|entry| entry.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    protos.retain(|p| p.extension().is_some_and(|ext| ext == "proto"));
    protos.sort();

    let descriptors = protox::compile(&protos, ["."])?;
    let out_dir = PathBuf::from(env::var("OUT_DIR")?);
    let encoded = descriptors.encode_to_vec();
    fs::write(out_dir.join("grapheqa_descriptor.bin"), &encoded)?;
    // Canonical protobuf JSON (serde) for episode records, result files and other languages.
    pbjson_build::Builder::new()
        .register_descriptors(&encoded)?
        .build(&[".grapheqa"])?;
    // `bytes` fields become `bytes::Bytes`: the orchestrator fans each frame out to mapping and
    // memory, and a clone of a 3 MB frame must be a reference-count bump, not a copy.
    tonic_prost_build::configure()
        .bytes(".")
        .compile_fds(descriptors)?;
    Ok(())
}
