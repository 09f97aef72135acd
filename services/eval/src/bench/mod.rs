//! Developer benchmarks behind `grapheqa bench`: each runs one stage on generated data and
//! returns the table the command prints. Speed figures compare against a peer in the same run
//! (one thread against all, gzip off against on), never against a fixed number; accuracy
//! checks of whole episodes ([`episodes`]) say which case failed, and why.

pub mod episodes;
pub mod render;
pub mod wire;
