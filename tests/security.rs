//! TLS, mutual TLS and bearer tokens on a real server: a plaintext client, a client without a
//! certificate and a wrong token are refused, touching no state; the right client is served;
//! health stays open for probes. With a token required by every service, an episode runs to
//! the end: the orchestrator's unary and streamed calls all carry it. Each token is its own
//! client of a stateful service, with its own session quota and only its own sessions.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{
    path::Path,
    sync::{Arc, Mutex},
    time::Duration,
};

use grapheqa_orchestrator::{OrchestratorConfig, server::OrchestratorGrpc};
use grapheqa_proto::v1::{
    DeleteMapSessionRequest, GetOccupancyRequest, IntegrateRequest, ListEpisodesRequest,
    ListMapSessionsRequest, ListMemorySessionsRequest, LoopOverrides, RunEpisodeRequest,
    mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
    orchestrator_service_client::OrchestratorServiceClient, run_episode_response::Event,
};
use grapheqa_runtime::{
    ServerConfig, ServiceSet,
    security::{ClientSecurity, SecretSource, ServerAuth, ServerTls, authorize},
};
use grapheqa_stack::StackConfig;
use grapheqa_tests::{Stack, TestServer, requests};
use rcgen::{BasicConstraints, CertificateParams, CertifiedIssuer, IsCa, KeyPair};
use tonic::Code;
use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

/// A CA, a server certificate for 127.0.0.1/localhost and a client certificate, as PEM files.
fn write_pki(dir: &Path) {
    let mut ca_params = CertificateParams::new(Vec::<String>::new()).unwrap();
    ca_params.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
    let ca = CertifiedIssuer::self_signed(ca_params, KeyPair::generate().unwrap()).unwrap();
    std::fs::write(dir.join("ca.pem"), ca.pem()).unwrap();
    for (name, names) in [
        (
            "server",
            vec!["localhost".to_string(), "127.0.0.1".to_string()],
        ),
        ("client", vec!["robot-1".to_string()]),
    ] {
        let key = KeyPair::generate().unwrap();
        let cert = CertificateParams::new(names)
            .unwrap()
            .signed_by(&key, &ca)
            .unwrap();
        std::fs::write(dir.join(format!("{name}.pem")), cert.pem()).unwrap();
        std::fs::write(dir.join(format!("{name}.key")), key.serialize_pem()).unwrap();
        // The key before the chain, in one file.
        std::fs::write(
            dir.join(format!("{name}-identity.pem")),
            key.serialize_pem() + &cert.pem(),
        )
        .unwrap();
    }
}

async fn secured_server(dir: &Path) -> TestServer {
    std::fs::write(dir.join("tokens"), "# accepted\nrobot-token\n").unwrap();
    let config = OrchestratorConfig {
        record_dir: dir.join("episodes"),
        server: ServerConfig {
            tls: Some(ServerTls {
                // One file holding the chain and the key: the reading picks each out.
                identity: vec![dir.join("server-identity.pem")],
                client_ca_path: Some(dir.join("ca.pem")),
            }),
            auth: Some(ServerAuth {
                tokens: vec![SecretSource::File(dir.join("tokens"))],
            }),
            ..ServerConfig::on_port(0)
        },
        ..OrchestratorConfig::default()
    };
    let set = ServiceSet::for_server(&config.server)
        .unwrap()
        .add_service(OrchestratorGrpc::server(&config).unwrap());
    TestServer::start(set).await
}

fn client_security(dir: &Path, with_cert: bool) -> ClientSecurity {
    ClientSecurity {
        ca_path: Some(dir.join("ca.pem")),
        identity: match with_cert {
            true => vec![dir.join("client.pem"), dir.join("client.key")],
            false => Vec::new(),
        },
        domain: Some("localhost".into()),
        ..Default::default()
    }
}

async fn tls_client(
    server: &TestServer,
    security: &ClientSecurity,
) -> Result<OrchestratorServiceClient<tonic::transport::Channel>, tonic::transport::Error> {
    let channel = security
        .endpoint(&format!("https://{}", server.addr))
        .unwrap()
        .connect_timeout(Duration::from_secs(5))
        .connect()
        .await?;
    Ok(OrchestratorServiceClient::new(channel))
}

fn with_token<T>(message: T, token: &str) -> tonic::Request<T> {
    let mut request = tonic::Request::new(message);
    let bearer = format!("Bearer {token}").parse().unwrap();
    authorize(&mut request, Some(&bearer));
    request
}

fn episode_request() -> RunEpisodeRequest {
    requests::episode_in_house("Is there a kettle?", vec![], 1)
}

#[tokio::test]
async fn tls_and_token_gate_every_rpc_but_health() {
    let dir = tempfile::tempdir().unwrap();
    write_pki(dir.path());
    let server = secured_server(dir.path()).await;

    // Plaintext is refused: the server speaks only TLS.
    let mut plaintext = OrchestratorServiceClient::new(server.channel().await);
    let status = plaintext
        .list_episodes(with_token(ListEpisodesRequest {}, "robot-token"))
        .await
        .unwrap_err();
    assert_ne!(status.code(), Code::Ok, "{status:?}");

    // TLS without a client certificate is refused by mutual TLS.
    let no_cert = match tls_client(&server, &client_security(dir.path(), false)).await {
        Ok(mut client) => client
            .list_episodes(with_token(ListEpisodesRequest {}, "robot-token"))
            .await
            .is_err(),
        Err(_) => true,
    };
    assert!(no_cert, "a client without a certificate was served");

    let mut client = tls_client(&server, &client_security(dir.path(), true))
        .await
        .unwrap();
    // No token and a wrong token: UNAUTHENTICATED, and the episode is never started.
    let status = client.run_episode(episode_request()).await.unwrap_err();
    assert_eq!(status.code(), Code::Unauthenticated, "{status:?}");
    let status = client
        .run_episode(with_token(episode_request(), "robot-tokens"))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::Unauthenticated, "{status:?}");

    // The right token is served, and shows no episode was created by the refused calls.
    let listed = client
        .list_episodes(with_token(ListEpisodesRequest {}, "robot-token"))
        .await
        .unwrap()
        .into_inner();
    assert!(listed.records.is_empty(), "{listed:?}");
    assert!(!dir.path().join("episodes").exists());

    // Health needs no token, so probes work.
    let tls_channel = client_security(dir.path(), true)
        .endpoint(&format!("https://{}", server.addr))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let health = HealthClient::new(tls_channel)
        .check(HealthCheckRequest::default())
        .await
        .unwrap()
        .into_inner();
    assert_eq!(health.status, 1, "{health:?}");

    server.stop().await.unwrap();
}

/// A stack whose mapping, memory, planner and simulator require the token `stack-token`
/// (written under `dir`), which the orchestrator sends them; records go under `dir` too.
fn tokens_everywhere(dir: &Path) -> StackConfig {
    let tokens = dir.join("tokens");
    std::fs::write(&tokens, "stack-token\n").unwrap();
    let auth = Some(ServerAuth {
        tokens: vec![SecretSource::File(tokens.clone())],
    });
    let mut config = StackConfig::default();
    config.mapping.server.auth = auth.clone();
    config.memory.server.auth = auth.clone();
    config.planner.server.auth = auth.clone();
    config.sim.server.auth = auth;
    for client in config.orchestrator.clients.all_mut() {
        client.token = Some(SecretSource::File(tokens.clone()));
    }
    config.orchestrator.record_dir = dir.join("episodes");
    // What these tests check is who may call whom, not the frames.
    config.sim.camera = grapheqa_tests::frames::small_camera();
    config.orchestrator.record_frames.every_n = 0;
    config
}

/// Issue 17: mapping, memory, planner and the simulator all require a token; the episode runs
/// to the end (the frame streams into mapping and memory carry it too), a caller without the
/// token cannot list the sessions, and the episode frees them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_episode_runs_with_a_token_required_by_every_service() {
    let dir = tempfile::tempdir().unwrap();
    let stack = Stack::start(tokens_everywhere(dir.path()), None).await;

    let request = RunEpisodeRequest {
        choices: vec!["yes".into(), "no".into()],
        overrides: Some(LoopOverrides {
            max_steps: Some(2),
            ..Default::default()
        }),
        ..episode_request()
    };
    let last = requests::last_event(&mut stack.client().await, request)
        .await
        .unwrap();
    assert!(
        matches!(last, Some(Event::Finished(_))),
        "the episode ends: {last:?}"
    );

    let mut mapping = MappingServiceClient::new(stack.mapping.channel().await);
    let status = mapping
        .list_map_sessions(ListMapSessionsRequest {})
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::Unauthenticated, "{status:?}");
    let maps = mapping
        .list_map_sessions(with_token(ListMapSessionsRequest {}, "stack-token"))
        .await
        .unwrap()
        .into_inner();
    let memories = MemoryServiceClient::new(stack.memory.channel().await)
        .list_memory_sessions(with_token(ListMemorySessionsRequest {}, "stack-token"))
        .await
        .unwrap()
        .into_inner();
    assert!(maps.session_ids.is_empty(), "{maps:?}");
    assert!(memories.session_ids.is_empty(), "{memories:?}");
}

/// Issue 20: the services' token never reaches an environment a client names. With a token
/// required by mapping, memory, planner and the simulator, an episode runs against a
/// client-named simulator that records every request's metadata: it saw calls, none with a
/// token; an address the operator did not allow is refused before anything starts.
#[tokio::test]
async fn a_client_named_environment_gets_no_token_and_must_be_allowed() {
    let dir = tempfile::tempdir().unwrap();

    // The client's environment: a plain simulator that notes each request's authorization.
    let seen: Arc<Mutex<Vec<Option<String>>>> = Arc::default();
    let record = {
        let seen = Arc::clone(&seen);
        move |request: tonic::Request<()>| {
            let authorization = request
                .metadata()
                .get("authorization")
                .map(|v| v.to_str().unwrap_or("<binary>").to_owned());
            seen.lock().unwrap().push(authorization);
            Ok(request)
        }
    };
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let robot = format!("http://{}", listener.local_addr().unwrap());
    let mut sim = grapheqa_sim::SimConfig::default();
    sim.camera.resolution = [96, 72];
    tokio::spawn(
        tonic::transport::Server::builder()
            .layer(tonic::service::InterceptorLayer::new(record))
            .add_service(grapheqa_sim::SimGrpc::server(&sim))
            .serve_with_incoming(tonic::transport::server::TcpIncoming::from(listener)),
    );

    let mut config = tokens_everywhere(dir.path());
    config.orchestrator.external_environments.allowed_addresses = vec![robot.clone()];
    let stack = Stack::start(config, None).await;

    let at = |address: &str| {
        let mut request = RunEpisodeRequest {
            choices: vec!["yes".into(), "no".into()],
            overrides: Some(LoopOverrides {
                max_steps: Some(2),
                ..Default::default()
            }),
            ..episode_request()
        };
        request.environment.as_mut().unwrap().address = address.into();
        request
    };
    let mut client = stack.client().await;
    let status = client
        .run_episode(at("http://127.0.0.1:9"))
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument, "{status:?}");
    assert!(
        status.message().starts_with("environment.address"),
        "{status:?}"
    );

    let last = requests::last_event(&mut client, at(&robot)).await.unwrap();
    assert!(
        matches!(last, Some(Event::Finished(_))),
        "the episode ends: {last:?}"
    );
    let seen = seen.lock().unwrap();
    assert!(seen.len() >= 2, "reset and close at least: {seen:?}");
    assert!(seen.iter().all(Option::is_none), "{seen:?}");
}

/// Issue 17: each bearer token is its own client of a stateful service. One token holder
/// can open only `max_sessions_per_client` maps, sees and deletes only its own (even under an
/// id another client uses), and the other client's maps are untouched by anything it does.
#[tokio::test]
async fn sessions_are_bounded_and_scoped_per_token() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("tokens"), "robot-token\nflood-token\n").unwrap();
    let mut config = grapheqa_mapping::MappingConfig::default();
    config.sessions.max_sessions = 4;
    config.sessions.max_sessions_per_client = Some(2);
    config.server.auth = Some(ServerAuth {
        tokens: vec![SecretSource::File(dir.path().join("tokens"))],
    });
    let set = ServiceSet::for_server(&config.server)
        .unwrap()
        .add_service(grapheqa_mapping::MappingGrpc::server(&config));
    let server = TestServer::start(set).await;
    let mut mapping = MappingServiceClient::new(server.channel().await);
    let frame = grapheqa_tests::frames::simulated(2, 1).remove(0);
    let open = |session_id: &str, token: &str| {
        let request = IntegrateRequest {
            session_id: session_id.into(),
            frame: Some(frame.clone()),
            floor_z_m: None,
        };
        with_token(tokio_stream::iter([request]), token)
    };
    async fn acked(
        mapping: &mut MappingServiceClient<tonic::transport::Channel>,
        request: tonic::Request<
            impl tokio_stream::Stream<Item = IntegrateRequest> + Send + 'static,
        >,
    ) -> Result<(), tonic::Status> {
        let mut acks = mapping.integrate(request).await?.into_inner();
        while acks.message().await?.is_some() {}
        Ok(())
    }
    let list = async |mapping: &mut MappingServiceClient<_>, token: &str| {
        mapping
            .list_map_sessions(with_token(ListMapSessionsRequest {}, token))
            .await
            .unwrap()
            .into_inner()
            .session_ids
    };
    let occupancy = async |mapping: &mut MappingServiceClient<_>, token: &str, id: &str| {
        mapping
            .get_occupancy(with_token(
                GetOccupancyRequest {
                    session_id: id.into(),
                },
                token,
            ))
            .await
            .map(|response| response.into_inner())
    };

    acked(&mut mapping, open("ep-1", "robot-token"))
        .await
        .unwrap();
    let robot_before = occupancy(&mut mapping, "robot-token", "ep-1")
        .await
        .unwrap();
    acked(&mut mapping, open("ep-1", "flood-token"))
        .await
        .unwrap();
    acked(&mut mapping, open("ep-2", "flood-token"))
        .await
        .unwrap();
    let refused = acked(&mut mapping, open("ep-3", "flood-token"))
        .await
        .unwrap_err();
    assert_eq!(refused.code(), Code::ResourceExhausted, "{refused:?}");
    assert!(
        refused.message().contains("max_sessions_per_client"),
        "{refused:?}"
    );
    assert_eq!(list(&mut mapping, "flood-token").await, ["ep-1", "ep-2"]);
    assert_eq!(list(&mut mapping, "robot-token").await, ["ep-1"]);

    // The flooder cannot see, read or delete the robot's maps; its "ep-1" is its own.
    let status = occupancy(&mut mapping, "robot-token", "ep-2")
        .await
        .unwrap_err();
    assert_eq!(status.code(), Code::NotFound, "{status:?}");
    mapping
        .delete_map_session(with_token(
            DeleteMapSessionRequest {
                session_id: "ep-1".into(),
            },
            "flood-token",
        ))
        .await
        .unwrap();
    assert_eq!(list(&mut mapping, "robot-token").await, ["ep-1"]);
    assert_eq!(
        occupancy(&mut mapping, "robot-token", "ep-1")
            .await
            .unwrap(),
        robot_before,
        "another client's calls left the robot's map byte-identical"
    );
    // The robot still has room although the flooder hit its own limit.
    acked(&mut mapping, open("ep-2", "robot-token"))
        .await
        .unwrap();
    server.stop().await.unwrap();
}
