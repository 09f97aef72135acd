//! Environment sessions: open a house, validate the poses an agent asks for against the ground
//! truth before moving, and hand back what to render. [`crate::service`] decodes the requests
//! and streams the frames.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use glam::Vec2;
use grapheqa_core::{SessionError, SessionStore, lock};
use grapheqa_proto::Caller;

use crate::camera::BasePose;
use crate::freespace::look_around;
use crate::house::House;
use crate::render::Renderer;
use crate::{SimConfig, SimError};

/// Which house a session explores: a storey of a seed's building, or a saved house (whose
/// storey must be the one asked for).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Scene {
    Seed { seed: u64, floor: u32 },
    Json { json: String, floor: u32 },
}

/// Everything the environment service answers with an error, naming the field or id at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum EnvironmentError {
    #[error("{0}")]
    Invalid(#[from] SimError),
    #[error("{field}: pose ({x:.2}, {y:.2}) {reason}")]
    Blocked {
        field: String,
        x: f32,
        y: f32,
        reason: String,
    },
    /// `poses[index]` of an `Execute` cannot be walked to; `reason` (whose message names the
    /// field) says why. The poses before it can.
    #[error("{reason}")]
    PoseRefused {
        index: usize,
        reason: Box<EnvironmentError>,
    },
    #[error(transparent)]
    Session(#[from] SessionError),
    #[error("poses has {given} entries, more than the {max} allowed per call")]
    TooManyPoses { given: usize, max: usize },
    /// A request field is missing or asks for what the simulator does not have.
    #[error("{field} {reason}")]
    Request { field: String, reason: String },
    /// The simulator itself failed (a rendering task panicked).
    #[error("{0}")]
    Internal(String),
}

impl EnvironmentError {
    /// A bad request field.
    pub(crate) fn request(field: &str, reason: impl Into<String>) -> Self {
        Self::Request {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

/// A house with its renderer, shared by the sessions in it.
#[derive(Debug)]
pub(crate) struct World {
    pub(crate) house: House,
    pub(crate) renderer: Renderer,
}

#[derive(Debug)]
struct Session {
    world: Arc<World>,
    pose: BasePose,
    next_frame: u64,
}

/// Frames to render for one call: the poses in order, the first frame's session index, and the
/// ground-truth distance travelled up to and including each pose.
#[derive(Debug)]
pub(crate) struct RenderJob {
    pub(crate) session_id: String,
    pub(crate) world: Arc<World>,
    pub(crate) first_frame: u64,
    pub(crate) poses: Vec<BasePose>,
    pub(crate) distance_m: Vec<f64>,
}

/// Every open session of one server.
#[derive(Debug)]
pub(crate) struct Sessions {
    config: SimConfig,
    sessions: SessionStore<Session>,
    next_id: Mutex<u64>,
}

/// Spacing of collision checks along a step between poses, metres.
const SEGMENT_CHECK_M: f32 = 0.05;

impl Sessions {
    pub(crate) fn new(config: SimConfig) -> Self {
        let limits = config.sessions.limits();
        Self {
            config,
            sessions: SessionStore::new("environment", limits),
            next_id: Mutex::new(0),
        }
    }

    pub(crate) fn config(&self) -> &SimConfig {
        &self.config
    }

    /// Opens (or reopens) a session in `scene` at `start` (or the house's first coverage
    /// viewpoint) and plans the look-around turn; a session closed since `requested_at` (the
    /// caller gave up while its house was being built) is not opened.
    pub(crate) fn reset(
        &self,
        caller: &Caller,
        scene: Scene,
        start: Option<BasePose>,
        look_around_frames: u32,
        session_id: Option<String>,
        requested_at: Instant,
    ) -> Result<RenderJob, EnvironmentError> {
        let house = match scene {
            Scene::Seed { seed, floor } => {
                if floor >= self.config.house.floors {
                    return Err(EnvironmentError::request(
                        "scene.floor",
                        format!(
                            "is {floor}: this simulator's houses have {} floor(s) (sim.house.floors)",
                            self.config.house.floors
                        ),
                    ));
                }
                House::generate_storey(seed, floor, &self.config.house)
            }
            Scene::Json { json, floor } => {
                let house = House::from_json(&json)?;
                if house.floor != floor {
                    return Err(EnvironmentError::request(
                        "scene.floor",
                        format!("is {floor}, but house_json is floor {}", house.floor),
                    ));
                }
                house
            }
        };
        let start = match start {
            Some(pose) => {
                self.check_pose(&house, pose, "start_pose")?;
                pose
            }
            None => house.coverage_route().first().copied().ok_or_else(|| {
                EnvironmentError::Invalid(SimError::HouseJson(
                    "the house has no free floor to start on".into(),
                ))
            })?,
        };
        let renderer = Renderer::new(&house, self.config.camera.clone())?;
        let world = Arc::new(World { house, renderer });
        let turns = if look_around_frames == 0 {
            crate::LOOK_AROUND_FRAMES
        } else {
            look_around_frames.min(360)
        };
        let id = match session_id {
            Some(id) => id,
            None => {
                let mut next = lock(&self.next_id);
                *next += 1;
                format!("sim-{}", *next)
            }
        };
        let mut poses = vec![start];
        // The turn ends where it began, facing the start yaw.
        poses.extend(
            look_around(start, turns as usize)
                .into_iter()
                .take((turns as usize).saturating_sub(1)),
        );
        let frames = poses.len() as u64;
        self.sessions.insert(
            caller,
            &id,
            requested_at,
            Session {
                world: world.clone(),
                pose: start,
                next_frame: frames,
            },
        )?;
        Ok(RenderJob {
            session_id: id,
            world,
            first_frame: 0,
            distance_m: vec![0.0; poses.len()],
            poses,
        })
    }

    /// Validates every pose (inside the house, clear of walls and furniture, and reachable by
    /// a straight step from the one before) and only then moves the session to the last.
    pub(crate) fn execute(
        &self,
        caller: &Caller,
        session_id: &str,
        poses: &[Result<BasePose, SimError>],
    ) -> Result<RenderJob, EnvironmentError> {
        if poses.len() > self.config.max_poses_per_execute {
            return Err(EnvironmentError::TooManyPoses {
                given: poses.len(),
                max: self.config.max_poses_per_execute,
            });
        }
        let session = self.sessions.get(caller, session_id)?;
        let (world, mut at, first_frame) = {
            let s = self.sessions.lock(session_id, &session)?;
            (s.world.clone(), s.pose, s.next_frame)
        };
        let mut checked = Vec::with_capacity(poses.len());
        let mut distance_m = Vec::with_capacity(poses.len());
        let mut travelled = 0.0_f64;
        for (i, pose) in poses.iter().enumerate() {
            let field = format!("poses[{i}]");
            let refused = |reason: EnvironmentError| EnvironmentError::PoseRefused {
                index: i,
                reason: Box::new(reason),
            };
            let pose = pose.clone().map_err(|e| refused(e.into()))?;
            self.check_pose(&world.house, pose, &field)
                .map_err(refused)?;
            check_step(&world.house, at.position(), pose.position(), &field).map_err(refused)?;
            travelled += f64::from(at.position().distance(pose.position()));
            distance_m.push(travelled);
            checked.push(pose);
            at = pose;
        }
        // A concurrent Reset of the same id replaced the session: refuse rather than mix houses.
        if !self.sessions.is_current(caller, session_id, &session) {
            return Err(SessionError::Unknown {
                kind: "environment",
                session_id: session_id.into(),
            }
            .into());
        }
        let mut s = self.sessions.lock(session_id, &session)?;
        s.pose = at;
        s.next_frame = first_frame + checked.len() as u64;
        Ok(RenderJob {
            session_id: session_id.into(),
            world,
            first_frame,
            poses: checked,
            distance_m,
        })
    }

    pub(crate) fn close(&self, caller: &Caller, session_id: &str) -> Result<(), EnvironmentError> {
        Ok(self.sessions.remove(caller, session_id)?)
    }

    fn check_pose(
        &self,
        house: &House,
        pose: BasePose,
        field: &str,
    ) -> Result<(), EnvironmentError> {
        let p = pose.position();
        match blocked_reason(house, p, self.config.agent_radius_m) {
            Some(reason) => Err(EnvironmentError::Blocked {
                field: field.into(),
                x: p.x,
                y: p.y,
                reason,
            }),
            None => Ok(()),
        }
    }
}

/// Why the agent's base, a disc of `agent_radius_m`, cannot stand at `p` on `house`'s storey:
/// outside the house, in a wall, or within the radius of a wall, the stairs or furniture
/// ([`House::clearance_m`]); `None` when it can. The one check of every start and pose the
/// environment is given, which the question generator runs on the starts it emits too.
pub(crate) fn blocked_reason(house: &House, p: Vec2, agent_radius_m: f32) -> Option<String> {
    if !house.is_inside(p) {
        let (lo, hi) = house.bounds_xy();
        let in_footprint = p.cmpge(lo).all() && p.cmple(hi).all();
        return Some(
            if in_footprint {
                "collides with a wall"
            } else {
                "is outside the house"
            }
            .into(),
        );
    }
    (house.clearance_m(p) <= agent_radius_m)
        .then(|| format!("collides with a wall or furniture (agent radius {agent_radius_m} m)"))
}

/// A straight step must not pass through a wall or an object (teleports through walls).
fn check_step(house: &House, from: Vec2, to: Vec2, field: &str) -> Result<(), EnvironmentError> {
    let steps = (from.distance(to) / SEGMENT_CHECK_M).ceil() as usize;
    for k in 1..steps {
        let p = from.lerp(to, k as f32 / steps as f32);
        if house.clearance_m(p) <= 0.0 {
            return Err(EnvironmentError::Blocked {
                field: field.into(),
                x: to.x,
                y: to.y,
                reason: format!(
                    "cannot be reached in a straight step: the way passes through ({:.2}, {:.2})",
                    p.x, p.y
                ),
            });
        }
    }
    Ok(())
}
