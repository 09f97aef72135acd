//! The report's PNG charts: success per category per planner, and a histogram of planning steps.
//!
//! Drawn with plotters into an RGB buffer and encoded by `image`; text uses an embedded Noto Sans,
//! so a container without system fonts draws the same chart.

use std::{collections::BTreeMap, io::Cursor, sync::OnceLock};

use plotters::{
    coord::ranged1d::SegmentValue,
    prelude::*,
    style::{FontStyle, register_font},
};

use super::{report, results::EpisodeLine};

const WIDTH_PX: u32 = 960;
const HEIGHT_PX: u32 = 540;
const FONT: &str = "sans-serif";

#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    #[error("the embedded font does not load")]
    Font,
    #[error("drawing the chart: {0}")]
    Draw(String),
    #[error("encoding the chart as PNG: {0}")]
    Encode(#[from] image::ImageError),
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
    GroupedBars {
        title: "Success per category",
        y_label: "success %",
        groups,
        series,
        y_max: 100.0,
    }
    .png()
}

/// How many finished episodes took each number of planning steps, one bar per planner.
pub fn steps_histogram(lines: &[EpisodeLine]) -> Result<Vec<u8>, ChartError> {
    let counts = step_counts(lines);
    let bins = counts.values().map(Vec::len).max().unwrap_or(1);
    let highest = counts.values().flatten().fold(1.0_f64, |a, &b| a.max(b));
    GroupedBars {
        title: "Planning steps of finished episodes",
        y_label: "episodes",
        groups: (1..=bins).map(|s| s.to_string()).collect(),
        series: counts
            .into_iter()
            .map(|(planner, bins)| (planner.to_owned(), bins.into_iter().map(Some).collect()))
            .collect(),
        y_max: highest,
    }
    .png()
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

/// A bar chart with one bar per series in each group, and a gap between groups.
struct GroupedBars {
    title: &'static str,
    y_label: &'static str,
    groups: Vec<String>,
    /// (name, one value per group).
    series: Vec<(String, Vec<Option<f64>>)>,
    y_max: f64,
}

impl GroupedBars {
    fn png(&self) -> Result<Vec<u8>, ChartError> {
        static FONT_LOADED: OnceLock<bool> = OnceLock::new();
        let loaded = *FONT_LOADED
            .get_or_init(|| register_font(FONT, FontStyle::Normal, ttf_noto_sans::REGULAR).is_ok());
        if !loaded {
            return Err(ChartError::Font);
        }
        let mut rgb = vec![0u8; (WIDTH_PX * HEIGHT_PX * 3) as usize];
        self.draw(&mut rgb)
            .map_err(|e| ChartError::Draw(e.to_string()))?;
        let image = image::RgbImage::from_raw(WIDTH_PX, HEIGHT_PX, rgb)
            .ok_or_else(|| ChartError::Draw("the pixel buffer has the wrong size".into()))?;
        let mut png = Cursor::new(Vec::new());
        image.write_to(&mut png, image::ImageFormat::Png)?;
        Ok(png.into_inner())
    }

    fn draw(&self, rgb: &mut [u8]) -> Result<(), Box<dyn std::error::Error + '_>> {
        let root = BitMapBackend::with_buffer(rgb, (WIDTH_PX, HEIGHT_PX)).into_drawing_area();
        root.fill(&WHITE)?;
        // Each group spans one slot per series plus a gap slot; its label sits under its middle.
        let slots = self.series.len() + 1;
        let segments = (self.groups.len() * slots).max(1);
        let mut chart = ChartBuilder::on(&root)
            .caption(self.title, (FONT, 24))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(60)
            // Headroom above the data for the legend; the axis is labelled up to y_max only.
            .build_cartesian_2d((0..segments).into_segmented(), 0.0..self.y_max * 1.25)?;
        let label_slot = (slots - 1).saturating_sub(1) / 2;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(segments + 1)
            .x_label_formatter(&|value| match value {
                SegmentValue::CenterOf(j) if j % slots == label_slot => {
                    self.groups.get(j / slots).cloned().unwrap_or_default()
                }
                _ => String::new(),
            })
            .y_label_formatter(&|&y| {
                if y <= self.y_max + 1e-9 {
                    format!("{y:.0}")
                } else {
                    String::new()
                }
            })
            .y_desc(self.y_label)
            .label_style((FONT, 15))
            .draw()?;
        for (index, (name, values)) in self.series.iter().enumerate() {
            let colour = Palette99::pick(index).to_rgba();
            let bars = values.iter().enumerate().filter_map(|(group, value)| {
                let slot = group * slots + index;
                value.map(|v| {
                    Rectangle::new(
                        [
                            (SegmentValue::Exact(slot), 0.0),
                            (SegmentValue::Exact(slot + 1), v),
                        ],
                        colour.filled(),
                    )
                })
            });
            chart
                .draw_series(bars)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 12, y + 6)], colour.filled())
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 15))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::benchmark::results::tests::line;

    fn decoded(png: &[u8]) -> image::RgbImage {
        image::load_from_memory(png).unwrap().to_rgb8()
    }

    /// Pixels of the first series' colour: more bar area means more of them.
    fn bar_pixels(image: &image::RgbImage) -> usize {
        let RGBAColor(r, g, b, _) = Palette99::pick(0).to_rgba();
        image.pixels().filter(|p| p.0 == [r, g, b]).count()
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
