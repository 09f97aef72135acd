//! The OpenAI-compatible chat completions backend: one client for OpenAI, Gemini's OpenAI
//! endpoint, vLLM, Ollama, llama.cpp's servers and Together. The schema goes where the server's
//! constrained decoding reads it ([`ResponseFormat`]; into the system prompt for the
//! `json_object` fallback); images go as base64 `data:` URLs with their MIME type, and message
//! content is a plain string when there is no image (chat templates of text-only models want
//! one). Ollama's native chat API differs only in path, body and reply envelope, so it lives here
//! too. Server quirks are configuration ([`OpenAiConfig`]), not code paths.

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

/// A chat request; a JSON reply's schema is embedded verbatim to keep its key order, in the one
/// field the configured [`ResponseFormat`] names; a free-text reply sends none.
#[derive(Debug, Serialize)]
pub(crate) struct ChatBody<'c> {
    #[serde(flatten)]
    fields: Value,
    #[serde(skip_serializing_if = "Option::is_none")]
    response_format: Option<FormatBody<'c>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    guided_json: Option<&'c RawValue>,
    #[serde(skip_serializing_if = "Option::is_none")]
    structured_outputs: Option<StructuredOutputsBody<'c>>,
    /// Ollama's native `format`.
    #[serde(skip_serializing_if = "Option::is_none")]
    format: Option<&'c RawValue>,
}

#[derive(Debug, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
enum FormatBody<'c> {
    JsonSchema {
        json_schema: JsonSchemaBody<'c>,
    },
    JsonObject {
        #[serde(skip_serializing_if = "Option::is_none")]
        schema: Option<&'c RawValue>,
    },
}

#[derive(Debug, Serialize)]
struct JsonSchemaBody<'c> {
    name: &'c str,
    strict: bool,
    schema: &'c RawValue,
}

#[derive(Debug, Serialize)]
struct StructuredOutputsBody<'c> {
    json: &'c RawValue,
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
            http: HttpClient::new(http, env)?,
            config: config.clone(),
            url: format!(
                "{}/{}",
                config.base_url.trim_end_matches('/'),
                match config.response_format {
                    ResponseFormat::OllamaFormat => "chat",
                    _ => "chat/completions",
                }
            ),
            headers,
        })
    }

    /// Whether schemas keep `additionalProperties` (config quirk).
    pub(crate) fn sends_additional_properties(&self) -> bool {
        self.config.additional_properties
    }

    /// Whether the model reads images (`vision`); the planner sends none otherwise.
    pub(crate) fn vision(&self) -> bool {
        self.config.vision
    }

    /// Whether the schema must keep to OpenAI's strict subset (no `maxLength`).
    pub(crate) fn strict_subset(&self) -> bool {
        self.config.response_format == ResponseFormat::JsonSchema
    }

    /// The request body for `conversation`.
    pub(crate) fn body<'c>(&self, conversation: &'c Conversation<'_>) -> ChatBody<'c> {
        let format = self.config.response_format;
        let schema = conversation.schema();
        let mut system = conversation.system.clone();
        if let (ResponseFormat::JsonObject, Some(schema)) = (format, schema) {
            system.push_str(
                "\n\nReply with one JSON object that validates against this JSON Schema:\n",
            );
            system.push_str(schema.get());
        }
        let native = format == ResponseFormat::OllamaFormat;
        let images = conversation.images;
        let user = if native {
            let b64 = |data: &[u8]| base64::engine::general_purpose::STANDARD.encode(data);
            let mut user = json!({"role": "user", "content": conversation.user});
            if !images.is_empty() {
                user["images"] = images.iter().map(|image| json!(b64(&image.data))).collect();
            }
            user
        } else if images.is_empty() {
            json!({"role": "user", "content": conversation.user})
        } else {
            let mut parts = vec![json!({"type": "text", "text": conversation.user})];
            parts.extend(images.iter().map(|image| {
                json!({"type": "image_url", "image_url": {"url": data_url(&image.mime_type, &image.data)}})
            }));
            json!({"role": "user", "content": parts})
        };
        // No system message when there is no system prompt (OpenEQA's judge sends none).
        let mut messages: Vec<_> = (!system.is_empty())
            .then(|| json!({"role": "system", "content": system}))
            .into_iter()
            .chain([user])
            .collect();
        for retry in &conversation.retries {
            messages.push(json!({"role": "assistant", "content": retry.reply}));
            messages.push(json!({"role": "user", "content": retry.feedback}));
        }
        let mut fields = json!({"model": self.config.model, "messages": messages});
        let fixed = conversation.sampling();
        let max_tokens = fixed.map_or(self.config.max_output_tokens, |s| s.max_tokens);
        let temperature = fixed.map(|s| s.temperature).or(self.config.temperature);
        let seed = fixed.map(|s| s.seed);
        // Ollama's native API takes sampling under `options`, the others at the top level.
        let sampling = if native {
            fields["stream"] = json!(false);
            fields["options"] = json!({"num_predict": max_tokens});
            &mut fields["options"]
        } else {
            fields[&self.config.max_tokens_field] = json!(max_tokens);
            &mut fields
        };
        if let Some(temperature) = temperature {
            sampling["temperature"] = json!(temperature);
        }
        if let Some(seed) = seed {
            sampling["seed"] = json!(seed);
        }
        let mut body = ChatBody {
            fields,
            response_format: None,
            guided_json: None,
            structured_outputs: None,
            format: None,
        };
        let Some(schema) = schema else {
            return body;
        };
        match format {
            ResponseFormat::JsonSchema | ResponseFormat::JsonSchemaNonstrict => {
                body.response_format = Some(FormatBody::JsonSchema {
                    json_schema: JsonSchemaBody {
                        name: conversation.schema_name,
                        strict: format == ResponseFormat::JsonSchema,
                        schema,
                    },
                });
            }
            ResponseFormat::JsonObjectSchema => {
                body.response_format = Some(FormatBody::JsonObject {
                    schema: Some(schema),
                });
            }
            ResponseFormat::GuidedJson => body.guided_json = Some(schema),
            ResponseFormat::StructuredOutputs => {
                body.structured_outputs = Some(StructuredOutputsBody { json: schema });
            }
            ResponseFormat::OllamaFormat => body.format = Some(schema),
            ResponseFormat::JsonObject => {
                body.response_format = Some(FormatBody::JsonObject { schema: None });
            }
        }
        body
    }

    pub(crate) async fn complete(
        &self,
        conversation: &Conversation<'_>,
    ) -> Result<ModelReply, BackendError> {
        let reply = self
            .http
            .post_json(&self.url, &self.headers, &self.body(conversation))
            .await
            .map_err(|error| error.naming_format(self.config.response_format))?;
        let reply = match self.config.response_format {
            ResponseFormat::OllamaFormat => {
                parse_ollama_reply(&reply.body, reply.requests, &self.config.model)
            }
            _ => parse_reply(&reply.body, reply.requests, &self.config.model),
        }?;
        self.http.charge_tokens(reply.tokens());
        Ok(reply)
    }
}

/// Reads Ollama's native reply: `message.content`, `done_reason`, the eval counts.
fn parse_ollama_reply(
    body: &Value,
    requests: u32,
    configured_model: &str,
) -> Result<ModelReply, BackendError> {
    let text = body["message"]["content"]
        .as_str()
        .ok_or_else(|| BackendError::Decode("no `message.content` in the reply".into()))?;
    let count = |field: &str| {
        body[field]
            .as_u64()
            .map_or(0, |n| u32::try_from(n).unwrap_or(u32::MAX))
    };
    Ok(ModelReply {
        text: text.to_owned(),
        tool_use_id: None,
        status: match body["done_reason"].as_str() {
            Some("length") => Err(ReplyError::Truncated),
            _ => Ok(()),
        },
        prompt_tokens: count("prompt_eval_count"),
        completion_tokens: count("eval_count"),
        requests,
        model: body["model"]
            .as_str()
            .unwrap_or(configured_model)
            .to_owned(),
    })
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
