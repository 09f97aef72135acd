//! Prompt tokens per planning step (o200k BPE, GPT-4o's tokenizer) for the hand-built houses,
//! next to the paper's 7,983 tokens per step (5,425 of them scene graph).
//!
//! `cargo run -p grapheqa-planner --example prompt_tokens`

#![allow(clippy::print_stdout, reason = "the report is printed")]

use grapheqa_planner::{
    fixture,
    prompt::{self, ImageNote, Prompts},
    schema::{ActionSpace, plan_schema},
};
use grapheqa_proto::v1::{
    GotoFrontierStep, HistoryEntry, PlanRequest, PlannerStep, SceneGraph, planner_step::Step,
};

fn main() -> anyhow::Result<()> {
    let bpe = tiktoken_rs::o200k_base()?;
    let tokens = |text: &str| bpe.encode_with_special_tokens(text).len();
    let prompts = Prompts::built_in();
    println!(
        "| graph | rooms | objects | regions | frontiers | system | scene graph | rest of user message | schema | total text |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let houses: [(&str, SceneGraph); 2] = [
        ("small_house (fully mapped)", fixture::small_house()),
        ("large_house (mid-exploration)", fixture::large_house()),
    ];
    for (name, graph) in houses {
        // Step 5 of an episode: four history entries, two images plus the current view.
        let history = (1..5)
            .map(|step| HistoryEntry {
                step,
                agent_state: prompt::agent_state_line(&graph),
                answer: "B".into(),
                is_confident: false,
                confidence_level: 0.3,
                action: Some(PlannerStep {
                    step: Some(Step::GotoFrontier(GotoFrontierStep {
                        frontier_id: format!("frontier_{step}"),
                        explanation_frontier: String::new(),
                    })),
                }),
            })
            .collect();
        let request = PlanRequest {
            question: "How many chairs are at the dining table?".into(),
            choices: ["2", "3", "4", "5"].map(String::from).to_vec(),
            scene_graph: Some(graph.clone()),
            history,
            step: 5,
            ..Default::default()
        };
        let system = tokens(&prompts.plan_system(ImageNote::Images, true));
        let user = tokens(&prompt::plan_user(&request, &graph));
        let scene = tokens(&prompt::render_scene_graph(&graph));
        let space = ActionSpace::new(&graph, &request.choices)?;
        let schema = tokens(plan_schema(&space, 1000).to_raw().get());
        println!(
            "| {name} | {} | {} | {} | {} | {system} | {scene} | {} | {schema} | {} |",
            graph.rooms.len(),
            graph.objects.len(),
            graph.regions.len(),
            graph.frontiers.len(),
            user - scene,
            system + user + schema,
        );
    }
    println!("| paper (GraphEQA, HM-EQA, GPT-4o) | | | | | | 5,425 | | | 7,983 |");
    println!();
    println!(
        "Text only: images are extra (OpenAI bills a 640x480 image at high detail as 765 tokens)."
    );
    Ok(())
}
