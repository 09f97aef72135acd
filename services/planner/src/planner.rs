//! One planning step and room labelling, whatever the backend: check the request, build the
//! prompt and the per-request schema, ask the backend, validate the reply, and on a bad reply
//! ask again with the validation error (bounded). After the last attempt the caller gets a typed
//! error, never an invented action.

use std::{
    collections::{BTreeSet, HashMap, VecDeque},
    sync::Mutex,
    time::Instant,
};

use grapheqa_proto::v1::{
    LabelRoomsRequest, LabelRoomsResponse, PlanRequest, PlanResponse, RoomLabel, Usage,
};

use crate::{
    anthropic::AnthropicClient,
    config::{BackendKind, PlannerConfig},
    error::{PlanError, ReplyError, SetupError},
    heuristic::Heuristic,
    http::Env,
    model::{Conversation, Model, Retry},
    openai::OpenAiClient,
    prompt::{self, Prompts},
    schema::{self, ActionSpace},
    validate,
};

/// The model name reported in [`Usage`] for the rule-based baseline.
pub const HEURISTIC_MODEL: &str = "heuristic-baseline";

/// MIME types accepted for images (what every backend can decode).
const IMAGE_TYPES: [&str; 2] = ["image/png", "image/jpeg"];

#[derive(Debug)]
enum Backend {
    Heuristic(Heuristic),
    Model(Box<Model>),
}

/// Room labels by object set, oldest evicted first.
#[derive(Debug, Default)]
struct LabelCache {
    labels: HashMap<String, Option<String>>,
    order: VecDeque<String>,
}

impl LabelCache {
    fn insert(&mut self, key: String, label: Option<String>, capacity: usize) {
        if self.labels.insert(key.clone(), label).is_none() {
            self.order.push_back(key);
        }
        while self.order.len() > capacity {
            if let Some(old) = self.order.pop_front() {
                self.labels.remove(&old);
            }
        }
    }
}

/// The planner: a backend, the prompts and the room-label cache. Shared by all requests.
#[derive(Debug)]
pub struct Planner {
    backend: Backend,
    prompts: Prompts,
    max_attempts: u32,
    max_enum_values: usize,
    room_labels: Vec<String>,
    cache_entries: usize,
    cache: Mutex<LabelCache>,
}

/// Accumulates [`Usage`] over the model calls of one request.
struct Meter {
    started: Instant,
    usage: Usage,
}

impl Meter {
    fn new() -> Self {
        Self {
            started: Instant::now(),
            usage: Usage::default(),
        }
    }

    fn add(&mut self, other: &Usage) {
        self.usage.prompt_tokens += other.prompt_tokens;
        self.usage.completion_tokens += other.completion_tokens;
        self.usage.attempts += other.attempts;
        if self.usage.model.is_empty() {
            self.usage.model.clone_from(&other.model);
        }
    }

    fn finish(mut self) -> Usage {
        self.usage.latency_ms = self.started.elapsed().as_secs_f64() * 1e3;
        self.usage
    }
}

impl Planner {
    /// Builds the configured backend (API keys from the process environment) and loads the
    /// prompts.
    pub fn new(config: &PlannerConfig) -> Result<Self, SetupError> {
        Self::with_env(config, &|name| std::env::var(name).ok())
    }

    /// [`Planner::new`] with API keys looked up through `env`.
    pub fn with_env(config: &PlannerConfig, env: &Env<'_>) -> Result<Self, SetupError> {
        let backend = match config.backend {
            BackendKind::Heuristic => Backend::Heuristic(Heuristic::new(config.heuristic.clone())),
            BackendKind::Openai => Backend::Model(Box::new(Model::OpenAi(OpenAiClient::new(
                &config.openai,
                &config.http,
                env,
            )?))),
            BackendKind::Anthropic => Backend::Model(Box::new(Model::Anthropic(
                AnthropicClient::new(&config.anthropic, &config.http, env)?,
            ))),
        };
        let prompts = match &config.prompts_dir {
            Some(dir) => Prompts::load(dir)?,
            None => Prompts::built_in(),
        };
        Ok(Self {
            backend,
            prompts,
            max_attempts: config.max_attempts,
            max_enum_values: config.max_enum_values,
            room_labels: config.room_labels.clone(),
            cache_entries: config.room_label_cache_entries,
            cache: Mutex::new(LabelCache::default()),
        })
    }

    /// Asks the model until a reply passes `check`, feeding each failure back.
    async fn converse<T>(
        &self,
        model: &Model,
        mut conversation: Conversation<'_>,
        check: impl Fn(&str) -> Result<T, String>,
    ) -> Result<(T, String, Usage), PlanError> {
        let mut usage = Usage::default();
        let mut last = ReplyError::Invalid("no attempt made".into());
        for attempt in 1..=self.max_attempts {
            let reply = model.complete(&conversation).await?;
            usage.prompt_tokens += reply.prompt_tokens;
            usage.completion_tokens += reply.completion_tokens;
            usage.attempts += reply.requests;
            usage.model.clone_from(&reply.model);
            let outcome = reply
                .status
                .clone()
                .and_then(|()| check(&reply.text).map_err(ReplyError::Invalid));
            match outcome {
                Ok(value) => return Ok((value, reply.text, usage)),
                Err(error) => {
                    tracing::warn!(
                        attempt,
                        max_attempts = self.max_attempts,
                        "model reply rejected: {error}"
                    );
                    conversation.retries.push(Retry {
                        reply: reply.text,
                        tool_use_id: reply.tool_use_id,
                        feedback: format!(
                            "Your reply was rejected: {error}. Reply again with one JSON object that \
                             follows the schema, using only the ids it offers."
                        ),
                    });
                    last = error;
                }
            }
        }
        Err(PlanError::NoValidReply {
            attempts: self.max_attempts,
            last,
        })
    }

    /// One planning step.
    pub async fn plan(&self, request: &PlanRequest) -> Result<PlanResponse, PlanError> {
        let mut meter = Meter::new();
        if request.question.trim().is_empty() {
            return Err(PlanError::invalid("question", "empty"));
        }
        for (i, choice) in request.choices.iter().enumerate() {
            if choice.trim().is_empty() {
                return Err(PlanError::invalid(format!("choices[{i}]"), "empty"));
            }
        }
        for (i, image) in request.images.iter().enumerate() {
            if !IMAGE_TYPES.contains(&image.mime_type.as_str()) {
                return Err(PlanError::invalid(
                    format!("images[{i}].mime_type"),
                    format!("{:?} is not one of {IMAGE_TYPES:?}", image.mime_type),
                ));
            }
            if image.data.is_empty() {
                return Err(PlanError::invalid(format!("images[{i}].data"), "empty"));
            }
        }
        let graph = request
            .scene_graph
            .as_ref()
            .ok_or_else(|| PlanError::invalid("scene_graph", "missing"))?;
        let space = ActionSpace::new(graph, &request.choices)?;
        let system = self.prompts.plan_system(!request.images.is_empty());
        let user = prompt::plan_user(request, graph);
        let prompt_text = format!("{system}\n\n{user}");
        let (decision, raw) = match &self.backend {
            Backend::Heuristic(heuristic) => {
                let raw = heuristic.plan(request, graph, &space);
                meter.add(&Usage {
                    attempts: 1,
                    model: HEURISTIC_MODEL.into(),
                    ..Usage::default()
                });
                // The baseline's reply goes through the same check as a model's.
                let decision =
                    validate::validate_plan(&raw, &space).map_err(|e| PlanError::NoValidReply {
                        attempts: 1,
                        last: ReplyError::Invalid(e),
                    })?;
                (decision, raw)
            }
            Backend::Model(model) => {
                let conversation = Conversation {
                    system,
                    user,
                    images: &request.images,
                    schema_name: "plan",
                    schema: schema::plan_schema(&space, self.max_enum_values).to_raw(),
                    retries: Vec::new(),
                };
                let (decision, raw, usage) = self
                    .converse(model, conversation, |text| {
                        validate::validate_plan(text, &space)
                    })
                    .await?;
                meter.add(&usage);
                (decision, raw)
            }
        };
        Ok(PlanResponse {
            decision: Some(decision),
            usage: Some(meter.finish()),
            raw_response: raw,
            prompt: prompt_text,
        })
    }

    /// Labels each room from its objects; rooms with no objects, or (heuristic) no object that
    /// is evidence for any allowed label, are left out of the response.
    pub async fn label_rooms(
        &self,
        request: &LabelRoomsRequest,
    ) -> Result<LabelRoomsResponse, PlanError> {
        let mut meter = Meter::new();
        let vocabulary = if request.vocabulary.is_empty() {
            &self.room_labels
        } else {
            &request.vocabulary
        };
        for (i, label) in request.vocabulary.iter().enumerate() {
            if label.trim().is_empty() {
                return Err(PlanError::invalid(format!("vocabulary[{i}]"), "empty"));
            }
        }
        let mut ids = BTreeSet::new();
        for (i, room) in request.rooms.iter().enumerate() {
            if room.room_id.is_empty() {
                return Err(PlanError::invalid(format!("rooms[{i}].room_id"), "empty"));
            }
            if !ids.insert(room.room_id.as_str()) {
                return Err(PlanError::invalid(
                    format!("rooms[{i}].room_id"),
                    format!("duplicate {:?}", room.room_id),
                ));
            }
        }
        let mut labels = Vec::new();
        for room in &request.rooms {
            // The object set, sorted and deduplicated: the cache key and what the model sees.
            let objects: Vec<String> = room
                .object_labels
                .iter()
                .map(|l| l.trim().to_lowercase())
                .filter(|l| !l.is_empty())
                .collect::<BTreeSet<_>>()
                .into_iter()
                .collect();
            if objects.is_empty() {
                continue;
            }
            let key = format!(
                "{}\u{1f}{}",
                objects.join("\u{1e}"),
                vocabulary.join("\u{1e}")
            );
            let cached = self.lock_cache().labels.get(&key).cloned();
            let label = match cached {
                Some(label) => label,
                None => {
                    let label = self.label_one(&objects, vocabulary, &mut meter).await?;
                    self.lock_cache()
                        .insert(key, label.clone(), self.cache_entries);
                    label
                }
            };
            if let Some(label) = label {
                labels.push(RoomLabel {
                    room_id: room.room_id.clone(),
                    label,
                });
            }
        }
        Ok(LabelRoomsResponse {
            labels,
            usage: Some(meter.finish()),
        })
    }

    async fn label_one(
        &self,
        objects: &[String],
        vocabulary: &[String],
        meter: &mut Meter,
    ) -> Result<Option<String>, PlanError> {
        match &self.backend {
            Backend::Heuristic(heuristic) => {
                meter.add(&Usage {
                    attempts: 1,
                    model: HEURISTIC_MODEL.into(),
                    ..Usage::default()
                });
                heuristic
                    .label_room(objects, vocabulary)
                    .map(|raw| {
                        validate::validate_label(&raw, vocabulary).map_err(|e| {
                            PlanError::NoValidReply {
                                attempts: 1,
                                last: ReplyError::Invalid(e),
                            }
                        })
                    })
                    .transpose()
            }
            Backend::Model(model) => {
                let conversation = Conversation {
                    system: self.prompts.room_labelling.trim().to_owned(),
                    user: prompt::label_user(objects, vocabulary),
                    images: &[],
                    schema_name: "room_label",
                    schema: schema::room_label_schema(vocabulary).to_raw(),
                    retries: Vec::new(),
                };
                let (label, _, usage) = self
                    .converse(model, conversation, |text| {
                        validate::validate_label(text, vocabulary)
                    })
                    .await?;
                meter.add(&usage);
                Ok(Some(label))
            }
        }
    }

    fn lock_cache(&self) -> std::sync::MutexGuard<'_, LabelCache> {
        // The cache holds plain data; a panic elsewhere cannot leave it inconsistent.
        self.cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}
