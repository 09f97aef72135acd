//! Test support for every test that needs real servers: [`TestServer`] (one service set on a
//! loopback port), [`Stack`] (every service on its own port, built as `grapheqa serve` builds
//! them), [`MockVlm`] (the planner's mock model API: a real HTTP server, canned or scripted),
//! the sensor [`frames`] they are fed, and [`environment::SimProxy`] (the simulator behind a
//! test's hook on every walk). It sits at the top of the workspace: no crate depends on it.

pub mod environment;
pub mod frames;
pub mod requests;
mod server;
mod stack;

pub use grapheqa_planner::mock_vlm::{self as vlm, MockVlm};
pub use server::TestServer;
pub use stack::{Stack, comparison_config};
