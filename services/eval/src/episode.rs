//! One episode's stream followed to its end ([`follow`], which the runner uses too), and told
//! to a person as it happens (`grapheqa ask`, `grapheqa demo`): each event as a step line or a
//! progress status ([`show`]), the result in words ([`result_lines`]), and the generated
//! question the demo asks ([`generated_question`]). Nothing here prints; the command puts the
//! words on its progress line and stdout.

use grapheqa_proto::{
    service::ServiceStream,
    v1::{
        EpisodeFailed, EpisodeResult, PlannerDecided, RunEpisodeResponse, planner_step,
        run_episode_response::Event,
    },
};
use grapheqa_sim::{EqaQuestion, House, HouseConfig, QuestionConfig, storey_questions};
use tokio_stream::StreamExt as _;

use crate::{EpisodeSpec, Scene};

/// A question a person asks about a simulator house: no dataset, no start pose (the
/// environment picks one), the answer key when known so the result reports success.
pub fn asked(
    question: &str,
    choices: &[String],
    seed: u64,
    floor: u32,
    answer_key: Option<&str>,
) -> EpisodeSpec {
    EpisodeSpec {
        id: String::new(),
        dataset: "ask".into(),
        category: String::new(),
        question: question.into(),
        choices: choices.to_vec(),
        answer_key: answer_key.map(str::to_owned),
        answer_text: None,
        extra_answers: Vec::new(),
        scene: Scene::HouseSeed(seed),
        floor,
        start_pose: None,
    }
}

/// How an episode's stream ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Ending {
    Finished(EpisodeResult),
    Failed(EpisodeFailed),
}

/// An episode followed to the end of its stream.
#[derive(Debug, Clone, PartialEq)]
pub struct Followed {
    pub episode_id: String,
    /// `None` when the stream ended without a final event.
    pub ending: Option<Ending>,
}

/// Reads `events` to their end, handing each event to `each` as it arrives; `Err` when the
/// stream broke.
pub async fn follow(
    mut events: ServiceStream<RunEpisodeResponse>,
    mut each: impl FnMut(&Event),
) -> anyhow::Result<Followed> {
    let mut followed = Followed {
        episode_id: String::new(),
        ending: None,
    };
    while let Some(response) = events.next().await {
        let response = response?;
        followed.episode_id = response.episode_id;
        let Some(event) = response.event else {
            continue;
        };
        each(&event);
        match event {
            Event::Finished(finished) => {
                followed.ending = Some(Ending::Finished(finished.result.unwrap_or_default()));
            }
            Event::Failed(failed) => followed.ending = Some(Ending::Failed(failed)),
            _ => {}
        }
    }
    Ok(followed)
}

/// What a person is shown of one event.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Shown {
    /// The planning step now under way, for a progress line.
    pub step: Option<u32>,
    /// What the loop is doing now, for the progress line's message.
    pub status: Option<String>,
    /// A line to keep above the progress line (a decision, a walk).
    pub line: Option<String>,
}

/// `event` for a person.
pub fn show(event: &Event) -> Shown {
    match event {
        Event::StepStarted(started) => Shown {
            step: Some(started.step),
            status: Some("mapping, remembering, planning…".into()),
            line: None,
        },
        Event::MapUpdated(map) => {
            let counts = map.counts.unwrap_or_default();
            Shown {
                status: Some(format!(
                    "{} objects, {} rooms, {} frontiers; planning…",
                    counts.objects, counts.rooms, counts.frontiers
                )),
                ..Shown::default()
            }
        }
        Event::PlannerDecided(decided) => Shown {
            line: Some(describe_decision(decided)),
            ..Shown::default()
        },
        Event::TrajectoryExecuted(trajectory) => Shown {
            line: Some(format!(
                "         walked {:.1} m to {} ({} frames)",
                trajectory.length_m, trajectory.target_id, trajectory.frames
            )),
            ..Shown::default()
        },
        Event::Finished(_) | Event::Failed(_) => Shown::default(),
    }
}

/// The planner's answer, confidence and next move, on two lines.
fn describe_decision(decided: &PlannerDecided) -> String {
    let decision = decided.decision.clone().unwrap_or_default();
    let action = match decision.steps.first().and_then(|s| s.step.as_ref()) {
        Some(planner_step::Step::GotoObject(object)) => format!(
            "go to {} in {}: {}",
            object.object_id, object.room_id, object.explanation_object
        ),
        Some(planner_step::Step::GotoFrontier(frontier)) => format!(
            "explore {}: {}",
            frontier.frontier_id, frontier.explanation_frontier
        ),
        None => "no further step".into(),
    };
    let room = if decided.agent_room_id.is_empty() {
        "?"
    } else {
        &decided.agent_room_id
    };
    format!(
        "step {:>2} in {room}: answer {} at confidence {:.2}{}\n         {action}",
        decided.step + 1,
        decision.answer,
        decision.confidence_level,
        if decision.is_confident {
            " (confident)"
        } else {
            ""
        },
    )
}

/// " — <choice text>" for a letter answer.
fn answer_text(choices: &[String], answer: &str) -> String {
    let mut letters = answer.trim().chars();
    match (letters.next(), letters.next()) {
        (Some(letter), None) if letter.is_ascii_uppercase() => {
            let index = usize::from(letter as u8 - b'A');
            choices
                .get(index)
                .map(|text| format!(" — {text}"))
                .unwrap_or_default()
        }
        _ => String::new(),
    }
}

/// The answer (with its choice's text), whether it is confident, the steps and the distance,
/// and whether it is right when the key was known; each line ends in a newline.
pub fn result_lines(choices: &[String], result: &EpisodeResult) -> String {
    let mut lines = format!(
        "answer: {}{} ({}) after {} planning steps, {:.1} m\n",
        result.answer,
        answer_text(choices, &result.answer),
        if result.confident {
            "confident"
        } else {
            "not confident: step budget reached"
        },
        result.planning_steps,
        result.trajectory_length_m,
    );
    if let Some(success) = result.success {
        lines += &format!("correct: {}\n", if success { "yes" } else { "no" });
    }
    lines
}

/// The `index`-th generated question of house `seed` built with `house` (the ground floor's
/// questions first, then each storey's above, as `synth:` datasets order them), with the
/// storey it is asked on.
pub fn generated_question(
    seed: u64,
    index: usize,
    house: &HouseConfig,
) -> anyhow::Result<(House, EqaQuestion)> {
    let questions: Vec<(House, EqaQuestion)> =
        storey_questions(seed..=seed, house, &QuestionConfig::default())
            .flat_map(|(storey, generated)| {
                let questions = generated.questions.into_iter();
                questions.map(move |question| (storey.clone(), question))
            })
            .collect();
    let count = questions.len();
    questions.into_iter().nth(index).ok_or_else(|| {
        anyhow::anyhow!("house {seed} has {count} questions; --question {index} is out of range")
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use grapheqa_proto::v1::{
        EpisodeFinished, GotoFrontierStep, MapCounts, MapUpdated, PlannerDecision, PlannerStep,
        StepStarted, TrajectoryExecuted,
    };

    use super::*;

    #[test]
    fn events_become_a_progress_status_or_lines_to_keep() {
        let started = show(&Event::StepStarted(StepStarted { step: 2 }));
        assert_eq!(started.step, Some(2));
        let map = show(&Event::MapUpdated(MapUpdated {
            counts: Some(MapCounts {
                objects: 7,
                rooms: 2,
                frontiers: 3,
                ..Default::default()
            }),
            ..Default::default()
        }));
        assert_eq!(
            map.status.as_deref(),
            Some("7 objects, 2 rooms, 3 frontiers; planning…")
        );
        let decided = show(&Event::PlannerDecided(PlannerDecided {
            step: 0,
            agent_room_id: "room_1".into(),
            decision: Some(PlannerDecision {
                answer: "B".into(),
                confidence_level: 0.5,
                steps: vec![PlannerStep {
                    step: Some(planner_step::Step::GotoFrontier(GotoFrontierStep {
                        frontier_id: "frontier_2".into(),
                        explanation_frontier: "unexplored".into(),
                    })),
                }],
                ..Default::default()
            }),
            ..Default::default()
        }));
        assert_eq!(
            decided.line.as_deref(),
            Some(
                "step  1 in room_1: answer B at confidence 0.50\n         explore frontier_2: unexplored"
            )
        );
        let walked = show(&Event::TrajectoryExecuted(TrajectoryExecuted {
            length_m: 2.34,
            target_id: "frontier_2".into(),
            frames: 12,
            ..Default::default()
        }));
        assert_eq!(
            walked.line.as_deref(),
            Some("         walked 2.3 m to frontier_2 (12 frames)")
        );
        let finished = Event::Finished(EpisodeFinished::default());
        assert_eq!(show(&finished), Shown::default());
    }

    #[test]
    fn a_result_names_the_choice_and_whether_it_is_right() {
        let choices = ["red".to_owned(), "blue".to_owned()];
        let result = EpisodeResult {
            answer: "B".into(),
            confident: true,
            planning_steps: 3,
            trajectory_length_m: 4.56,
            success: Some(false),
            ..Default::default()
        };
        assert_eq!(
            result_lines(&choices, &result),
            "answer: B — blue (confident) after 3 planning steps, 4.6 m\ncorrect: no\n"
        );
        let open = EpisodeResult {
            answer: "a blue sofa".into(),
            ..Default::default()
        };
        assert_eq!(
            result_lines(&[], &open),
            "answer: a blue sofa (not confident: step budget reached) after 0 planning steps, 0.0 m\n"
        );
    }

    #[test]
    fn the_demo_asks_the_synthetic_benchmark_s_question_of_that_index() {
        let house = HouseConfig::default();
        let (storey, question) = generated_question(2, 5, &house).unwrap();
        let spec = &datasets_spec(2, "synth-2-5");
        assert_eq!((storey.seed, storey.floor), (2, 0));
        assert_eq!(question.question, spec.question);
        let error = generated_question(2, 1000, &house).unwrap_err().to_string();
        assert!(error.contains("--question 1000 is out of range"), "{error}");
    }

    fn datasets_spec(seed: u64, id: &str) -> EpisodeSpec {
        crate::datasets::synthetic(seed..=seed, &HouseConfig::default())
            .into_iter()
            .find(|s| s.id == id)
            .unwrap()
    }
}
