//! One episode is one trace: the W3C trace context of an incoming `Plan` request reaches the
//! planner's outgoing HTTP call to the VLM API (captured by a real mock HTTP server).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_planner::PlannerGrpc;
use grapheqa_proto::v1::{PlanRequest, planner_service_client::PlannerServiceClient};
use grapheqa_runtime::{LogFormat, ServiceSet};
use grapheqa_tests::{MockVlm, TestServer, vlm::Canned};

#[tokio::test]
async fn the_incoming_trace_reaches_the_vlm_http_call() {
    // Production's subscriber (with its OpenTelemetry layer) so spans carry trace contexts.
    // The exporter stays off: OTEL_EXPORTER_OTLP_ENDPOINT is unset.
    let _telemetry = grapheqa_runtime::init_tracing("grapheqa-test", LogFormat::Text);

    // A client error: the planner does not retry it, which keeps the test short.
    let vlm =
        MockVlm::scripted(|_| Canned::status(400, "{\"error\":{\"message\":\"no model here\"}}"))
            .await;
    let config = vlm.planner_config();
    let planner =
        TestServer::start(ServiceSet::new().add_service(PlannerGrpc::server(&config).unwrap()))
            .await;

    let trace_id = "4bf92f3577b34da6a3ce929d0e0e4736";
    let mut request = tonic::Request::new(PlanRequest {
        question: "Is there a kettle in the kitchen?".into(),
        choices: vec!["Yes".into(), "No".into()],
        scene_graph: Some(grapheqa_planner::fixture::small_house()),
        ..Default::default()
    });
    request.metadata_mut().insert(
        "traceparent",
        format!("00-{trace_id}-00f067aa0ba902b7-01")
            .parse()
            .unwrap(),
    );
    let mut client = PlannerServiceClient::new(planner.channel().await);
    let status = client.plan(request).await.unwrap_err();
    assert_eq!(status.code(), tonic::Code::FailedPrecondition, "{status:?}");

    let seen: Vec<String> = vlm
        .requests()
        .iter()
        .map(|r| {
            r.headers
                .get("traceparent")
                .map(|v| v.to_str().unwrap().to_owned())
                .unwrap_or_default()
        })
        .collect();
    assert_eq!(seen.len(), 1, "one model call, not retried: {seen:?}");
    assert!(
        seen[0].starts_with(&format!("00-{trace_id}-")),
        "the VLM call carries the caller's trace: {seen:?}"
    );
    planner.stop().await.unwrap();
}
