//! Grading open-vocabulary answers after an episode: OpenEQA's LLM-Match, asked of a planner's
//! `JudgeAnswer` (a 1–5 mark; the report turns it into (score − 1) / 4 × 100 %). The line
//! records the judge's model and rubric (our prompt, OpenEQA's prompt, or the string-match
//! baseline a planner without a judge model answers with), so marks of one rubric are never
//! mistaken for another's.

use std::{net::SocketAddr, time::Duration};

use anyhow::Context as _;
use grapheqa_planner::PlannerConfig;
use grapheqa_proto::{
    MAX_MESSAGE_BYTES, MessageLimits,
    v1::{JudgeAnswerRequest, planner_service_client::PlannerServiceClient},
};
use grapheqa_runtime::{
    ServeError,
    security::{ClientSecurity, authorize},
};
use tokio::{sync::oneshot, task::JoinHandle};
use tonic::{metadata::AsciiMetadataValue, transport::Channel};

use super::EpisodeSpec;

/// An episode whose answer needs a judge: no choices, and a free-form reference answer.
pub fn is_open_vocabulary(spec: &EpisodeSpec) -> bool {
    spec.choices.is_empty() && spec.answer_text.is_some()
}

/// Where open-vocabulary answers are graded: a planner service.
#[derive(Debug, Clone)]
pub struct JudgeTarget {
    pub url: String,
    pub security: ClientSecurity,
}

/// One grade.
#[derive(Debug, Clone, PartialEq)]
pub struct Grade {
    /// 1 (wrong) to 5 (right).
    pub score: u32,
    /// The judge's model (`string-match-judge-baseline` for the offline baseline); `None` when
    /// no judge was asked because there was no answer, which scores 1.
    pub model: Option<String>,
    /// The rubric's name ([`grapheqa_planner::judge::rubric_name`]); `None` when no judge was
    /// asked.
    pub rubric: Option<String>,
}

/// A connected judge, cheap to clone per episode.
#[derive(Debug, Clone)]
pub struct Judge {
    client: PlannerServiceClient<Channel>,
    bearer: Option<AsciiMetadataValue>,
}

impl Judge {
    pub async fn connect(target: &JudgeTarget) -> anyhow::Result<Self> {
        let channel = target
            .security
            .endpoint(&target.url)?
            .connect_timeout(Duration::from_secs(10))
            .connect()
            .await
            .with_context(|| format!("connecting to the judge (a planner) at {}", target.url))?;
        Ok(Self {
            client: PlannerServiceClient::new(channel).with_message_limits(MAX_MESSAGE_BYTES),
            bearer: target.security.bearer()?,
        })
    }

    /// Grades `answer` to `spec`'s question against its reference answer. An empty answer
    /// (the episode gave none) is wrong without asking.
    pub async fn grade(&self, spec: &EpisodeSpec, answer: &str) -> anyhow::Result<Grade> {
        let reference = spec
            .answer_text
            .clone()
            .with_context(|| format!("episode {}: no reference answer to judge by", spec.id))?;
        if answer.trim().is_empty() {
            return Ok(Grade {
                score: 1,
                model: None,
                rubric: None,
            });
        }
        let mut call = tonic::Request::new(JudgeAnswerRequest {
            question: spec.question.clone(),
            reference_answer: reference,
            extra_answers: spec.extra_answers.clone(),
            candidate_answer: answer.to_owned(),
        });
        authorize(&mut call, self.bearer.as_ref());
        let response = self
            .client
            .clone()
            .judge_answer(call)
            .await
            .with_context(|| format!("judging episode {}", spec.id))?
            .into_inner();
        anyhow::ensure!(
            (1..=5).contains(&response.score),
            "episode {}: the judge gave {} (expected 1 to 5)",
            spec.id,
            response.score
        );
        Ok(Grade {
            score: response.score,
            rubric: Some(grapheqa_planner::judge::rubric_name(response.rubric()).to_owned()),
            model: response.usage.map(|u| u.model),
        })
    }
}

/// A planner started in this process only to judge, for runs against a deployed orchestrator
/// given no `--judge` address.
#[derive(Debug)]
pub struct LocalJudge {
    pub url: String,
    stop: oneshot::Sender<()>,
    server: JoinHandle<Result<(), ServeError>>,
}

impl LocalJudge {
    /// Serves `config`'s planner on a loopback port the OS picks (TLS and auth off, as in the
    /// in-process stack).
    pub async fn start(config: &PlannerConfig) -> anyhow::Result<Self> {
        let mut config = config.clone();
        config.server.tls = None;
        config.server.auth = None;
        let set = crate::services::planner(&config)?;
        let listener = grapheqa_runtime::bind(SocketAddr::from(([127, 0, 0, 1], 0))).await?;
        let url = format!("http://{}", listener.local_addr()?);
        let (stop, stopped) = oneshot::channel::<()>();
        let server = tokio::spawn(grapheqa_runtime::serve(listener, set, async move {
            let _ = stopped.await;
        }));
        Ok(Self { url, stop, server })
    }

    pub async fn stop(self) -> anyhow::Result<()> {
        let _ = self.stop.send(());
        Ok(self.server.await??)
    }
}
