//! The library half of the `grapheqa` command: how each service is built from its
//! configuration ([`services`]) and how all of them run in one process on loopback ports
//! ([`stack`]), benchmarks ([`benchmark`]), shared by `grapheqa serve`, `ask`, `demo` and the cross-service tests.

pub mod benchmark;
pub mod client;
pub mod reference;
pub mod services;
pub mod stack;
