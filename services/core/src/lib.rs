//! The small core below the services: what mapping, memory, the scene graph, the planner and
//! the simulator all read, written once. No gRPC, no I/O; each module is one shared idea.

pub mod vocabulary;
