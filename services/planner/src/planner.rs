//! One planning step and room labelling, whatever the backend: check the request, build the
//! prompt and the per-request schema, ask the backend, validate the reply, and on a bad reply
//! ask again with the validation error (bounded). After the last attempt the caller gets a typed
//! error, never an invented action.

use std::{
    collections::{BTreeSet, HashMap, VecDeque},
    sync::Mutex,
    time::Instant,
};

use grapheqa_proto::{
    ServiceError, service,
    v1::{
        JudgeAnswerRequest, JudgeAnswerResponse, JudgeRubric, LabelRoomsRequest,
        LabelRoomsResponse, PlanRequest, PlanResponse, RoomLabel, SceneGraph, Usage,
    },
};

use crate::{
    anthropic::AnthropicClient,
    config::{BackendKind, JudgeBackend, PlannerConfig},
    error::{PlanError, ReplyError, SetupError},
    heuristic::Heuristic,
    http::Env,
    judge::{self, OpenEqaPrompt},
    model::{Conversation, Model, ReplyForm, Retry},
    openai::OpenAiClient,
    prior::Prior,
    prompt::{self, ImageNote, Prompts},
    schema::{self, ActionSpace},
    validate,
};

/// The model name reported in [`Usage`] for the rule-based baseline.
pub(crate) const HEURISTIC_MODEL: &str = "heuristic-baseline";

/// The model name reported in [`Usage`] for the question-only prior.
pub(crate) const PRIOR_MODEL: &str = "blind-prior";

/// MIME types accepted for images (what every backend can decode).
const IMAGE_TYPES: [&str; 2] = ["image/png", "image/jpeg"];

#[derive(Debug)]
enum Backend {
    Heuristic(Heuristic),
    Prior(Prior),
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

/// Who grades `JudgeAnswer`.
#[derive(Debug)]
enum JudgeModel {
    /// The planning backend's model, or the string-match baseline without one.
    Planner,
    StringMatch,
    Own(Box<Model>),
}

/// The planner: a backend, the prompts and the room-label cache. Shared by all requests.
#[derive(Debug)]
pub struct Planner {
    backend: Backend,
    prompts: Prompts,
    /// The system prompt of `JudgeAnswer` with our rubric.
    judge_system: String,
    /// OpenEQA's own prompts, when configured: they replace `judge_system`.
    judge_openeqa: Option<OpenEqaPrompt>,
    judge_model: JudgeModel,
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
            BackendKind::Prior => Backend::Prior(Prior),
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
        let judge = &config.judge;
        let judge_model =
            match judge.backend {
                JudgeBackend::Planner => JudgeModel::Planner,
                JudgeBackend::StringMatch => JudgeModel::StringMatch,
                JudgeBackend::Openai => JudgeModel::Own(Box::new(Model::OpenAi(
                    OpenAiClient::new(&judge.openai, &config.http, env)?,
                ))),
                JudgeBackend::Anthropic => JudgeModel::Own(Box::new(Model::Anthropic(
                    AnthropicClient::new(&judge.anthropic, &config.http, env)?,
                ))),
            };
        if let Some(warning) = config.judge_warning() {
            tracing::warn!("{warning}");
        }
        let judge_openeqa = judge
            .openeqa_prompts_dir
            .as_deref()
            .map(OpenEqaPrompt::load)
            .transpose()?;
        Ok(Self {
            backend,
            prompts,
            judge_system: judge::system_prompt(config.prompts_dir.as_deref())?,
            judge_openeqa,
            judge_model,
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
                    let feedback = match conversation.reply {
                        ReplyForm::Json(_) => format!(
                            "Your reply was rejected: {error}. Reply again with one JSON object \
                             that follows the schema, using only the ids it offers."
                        ),
                        ReplyForm::Text(_) => {
                            format!("Your reply was rejected: {error}. Reply again.")
                        }
                    };
                    conversation.retries.push(Retry {
                        reply: reply.text,
                        tool_use_id: reply.tool_use_id,
                        feedback,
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
                    format!(
                        "{} is not one of {IMAGE_TYPES:?}",
                        grapheqa_proto::quoted(&image.mime_type)
                    ),
                ));
            }
            if image.data.is_empty() {
                return Err(PlanError::invalid(format!("images[{i}].data"), "empty"));
            }
        }
        // A text-only model is shown no images and told so.
        let vision = match &self.backend {
            Backend::Model(model) => model.vision(),
            Backend::Heuristic(_) | Backend::Prior(_) => true,
        };
        let images = if vision { &request.images[..] } else { &[] };
        // Without a scene graph (GraphEQA-Vis) the planner answers from the images and has no
        // node to choose; with neither there is nothing to answer from.
        let no_graph = SceneGraph::default();
        let graph = match &request.scene_graph {
            Some(graph) => graph,
            None if !images.is_empty() => &no_graph,
            None if !request.images.is_empty() => {
                return Err(PlanError::invalid(
                    "scene_graph",
                    "missing, and the model reads no images (planner.openai.vision = false): \
                     nothing to plan from; run a variant with the scene graph (sg)",
                ));
            }
            None => {
                return Err(PlanError::invalid(
                    "scene_graph",
                    "missing, and no images either: nothing to plan from",
                ));
            }
        };
        let with_graph = request.scene_graph.is_some();
        let space = ActionSpace::new(graph, &request.choices)?;
        let note = match (vision, images.is_empty()) {
            (false, _) => ImageNote::TextOnly,
            (true, false) => ImageNote::Images,
            (true, true) => ImageNote::None,
        };
        let system = self.prompts.plan_system(note, with_graph);
        let user = prompt::plan_user(request, graph);
        let prompt_text = format!("{system}\n\n{user}");
        let (decision, raw) = match &self.backend {
            Backend::Heuristic(heuristic) => local_plan(
                heuristic.plan(request, graph, &space),
                HEURISTIC_MODEL,
                &space,
                &mut meter,
            )?,
            Backend::Prior(prior) => {
                local_plan(prior.plan(request, &space), PRIOR_MODEL, &space, &mut meter)?
            }
            Backend::Model(model) => {
                let conversation = Conversation {
                    system,
                    user,
                    images,
                    schema_name: "plan",
                    reply: model.prepare(match with_graph {
                        true => schema::plan_schema(&space, self.max_enum_values),
                        false => schema::answer_only_schema(&space.answer_letters),
                    }),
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
                    format!("duplicate {}", grapheqa_proto::quoted(&room.room_id)),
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
            // The prior looks at nothing, rooms included.
            Backend::Prior(_) => Ok(None),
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
                    reply: model.prepare(schema::room_label_schema(vocabulary)),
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

    /// OpenEQA's LLM-Match mark (1–5) of an open-vocabulary answer, its candidate cut as
    /// OpenEQA's scorer cuts it, by the judge model with our prompt or OpenEQA's; without a
    /// judge model, the string-match baseline ([`judge`]).
    pub async fn judge_answer(
        &self,
        request: &JudgeAnswerRequest,
    ) -> Result<JudgeAnswerResponse, PlanError> {
        let mut meter = Meter::new();
        judge::check(request)?;
        let cut = JudgeAnswerRequest {
            candidate_answer: judge::openeqa_cut(request.candidate_answer.trim()).to_owned(),
            ..request.clone()
        };
        let model = match (&self.judge_model, &self.backend) {
            (JudgeModel::Own(model), _) | (JudgeModel::Planner, Backend::Model(model)) => {
                Some(model.as_ref())
            }
            (JudgeModel::StringMatch | JudgeModel::Planner, _) => None,
        };
        let (system, user, rubric) = match &self.judge_openeqa {
            Some(openeqa) => (
                String::new(),
                openeqa.user(&cut, &cut.candidate_answer),
                JudgeRubric::OpenEqaPrompt,
            ),
            None => (
                self.judge_system.clone(),
                judge::judge_user(&cut),
                JudgeRubric::OurPrompt,
            ),
        };
        let openeqa = rubric == JudgeRubric::OpenEqaPrompt;
        let (score, raw, prompt_text, rubric) = match model {
            None => {
                meter.add(&Usage {
                    attempts: 1,
                    model: judge::STRING_MATCH_MODEL.into(),
                    ..Usage::default()
                });
                let judged = judge::string_match(&cut);
                let prompt = judge::judge_user(&cut);
                (
                    judged.score,
                    judged.to_json(),
                    prompt,
                    JudgeRubric::StringMatch,
                )
            }
            Some(model) => {
                let prompt_text = if system.is_empty() {
                    user.clone()
                } else {
                    format!("{system}\n\n{user}")
                };
                let conversation = Conversation {
                    system,
                    user,
                    images: &[],
                    schema_name: "llm_match",
                    reply: match openeqa {
                        true => ReplyForm::Text(judge::OPENEQA_SAMPLING),
                        false => model.prepare(judge::judge_schema()),
                    },
                    retries: Vec::new(),
                };
                let parse = match openeqa {
                    true => judge::parse_openeqa_mark,
                    false => judge::parse_score,
                };
                let (score, raw, usage) = self.converse(model, conversation, parse).await?;
                meter.add(&usage);
                (score, raw, prompt_text, rubric)
            }
        };
        Ok(JudgeAnswerResponse {
            score,
            usage: Some(meter.finish()),
            raw_response: raw,
            prompt: prompt_text,
            rubric: rubric.into(),
        })
    }

    fn lock_cache(&self) -> std::sync::MutexGuard<'_, LabelCache> {
        // The cache holds plain data; a panic elsewhere cannot leave it inconsistent.
        self.cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

/// The reply of an in-process backend, checked like a model's and metered as one attempt.
fn local_plan(
    raw: String,
    model: &str,
    space: &ActionSpace,
    meter: &mut Meter,
) -> Result<(grapheqa_proto::v1::PlannerDecision, String), PlanError> {
    meter.add(&Usage {
        attempts: 1,
        model: model.into(),
        ..Usage::default()
    });
    let decision = validate::validate_plan(&raw, space).map_err(|e| PlanError::NoValidReply {
        attempts: 1,
        last: ReplyError::Invalid(e),
    })?;
    Ok((decision, raw))
}

/// The planner in-process, as the orchestrator calls it: the same logic as the gRPC edge,
/// errors in the service model.
#[service::async_trait]
impl service::Planner for Planner {
    async fn plan(&self, request: PlanRequest) -> Result<PlanResponse, ServiceError> {
        Ok(Planner::plan(self, &request).await?)
    }

    async fn label_rooms(
        &self,
        request: LabelRoomsRequest,
    ) -> Result<LabelRoomsResponse, ServiceError> {
        Ok(Planner::label_rooms(self, &request).await?)
    }

    async fn judge_answer(
        &self,
        request: JudgeAnswerRequest,
    ) -> Result<JudgeAnswerResponse, ServiceError> {
        Ok(Planner::judge_answer(self, &request).await?)
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::{ErrorCode, ErrorDetail, v1::RoomObjects};

    use super::*;
    use crate::fixture;

    fn request() -> PlanRequest {
        PlanRequest {
            question: "Where is the kettle?".into(),
            choices: vec!["kitchen".into(), "garage".into()],
            scene_graph: Some(fixture::small_house()),
            ..Default::default()
        }
    }

    #[tokio::test]
    async fn prompts_dir_replaces_the_built_in_prompts() {
        let dir = tempfile::tempdir().unwrap();
        for name in [
            "agent_role.txt",
            "scene_graph.txt",
            "agent_state.txt",
            "instructions.txt",
            "images.txt",
            "answer_only.txt",
            "text_only.txt",
            "room_labelling.txt",
            judge::PROMPT_FILE,
        ] {
            std::fs::write(dir.path().join(name), format!("CUSTOM {name}")).unwrap();
        }
        let config = PlannerConfig {
            prompts_dir: Some(dir.path().to_owned()),
            ..PlannerConfig::default()
        };
        let response = Planner::new(&config)
            .unwrap()
            .plan(&request())
            .await
            .unwrap();
        assert!(
            response.prompt.starts_with("CUSTOM agent_role.txt"),
            "{}",
            response.prompt
        );
        assert!(
            !response.prompt.contains("CUSTOM images.txt"),
            "no images, no image note"
        );
    }

    #[tokio::test]
    async fn the_prior_backend_stops_at_once_whatever_the_graph_offers() {
        let config = PlannerConfig {
            backend: BackendKind::Prior,
            ..PlannerConfig::default()
        };
        let planner = Planner::new(&config).unwrap();
        let response = planner.plan(&request()).await.unwrap();
        let decision = response.decision.unwrap();
        assert!(decision.is_confident);
        assert!(decision.steps.is_empty());
        assert_eq!(response.usage.unwrap().model, PRIOR_MODEL);
        // It labels no room: it looks at nothing.
        let rooms = LabelRoomsRequest {
            rooms: vec![RoomObjects {
                room_id: "room_0".into(),
                object_labels: vec!["bed".into()],
            }],
            vocabulary: Vec::new(),
        };
        assert!(planner.label_rooms(&rooms).await.unwrap().labels.is_empty());
    }

    #[tokio::test]
    async fn the_mapping_services_prompt_form_is_used_verbatim() {
        let planner = Planner::new(&PlannerConfig::default()).unwrap();
        let request = PlanRequest {
            scene_graph_prompt: "{\"from\": \"mapping\"}".into(),
            ..request()
        };
        let response = planner.plan(&request).await.unwrap();
        assert!(
            response
                .prompt
                .contains("SCENE GRAPH:\n{\"from\": \"mapping\"}\n")
        );
        assert!(!response.prompt.contains("\"rooms\":["));
        // The graph itself still defines what may be chosen.
        assert_eq!(response.decision.unwrap().answer, "A");
    }

    #[tokio::test]
    async fn without_a_scene_graph_the_planner_answers_from_images_only() {
        let planner = Planner::new(&PlannerConfig::default()).unwrap();
        let image = grapheqa_proto::v1::EncodedImage {
            mime_type: "image/png".into(),
            data: vec![1, 2, 3].into(),
            ..Default::default()
        };
        let images_only = PlanRequest {
            scene_graph: None,
            images: vec![image],
            ..request()
        };
        let response = planner.plan(&images_only).await.unwrap();
        let decision = response.decision.unwrap();
        // Nothing to go to, and no graph evidence to be confident on.
        assert!(decision.steps.is_empty(), "{decision:?}");
        assert!(!decision.is_confident, "{decision:?}");
        assert!(!response.prompt.contains("SCENE GRAPH:"));
        assert!(
            response
                .prompt
                .contains(Prompts::built_in().answer_only.trim())
        );
        // Not even where the graph would say "the house is explored, the target is absent".
        let existence = PlanRequest {
            question: "Is there a piano in the house?".into(),
            choices: vec!["Yes".into(), "No".into()],
            ..images_only.clone()
        };
        let decision = planner.plan(&existence).await.unwrap().decision.unwrap();
        assert!(!decision.is_confident, "{decision:?}");
        let neither = PlanRequest {
            scene_graph: None,
            ..request()
        };
        let error = planner.plan(&neither).await.unwrap_err().to_string();
        assert!(error.contains("scene_graph"), "{error}");
    }

    #[tokio::test]
    async fn label_rooms_checks_its_input_and_uses_the_request_vocabulary() {
        let planner = Planner::new(&PlannerConfig::default()).unwrap();
        let room = |id: &str, objects: &[&str]| RoomObjects {
            room_id: id.into(),
            object_labels: objects.iter().map(|o| (*o).to_owned()).collect(),
        };
        let duplicate = LabelRoomsRequest {
            rooms: vec![room("room_0", &["bed"]), room("room_0", &["sink"])],
            vocabulary: Vec::new(),
        };
        let error = planner.label_rooms(&duplicate).await.unwrap_err();
        assert!(error.to_string().contains("rooms[1].room_id"), "{error}");
        let request = LabelRoomsRequest {
            rooms: vec![
                room("room_0", &["car", "bicycle"]),
                room("room_1", &["bed"]),
            ],
            vocabulary: vec!["kitchen".into(), "garage".into()],
        };
        let response = planner.label_rooms(&request).await.unwrap();
        // A bed is no evidence for a kitchen or a garage: room_1 stays unlabelled.
        assert_eq!(response.labels.len(), 1);
        assert_eq!(
            (
                response.labels[0].room_id.as_str(),
                response.labels[0].label.as_str()
            ),
            ("room_0", "garage")
        );
    }

    #[tokio::test]
    async fn the_service_trait_runs_the_same_planner_with_typed_errors() {
        let planner = Planner::new(&PlannerConfig::default()).unwrap();
        let service: &dyn service::Planner = &planner;
        // The kettle is in the small house's kitchen, choice A; the baseline sees it.
        let response = service.plan(request()).await.unwrap();
        let decision = response.decision.unwrap();
        assert_eq!(decision.answer, "A", "{decision:?}");
        assert_eq!(response.usage.unwrap().model, HEURISTIC_MODEL);
        let labels = service
            .label_rooms(LabelRoomsRequest {
                rooms: vec![RoomObjects {
                    room_id: "room_0".into(),
                    object_labels: vec!["car".into(), "bicycle".into()],
                }],
                vocabulary: vec!["kitchen".into(), "garage".into()],
            })
            .await
            .unwrap();
        assert_eq!(labels.labels[0].label, "garage");

        let blank_choice = PlanRequest {
            choices: vec!["kitchen".into(), " ".into()],
            ..request()
        };
        let error = service.plan(blank_choice).await.unwrap_err();
        assert_eq!(error.code(), ErrorCode::InvalidArgument);
        assert_eq!(
            error.detail(),
            Some(&ErrorDetail::Field {
                field: "choices[1]".into()
            })
        );
        assert_eq!(error.message(), "choices[1]: empty");
    }

    #[test]
    fn the_label_cache_evicts_the_oldest_entry() {
        let mut cache = LabelCache::default();
        for key in ["a", "b", "c"] {
            cache.insert(key.into(), Some(key.to_uppercase()), 2);
        }
        assert!(!cache.labels.contains_key("a"));
        assert_eq!(cache.labels.get("c"), Some(&Some("C".into())));
        assert_eq!(cache.order.len(), 2);
    }
}
