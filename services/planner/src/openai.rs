//! The OpenAI-compatible chat completions backend: one client for OpenAI, Gemini's OpenAI
//! endpoint, vLLM, Ollama's `/v1`, llama.cpp's server and Together. The schema goes in
//! `response_format` (or, for servers without `json_schema`, into the system prompt with
//! `json_object`); images go as base64 `data:` URLs with their MIME type. Server quirks are
//! configuration ([`OpenAiConfig`]), not code paths.

use base64::Engine as _;
use reqwest::header::{AUTHORIZATION, HeaderMap};
use serde::Serialize;
use serde_json::{Value, json, value::RawValue};

use crate::{
    config::{HttpConfig, OpenAiConfig, ResponseFormat},
    error::{BackendError, ReplyError, SetupError},
    http::{ApiKey, Env, HttpClient},
    model::{Conversation, ModelReply, usage_field},
};

/// The client of one OpenAI-compatible server.
#[derive(Debug)]
pub(crate) struct OpenAiClient {
    http: HttpClient,
    config: OpenAiConfig,
    url: String,
    headers: HeaderMap,
}

/// A chat completions request; the schema is embedded verbatim to keep its key order.
#[derive(Debug, Serialize)]
pub(crate) struct ChatBody<'c> {
    #[serde(flatten)]
    fields: Value,
    response_format: FormatBody<'c>,
}

#[derive(Debug, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
enum FormatBody<'c> {
    JsonSchema { json_schema: JsonSchemaBody<'c> },
    JsonObject,
}

#[derive(Debug, Serialize)]
struct JsonSchemaBody<'c> {
    name: &'c str,
    strict: bool,
    schema: &'c RawValue,
}

/// `data:<mime>;base64,<data>`.
pub(crate) fn data_url(mime_type: &str, data: &[u8]) -> String {
    format!(
        "data:{mime_type};base64,{}",
        base64::engine::general_purpose::STANDARD.encode(data)
    )
}

impl OpenAiClient {
    /// Reads the API key from `config.api_key_env` (unless empty).
    pub(crate) fn new(
        config: &OpenAiConfig,
        http: &HttpConfig,
        env: &Env<'_>,
    ) -> Result<Self, SetupError> {
        let mut headers = HeaderMap::new();
        if let Some(key) = ApiKey::from_env(&config.api_key_env, env)? {
            headers.insert(AUTHORIZATION, key.header("Bearer ")?);
        }
        Ok(Self {
            http: HttpClient::new(http)?,
            config: config.clone(),
            url: format!("{}/chat/completions", config.base_url.trim_end_matches('/')),
            headers,
        })
    }

    /// Whether schemas keep `additionalProperties` (config quirk).
    pub(crate) fn sends_additional_properties(&self) -> bool {
        self.config.additional_properties
    }

    /// The request body for `conversation`.
    pub(crate) fn body<'c>(&self, conversation: &'c Conversation<'_>) -> ChatBody<'c> {
        let mut system = conversation.system.clone();
        let response_format = match self.config.response_format {
            ResponseFormat::JsonSchema => FormatBody::JsonSchema {
                json_schema: JsonSchemaBody {
                    name: conversation.schema_name,
                    strict: self.config.strict,
                    schema: &conversation.schema,
                },
            },
            ResponseFormat::JsonObject => {
                system.push_str(
                    "\n\nReply with one JSON object that validates against this JSON Schema:\n",
                );
                system.push_str(conversation.schema.get());
                FormatBody::JsonObject
            }
        };
        let mut user = vec![json!({"type": "text", "text": conversation.user})];
        user.extend(conversation.images.iter().map(|image| {
            json!({"type": "image_url", "image_url": {"url": data_url(&image.mime_type, &image.data)}})
        }));
        let mut messages = vec![
            json!({"role": "system", "content": system}),
            json!({"role": "user", "content": user}),
        ];
        for retry in &conversation.retries {
            messages.push(json!({"role": "assistant", "content": retry.reply}));
            messages.push(json!({"role": "user", "content": retry.feedback}));
        }
        let mut fields = json!({"model": self.config.model, "messages": messages});
        fields[&self.config.max_tokens_field] = json!(self.config.max_output_tokens);
        if let Some(temperature) = self.config.temperature {
            fields["temperature"] = json!(temperature);
        }
        ChatBody {
            fields,
            response_format,
        }
    }

    pub(crate) async fn complete(
        &self,
        conversation: &Conversation<'_>,
    ) -> Result<ModelReply, BackendError> {
        let reply = self
            .http
            .post_json(&self.url, &self.headers, &self.body(conversation))
            .await?;
        parse_reply(&reply.body, reply.requests, &self.config.model)
    }
}

/// Reads the first choice: its text, and whether it was cut off or refused.
fn parse_reply(
    body: &Value,
    requests: u32,
    configured_model: &str,
) -> Result<ModelReply, BackendError> {
    let choice = body["choices"]
        .get(0)
        .ok_or_else(|| BackendError::Decode("no `choices[0]` in the reply".into()))?;
    let message = &choice["message"];
    let text = match &message["content"] {
        Value::String(text) => text.clone(),
        // Some servers send content parts even for text.
        Value::Array(parts) => parts.iter().filter_map(|p| p["text"].as_str()).collect(),
        _ => String::new(),
    };
    let status = if let Some(refusal) = message["refusal"].as_str().filter(|r| !r.is_empty()) {
        Err(ReplyError::Refused(refusal.to_owned()))
    } else {
        match choice["finish_reason"].as_str() {
            Some("length") => Err(ReplyError::Truncated),
            Some("content_filter") => {
                Err(ReplyError::Refused("stopped by the content filter".into()))
            }
            _ => Ok(()),
        }
    };
    Ok(ModelReply {
        text,
        tool_use_id: None,
        status,
        prompt_tokens: usage_field(body, "prompt_tokens"),
        completion_tokens: usage_field(body, "completion_tokens"),
        requests,
        model: body["model"]
            .as_str()
            .unwrap_or(configured_model)
            .to_owned(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_and_truncation_are_reply_errors() {
        let refused = json!({"choices": [{"message": {"content": null, "refusal": "no"}, "finish_reason": "stop"}]});
        assert_eq!(
            parse_reply(&refused, 1, "m").unwrap().status,
            Err(ReplyError::Refused("no".into()))
        );
        let cut = json!({"choices": [{"message": {"content": "{\"a\""}, "finish_reason": "length"}],
                         "usage": {"prompt_tokens": 10, "completion_tokens": 4}, "model": "gpt-4o-2024"});
        let reply = parse_reply(&cut, 2, "m").unwrap();
        assert_eq!(reply.status, Err(ReplyError::Truncated));
        assert_eq!(
            (reply.prompt_tokens, reply.completion_tokens, reply.requests),
            (10, 4, 2)
        );
        assert_eq!(reply.model, "gpt-4o-2024");
        assert!(matches!(
            parse_reply(&json!({}), 1, "m"),
            Err(BackendError::Decode(_))
        ));
    }

    #[test]
    fn images_become_data_urls_with_their_mime_type() {
        assert_eq!(
            data_url("image/jpeg", b"abc"),
            "data:image/jpeg;base64,YWJj"
        );
    }
}
