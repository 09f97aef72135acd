//! `grapheqa bench wire`: what gzip does to frames on their way into mapping. One run renders a
//! simulator house's coverage route once, then streams the same frames through `Integrate`
//! with the orchestrator's own client (`grapheqa_runtime::client::MappingClient`), gzip off
//! and on, into an in-process mapping server behind a loopback relay that counts the bytes on
//! the wire and can hold them to a link rate (a robot's Wi-Fi). Frames go one at a time, each
//! waiting for its ack, so a frame's latency is compress + transfer + integrate + ack.

use std::{
    fmt::Write as _,
    net::SocketAddr,
    sync::{
        Arc,
        atomic::{AtomicU64, Ordering},
    },
    time::{Duration, Instant},
};

use anyhow::{Context, bail};
use grapheqa_mapping::MappingConfig;
use grapheqa_proto::{
    MAX_MESSAGE_BYTES,
    service::Mapping,
    v1::{DeleteMapSessionRequest, IntegrateRequest},
};
use grapheqa_runtime::{
    LoopbackServer,
    client::{CallCredentials, Connection, MappingClient},
    security::Compression,
};
use grapheqa_sim::{CameraConfig, House, Renderer};
use prost::Message as _;
use tokio::{
    io::{AsyncReadExt as _, AsyncWriteExt as _},
    net::{TcpListener, TcpStream},
    sync::{mpsc, oneshot},
};
use tokio_stream::{StreamExt as _, wrappers::ReceiverStream};
use tonic::transport::Endpoint;

/// What to stream.
#[derive(Debug, Clone)]
pub struct WireOptions {
    /// House seed.
    pub seed: u64,
    /// Frames of the coverage route streamed per run (the route's first ones).
    pub frames: usize,
    /// Link rates to hold the relay to, Mbit/s; 0 is the bare loopback.
    pub link_mbps: Vec<f64>,
}

/// Bytes the relay moved each way.
#[derive(Debug, Default)]
struct Counted {
    to_server: AtomicU64,
    to_client: AtomicU64,
}

/// Copies `from` to `to`, counting into `count` and, at `mbps` > 0, holding each chunk for its
/// time on a link of that rate (no credit for idle time, as a busy link gives none).
async fn pump(
    mut from: tokio::net::tcp::OwnedReadHalf,
    mut to: tokio::net::tcp::OwnedWriteHalf,
    count: Arc<Counted>,
    to_server: bool,
    mbps: f64,
) {
    let mut buffer = vec![0u8; 64 * 1024];
    let mut link_free = Instant::now();
    while let Ok(read) = from.read(&mut buffer).await {
        if read == 0 {
            break;
        }
        if mbps > 0.0 {
            let on_link = Duration::from_secs_f64(read as f64 * 8.0 / (mbps * 1e6));
            link_free = link_free.max(Instant::now()) + on_link;
            tokio::time::sleep_until(link_free.into()).await;
        }
        let counter = match to_server {
            true => &count.to_server,
            false => &count.to_client,
        };
        counter.fetch_add(read as u64, Ordering::Relaxed);
        if to.write_all(&buffer[..read]).await.is_err() {
            break;
        }
    }
    let _closed = to.shutdown().await;
}

/// A relay on a loopback port to `target`, each way of each connection paced to `mbps`.
async fn relay(target: SocketAddr, mbps: f64, count: Arc<Counted>) -> anyhow::Result<SocketAddr> {
    let listener = TcpListener::bind(SocketAddr::from(([127, 0, 0, 1], 0))).await?;
    let addr = listener.local_addr()?;
    tokio::spawn(async move {
        while let Ok((client, _)) = listener.accept().await {
            let Ok(server) = TcpStream::connect(target).await else {
                continue;
            };
            let _ = (client.set_nodelay(true), server.set_nodelay(true));
            let (client_read, client_write) = client.into_split();
            let (server_read, server_write) = server.into_split();
            tokio::spawn(pump(
                client_read,
                server_write,
                Arc::clone(&count),
                true,
                mbps,
            ));
            tokio::spawn(pump(
                server_read,
                client_write,
                Arc::clone(&count),
                false,
                mbps,
            ));
        }
    });
    Ok(addr)
}

/// One run's figures.
struct Row {
    compression: Compression,
    mbps: f64,
    wire_bytes_per_frame: f64,
    latency_ms: Vec<f64>,
    server_ms: f64,
}

/// Streams `frames` into a fresh session through a relay at `mbps`, one frame per ack.
async fn run_once(
    mapping: SocketAddr,
    frames: &[IntegrateRequest],
    compression: Compression,
    mbps: f64,
    session_id: &str,
) -> anyhow::Result<Row> {
    let count = Arc::new(Counted::default());
    let addr = relay(mapping, mbps, Arc::clone(&count)).await?;
    let channel = Endpoint::from_shared(format!("http://{addr}"))?
        .tcp_nodelay(true)
        .connect()
        .await
        .context("connecting through the relay")?;
    let connection = Connection::new(channel, CallCredentials::new(None), MAX_MESSAGE_BYTES)
        .with_compression(compression);
    let client = MappingClient::new(&connection, Duration::from_secs(60));
    let (to_mapping, outbound) = mpsc::channel(1);
    let mut acks = client
        .integrate(Box::pin(ReceiverStream::new(outbound)))
        .await
        .context("Integrate")?;
    let before = count.to_server.load(Ordering::Relaxed);
    let (mut latency_ms, mut server_ms) = (Vec::with_capacity(frames.len()), 0.0);
    for frame in frames {
        let mut frame = frame.clone();
        frame.session_id = session_id.to_owned();
        let sent = Instant::now();
        to_mapping
            .send(frame)
            .await
            .context("Integrate stream closed")?;
        let ack = acks
            .next()
            .await
            .context("Integrate ended early")?
            .context("Integrate ack")?;
        latency_ms.push(sent.elapsed().as_secs_f64() * 1e3);
        server_ms += ack.integrate_ms + ack.update_ms;
    }
    let wire = count.to_server.load(Ordering::Relaxed) - before;
    drop(to_mapping);
    while acks.next().await.is_some() {}
    client
        .delete_map_session(DeleteMapSessionRequest {
            session_id: session_id.to_owned(),
        })
        .await
        .context("DeleteMapSession")?;
    Ok(Row {
        compression,
        mbps,
        wire_bytes_per_frame: wire as f64 / frames.len() as f64,
        server_ms: server_ms / frames.len() as f64,
        latency_ms,
    })
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    let index = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted.get(index).copied().unwrap_or(0.0)
}

/// Runs every link rate gzip off and on, and returns the table of wire bytes and latencies.
pub async fn run(args: &WireOptions) -> anyhow::Result<String> {
    if args.frames == 0 {
        bail!("frames: at least 1");
    }
    if let Some(bad) = args
        .link_mbps
        .iter()
        .find(|m| !(m.is_finite() && **m >= 0.0))
    {
        bail!("link_mbps {bad}: a rate is a finite number >= 0 (0: no limit)");
    }
    let house = House::generate(args.seed);
    let camera = CameraConfig::default();
    let renderer = Renderer::new(&house, camera.clone())?;
    let frames: Vec<IntegrateRequest> = house
        .coverage_route()
        .into_iter()
        .take(args.frames)
        .enumerate()
        .map(|(index, pose)| IntegrateRequest {
            session_id: String::new(),
            frame: Some(
                renderer
                    .render(pose)
                    .to_proto(index as u64, index as i64 * 100_000_000),
            ),
            floor_z_m: (index == 0).then_some(f64::from(house.floor_z_m)),
        })
        .collect();
    let raw = frames.iter().map(|f| f.encoded_len()).sum::<usize>() as f64 / frames.len() as f64;

    let set = grapheqa_stack::wiring::mapping(&MappingConfig::default())?;
    let (stop, stopped) = oneshot::channel::<()>();
    let server = LoopbackServer::spawn(set, async move {
        let _ = stopped.await;
    })
    .await?;
    let mapping = server.addr;

    let mut rows = Vec::new();
    for &mbps in &args.link_mbps {
        for compression in [Compression::None, Compression::Gzip] {
            let session = format!("wire-{}-{mbps}-{compression:?}", house.scene_name());
            rows.push(run_once(mapping, &frames, compression, mbps, &session).await?);
        }
    }
    let _ = stop.send(());
    server.task.await.context("mapping server task")??;

    let mut table = String::new();
    writeln!(
        table,
        "{} frames of {} ({}x{}), protobuf {:.0} bytes per frame",
        frames.len(),
        house.scene_name(),
        camera.resolution[0],
        camera.resolution[1],
        raw
    )?;
    writeln!(
        table,
        "{:<10} {:<11} {:>16} {:>7} {:>10} {:>10} {:>10} {:>12}",
        "link",
        "compression",
        "wire bytes/frame",
        "ratio",
        "mean ms",
        "p50 ms",
        "p95 ms",
        "server ms"
    )?;
    for mut row in rows {
        row.latency_ms.sort_by(f64::total_cmp);
        let mean = row.latency_ms.iter().sum::<f64>() / row.latency_ms.len() as f64;
        let link = if row.mbps > 0.0 {
            format!("{} Mbit/s", row.mbps)
        } else {
            "loopback".to_owned()
        };
        let compression = match row.compression {
            Compression::Gzip => "gzip",
            Compression::None => "none",
        };
        writeln!(
            table,
            "{link:<10} {compression:<11} {:>16.0} {:>7.3} {mean:>10.1} {:>10.1} {:>10.1} {:>12.1}",
            row.wire_bytes_per_frame,
            row.wire_bytes_per_frame / raw,
            percentile(&row.latency_ms, 0.5),
            percentile(&row.latency_ms, 0.95),
            row.server_ms,
        )?;
    }
    Ok(table)
}
