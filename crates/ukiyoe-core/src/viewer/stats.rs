//! Frame-rate and per-stage timing statistics: a summary for the title bar about twice a second
//! and a report (fps, median per stage) when the viewer exits.

use std::collections::VecDeque;

use crate::frame::Timings;

/// Seconds between title-bar updates.
pub const SUMMARY_INTERVAL_S: f64 = 0.5;
/// Frames kept for the exit report (the most recent ones).
const MAX_SAMPLES: usize = 10_000;

/// Stage names and milliseconds, in pipeline order (as [`FrameTimes::stages`]).
pub type StageMs = Vec<(&'static str, f64)>;

/// One presented frame's milliseconds: the renderer's stages and the window's own.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameTimes {
    pub render: Timings,
    /// Waiting for the surface to hand out a texture.
    pub acquire: f64,
    /// Handing the drawn texture to the window system.
    pub present: f64,
}

impl FrameTimes {
    /// The renderer's stages ([`Timings::stages`]), then `acquire` and `present`.
    pub fn stages(&self) -> StageMs {
        let mut stages = self.render.stages().to_vec();
        stages.extend([("acquire", self.acquire), ("present", self.present)]);
        stages
    }
}

/// What the title bar shows: fps and mean stage times since the previous summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub fps: f64,
    pub mean_ms: StageMs,
}

/// What the viewer measured over a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Frames presented.
    pub frames: u32,
    /// Frames per second between the first and the last presented frame (the first frame,
    /// which builds pipelines, is not counted); 0 with fewer than two frames.
    pub fps: f64,
    /// Median milliseconds per stage over the recorded frames.
    pub median_ms: StageMs,
}

impl RunReport {
    /// One line for a terminal: frames, fps and the median stage times.
    pub fn line(&self) -> String {
        let stages: Vec<String> = self
            .median_ms
            .iter()
            .map(|(name, ms)| format!("{name} {ms:.2}"))
            .collect();
        format!(
            "{} frames, {:.1} fps; median ms: {}",
            self.frames,
            self.fps,
            stages.join(", ")
        )
    }
}

/// Collects one sample per presented frame.
#[derive(Debug, Clone, Default)]
pub struct FrameStats {
    frames: u32,
    first_s: Option<f64>,
    last_s: f64,
    window_start_s: Option<f64>,
    window_frames: u32,
    window_sum: Vec<f64>,
    samples: VecDeque<FrameTimes>,
}

impl FrameStats {
    /// Records a frame presented at `now_s` seconds (any fixed origin) that took `times`.
    /// Returns a summary when [`SUMMARY_INTERVAL_S`] has passed since the last one.
    pub fn record(&mut self, now_s: f64, times: FrameTimes) -> Option<Summary> {
        self.frames += 1;
        self.first_s.get_or_insert(now_s);
        self.last_s = now_s;
        if self.samples.len() == MAX_SAMPLES {
            self.samples.pop_front();
        }
        self.samples.push_back(times);

        let stages = times.stages();
        if self.window_sum.len() != stages.len() {
            self.window_sum = vec![0.0; stages.len()];
        }
        for (sum, (_, ms)) in self.window_sum.iter_mut().zip(&stages) {
            *sum += ms;
        }
        self.window_frames += 1;
        let start = *self.window_start_s.get_or_insert(now_s);
        let elapsed = now_s - start;
        if elapsed < SUMMARY_INTERVAL_S {
            return None;
        }
        let n = self.window_frames as f64;
        let summary = Summary {
            // The window's first frame opened it, so the frames after it span `elapsed`.
            fps: (n - 1.0).max(1.0) / elapsed,
            mean_ms: stages
                .iter()
                .zip(&self.window_sum)
                .map(|((name, _), sum)| (*name, sum / n))
                .collect(),
        };
        self.window_start_s = Some(now_s);
        self.window_frames = 1;
        self.window_sum = stages.iter().map(|(_, ms)| *ms).collect();
        Some(summary)
    }

    /// The report over everything recorded.
    pub fn report(&self) -> RunReport {
        let elapsed = self.first_s.map_or(0.0, |first| self.last_s - first);
        let fps = if self.frames >= 2 && elapsed > 0.0 {
            (self.frames - 1) as f64 / elapsed
        } else {
            0.0
        };
        let names: Vec<&'static str> = FrameTimes::default()
            .stages()
            .into_iter()
            .map(|(name, _)| name)
            .collect();
        let median_ms = names
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let values: Vec<f64> = self.samples.iter().map(|t| t.stages()[i].1).collect();
                (*name, median(values))
            })
            .collect();
        RunReport {
            frames: self.frames,
            fps,
            median_ms,
        }
    }
}

/// The median (mean of the middle two for an even count); 0 for no values.
fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        (values[mid - 1] + values[mid]) * 0.5
    }
}

/// Short stage label for the title bar.
fn short_label(name: &str) -> &str {
    match name {
        "important_edges" => "edges",
        "reference" => "ref",
        "reference_readback" => "ref-rb",
        "final_readback" => "rb",
        "acquire" => "acq",
        "present" => "pres",
        other => other,
    }
}

/// The timing part of the title bar: "12.5 fps | edges 0.4 ref 3.1 … total 80.0 ms".
pub fn summary_text(summary: &Summary) -> String {
    let stages: Vec<String> = summary
        .mean_ms
        .iter()
        .map(|(name, ms)| format!("{} {ms:.1}", short_label(name)))
        .collect();
    format!("{:.1} fps | {} ms", summary.fps, stages.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn timings(total: f64) -> FrameTimes {
        FrameTimes {
            render: Timings {
                trace: total / 2.0,
                total,
                ..Default::default()
            },
            acquire: 1.0,
            present: total / 10.0,
        }
    }

    fn stage(ms: &StageMs, name: &str) -> f64 {
        ms.iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .unwrap()
    }

    #[test]
    fn summaries_come_twice_a_second_with_mean_times() {
        let mut stats = FrameStats::default();
        // 10 frames 0.1 s apart: a summary once 0.5 s have passed since the first.
        let mut summaries = Vec::new();
        for i in 0..10 {
            if let Some(s) = stats.record(i as f64 * 0.1, timings(10.0 + i as f64)) {
                summaries.push((i, s));
            }
        }
        assert_eq!(summaries.len(), 1, "{summaries:?}");
        let (at, s) = &summaries[0];
        assert_eq!(*at, 5);
        assert!((s.fps - 10.0).abs() < 1e-9, "{}", s.fps);
        // Frames 0..=5 have totals 10..=15.
        assert!((stage(&s.mean_ms, "total") - 12.5).abs() < 1e-9);
        assert!(summary_text(s).starts_with("10.0 fps | edges 0.0 ref 0.0"));
    }

    #[test]
    fn report_gives_fps_and_medians() {
        let mut stats = FrameStats::default();
        for (i, total) in [40.0, 10.0, 30.0, 20.0].into_iter().enumerate() {
            stats.record(1.0 + i as f64 * 0.25, timings(total));
        }
        let report = stats.report();
        assert_eq!(report.frames, 4);
        // 3 frame intervals over 0.75 s.
        assert!((report.fps - 4.0).abs() < 1e-9);
        assert_eq!(stage(&report.median_ms, "total"), 25.0);
        assert_eq!(stage(&report.median_ms, "trace"), 12.5);
        assert_eq!(stage(&report.median_ms, "present"), 2.5);
        let names: Vec<&str> = report.median_ms.iter().map(|(n, _)| *n).collect();
        assert_eq!(&names[names.len() - 3..], ["total", "acquire", "present"]);
        assert!(report.line().starts_with("4 frames, 4.0 fps; median ms: "));
    }

    #[test]
    fn a_single_frame_has_no_rate() {
        let mut stats = FrameStats::default();
        stats.record(3.0, timings(5.0));
        let report = stats.report();
        assert_eq!((report.frames, report.fps), (1, 0.0));
        assert_eq!(stage(&report.median_ms, "total"), 5.0);
        assert_eq!(FrameStats::default().report().fps, 0.0);
    }
}
