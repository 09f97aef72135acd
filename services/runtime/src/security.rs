//! TLS, mutual TLS and bearer tokens, for servers and for the clients that call them.
//!
//! Both are off by default: plaintext and no auth suit loopback and a pod network behind a
//! mesh. Turn TLS on with certificate files, and auth with tokens from files or environment
//! variables ([`SecretSource`]). Tokens are never logged (their `Debug` shows only a count), and a
//! request without a valid token is refused with `UNAUTHENTICATED` before it reaches a
//! service, so it touches no state. `grpc.health.v1.Health` stays open for probes.

use std::{
    future::Future,
    path::{Path, PathBuf},
    pin::Pin,
    sync::Arc,
    task::{Context, Poll},
};

use grapheqa_proto::Caller;
use serde::{Deserialize, Deserializer, Serialize, de::Error as _};
use subtle::{Choice, ConditionallySelectable as _, ConstantTimeEq as _};
use tonic::{
    Status,
    codegen::{Service, http},
    metadata::{AsciiMetadataValue, MetadataValue},
    transport::{Certificate, ClientTlsConfig, Endpoint, Identity, ServerTlsConfig},
};

/// `[<service>.server.tls]`: serve over TLS.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ServerTls {
    /// PEM files read together holding this server's certificate chain and its private key:
    /// `["server.crt", "server.key"]`, or one file holding both.
    pub identity: Vec<PathBuf>,
    /// When set, clients must present a certificate signed by this PEM CA (mutual TLS).
    pub client_ca_path: Option<PathBuf>,
}

/// `[<service>.server.auth]`: accepted bearer tokens. At least one token must be accepted.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ServerAuth {
    /// Where the accepted tokens come from, `[{ env = "VAR" }, { file = "path" }]`: a variable
    /// holds one token, a file one per line (blank lines and `#` comments ignored).
    pub tokens: Vec<SecretSource>,
}

/// Where a secret is read from, so that it stays out of the configuration file:
/// `{ env = "VAR" }` or `{ file = "path" }`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum SecretSource {
    /// An environment variable holding it.
    Env(String),
    /// A file holding it, one per line (blank lines and `#` comments ignored).
    File(PathBuf),
}

/// Read by hand rather than derived: serde's enum form would silently ignore a second key of
/// `{ env = "A", file = "b" }` instead of refusing it.
impl<'de> Deserialize<'de> for SecretSource {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Fields {
            env: Option<String>,
            file: Option<PathBuf>,
        }
        match Fields::deserialize(deserializer)? {
            Fields {
                env: Some(env),
                file: None,
            } => Ok(Self::Env(env)),
            Fields {
                env: None,
                file: Some(file),
            } => Ok(Self::File(file)),
            _ => Err(D::Error::custom(
                "set exactly one of `env` and `file`: { env = \"VAR\" } or { file = \"path\" }",
            )),
        }
    }
}

impl SecretSource {
    /// The secrets it holds: the variable's value, or the file's lines, trimmed; blank lines
    /// and `#` comments of a file are skipped.
    fn read(&self) -> Result<Vec<String>, SecurityError> {
        match self {
            Self::Env(name) => Ok(vec![read_env(name)?.trim().to_owned()]),
            Self::File(path) => {
                let bytes = read(path)?;
                let text = String::from_utf8_lossy(&bytes);
                Ok(token_lines(&text).map(str::to_owned).collect())
            }
        }
    }
}

impl std::fmt::Display for SecretSource {
    /// Where it comes from (never the secret): `$VAR` or the path.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Env(name) => write!(f, "${name}"),
            Self::File(path) => write!(f, "{}", path.display()),
        }
    }
}

/// How a client reaches a server: TLS roots, its own certificate for mutual TLS, a token.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClientSecurity {
    /// PEM CA that signed the servers' certificates; set it to use TLS (`https://` URLs).
    pub ca_path: Option<PathBuf>,
    /// PEM files read together holding the certificate chain and private key presented to
    /// servers that require mutual TLS: `["client.crt", "client.key"]`, or one file holding
    /// both; empty presents none.
    #[serde(default)]
    pub identity: Vec<PathBuf>,
    /// Server name to verify instead of the URL's host.
    pub domain: Option<String>,
    /// The bearer token sent with every call: `{ env = "VAR" }`, or `{ file = "path" }` whose
    /// first line is the token.
    pub token: Option<SecretSource>,
    /// `"gzip"` (default): frames sent to mapping and memory are gzip-compressed and every
    /// server is asked to gzip its responses (the environment's frames), so a frame costs a
    /// fraction of its raw ~3.3 MB on a slow link; `"none"` saves the CPU on a fast one.
    #[serde(default)]
    pub compression: Compression,
}

/// How a client compresses what it sends and asks servers to compress.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Compression {
    #[default]
    Gzip,
    None,
}

/// Why security settings could not be used, naming the file or variable.
#[derive(Debug, thiserror::Error)]
pub enum SecurityError {
    #[error("{}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("environment variable {0} is not set")]
    MissingEnv(String),
    #[error("{0}")]
    Invalid(String),
    #[error("TLS setup failed: {0}")]
    Tls(#[from] tonic::transport::Error),
}

fn read(path: &Path) -> Result<Vec<u8>, SecurityError> {
    std::fs::read(path).map_err(|source| SecurityError::Read {
        path: path.to_owned(),
        source,
    })
}

fn read_env(name: &str) -> Result<String, SecurityError> {
    std::env::var(name).map_err(|_| SecurityError::MissingEnv(name.to_owned()))
}

/// The certificate chain and private key in `files`, read together: tonic picks the
/// certificates and the key out of the PEM blocks, so any split between files works.
fn read_identity(key: &str, files: &[PathBuf]) -> Result<Identity, SecurityError> {
    if files.is_empty() {
        return Err(SecurityError::Invalid(format!(
            "{key} names no file: list the PEM certificate chain and its private key"
        )));
    }
    let mut pem = Vec::new();
    for file in files {
        pem.extend(read(file)?);
        pem.push(b'\n');
    }
    Ok(Identity::from_pem(&pem, &pem))
}

impl ServerTls {
    /// Loads the certificate files.
    pub fn load(&self) -> Result<ServerTlsConfig, SecurityError> {
        let identity = read_identity("server.tls.identity", &self.identity)?;
        let mut config = ServerTlsConfig::new().identity(identity);
        if let Some(ca) = &self.client_ca_path {
            config = config.client_ca_root(Certificate::from_pem(read(ca)?));
        }
        Ok(config)
    }
}

/// The accepted tokens. Compared in constant time; never printed.
#[derive(Clone)]
pub struct Tokens(Arc<Vec<Vec<u8>>>);

impl std::fmt::Debug for Tokens {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Tokens({} accepted)", self.0.len())
    }
}

fn token_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines()
        .map(str::trim)
        .filter(|line| !line.is_empty() && !line.starts_with('#'))
}

impl ServerAuth {
    /// Loads the accepted tokens; refuses an empty set, which would lock everyone out.
    pub fn load(&self) -> Result<Tokens, SecurityError> {
        let mut tokens = Vec::new();
        for source in &self.tokens {
            tokens.extend(source.read()?.into_iter().map(String::into_bytes));
        }
        tokens.retain(|t| !t.is_empty());
        if tokens.is_empty() {
            return Err(SecurityError::Invalid(
                "server.auth accepts no token: list a source in tokens".into(),
            ));
        }
        Ok(Tokens(Arc::new(tokens)))
    }
}

impl Tokens {
    /// Tokens given directly (tests, embedding).
    pub fn new(tokens: impl IntoIterator<Item = String>) -> Self {
        Self(Arc::new(
            tokens.into_iter().map(String::into_bytes).collect(),
        ))
    }

    /// The caller whose token `authorization` presents, if any token matches.
    fn caller(&self, authorization: Option<&http::HeaderValue>) -> Option<Caller> {
        let presented = authorization?.as_bytes().strip_prefix(b"Bearer ")?;
        // Every token is compared, in constant time, whatever matched: no timing signal
        // beyond the presented token's length.
        let (accepted, index) = self.0.iter().enumerate().fold(
            (Choice::from(0), 0u64),
            |(accepted, index), (i, token)| {
                let matches = token.as_slice().ct_eq(presented);
                (
                    accepted | matches,
                    u64::conditional_select(&index, &(i as u64), matches),
                )
            },
        );
        bool::from(accepted).then(|| Caller::token(index as usize))
    }
}

/// Paths served without a token, so load balancers and Kubernetes probes work.
const OPEN_PREFIX: &str = "/grpc.health.v1.Health/";

/// Tower layer that refuses requests without an accepted bearer token.
#[derive(Debug, Clone)]
pub struct BearerAuthLayer {
    tokens: Tokens,
}

impl BearerAuthLayer {
    pub fn new(tokens: Tokens) -> Self {
        Self { tokens }
    }
}

impl<S> tower::Layer<S> for BearerAuthLayer {
    type Service = BearerAuth<S>;

    fn layer(&self, inner: S) -> Self::Service {
        BearerAuth {
            inner,
            tokens: self.tokens.clone(),
        }
    }
}

/// The service [`BearerAuthLayer`] wraps around a server's routes.
#[derive(Debug, Clone)]
pub struct BearerAuth<S> {
    inner: S,
    tokens: Tokens,
}

type BoxFuture<T, E> = Pin<Box<dyn Future<Output = Result<T, E>> + Send>>;

impl<S, ReqBody, ResBody> Service<http::Request<ReqBody>> for BearerAuth<S>
where
    S: Service<http::Request<ReqBody>, Response = http::Response<ResBody>>,
    S::Future: Send + 'static,
    S::Error: Send + 'static,
    ResBody: Default + Send + 'static,
{
    type Response = S::Response;
    type Error = S::Error;
    type Future = BoxFuture<Self::Response, Self::Error>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, mut request: http::Request<ReqBody>) -> Self::Future {
        if request.uri().path().starts_with(OPEN_PREFIX) {
            return Box::pin(self.inner.call(request));
        }
        if let Some(caller) = self
            .tokens
            .caller(request.headers().get(http::header::AUTHORIZATION))
        {
            // The services read it back with `Caller::of` to bound and scope sessions.
            request.extensions_mut().insert(caller);
            return Box::pin(self.inner.call(request));
        }
        tracing::info!(method = %request.uri().path(), "refused: missing or invalid bearer token");
        let refusal = Status::unauthenticated("missing or invalid bearer token").into_http();
        Box::pin(async move { Ok(refusal) })
    }
}

impl ClientSecurity {
    /// An endpoint for `url` with these TLS settings (TLS when `ca_path` is set).
    pub fn endpoint(&self, url: &str) -> Result<Endpoint, SecurityError> {
        let mut endpoint = Endpoint::from_shared(url.to_owned())
            .map_err(|e| SecurityError::Invalid(format!("invalid URL {url:?}: {e}")))?;
        if let Some(ca) = &self.ca_path {
            let mut tls = ClientTlsConfig::new().ca_certificate(Certificate::from_pem(read(ca)?));
            if !self.identity.is_empty() {
                tls = tls.identity(read_identity("client.identity", &self.identity)?);
            }
            if let Some(domain) = &self.domain {
                tls = tls.domain_name(domain.clone());
            }
            endpoint = endpoint.tls_config(tls)?;
        }
        Ok(endpoint)
    }

    /// The `authorization` value to send, if a token is configured.
    pub fn bearer(&self) -> Result<Option<AsciiMetadataValue>, SecurityError> {
        let Some(source) = &self.token else {
            return Ok(None);
        };
        let token = source.read()?.into_iter().next().unwrap_or_default();
        if token.is_empty() {
            return Err(SecurityError::Invalid("the bearer token is empty".into()));
        }
        MetadataValue::try_from(format!("Bearer {token}"))
            .map(Some)
            .map_err(|_| SecurityError::Invalid("the bearer token is not printable ASCII".into()))
    }
}

/// Adds `authorization` to a request when a token is configured.
pub fn authorize<T>(request: &mut tonic::Request<T>, bearer: Option<&AsciiMetadataValue>) {
    if let Some(bearer) = bearer {
        request
            .metadata_mut()
            .insert("authorization", bearer.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(value: &str) -> http::HeaderValue {
        http::HeaderValue::from_str(value).unwrap()
    }

    #[test]
    fn only_exact_bearer_tokens_are_accepted_and_each_is_its_own_caller() {
        let tokens = Tokens::new(["s3cret".to_string(), "other".to_string()]);
        assert_eq!(
            tokens.caller(Some(&header("Bearer s3cret"))),
            Some(Caller::token(0))
        );
        assert_eq!(
            tokens.caller(Some(&header("Bearer other"))),
            Some(Caller::token(1))
        );
        for refused in [
            "Bearer s3cre",
            "Bearer s3cret2",
            "s3cret",
            "Basic s3cret",
            "Bearer ",
        ] {
            assert_eq!(tokens.caller(Some(&header(refused))), None, "{refused}");
        }
        assert_eq!(tokens.caller(None), None);
    }

    #[test]
    fn tokens_never_print() {
        let tokens = Tokens::new(["s3cret".to_string()]);
        assert_eq!(format!("{tokens:?}"), "Tokens(1 accepted)");
        let layer = BearerAuthLayer::new(tokens);
        assert!(!format!("{layer:?}").contains("s3cret"));
    }

    #[test]
    fn token_files_skip_comments_and_an_empty_set_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("tokens");
        std::fs::write(&path, "# robots\n\n  alpha  \nbeta\n").unwrap();
        let auth = ServerAuth {
            tokens: vec![SecretSource::File(path.clone())],
        };
        let tokens = auth.load().unwrap();
        assert!(tokens.caller(Some(&header("Bearer alpha"))).is_some());
        assert!(tokens.caller(Some(&header("Bearer beta"))).is_some());
        std::fs::write(&path, "# nothing\n").unwrap();
        assert!(
            auth.load()
                .unwrap_err()
                .to_string()
                .contains("accepts no token")
        );
        let client = ClientSecurity {
            token: Some(SecretSource::File(path)),
            ..Default::default()
        };
        assert!(client.bearer().is_err());
    }

    /// `{ env }` or `{ file }`, one of them: both, neither or another key is refused.
    #[test]
    fn a_secret_source_is_one_env_or_one_file() {
        use figment::providers::{Format as _, Toml};
        let parse = |text: &str| {
            figment::Figment::from(Toml::string(text))
                .extract::<ServerAuth>()
                .map(|a| a.tokens)
                .map_err(|e| e.to_string())
        };
        assert_eq!(
            parse("tokens = [{ env = \"T\" }, { file = \"t\" }]").unwrap(),
            vec![
                SecretSource::Env("T".into()),
                SecretSource::File("t".into())
            ]
        );
        for refused in [
            "tokens = [{ env = \"T\", file = \"t\" }]",
            "tokens = [{}]",
            "tokens = [{ path = \"t\" }]",
        ] {
            assert!(parse(refused).is_err(), "{refused}");
        }
        assert_eq!(SecretSource::Env("T".into()).to_string(), "$T");
    }
}
