//! Developer benchmarks behind `grapheqa bench`: each runs one stage on generated data and
//! returns the table the command prints. Speed figures compare against a peer in the same run
//! (one thread against all, gzip off against on), never against a fixed number.

pub mod render;
pub mod wire;
