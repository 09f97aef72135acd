//! The `[planner]` configuration table: which backend answers, its endpoint and quirks, HTTP
//! robustness, validation retries, the heuristic's thresholds and the room-label vocabulary.

use std::collections::BTreeMap;
use std::path::PathBuf;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the planner service.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerConfig {
    /// `[planner.server]`: listen address (default `0.0.0.0:50053`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// Which backend plans: `heuristic` (offline default), `prior` (question only), `openai` (any OpenAI-compatible chat
    /// completions server) or `anthropic`.
    pub backend: BackendKind,
    /// Directory holding the prompt text files (see `prompts/README.md`); unset means the copies
    /// of `prompts/` built into the binary.
    pub prompts_dir: Option<PathBuf>,
    /// Model replies tried per request, the first included; each retry feeds the validation
    /// error back to the model (default 3).
    pub max_attempts: u32,
    /// Most enum values one reply schema may hold (OpenAI strict mode allows 1,000); past it
    /// object ids, then frontier ids, are left to our validation alone.
    pub max_enum_values: usize,
    /// Room labels `LabelRooms` chooses from when a request names none (the reference's 15).
    pub room_labels: Vec<String>,
    /// Room-label results kept, keyed by a room's object set (default 4096).
    pub room_label_cache_entries: usize,
    /// `[planner.openai]`: the OpenAI-compatible backend.
    pub openai: OpenAiConfig,
    /// `[planner.anthropic]`: the Anthropic messages backend.
    pub anthropic: AnthropicConfig,
    /// `[planner.http]`: timeouts and retries of every HTTP backend.
    pub http: HttpConfig,
    /// `[planner.heuristic]`: the rule-based baseline.
    pub heuristic: HeuristicConfig,
    /// `[planner.judge]`: who grades open-vocabulary answers (`JudgeAnswer`), with which prompt.
    pub judge: JudgeConfig,
}

/// Who grades open-vocabulary answers: a model configured apart from the planner's, so the
/// model that answered does not mark its own answers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct JudgeConfig {
    /// `planner` (default): the planning backend's model (warned at startup: a model grading
    /// its own answers), or the string-match baseline when the planner has no model;
    /// `string_match`: the offline baseline (not LLM-Match); `openai` or `anthropic`: the model
    /// of `[planner.judge.openai]` / `[planner.judge.anthropic]`, each over the planner's
    /// table of that backend key by key.
    pub backend: JudgeBackend,
    /// A directory holding OpenEQA's LLM-Match prompts as it names them, `mmbench.txt`
    /// (single answer) and `mmbench-extra.txt` (further correct answers): open-eqa's
    /// `prompts/`. Set, they replace our `llm_match.txt` and the judge grades as OpenEQA's
    /// scorer prompts. Unset: our prompt, reported as "LLM-Match (our prompt)".
    pub openeqa_prompts_dir: Option<PathBuf>,
    /// `[planner.judge.openai]`: the judge's OpenAI-compatible model, over `[planner.openai]`
    /// key by key (a judge on the planner's server sets only `model`).
    #[schemars(extend("x-inherits" = "planner.openai"))]
    pub openai: OpenAiConfig,
    /// `[planner.judge.anthropic]`: the judge's Anthropic model, over `[planner.anthropic]`
    /// key by key.
    #[schemars(extend("x-inherits" = "planner.anthropic"))]
    pub anthropic: AnthropicConfig,
}

/// The judge's backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JudgeBackend {
    /// The planning backend's model (or the string-match baseline without one).
    Planner,
    /// The offline string-match baseline.
    StringMatch,
    /// `[planner.judge.openai]`.
    Openai,
    /// `[planner.judge.anthropic]`.
    Anthropic,
}

impl Default for JudgeConfig {
    fn default() -> Self {
        Self {
            backend: JudgeBackend::Planner,
            openeqa_prompts_dir: None,
            openai: OpenAiConfig::default(),
            anthropic: AnthropicConfig::default(),
        }
    }
}

impl PlannerConfig {
    /// The model the planner plans with (`backend/model`), `None` without one.
    fn planning_model(&self) -> Option<String> {
        match self.backend {
            BackendKind::Openai => Some(format!("openai/{}", self.openai.model)),
            BackendKind::Anthropic => Some(format!("anthropic/{}", self.anthropic.model)),
            BackendKind::Heuristic | BackendKind::Prior => None,
        }
    }

    /// The model that grades open-vocabulary answers (`backend/model`), `None` for the
    /// string-match baseline.
    pub fn judge_model(&self) -> Option<String> {
        match self.judge.backend {
            JudgeBackend::Planner => self.planning_model(),
            JudgeBackend::StringMatch => None,
            JudgeBackend::Openai => Some(format!("openai/{}", self.judge.openai.model)),
            JudgeBackend::Anthropic => Some(format!("anthropic/{}", self.judge.anthropic.model)),
        }
    }

    /// The startup warning when the judge is the planning model itself.
    pub fn judge_warning(&self) -> Option<String> {
        let judge = self.judge_model()?;
        (self.planning_model().as_ref() == Some(&judge)).then(|| {
            format!(
                "the judge of open-vocabulary answers is the planner's own model ({judge}): set \
                 [planner.judge] backend and its model block to grade with another model"
            )
        })
    }
}

/// The planning backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum BackendKind {
    /// The rule-based baseline: no network, no model.
    Heuristic,
    /// The blind prior: answers from the question and options alone, never explores.
    Prior,
    /// OpenAI-compatible `POST {base_url}/chat/completions` with a JSON-schema response format.
    Openai,
    /// Anthropic `POST {base_url}/messages` with a forced tool whose input schema is the plan.
    Anthropic,
}

/// How the reply's schema reaches the server: the constrained-decoding parameter each server
/// family takes. Whatever the mode, our validation checks every reply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ResponseFormat {
    /// `response_format: {type: "json_schema", json_schema: {name, strict: true, schema}}`:
    /// OpenAI, Gemini's OpenAI endpoint, vLLM, llama.cpp's own `llama-server`, Ollama's `/v1`.
    /// The schema keeps to OpenAI's documented strict subset (no `maxLength`).
    JsonSchema,
    /// As `json_schema` with `strict: false` and the whole schema (its `maxLength` too), for
    /// servers that reject `strict: true`.
    JsonSchemaNonstrict,
    /// `response_format: {type: "json_object", schema}`: llama-cpp-python's server, which
    /// turns the schema into a grammar (it rejects `json_schema`).
    JsonObjectSchema,
    /// `guided_json: <schema>` beside the OpenAI fields: vLLM up to 0.11 (removed in 0.12).
    GuidedJson,
    /// `structured_outputs: {json: <schema>}` beside the OpenAI fields: vLLM 0.10.2 and later.
    StructuredOutputs,
    /// Ollama's native chat API (`POST {base_url}/chat` with `base_url` ending in `/api`):
    /// `format: <schema>`, options `num_predict` and `temperature`, images per message.
    OllamaFormat,
    /// `response_format: {type: "json_object"}` with the schema written into the system prompt:
    /// the fallback for servers with JSON mode only. Nothing constrains the ids; our
    /// validation rejects bad ones and the model tries again.
    JsonObject,
}

impl ResponseFormat {
    /// The config value, as written in TOML.
    pub fn name(self) -> &'static str {
        match self {
            Self::JsonSchema => "json_schema",
            Self::JsonSchemaNonstrict => "json_schema_nonstrict",
            Self::JsonObjectSchema => "json_object_schema",
            Self::GuidedJson => "guided_json",
            Self::StructuredOutputs => "structured_outputs",
            Self::OllamaFormat => "ollama_format",
            Self::JsonObject => "json_object",
        }
    }
}

/// The OpenAI-compatible backend (OpenAI, Gemini's `/v1beta/openai`, vLLM, Ollama's `/v1`,
/// llama.cpp's server, Together).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct OpenAiConfig {
    /// API root without the `/chat/completions` suffix.
    pub base_url: String,
    /// Model name sent in every request.
    pub model: String,
    /// Environment variable holding the API key, sent as `Authorization: Bearer`; empty sends no
    /// key (local servers).
    pub api_key_env: String,
    /// How the schema is sent: the server's constrained-decoding parameter ([`ResponseFormat`]).
    pub response_format: ResponseFormat,
    /// Whether the model reads images. `false` (text-only models) sends no image parts and tells
    /// the model it sees none; the `sg` variant is the natural way to run such a model.
    pub vision: bool,
    /// Keep `additionalProperties: false` in the schema; some servers (some Gemini versions)
    /// reject the keyword. Our validation refuses unknown fields either way.
    pub additional_properties: bool,
    /// Name of the output-length field: `max_completion_tokens` (OpenAI) or `max_tokens` (most
    /// other servers).
    pub max_tokens_field: String,
    /// Largest reply, tokens.
    pub max_output_tokens: u32,
    /// Sampling temperature; unset leaves the server's default (some models accept only it).
    pub temperature: Option<f64>,
}

/// The Anthropic messages backend.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct AnthropicConfig {
    /// API root without the `/messages` suffix.
    pub base_url: String,
    /// Model name sent in every request.
    pub model: String,
    /// Environment variable holding the API key, sent as `x-api-key`.
    pub api_key_env: String,
    /// Largest reply, tokens.
    pub max_output_tokens: u32,
}

/// Timeouts and retries of the HTTP backends.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct HttpConfig {
    /// TCP + TLS connect timeout, seconds.
    pub connect_timeout_s: f64,
    /// Whole-request timeout (send to last byte), seconds.
    pub request_timeout_s: f64,
    /// Retries after the first request on 429, 5xx, timeouts and connection errors.
    pub max_retries: u32,
    /// First and longest backoff delay, milliseconds: the first doubles per retry, with jitter,
    /// up to the longest. Default [500, 20000].
    pub backoff_range_ms: [u64; 2],
    /// Longest `Retry-After` honoured, seconds; a longer one fails the call instead of waiting.
    pub retry_after_max_s: f64,
    /// Most requests per minute to the backend's API (retries included), 0 = no limit; shared
    /// by every episode this planner serves (several planner replicas: give each its share).
    pub requests_per_minute: u32,
    /// Most tokens (prompt + completion) per minute, 0 = no limit; a call's tokens count when
    /// its reply arrives, so the limit can be overshot by one call, and the next call waits.
    pub tokens_per_minute: u64,
    /// PEM bundle of extra CA certificates for the API's TLS (an in-house server behind an
    /// internal CA), trusted besides the webpki roots.
    pub ca_path: Option<PathBuf>,
    /// Extra headers sent with every request, name -> value: the text (`OpenAI-Organization =
    /// "org-123"`) or `{ env = "VAR" }`, read from the environment, sent marked sensitive and
    /// never logged (Azure's `api-key = { env = "AZURE_OPENAI_API_KEY" }`). An entry replaces a
    /// backend's own header of that name, such as Anthropic's `anthropic-version: 2023-06-01`.
    pub headers: BTreeMap<String, HeaderSetting>,
}

/// A header's value in `[planner.http] headers`: written out, or read from the environment.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum HeaderSetting {
    /// The value itself.
    Text(String),
    /// `{ env = "VAR" }`: the value of an environment variable, so that keys stay out of the
    /// file; sent marked sensitive and never logged.
    Env(EnvHeader),
}

/// `{ env = "VAR" }`: a header read from the environment.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvHeader {
    /// The environment variable holding the value.
    pub env: String,
}

/// The rule-based baseline's thresholds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct HeuristicConfig {
    /// An object counts as verified once the camera stood at most this far from it (floor
    /// plane, to its nearest point) while seeing it, metres; above the mapping's approach
    /// distance (`paths.view_distance_m`, 1 m) so that walking to an object verifies it.
    pub close_view_m: f64,
    /// Confidence by evidence, `[unseen, distant, verified]`: the graph does not hold the
    /// answer yet, the objects it rests on were seen only from afar, every one is verified.
    /// Each in [0, 1], non-decreasing: more evidence never lowers it.
    pub confidences: [f64; 3],
}

impl HeuristicConfig {
    /// Confidence when the graph does not hold the answer yet.
    pub fn unseen_confidence(&self) -> f64 {
        self.confidences[0]
    }

    /// Confidence when the answer rests on objects seen only from afar.
    pub fn distant_confidence(&self) -> f64 {
        self.confidences[1]
    }

    /// Confidence once every object the answer rests on is verified.
    pub fn verified_confidence(&self) -> f64 {
        self.confidences[2]
    }
}

/// The reference implementation's room vocabulary.
pub(crate) const REFERENCE_ROOM_LABELS: [&str; 15] = [
    "bedroom",
    "bathroom",
    "living room",
    "kitchen",
    "lobby",
    "dining room",
    "patio",
    "closet",
    "study room",
    "staircase",
    "porch",
    "laboratory",
    "office",
    "workshop",
    "garage",
];

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50053),
            backend: BackendKind::Heuristic,
            prompts_dir: None,
            max_attempts: 3,
            max_enum_values: 1000,
            room_labels: REFERENCE_ROOM_LABELS.map(String::from).to_vec(),
            room_label_cache_entries: 4096,
            openai: OpenAiConfig::default(),
            anthropic: AnthropicConfig::default(),
            http: HttpConfig::default(),
            heuristic: HeuristicConfig::default(),
            judge: JudgeConfig::default(),
        }
    }
}

impl Default for OpenAiConfig {
    fn default() -> Self {
        Self {
            base_url: "https://api.openai.com/v1".into(),
            model: "gpt-4o".into(),
            api_key_env: "OPENAI_API_KEY".into(),
            response_format: ResponseFormat::JsonSchema,
            vision: true,
            additional_properties: true,
            max_tokens_field: "max_completion_tokens".into(),
            max_output_tokens: 4096,
            temperature: None,
        }
    }
}

impl Default for AnthropicConfig {
    fn default() -> Self {
        Self {
            base_url: "https://api.anthropic.com/v1".into(),
            model: "claude-sonnet-4-5".into(),
            api_key_env: "ANTHROPIC_API_KEY".into(),
            max_output_tokens: 4096,
        }
    }
}

impl Default for HttpConfig {
    fn default() -> Self {
        Self {
            connect_timeout_s: 10.0,
            request_timeout_s: 120.0,
            max_retries: 4,
            backoff_range_ms: [500, 20_000],
            retry_after_max_s: 60.0,
            requests_per_minute: 0,
            tokens_per_minute: 0,
            ca_path: None,
            headers: BTreeMap::new(),
        }
    }
}

impl Default for HeuristicConfig {
    fn default() -> Self {
        Self {
            close_view_m: 1.5,
            confidences: [0.2, 0.6, 0.95],
        }
    }
}

fn invalid(key: &str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid {
        key: format!("planner.{key}"),
        message: message.into(),
    }
}

fn positive(key: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(invalid(key, format!("must be positive, got {value}")))
    }
}

impl ServiceConfig for PlannerConfig {
    const SECTION: &'static str = "planner";
    /// The judge's model blocks over the planner's: one endpoint, written once.
    const INHERITS: &'static [(&'static str, &'static str)] = &[
        ("server", "server"),
        ("planner.openai", "judge.openai"),
        ("planner.anthropic", "judge.anthropic"),
    ];

    fn uses_table(&self, at: &str) -> bool {
        match at {
            "judge.openai" => self.judge.backend == JudgeBackend::Openai,
            "judge.anthropic" => self.judge.backend == JudgeBackend::Anthropic,
            _ => true,
        }
    }

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        if self.max_attempts == 0 {
            return Err(invalid("max_attempts", "must be at least 1"));
        }
        if self.max_enum_values == 0 {
            return Err(invalid("max_enum_values", "must be at least 1"));
        }
        if self.room_labels.is_empty() || self.room_labels.iter().any(|l| l.trim().is_empty()) {
            return Err(invalid(
                "room_labels",
                "must be a non-empty list of non-empty labels",
            ));
        }
        if self.room_label_cache_entries == 0 {
            return Err(invalid("room_label_cache_entries", "must be at least 1"));
        }
        for (key, url) in [
            ("openai.base_url", &self.openai.base_url),
            ("anthropic.base_url", &self.anthropic.base_url),
            ("judge.openai.base_url", &self.judge.openai.base_url),
            ("judge.anthropic.base_url", &self.judge.anthropic.base_url),
        ] {
            if !(url.starts_with("http://") || url.starts_with("https://")) {
                return Err(invalid(
                    key,
                    format!("must start with http:// or https://, got {url:?}"),
                ));
            }
        }
        if self.openai.response_format == ResponseFormat::OllamaFormat
            && !self.openai.base_url.trim_end_matches('/').ends_with("/api")
        {
            return Err(invalid(
                "openai.base_url",
                format!(
                    "response_format = \"ollama_format\" talks to Ollama's native API, whose \
                     root ends in /api (http://localhost:11434/api); got {:?}",
                    self.openai.base_url
                ),
            ));
        }
        if !["max_completion_tokens", "max_tokens"].contains(&self.openai.max_tokens_field.as_str())
        {
            return Err(invalid(
                "openai.max_tokens_field",
                "must be \"max_completion_tokens\" or \"max_tokens\"",
            ));
        }
        if let Some(t) = self.openai.temperature
            && !(0.0..=2.0).contains(&t)
        {
            return Err(invalid(
                "openai.temperature",
                format!("must lie in [0, 2], got {t}"),
            ));
        }
        positive("http.connect_timeout_s", self.http.connect_timeout_s)?;
        positive("http.request_timeout_s", self.http.request_timeout_s)?;
        if self.http.retry_after_max_s.is_nan() || self.http.retry_after_max_s < 0.0 {
            return Err(invalid("http.retry_after_max_s", "must not be negative"));
        }
        let [first_ms, longest_ms] = self.http.backoff_range_ms;
        if longest_ms < first_ms {
            return Err(invalid(
                "http.backoff_range_ms",
                format!(
                    "must be [first, longest] with first <= longest, got [{first_ms}, {longest_ms}]"
                ),
            ));
        }
        positive("heuristic.close_view_m", self.heuristic.close_view_m)?;
        let confidences = self.heuristic.confidences;
        if !confidences.iter().all(|c| (0.0..=1.0).contains(c))
            || confidences.windows(2).any(|w| w[1] < w[0])
        {
            return Err(invalid(
                "heuristic.confidences",
                format!(
                    "must be [unseen, distant, verified], each in [0, 1] and non-decreasing, \
                     got {confidences:?}"
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    /// The ```toml blocks of the planner's documentation page, `docs/planner.md`.
    fn documented_blocks() -> Vec<String> {
        let page = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/planner.md"),
        )
        .unwrap();
        page.split("```toml\n")
            .skip(1)
            .map(|block| block.split("```").next().unwrap().to_owned())
            .collect()
    }

    fn load(toml: &str) -> PlannerConfig {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("grapheqa.toml");
        std::fs::write(&path, toml).unwrap();
        grapheqa_runtime::config::load::<PlannerConfig>(Some(&path))
            .unwrap_or_else(|e| panic!("{e}\n{toml}"))
    }

    #[test]
    fn the_documented_config_blocks_load_and_build() {
        let blocks = documented_blocks();
        assert_eq!(blocks.len(), 6, "{blocks:?}");
        for block in &blocks[..5] {
            let config = load(block);
            assert_eq!(config.backend, BackendKind::Openai, "{block}");
            crate::Planner::with_env(&config, &|_| Some("key".into())).unwrap();
        }
        // The shared-settings block lists the defaults.
        let shared = load(&blocks[5]);
        assert_eq!(shared.prompts_dir.as_deref(), Some(Path::new("prompts")));
        assert_eq!(
            PlannerConfig {
                prompts_dir: None,
                ..shared
            },
            PlannerConfig::default()
        );
    }

    /// The judge's model block inherits the planner's key by key, so a judge on the planner's
    /// server names only its model; a key that used to be the judge's own default is reported.
    #[test]
    fn the_judge_inherits_the_planners_endpoint_key_by_key() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("grapheqa.toml");
        std::fs::write(
            &path,
            "[planner]\nbackend = \"openai\"\n[planner.openai]\n\
             base_url = \"http://localhost:8000/v1\"\nmodel = \"qwen\"\napi_key_env = \"\"\n\
             [planner.judge]\nbackend = \"openai\"\n[planner.judge.openai]\nmodel = \"judge\"\n\
             [planner.anthropic]\nmodel = \"claude-x\"\n",
        )
        .unwrap();
        let loaded =
            grapheqa_runtime::config::load_reporting::<PlannerConfig>(Some(&path)).unwrap();
        let judge = &loaded.config.judge;
        assert_eq!(judge.openai.base_url, "http://localhost:8000/v1");
        assert_eq!(judge.openai.api_key_env, "");
        assert_eq!(judge.openai.model, "judge");
        assert_eq!(judge.anthropic.model, "claude-x");
        assert_eq!(loaded.config.judge_model().as_deref(), Some("openai/judge"));
        let keys: Vec<&str> = loaded.inherited.iter().map(|i| i.key.as_str()).collect();
        // The anthropic judge is not in use: its inherited model is not reported.
        assert_eq!(
            keys,
            [
                "planner.judge.openai.api_key_env",
                "planner.judge.openai.base_url"
            ]
        );
        assert_eq!(loaded.inherited[1].from, "planner.openai.base_url");
    }

    #[test]
    fn nonsense_values_name_their_key() {
        let error = grapheqa_runtime::config::load::<PlannerConfig>(None).map(|_| ());
        assert!(error.is_ok());
        let cases = [
            ("[planner]\nmax_attempts = 0\n", "planner.max_attempts"),
            (
                "[planner.openai]\nbase_url = \"api.openai.com\"\n",
                "planner.openai.base_url",
            ),
            (
                "[planner.openai]\nmax_tokens_field = \"tokens\"\n",
                "planner.openai.max_tokens_field",
            ),
            (
                "[planner.http]\nrequest_timeout_s = 0.0\n",
                "planner.http.request_timeout_s",
            ),
            (
                "[planner.heuristic]\nconfidences = [0.2, 0.6, 1.5]\n",
                "planner.heuristic.confidences",
            ),
            (
                "[planner.heuristic]\nconfidences = [0.7, 0.6, 0.95]\n",
                "planner.heuristic.confidences",
            ),
            // An old file's bound out of order with the defaults' others.
            (
                "[planner.heuristic]\nunseen_confidence = 0.9\n",
                "planner.heuristic.confidences",
            ),
            ("[planner]\nbackend = \"gpt\"\n", "backend"),
        ];
        for (toml, key) in cases {
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("grapheqa.toml");
            std::fs::write(&path, toml).unwrap();
            let error = grapheqa_runtime::config::load::<PlannerConfig>(Some(&path))
                .unwrap_err()
                .to_string();
            assert!(error.contains(key), "{key}: {error}");
        }
    }
}
