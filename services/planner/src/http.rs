//! The HTTP layer under every model backend: connect and request timeouts, the client-side rate
//! limits ([`RateLimiter`]), extra CA certificates and headers, and bounded retries with
//! exponential backoff and jitter on 429, 5xx, timeouts and connection errors, honouring
//! `Retry-After` (seconds or HTTP date). Other 4xx fail at once, and so does a 5xx whose body is
//! a request-validation error (llama-cpp-python answers those with 500; a retry cannot help).
//! Header values are never logged, and API keys travel in headers marked sensitive.

use std::time::Duration;

use rand::RngExt as _;
use reqwest::{
    StatusCode,
    header::{HeaderMap, HeaderName, HeaderValue, RETRY_AFTER},
};
use serde_json::Value;

use crate::{
    config::{EnvHeader, HeaderSetting, HttpConfig},
    error::{BackendError, SetupError},
    rate_limit::RateLimiter,
};

/// Looks up an environment variable.
pub(crate) type Env<'a> = dyn Fn(&str) -> Option<String> + 'a;

/// An API key read from the environment. Its `Debug` never shows it.
#[derive(Clone)]
pub(crate) struct ApiKey(String);

impl std::fmt::Debug for ApiKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ApiKey([redacted])")
    }
}

impl ApiKey {
    /// Reads `env_var` through `env` (the process environment in production); `None` when
    /// `env_var` is empty (servers without keys).
    pub(crate) fn from_env(env_var: &str, env: &Env<'_>) -> Result<Option<Self>, SetupError> {
        if env_var.is_empty() {
            return Ok(None);
        }
        match env(env_var) {
            Some(key) if !key.trim().is_empty() => Ok(Some(Self(key.trim().to_owned()))),
            _ => Err(SetupError::MissingApiKey(env_var.to_owned())),
        }
    }

    /// A header value carrying `prefix` + the key, marked sensitive so it is never printed.
    pub(crate) fn header(&self, prefix: &str) -> Result<HeaderValue, SetupError> {
        let mut value = HeaderValue::from_str(&format!("{prefix}{}", self.0)).map_err(|_| {
            SetupError::Http("the API key holds characters not allowed in a header".into())
        })?;
        value.set_sensitive(true);
        Ok(value)
    }
}

/// A JSON-over-HTTP client with the configured timeouts, limits, headers and retry policy.
#[derive(Debug, Clone)]
pub(crate) struct HttpClient {
    client: reqwest::Client,
    config: HttpConfig,
    limiter: RateLimiter,
    /// `headers`, sent with every request.
    headers: HeaderMap,
}

/// A successful reply and how many HTTP requests it took.
#[derive(Debug)]
pub(crate) struct HttpReply {
    pub body: Value,
    pub requests: u32,
}

/// The first 500 characters of an error body, for messages.
fn snippet(text: &str) -> String {
    let mut s: String = text.chars().take(500).collect();
    if s.len() < text.len() {
        s.push('…');
    }
    s
}

/// Whether an error body reports that the request failed validation: FastAPI/pydantic's error
/// list (`'loc': ('body', ...)`, "Input should be", "Field required"), as some servers wrap it
/// in a 500.
fn is_request_validation_error(body: &str) -> bool {
    [
        "'loc': ('body'",
        "\"loc\":[\"body\"",
        "\"loc\": [\"body\"",
        "Input should be",
        "Field required",
    ]
    .iter()
    .any(|marker| body.contains(marker))
}

/// `Retry-After` as delta-seconds or an HTTP date (a date in the past means now).
fn retry_after(headers: &HeaderMap) -> Option<Duration> {
    let text = headers.get(RETRY_AFTER)?.to_str().ok()?.trim();
    if let Ok(seconds) = text.parse::<f64>() {
        return (seconds.is_finite() && seconds >= 0.0).then(|| Duration::from_secs_f64(seconds));
    }
    let at = httpdate::parse_http_date(text).ok()?;
    Some(
        at.duration_since(std::time::SystemTime::now())
            .unwrap_or(Duration::ZERO),
    )
}

/// `[planner.http] headers`, the `{ env = "VAR" }` ones read through `env` and marked
/// sensitive.
fn extra_headers(config: &HttpConfig, env: &Env<'_>) -> Result<HeaderMap, SetupError> {
    let mut headers = HeaderMap::new();
    for (key, setting) in &config.headers {
        let name = HeaderName::from_bytes(key.as_bytes())
            .map_err(|_| SetupError::Http(format!("http.headers: {key:?} is not a header name")))?;
        let value = match setting {
            HeaderSetting::Text(text) => HeaderValue::from_str(text).map_err(|_| {
                SetupError::Http(format!("http.headers.{key}: not a valid header value"))
            })?,
            HeaderSetting::Env(EnvHeader { env: var }) => {
                let mut value = env(var)
                    .filter(|v| !v.trim().is_empty())
                    .ok_or_else(|| SetupError::MissingApiKey(var.clone()))
                    .and_then(|v| {
                        HeaderValue::from_str(v.trim()).map_err(|_| {
                            SetupError::Http(format!(
                                "http.headers.{key}: ${var} is not a valid header value"
                            ))
                        })
                    })?;
                value.set_sensitive(true);
                value
            }
        };
        headers.insert(name, value);
    }
    Ok(headers)
}

impl HttpClient {
    pub(crate) fn new(config: &HttpConfig, env: &Env<'_>) -> Result<Self, SetupError> {
        let mut builder = reqwest::Client::builder()
            .connect_timeout(Duration::from_secs_f64(config.connect_timeout_s))
            .timeout(Duration::from_secs_f64(config.request_timeout_s));
        if let Some(path) = &config.ca_path {
            let pem = std::fs::read(path)
                .map_err(|e| SetupError::Http(format!("http.ca_path {}: {e}", path.display())))?;
            let certificates = reqwest::Certificate::from_pem_bundle(&pem)
                .map_err(|e| SetupError::Http(format!("http.ca_path {}: {e}", path.display())))?;
            if certificates.is_empty() {
                return Err(SetupError::Http(format!(
                    "http.ca_path {}: holds no PEM certificate",
                    path.display()
                )));
            }
            for certificate in certificates {
                builder = builder.add_root_certificate(certificate);
            }
        }
        let client = builder
            .build()
            .map_err(|e| SetupError::Http(e.to_string()))?;
        Ok(Self {
            client,
            limiter: RateLimiter::new(config.requests_per_minute, config.tokens_per_minute),
            headers: extra_headers(config, env)?,
            config: config.clone(),
        })
    }

    /// Counts a reply's tokens against `tokens_per_minute`.
    pub(crate) fn charge_tokens(&self, tokens: u64) {
        self.limiter.charge_tokens(tokens);
    }

    /// The delay before retry number `retry` (1-based): exponential, capped, with equal jitter
    /// (half fixed, half uniform) so concurrent clients spread out.
    fn backoff(&self, retry: u32) -> Duration {
        let exponent = retry.saturating_sub(1).min(30);
        let [first_ms, longest_ms] = self.config.backoff_range_ms;
        let base_ms = first_ms.saturating_mul(1u64 << exponent).min(longest_ms);
        let half = base_ms / 2;
        Duration::from_millis(half + rand::rng().random_range(0..=base_ms - half))
    }

    /// POSTs `body` to `url` and parses the JSON reply, retrying transient failures.
    pub(crate) async fn post_json(
        &self,
        url: &str,
        headers: &HeaderMap,
        body: &impl serde::Serialize,
    ) -> Result<HttpReply, BackendError> {
        // The model call joins the trace of the Plan request that caused it.
        let mut headers = headers.clone();
        headers.extend(self.headers.clone());
        grapheqa_runtime::inject_trace_headers(&mut headers);
        let mut requests = 0;
        loop {
            self.limiter.acquire().await;
            requests += 1;
            let (failure, wait) = match self
                .client
                .post(url)
                .headers(headers.clone())
                .json(body)
                .send()
                .await
            {
                Ok(response) => {
                    let status = response.status();
                    let wait = retry_after(response.headers());
                    match response.bytes().await {
                        Ok(bytes) if status.is_success() => {
                            let body = serde_json::from_slice(&bytes).map_err(|e| {
                                BackendError::Decode(format!(
                                    "{e}: {}",
                                    snippet(&String::from_utf8_lossy(&bytes))
                                ))
                            })?;
                            return Ok(HttpReply { body, requests });
                        }
                        Ok(bytes) => {
                            let text = String::from_utf8_lossy(&bytes);
                            let message = snippet(&text);
                            if status == StatusCode::TOO_MANY_REQUESTS {
                                (BackendError::RateLimited { attempts: requests }, wait)
                            } else if status.is_server_error()
                                && !is_request_validation_error(&text)
                            {
                                (
                                    BackendError::Unavailable {
                                        attempts: requests,
                                        message: format!("HTTP {status}: {message}"),
                                    },
                                    wait,
                                )
                            } else {
                                return Err(BackendError::Rejected {
                                    status: status.as_u16(),
                                    message,
                                });
                            }
                        }
                        Err(e) if e.is_timeout() => {
                            (BackendError::Timeout { attempts: requests }, None)
                        }
                        Err(e) => (
                            BackendError::Unavailable {
                                attempts: requests,
                                message: e.to_string(),
                            },
                            None,
                        ),
                    }
                }
                Err(e) if e.is_timeout() => (BackendError::Timeout { attempts: requests }, None),
                Err(e) => (
                    BackendError::Unavailable {
                        attempts: requests,
                        message: e.without_url().to_string(),
                    },
                    None,
                ),
            };
            if requests > self.config.max_retries {
                return Err(failure);
            }
            let delay = match wait {
                Some(wait) if wait.as_secs_f64() > self.config.retry_after_max_s => {
                    return Err(failure);
                }
                Some(wait) => wait,
                None => self.backoff(requests),
            };
            tracing::warn!(
                url,
                requests,
                delay_ms = delay.as_millis() as u64,
                "retrying model API call: {failure}"
            );
            tokio::time::sleep(delay).await;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backoff_grows_is_capped_and_jittered() {
        let client = HttpClient::new(
            &HttpConfig {
                backoff_range_ms: [100, 1000],
                ..HttpConfig::default()
            },
            &|_| None,
        )
        .unwrap();
        for _ in 0..50 {
            let first = client.backoff(1).as_millis();
            assert!((50..=100).contains(&first), "{first}");
            let third = client.backoff(3).as_millis();
            assert!((200..=400).contains(&third), "{third}");
            let tenth = client.backoff(10).as_millis();
            assert!((500..=1000).contains(&tenth), "{tenth}");
        }
    }

    #[test]
    fn retry_after_reads_seconds_and_dates() {
        let mut headers = HeaderMap::new();
        headers.insert(RETRY_AFTER, HeaderValue::from_static("2"));
        assert_eq!(retry_after(&headers), Some(Duration::from_secs(2)));
        headers.insert(
            RETRY_AFTER,
            HeaderValue::from_static("Wed, 21 Oct 2015 07:28:00 GMT"),
        );
        assert_eq!(retry_after(&headers), Some(Duration::ZERO));
        let later = httpdate::fmt_http_date(std::time::SystemTime::now() + Duration::from_secs(30));
        headers.insert(RETRY_AFTER, HeaderValue::from_str(&later).unwrap());
        let wait = retry_after(&headers).unwrap();
        assert!(
            wait > Duration::from_secs(28) && wait <= Duration::from_secs(30),
            "{wait:?}"
        );
        headers.insert(RETRY_AFTER, HeaderValue::from_static("soon"));
        assert_eq!(retry_after(&headers), None);
    }

    #[test]
    fn api_keys_are_redacted() {
        let key = ApiKey("sk-secret-123".into());
        assert!(!format!("{key:?}").contains("secret"));
        let header = key.header("Bearer ").unwrap();
        assert!(header.is_sensitive());
        assert!(!format!("{header:?}").contains("secret"));
    }
}
