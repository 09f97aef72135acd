//! The report's PNG charts: success per category per planner, and a histogram of planning steps.
//!
//! Drawn by grapheqa-draw, the module behind every PNG of the project (embedded Noto Sans, so a
//! container without system fonts draws the same chart).

use std::collections::BTreeMap;

use grapheqa_draw::{BarChart, DrawError};

use crate::{report, results::EpisodeLine};

const WIDTH_PX: u32 = 1280;
const HEIGHT_PX: u32 = 720;

#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    #[error("drawing the chart: {0}")]
    Draw(#[from] DrawError),
}

/// Success % per category, one bar per planner; categories without scored episodes get no bar.
pub fn success_by_category(lines: &[EpisodeLine]) -> Result<Vec<u8>, ChartError> {
    let table = report::by_category(lines);
    let groups: Vec<String> = table
        .values()
        .next()
        .map(|row| row.keys().cloned().collect())
        .unwrap_or_default();
    let series = table
        .iter()
        .map(|(planner, row)| (planner.clone(), row.values().copied().collect()))
        .collect();
    Ok(BarChart {
        title: "Success per category".into(),
        y_label: "success %".into(),
        groups,
        series,
        y_max: 100.0,
    }
    .png(WIDTH_PX, HEIGHT_PX)?)
}

/// How many finished episodes took each number of planning steps, one bar per planner.
pub fn steps_histogram(lines: &[EpisodeLine]) -> Result<Vec<u8>, ChartError> {
    let counts = step_counts(lines);
    let bins = counts.values().map(Vec::len).max().unwrap_or(1);
    let highest = counts.values().flatten().fold(1.0_f64, |a, &b| a.max(b));
    Ok(BarChart {
        title: "Planning steps of finished episodes".into(),
        y_label: "episodes".into(),
        groups: (1..=bins).map(|s| s.to_string()).collect(),
        series: counts
            .into_iter()
            .map(|(planner, bins)| (planner.to_owned(), bins.into_iter().map(Some).collect()))
            .collect(),
        y_max: highest,
    }
    .png(WIDTH_PX, HEIGHT_PX)?)
}

/// Per planner, the number of finished episodes that took 1, 2, ... planning steps (one bin per
/// step count up to the largest).
fn step_counts(lines: &[EpisodeLine]) -> BTreeMap<&str, Vec<f64>> {
    let finished: Vec<&EpisodeLine> = lines.iter().filter(|l| l.failure.is_none()).collect();
    let max_steps = finished.iter().map(|l| l.planning_steps).max().unwrap_or(1);
    let mut counts: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
    for line in &finished {
        let bins = counts
            .entry(line.planner.as_str())
            .or_insert_with(|| vec![0.0; max_steps as usize]);
        if let Some(bin) = line.planning_steps.checked_sub(1) {
            bins[bin as usize] += 1.0;
        }
    }
    counts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::tests::line;

    fn decoded(png: &[u8]) -> image::RgbImage {
        image::load_from_memory(png).unwrap().to_rgb8()
    }

    /// Pixels of the first series' colour: more bar area means more of them.
    fn bar_pixels(image: &image::RgbImage) -> usize {
        let colour = BarChart::colour(0);
        image.pixels().filter(|p| p.0 == colour).count()
    }

    #[test]
    fn category_bars_grow_with_success() {
        let mut lines = vec![
            line("a", "count", true, 2, 4.0),
            line("b", "state", false, 3, 1.0),
        ];
        let half = decoded(&success_by_category(&lines).unwrap());
        assert_eq!((half.width(), half.height()), (WIDTH_PX, HEIGHT_PX));
        lines[1].success = Some(true);
        let full = decoded(&success_by_category(&lines).unwrap());
        // The state bar goes from 0 % to 100 %, roughly doubling the bar area.
        let (half_px, full_px) = (bar_pixels(&half), bar_pixels(&full));
        assert!(half_px > 1_000, "{half_px}");
        assert!(
            full_px as f64 > 1.8 * half_px as f64,
            "{half_px} -> {full_px}"
        );
    }

    #[test]
    fn steps_histogram_counts_finished_episodes_only() {
        let mut lines = vec![
            line("a", "count", true, 2, 4.0),
            line("b", "count", false, 2, 4.0),
            line("c", "state", true, 3, 4.0),
            line("d", "state", true, 5, 4.0),
        ];
        lines[3].failure = Some("planner: down".into());
        // d failed: three finished episodes, bins for 1..=3 steps.
        assert_eq!(step_counts(&lines)["heuristic"], [0.0, 2.0, 1.0]);
        let png = decoded(&steps_histogram(&lines).unwrap());
        assert_eq!((png.width(), png.height()), (WIDTH_PX, HEIGHT_PX));
        assert!(bar_pixels(&png) > 1_000);
    }
}
