//! The Anthropic messages backend: a JSON reply's schema becomes the input schema of one tool,
//! and `tool_choice` forces the model to call it, so the tool input is the structured reply. A
//! rejected reply is answered with an error `tool_result` carrying the validation message. A
//! free-text reply is the text blocks, with no tool.

use base64::Engine as _;
use reqwest::header::{HeaderMap, HeaderName, HeaderValue};
use serde::Serialize;
use serde_json::{Value, json, value::RawValue};

use crate::{
    config::{AnthropicConfig, HttpConfig},
    error::{BackendError, ReplyError, SetupError},
    http::{ApiKey, Env, HttpClient},
    model::{Conversation, ModelReply, usage_field},
};

/// A messages request; the tool's schema is embedded verbatim to keep its key order.
#[derive(Debug, Serialize)]
pub(crate) struct MessagesBody<'c> {
    #[serde(flatten)]
    fields: Value,
    #[serde(skip_serializing_if = "Option::is_none")]
    tools: Option<[ToolBody<'c>; 1]>,
}

#[derive(Debug, Serialize)]
struct ToolBody<'c> {
    name: &'c str,
    description: &'c str,
    input_schema: &'c RawValue,
}

/// The messages API version sent as `anthropic-version` unless `[planner.http] headers` names
/// another.
const API_VERSION: &str = "2023-06-01";

/// The client of the Anthropic messages API.
#[derive(Debug)]
pub(crate) struct AnthropicClient {
    http: HttpClient,
    config: AnthropicConfig,
    url: String,
    headers: HeaderMap,
}

impl AnthropicClient {
    /// Reads the API key from `config.api_key_env` (unless empty).
    pub(crate) fn new(
        config: &AnthropicConfig,
        http: &HttpConfig,
        env: &Env<'_>,
    ) -> Result<Self, SetupError> {
        let mut headers = HeaderMap::new();
        if let Some(key) = ApiKey::from_env(&config.api_key_env, env)? {
            headers.insert(HeaderName::from_static("x-api-key"), key.header("")?);
        }
        // `[planner.http] headers` replace it, sent after these.
        headers.insert(
            HeaderName::from_static("anthropic-version"),
            HeaderValue::from_static(API_VERSION),
        );
        Ok(Self {
            http: HttpClient::new(http, env)?,
            config: config.clone(),
            url: format!("{}/messages", config.base_url.trim_end_matches('/')),
            headers,
        })
    }

    pub(crate) fn body<'c>(&self, conversation: &'c Conversation<'_>) -> MessagesBody<'c> {
        let mut user = vec![json!({"type": "text", "text": conversation.user})];
        user.extend(conversation.images.iter().map(|image| {
            json!({"type": "image", "source": {
                "type": "base64",
                "media_type": image.mime_type,
                "data": base64::engine::general_purpose::STANDARD.encode(&image.data),
            }})
        }));
        let mut messages = vec![json!({"role": "user", "content": user})];
        for retry in &conversation.retries {
            match &retry.tool_use_id {
                Some(id) => {
                    let input: Value =
                        serde_json::from_str(&retry.reply).unwrap_or_else(|_| json!({}));
                    messages.push(json!({"role": "assistant", "content": [
                        {"type": "tool_use", "id": id, "name": conversation.schema_name, "input": input}
                    ]}));
                    messages.push(json!({"role": "user", "content": [
                        {"type": "tool_result", "tool_use_id": id, "is_error": true, "content": retry.feedback}
                    ]}));
                }
                None => {
                    messages.push(json!({"role": "assistant", "content": retry.reply}));
                    messages.push(json!({"role": "user", "content": retry.feedback}));
                }
            }
        }
        let fixed = conversation.sampling();
        let mut fields = json!({
            "model": self.config.model,
            "max_tokens": fixed.map_or(self.config.max_output_tokens, |s| s.max_tokens),
            "messages": messages,
        });
        if let Some(sampling) = fixed {
            fields["temperature"] = json!(sampling.temperature);
        }
        // No system prompt when there is none (OpenEQA's judge sends none).
        if !conversation.system.is_empty() {
            fields["system"] = json!(conversation.system);
        }
        let tools = conversation.schema().map(|schema| {
            fields["tool_choice"] = json!({"type": "tool", "name": conversation.schema_name});
            [ToolBody {
                name: conversation.schema_name,
                description: "Submit the reply. Its input is the whole structured reply.",
                input_schema: schema,
            }]
        });
        MessagesBody { fields, tools }
    }

    pub(crate) async fn complete(
        &self,
        conversation: &Conversation<'_>,
    ) -> Result<ModelReply, BackendError> {
        let reply = self
            .http
            .post_json(&self.url, &self.headers, &self.body(conversation))
            .await?;
        let tool = conversation.schema().map(|_| conversation.schema_name);
        let reply = parse_reply(&reply.body, reply.requests, &self.config.model, tool)?;
        self.http.charge_tokens(reply.tokens());
        Ok(reply)
    }
}

/// Reads a reply: the call of `tool` when the reply must be one, else the text blocks.
fn parse_reply(
    body: &Value,
    requests: u32,
    configured_model: &str,
    tool: Option<&str>,
) -> Result<ModelReply, BackendError> {
    let content = body["content"]
        .as_array()
        .ok_or_else(|| BackendError::Decode("no `content` array in the reply".into()))?;
    let call = tool.and_then(|tool| {
        content
            .iter()
            .find(|block| block["type"] == "tool_use" && block["name"] == tool)
    });
    let status = match (body["stop_reason"].as_str(), tool) {
        (Some("max_tokens"), _) => Err(ReplyError::Truncated),
        (Some("refusal"), _) => Err(ReplyError::Refused("stop_reason refusal".into())),
        (_, Some(tool)) if call.is_none() => Err(ReplyError::Invalid(format!(
            "the reply does not call the `{tool}` tool"
        ))),
        _ => Ok(()),
    };
    Ok(ModelReply {
        // Without a tool call, the text blocks, so the feedback turn quotes what was said.
        text: call.map_or_else(
            || content.iter().filter_map(|b| b["text"].as_str()).collect(),
            |c| c["input"].to_string(),
        ),
        tool_use_id: call.and_then(|c| c["id"].as_str()).map(String::from),
        status,
        prompt_tokens: usage_field(body, "input_tokens"),
        completion_tokens: usage_field(body, "output_tokens"),
        requests,
        model: body["model"]
            .as_str()
            .unwrap_or(configured_model)
            .to_owned(),
    })
}
