//! The cross-service tests: real servers on loopback ports, real clients; one module per area
//! (the list in README.md), one binary.

mod episode;
mod eval;
mod foundation;
mod fuzz;
mod hardening;
mod in_process;
mod mapping;
mod memory;
mod perception;
mod placement;
mod planner;
mod security;
mod sessions;
mod sim;
mod storeys;
mod variants;
