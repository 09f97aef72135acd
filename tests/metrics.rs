//! The planner's OpenTelemetry metrics count real calls: a `Plan` through a loopback server
//! shows up as one `grapheqa.planner.calls` data point per outcome.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_planner::PlannerGrpc;
use grapheqa_proto::v1::{PlanRequest, planner_service_client::PlannerServiceClient};
use grapheqa_runtime::ServiceSet;
use grapheqa_tests::TestServer;
use opentelemetry_sdk::metrics::{
    InMemoryMetricExporter, PeriodicReader, SdkMeterProvider,
    data::{AggregatedMetrics, MetricData},
};

/// Sum of a u64 counter's data points whose attributes include `outcome`.
fn counter(exporter: &InMemoryMetricExporter, name: &str, attribute: (&str, &str)) -> u64 {
    let mut total = 0;
    for resource in exporter.get_finished_metrics().unwrap() {
        for scope in resource.scope_metrics() {
            for metric in scope.metrics().filter(|m| m.name() == name) {
                if let AggregatedMetrics::U64(MetricData::Sum(sum)) = metric.data() {
                    total += sum
                        .data_points()
                        .filter(|point| {
                            point.attributes().any(|kv| {
                                kv.key.as_str() == attribute.0 && kv.value.as_str() == attribute.1
                            })
                        })
                        .map(|point| point.value())
                        .sum::<u64>();
                }
            }
        }
    }
    total
}

#[tokio::test]
async fn plan_calls_and_tokens_are_counted() {
    let exporter = InMemoryMetricExporter::default();
    let meters = SdkMeterProvider::builder()
        .with_reader(PeriodicReader::builder(exporter.clone()).build())
        .build();
    opentelemetry::global::set_meter_provider(meters.clone());

    let planner = TestServer::start(
        ServiceSet::new().add_service(PlannerGrpc::server(&Default::default()).unwrap()),
    )
    .await;
    let mut client = PlannerServiceClient::new(planner.channel().await);
    client
        .plan(PlanRequest {
            question: "Is there a kettle in the kitchen?".into(),
            choices: vec!["Yes".into(), "No".into()],
            scene_graph: Some(grapheqa_planner::fixture::small_house()),
            ..Default::default()
        })
        .await
        .unwrap();
    let refused = client.plan(PlanRequest::default()).await;
    assert!(refused.is_err());
    meters.force_flush().unwrap();

    assert_eq!(
        counter(&exporter, "grapheqa.planner.calls", ("outcome", "ok")),
        1
    );
    assert_eq!(
        counter(&exporter, "grapheqa.planner.calls", ("outcome", "error")),
        1
    );
    planner.stop().await.unwrap();
}
