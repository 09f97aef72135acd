//! What grapheqa-proto's committed `src/generated/` was made from: the `.proto` files of
//! `proto/grapheqa/v1` and their CRC-32, which `src/generated/proto.crc32` records. Generating
//! in a build script compiled protox, prost-build, tonic-build and two versions of prettyplease
//! on every clean build (about a tenth of a clean test build's CPU); grapheqa-proto's tests compare
//! the checksum instead, so an edited `.proto` without regenerated code fails them.

use std::{
    fs, io,
    path::{Path, PathBuf},
};

/// The `.proto` files of `grapheqa/v1` under grapheqa-proto's root, sorted by name.
///
/// # Errors
/// When the directory or an entry of it cannot be read.
pub fn proto_files(proto_root: &Path) -> io::Result<Vec<PathBuf>> {
    let mut protos: Vec<PathBuf> = fs::read_dir(proto_root.join("grapheqa/v1"))?
        .map(|entry| entry.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    protos.retain(|p| p.extension().is_some_and(|ext| ext == "proto"));
    protos.sort();
    Ok(protos)
}

/// CRC-32 of the files' names and bytes, in order, as 8 hex digits: a rename changes it too.
///
/// # Errors
/// When a file cannot be read.
pub fn checksum(files: &[PathBuf]) -> io::Result<String> {
    let mut hasher = crc32fast::Hasher::new();
    for file in files {
        let name = file.file_name().unwrap_or_default().as_encoded_bytes();
        hasher.update(name);
        hasher.update(&[0]);
        hasher.update(&fs::read(file)?);
    }
    Ok(format!("{:08x}", hasher.finalize()))
}
