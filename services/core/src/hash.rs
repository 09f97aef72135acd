//! A hash for seeds and fingerprints that must come out the same on every machine.

/// A 64-bit FNV-1a hash: stable across platforms and Rust versions, unlike `DefaultHasher`, so
/// a seed derived from it reproduces a random walk on any machine, and a fingerprint taken
/// from it names the same configuration everywhere.
pub fn stable_hash(parts: &[&[u8]]) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325_u64;
    for part in parts {
        for byte in part.iter().chain(&[0xff]) {
            hash ^= u64::from(*byte);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    }
    hash
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hash_is_stable_and_separates_parts() {
        // FNV-1a of the empty input is its offset basis; fixed values guard against changes.
        assert_eq!(stable_hash(&[]), 0xcbf2_9ce4_8422_2325);
        assert_eq!(stable_hash(&[b"ep-1"]), stable_hash(&[b"ep-1"]));
        assert_ne!(stable_hash(&[b"ab", b"c"]), stable_hash(&[b"a", b"bc"]));
        assert_ne!(stable_hash(&[b"ep-1"]), stable_hash(&[b"ep-2"]));
    }
}
