//! Recall: the task-relevant frames memory keeps for the question, and the current view.

use grapheqa_proto::v1::{ImageLayout, ScoredFrame, Task, TopKRequest};

use super::{Episode, EpisodeError, Stage};

/// A frame shown to the planner with what the record keeps of it: memory's score, the frame's
/// index and camera pose, and whether it is the current view rather than a top-K frame.
#[derive(Debug)]
pub(super) struct Shown {
    pub frame: ScoredFrame,
    pub current_view: bool,
}

impl Episode {
    /// The top-K frames for the question, best first, then the current view; only what the
    /// variant shows the planner, and only frames that carry an image.
    pub(super) async fn task_images(&mut self) -> Result<Vec<Shown>, EpisodeError> {
        if !self.inputs.images() {
            return Ok(Vec::new());
        }
        let request = TopKRequest {
            session_id: self.id.clone(),
            task: Some(Task {
                question: self.request.question.clone(),
                choices: self.request.choices.clone(),
                keywords: Vec::new(),
            }),
            // Without top-K frames only the current view is kept; K = 0 would mean the paper's
            // K = 2, so the cheapest query is K = 1.
            k: match self.inputs.top_k_frames {
                true => self.params.top_k,
                false => 1,
            },
            layout: ImageLayout::Separate.into(),
        };
        let memory = &self.services.memory;
        let response = self
            .state
            .call("memory.top_k", Stage::Memory, memory.top_k(request))
            .await?;
        let top_k = match self.inputs.top_k_frames {
            true => response.frames,
            false => Vec::new(),
        };
        let current_view = response.current_view.filter(|_| self.inputs.current_view);
        Ok(top_k
            .into_iter()
            .map(|frame| Shown {
                frame,
                current_view: false,
            })
            .chain(current_view.map(|frame| Shown {
                frame,
                current_view: true,
            }))
            .filter(|shown| shown.frame.image.is_some())
            .collect())
    }
}
