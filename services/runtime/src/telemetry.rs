//! Logs, traces and process signals.
//!
//! Logs go to stderr as text or JSON lines (span fields such as the episode id ride along on
//! every line). Traces are exported over OTLP/gRPC only when `OTEL_EXPORTER_OTLP_ENDPOINT` is
//! set — with it unset there is no exporter, only span ids in memory. W3C trace context
//! (`traceparent`) is read from incoming requests and written to outgoing gRPC and HTTP calls,
//! so one episode is one trace across orchestrator, mapping, memory, planner and the VLM API.

use opentelemetry::{
    global,
    propagation::{Extractor, Injector},
    trace::TracerProvider as _,
};
use opentelemetry_sdk::{
    Resource, metrics::SdkMeterProvider, propagation::TraceContextPropagator,
    trace::SdkTracerProvider,
};
use tonic::codegen::http::{HeaderMap, HeaderName, HeaderValue};
use tracing_opentelemetry::OpenTelemetrySpanExt as _;
use tracing_subscriber::{
    EnvFilter, Layer as _, fmt, layer::SubscriberExt as _, util::SubscriberInitExt as _,
};

/// How log lines are written to stderr.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LogFormat {
    /// Human-readable lines.
    #[default]
    Text,
    /// One JSON object per line, for log collectors.
    Json,
}

/// Keeps the exporters alive; dropping it flushes and shuts them down.
#[derive(Debug)]
#[must_use = "dropping the guard stops trace and metric export"]
pub struct Telemetry {
    provider: Option<SdkTracerProvider>,
    meters: Option<SdkMeterProvider>,
}

impl Drop for Telemetry {
    fn drop(&mut self) {
        if let Some(provider) = self.provider.take()
            && let Err(error) = provider.shutdown()
        {
            tracing::warn!(%error, "flushing traces failed");
        }
        if let Some(meters) = self.meters.take()
            && let Err(error) = meters.shutdown()
        {
            tracing::warn!(%error, "flushing metrics failed");
        }
    }
}

/// The meter every service records its metrics with (a no-op until [`init_tracing`] installs
/// an exporter). Instruments are named `grapheqa.<service>.<what>`.
pub fn meter() -> opentelemetry::metrics::Meter {
    global::meter("grapheqa")
}

/// Installs the global subscriber: level from `RUST_LOG` (default `info`), logs to stderr, and
/// OTLP trace export when `OTEL_EXPORTER_OTLP_ENDPOINT` is set (service name from
/// `OTEL_SERVICE_NAME`, else `service_name`). Call once, inside the tokio runtime. A second call
/// keeps the first subscriber.
pub fn init_tracing(service_name: &str, format: LogFormat) -> Telemetry {
    global::set_text_map_propagator(TraceContextPropagator::new());
    // Spans always carry trace contexts, so a request's `traceparent` is passed on even by a
    // service that exports nothing; only the exporter depends on the endpoint being set.
    let exporting = std::env::var_os("OTEL_EXPORTER_OTLP_ENDPOINT").is_some();
    let provider = match exporting.then(|| otlp_provider(service_name)) {
        Some(Ok(provider)) => provider,
        Some(Err(error)) => {
            eprintln!("warning: OTLP trace export disabled: {error}");
            SdkTracerProvider::builder().build()
        }
        None => SdkTracerProvider::builder().build(),
    };
    let traces = tracing_opentelemetry::layer().with_tracer(provider.tracer("grapheqa"));
    let filter = EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new("info"));
    let logs = fmt::layer().with_writer(std::io::stderr);
    let logs = match format {
        LogFormat::Text => logs.boxed(),
        LogFormat::Json => logs.json().with_current_span(true).boxed(),
    };
    let _already_set = tracing_subscriber::registry()
        .with(filter)
        .with(logs)
        .with(traces)
        .try_init();
    global::set_tracer_provider(provider.clone());
    let meters = exporting
        .then(|| otlp_meters(service_name))
        .and_then(|built| match built {
            Ok(meters) => Some(meters),
            Err(error) => {
                eprintln!("warning: OTLP metric export disabled: {error}");
                None
            }
        });
    if let Some(meters) = &meters {
        global::set_meter_provider(meters.clone());
    }
    Telemetry {
        provider: exporting.then_some(provider),
        meters,
    }
}

fn resource(service_name: &str) -> Resource {
    let name = std::env::var("OTEL_SERVICE_NAME").unwrap_or_else(|_| service_name.to_owned());
    Resource::builder().with_service_name(name).build()
}

fn otlp_meters(
    service_name: &str,
) -> Result<SdkMeterProvider, opentelemetry_otlp::ExporterBuildError> {
    let exporter = opentelemetry_otlp::MetricExporter::builder()
        .with_tonic()
        .build()?;
    Ok(SdkMeterProvider::builder()
        .with_resource(resource(service_name))
        .with_periodic_exporter(exporter)
        .build())
}

fn otlp_provider(
    service_name: &str,
) -> Result<SdkTracerProvider, opentelemetry_otlp::ExporterBuildError> {
    // The exporter reads OTEL_EXPORTER_OTLP_ENDPOINT (and _TIMEOUT, _HEADERS) itself.
    let exporter = opentelemetry_otlp::SpanExporter::builder()
        .with_tonic()
        .build()?;
    let name = std::env::var("OTEL_SERVICE_NAME").unwrap_or_else(|_| service_name.to_owned());
    Ok(SdkTracerProvider::builder()
        .with_resource(Resource::builder().with_service_name(name).build())
        .with_batch_exporter(exporter)
        .build())
}

struct HeaderMapCarrier<'a>(&'a mut HeaderMap);

impl Injector for HeaderMapCarrier<'_> {
    fn set(&mut self, key: &str, value: String) {
        if let (Ok(name), Ok(value)) = (
            HeaderName::from_bytes(key.as_bytes()),
            HeaderValue::from_str(&value),
        ) {
            self.0.insert(name, value);
        }
    }
}

struct HeaderMapReader<'a>(&'a HeaderMap);

impl Extractor for HeaderMapReader<'_> {
    fn get(&self, key: &str) -> Option<&str> {
        self.0.get(key).and_then(|value| value.to_str().ok())
    }

    fn keys(&self) -> Vec<&str> {
        self.0.keys().map(HeaderName::as_str).collect()
    }
}

/// Makes `span` a child of the trace an incoming request carries, if any.
pub fn continue_trace(span: &tracing::Span, headers: &HeaderMap) {
    let parent = global::get_text_map_propagator(|p| p.extract(&HeaderMapReader(headers)));
    let _ = span.set_parent(parent);
}

/// Writes the current span's trace context into outgoing HTTP headers (VLM API calls).
pub fn inject_trace_headers(headers: &mut HeaderMap) {
    let context = tracing::Span::current().context();
    global::get_text_map_propagator(|p| p.inject_context(&context, &mut HeaderMapCarrier(headers)));
}

/// Writes the current span's trace context into an outgoing gRPC request's metadata.
pub fn inject_trace_metadata<T>(request: &mut tonic::Request<T>) {
    let mut headers = std::mem::take(request.metadata_mut()).into_headers();
    inject_trace_headers(&mut headers);
    *request.metadata_mut() = tonic::metadata::MetadataMap::from_headers(headers);
}

/// Resolves on Ctrl-C or, on Unix, SIGTERM (what Kubernetes and Docker send to stop a pod).
pub async fn shutdown_signal() {
    let ctrl_c = async {
        if let Err(error) = tokio::signal::ctrl_c().await {
            tracing::warn!(%error, "cannot listen for Ctrl-C");
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(error) => {
                tracing::warn!(%error, "cannot listen for SIGTERM");
                std::future::pending::<()>().await;
            }
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => tracing::info!("received Ctrl-C"),
        () = terminate => tracing::info!("received SIGTERM"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Installs a tracer (no exporter) so spans have OpenTelemetry contexts, as in production.
    fn with_tracer<R>(f: impl FnOnce() -> R) -> R {
        global::set_text_map_propagator(TraceContextPropagator::new());
        let provider = SdkTracerProvider::builder().build();
        let subscriber = tracing_subscriber::registry()
            .with(tracing_opentelemetry::layer().with_tracer(provider.tracer("test")));
        tracing::subscriber::with_default(subscriber, f)
    }

    #[test]
    fn incoming_trace_continues_into_outgoing_calls() {
        let trace_id = "4bf92f3577b34da6a3ce929d0e0e4736";
        let mut incoming = HeaderMap::new();
        incoming.insert(
            "traceparent",
            HeaderValue::from_str(&format!("00-{trace_id}-00f067aa0ba902b7-01")).unwrap(),
        );
        let (http, grpc) = with_tracer(|| {
            let span = tracing::info_span!("grpc");
            continue_trace(&span, &incoming);
            let _entered = span.enter();
            let mut http = HeaderMap::new();
            inject_trace_headers(&mut http);
            let mut grpc = tonic::Request::new(());
            inject_trace_metadata(&mut grpc);
            (http, grpc)
        });
        let http = http
            .get("traceparent")
            .unwrap()
            .to_str()
            .unwrap()
            .to_owned();
        assert!(http.starts_with(&format!("00-{trace_id}-")), "{http}");
        // A new span id: the outgoing call is a child, not a copy of the caller.
        assert!(!http.contains("00f067aa0ba902b7"), "{http}");
        let grpc = grpc
            .metadata()
            .get("traceparent")
            .unwrap()
            .to_str()
            .unwrap();
        assert!(grpc.starts_with(&format!("00-{trace_id}-")), "{grpc}");
    }

    #[test]
    fn without_an_incoming_trace_a_new_one_starts() {
        let http = with_tracer(|| {
            let span = tracing::info_span!("grpc");
            continue_trace(&span, &HeaderMap::new());
            let _entered = span.enter();
            let mut http = HeaderMap::new();
            inject_trace_headers(&mut http);
            http
        });
        let value = http.get("traceparent").unwrap().to_str().unwrap();
        assert_eq!(value.len(), 55, "{value}");
    }
}
