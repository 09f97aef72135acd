//! The requests tests send most: an episode in a simulator house, an episode run to its last
//! event, and a stream of frames into mapping read to its end.

use grapheqa_proto::v1::{
    EnvironmentTarget, IntegrateRequest, IntegrateResponse, RunEpisodeRequest, SceneSpec,
    mapping_service_client::MappingServiceClient,
    orchestrator_service_client::OrchestratorServiceClient, run_episode_response::Event,
    scene_spec,
};
use tonic::transport::Channel;

/// An episode asking `question` in simulator house `seed` (floor 0), every other field at the
/// service defaults.
pub fn episode_in_house(question: &str, choices: Vec<String>, seed: u64) -> RunEpisodeRequest {
    RunEpisodeRequest {
        question: question.into(),
        choices,
        environment: Some(EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(seed)),
                floor: 0,
            }),
            ..Default::default()
        }),
        ..Default::default()
    }
}

/// Runs `request` and reads its events to the end; the last one (finished or failed).
pub async fn last_event(
    client: &mut OrchestratorServiceClient<Channel>,
    request: RunEpisodeRequest,
) -> Result<Option<Event>, tonic::Status> {
    let mut events = client.run_episode(request).await?.into_inner();
    let mut last = None;
    while let Some(event) = events.message().await? {
        last = event.event;
    }
    Ok(last)
}

/// Streams `requests` into mapping and collects the acks, or the status that ended the stream.
pub async fn integrate(
    client: &mut MappingServiceClient<Channel>,
    requests: Vec<IntegrateRequest>,
) -> (Vec<IntegrateResponse>, Option<tonic::Status>) {
    let mut acks = Vec::new();
    let mut stream = match client.integrate(tokio_stream::iter(requests)).await {
        Ok(response) => response.into_inner(),
        Err(status) => return (acks, Some(status)),
    };
    loop {
        match stream.message().await {
            Ok(Some(ack)) => acks.push(ack),
            Ok(None) => return (acks, None),
            Err(status) => return (acks, Some(status)),
        }
    }
}
