//! HM-EQA's file formats, read and written by one loader for the real benchmark and the
//! synthetic one: `questions.csv` (`scene,floor,question,choices,question_formatted,answer,
//! label`, `choices` a Python list literal) and `scene_init_poses.csv`
//! (`scene_floor,init_x,init_y,init_z,init_angle`).
//!
//! Start poses are in Habitat's frame (y up). [`StartPose::base_pose`] converts to this
//! project's z-up world the way Habitat's axes map (x = x, y = -z) with Habitat's heading
//! convention (angle 0 faces -z, so yaw = angle + pi/2); synthetic files are written through
//! the inverse, so both benchmarks load the same way.

use grapheqa_core::python_list;

use crate::camera::BasePose;

/// The padding HM-EQA uses to make every question four-choice.
pub(crate) const PADDING_CHOICE: &str = "(Do not choose this option)";

/// A malformed file, naming the line and column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DatasetError {
    #[error("line {line}: {message}")]
    Row { line: usize, message: String },
    #[error("header is {found:?}, expected {expected:?}")]
    Header { found: String, expected: String },
}

/// One row of `questions.csv`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EqaQuestion {
    pub scene: String,
    pub floor: u32,
    pub question: String,
    /// Usually four, padded with [`PADDING_CHOICE`].
    pub choices: Vec<String>,
    pub question_formatted: String,
    /// The answer letter, `A`..`D`.
    pub answer: String,
    /// HM-EQA's category: identification, count, existence, state or location.
    pub label: String,
}

impl EqaQuestion {
    /// The choice the answer letter points at.
    pub fn answer_text(&self) -> Option<&str> {
        let letter = self.answer.chars().next()?;
        let index = (letter as u32).checked_sub('A' as u32)? as usize;
        self.choices.get(index).map(String::as_str)
    }

    /// The choices a person may pick: the padding choice left out.
    pub fn options(&self) -> impl Iterator<Item = &str> {
        self.choices
            .iter()
            .map(String::as_str)
            .filter(|c| *c != PADDING_CHOICE)
    }

    /// `scene_floor` key of the start pose file (`00800-TEEsavR23oF_0`).
    pub fn scene_floor(&self) -> String {
        format!("{}_{}", self.scene, self.floor)
    }
}

/// HM-EQA's prompt form: `Q? A) a B) b C) c D) d. Answer:`.
pub(crate) fn format_question(question: &str, choices: &[String]) -> String {
    let lettered: Vec<String> = choices
        .iter()
        .enumerate()
        .map(|(i, c)| format!("{}) {c}", char::from(b'A' + i as u8)))
        .collect();
    format!("{question} {}. Answer:", lettered.join(" "))
}

/// One row of `scene_init_poses.csv` (Habitat frame).
#[derive(Debug, Clone, PartialEq)]
pub struct StartPose {
    pub scene_floor: String,
    pub init_x: f64,
    pub init_y: f64,
    pub init_z: f64,
    pub init_angle: f64,
}

impl StartPose {
    /// The base pose in the z-up world.
    pub fn base_pose(&self) -> BasePose {
        BasePose::new(
            self.init_x as f32,
            -self.init_z as f32,
            crate::freespace::wrap_angle((self.init_angle + std::f64::consts::FRAC_PI_2) as f32),
        )
    }

    /// The row for a z-up base pose (height 0), rounded to micrometres and microradians so
    /// the file shows the f32 values rather than their f64 widening.
    pub fn from_base_pose(scene_floor: String, pose: BasePose) -> Self {
        let micro = |v: f64| (v * 1e6).round() / 1e6 + 0.0;
        Self {
            scene_floor,
            init_x: micro(f64::from(pose.x)),
            init_y: 0.0,
            init_z: micro(-f64::from(pose.y)),
            init_angle: micro(f64::from(pose.yaw_rad) - std::f64::consts::FRAC_PI_2),
        }
    }
}

const QUESTION_HEADER: [&str; 7] = [
    "scene",
    "floor",
    "question",
    "choices",
    "question_formatted",
    "answer",
    "label",
];
const POSE_HEADER: [&str; 5] = ["scene_floor", "init_x", "init_y", "init_z", "init_angle"];

/// Reads `questions.csv`.
pub fn read_questions(text: &str) -> Result<Vec<EqaQuestion>, DatasetError> {
    let rows = parse_csv(text)?;
    check_header(&rows, &QUESTION_HEADER)?;
    rows.into_iter()
        .skip(1)
        .map(|(line, fields)| {
            let bad = |message: String| DatasetError::Row { line, message };
            let [scene, floor, question, choices, formatted, answer, label]: [String; 7] = fields
                .try_into()
                .map_err(|f: Vec<String>| bad(format!("{} fields, expected 7", f.len())))?;
            Ok(EqaQuestion {
                scene,
                floor: floor
                    .parse()
                    .map_err(|_| bad(format!("floor {floor:?} is not a number")))?,
                question,
                choices: python_list::parse(&choices).map_err(|m| bad(format!("choices: {m}")))?,
                question_formatted: formatted,
                answer,
                label,
            })
        })
        .collect()
}

/// Writes `questions.csv` as HM-EQA does (CRLF rows, minimal quoting).
pub fn write_questions(questions: &[EqaQuestion]) -> String {
    let header = QUESTION_HEADER.map(str::to_owned);
    write_csv(std::iter::once(header).chain(questions.iter().map(|q| {
        [
            q.scene.clone(),
            q.floor.to_string(),
            q.question.clone(),
            python_list::repr(&q.choices),
            q.question_formatted.clone(),
            q.answer.clone(),
            q.label.clone(),
        ]
    })))
}

/// Reads `scene_init_poses.csv`.
pub fn read_start_poses(text: &str) -> Result<Vec<StartPose>, DatasetError> {
    let rows = parse_csv(text)?;
    check_header(&rows, &POSE_HEADER)?;
    rows.into_iter()
        .skip(1)
        .map(|(line, fields)| {
            let bad = |message: String| DatasetError::Row { line, message };
            let [scene_floor, x, y, z, angle]: [String; 5] = fields
                .try_into()
                .map_err(|f: Vec<String>| bad(format!("{} fields, expected 5", f.len())))?;
            let number = |name: &str, v: &str| {
                v.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| bad(format!("{name} {v:?} is not a finite number")))
            };
            Ok(StartPose {
                init_x: number("init_x", &x)?,
                init_y: number("init_y", &y)?,
                init_z: number("init_z", &z)?,
                init_angle: number("init_angle", &angle)?,
                scene_floor,
            })
        })
        .collect()
}

/// Writes `scene_init_poses.csv`.
pub fn write_start_poses(poses: &[StartPose]) -> String {
    let header = POSE_HEADER.map(str::to_owned);
    write_csv(std::iter::once(header).chain(poses.iter().map(|p| {
        [
            p.scene_floor.clone(),
            p.init_x.to_string(),
            p.init_y.to_string(),
            p.init_z.to_string(),
            p.init_angle.to_string(),
        ]
    })))
}

fn check_header(rows: &[(usize, Vec<String>)], expected: &[&str]) -> Result<(), DatasetError> {
    let found = rows.first().map(|(_, h)| h.join(",")).unwrap_or_default();
    // A UTF-8 byte-order mark before the header is tolerated.
    if found.trim_start_matches('\u{feff}') == expected.join(",") {
        Ok(())
    } else {
        Err(DatasetError::Header {
            found,
            expected: expected.join(","),
        })
    }
}

/// RFC 4180 records (LF or CRLF rows, blank lines skipped), each with the line it starts on.
fn parse_csv(text: &str) -> Result<Vec<(usize, Vec<String>)>, DatasetError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    // The line a record starts on, from its byte offset; after a CRLF row the offset points at
    // the row's LF, so that LF is counted too.
    let line_at = |position: Option<&csv::Position>| {
        let byte = position.map_or(0, |p| p.byte() as usize);
        1 + text.as_bytes()[..(byte + 1).min(text.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    };
    reader
        .records()
        .map(|record| {
            let record = record.map_err(|e| DatasetError::Row {
                line: line_at(e.position()),
                message: e.to_string(),
            })?;
            let line = line_at(record.position());
            Ok((line, record.iter().map(str::to_owned).collect()))
        })
        .collect()
}

/// Rows as HM-EQA's files have them: CRLF endings, fields quoted only when they must be.
fn write_csv<const N: usize>(rows: impl IntoIterator<Item = [String; N]>) -> String {
    let mut writer = csv::WriterBuilder::new()
        .terminator(csv::Terminator::CRLF)
        .from_writer(Vec::new());
    for row in rows {
        // Writing to a Vec cannot fail: the only errors are I/O ones.
        let _ = writer.write_record(&row);
    }
    let bytes = writer.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    const REAL: &str = "/work/shared/datasets/hm-eqa";

    #[test]
    fn the_real_hm_eqa_questions_load_and_write_back_byte_for_byte() {
        let Ok(text) = std::fs::read_to_string(format!("{REAL}/questions.csv")) else {
            // The dataset lives outside the repository; CI machines without it skip this.
            return;
        };
        let questions = read_questions(&text).unwrap();
        assert_eq!(questions.len(), 500);
        for q in &questions {
            assert!((2..=4).contains(&q.choices.len()), "{q:?}");
            assert!(q.answer_text().is_some(), "{q:?}");
            assert_eq!(
                format_question(&q.question, &q.choices),
                q.question_formatted
            );
        }
        assert!(
            questions
                .iter()
                .any(|q| q.choices.iter().any(|c| c.contains('\'')))
        );
        let written = write_questions(&questions);
        assert_eq!(written.trim_end(), text.trim_end());
        assert_eq!(read_questions(&written).unwrap(), questions);
    }

    #[test]
    fn the_real_start_poses_load_and_round_trip() {
        let Ok(text) = std::fs::read_to_string(format!("{REAL}/scene_init_poses.csv")) else {
            return;
        };
        let poses = read_start_poses(&text).unwrap();
        assert!(poses.len() > 1000);
        assert_eq!(read_start_poses(&write_start_poses(&poses)).unwrap(), poses);
    }

    #[test]
    fn base_poses_survive_the_habitat_frame() {
        let pose = BasePose::new(1.5, -2.25, 0.75);
        let back = StartPose::from_base_pose("sim-00001_0".into(), pose).base_pose();
        assert!((back.x - pose.x).abs() < 1e-6 && (back.y - pose.y).abs() < 1e-6);
        assert!((back.yaw_rad - pose.yaw_rad).abs() < 1e-5);
    }

    #[test]
    fn malformed_rows_name_their_line() {
        let text = "scene,floor,question,choices,question_formatted,answer,label\r\n\
                    a,0,q,\"['x', 'y']\",f,A,count\r\n\
                    b,zero,q,\"['x']\",f,A,count\r\n";
        let error = read_questions(text).unwrap_err();
        assert_eq!(
            read_questions(&text.replace("\r\n", "\n")).unwrap_err(),
            error
        );
        assert_eq!(
            error,
            DatasetError::Row {
                line: 3,
                message: "floor \"zero\" is not a number".into()
            }
        );
        assert!(read_questions("nope\r\n").is_err());
    }
}
