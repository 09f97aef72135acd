//! Answer stage: the option (or open-vocabulary answer) the graph supports, why, and the
//! objects it rests on, for each kind of question.

use std::collections::BTreeSet;

use grapheqa_core::vocabulary::{colour_rgb, normal_words, normalise};
use grapheqa_proto::v1::{ObjectNode, SceneGraph};

use super::{
    question::{Kind, mentions, number_of, usable},
    scope::Scope,
};

/// What the baseline concluded: the chosen choice, why, and the objects it rests on.
pub(super) struct Conclusion<'g> {
    pub(super) choice: Option<usize>,
    pub(super) explanation: String,
    pub(super) evidence: Vec<&'g ObjectNode>,
    /// Whether the answer needs the question's scope (its room, else the house) fully explored:
    /// counts and absence.
    pub(super) needs_scope_explored: bool,
    /// Whether the answer can be read from the graph at all.
    pub(super) observable: bool,
}

/// The conclusion for a question of `kind` over `choices`, from the objects `matching` its
/// target in its scope.
pub(super) fn conclude<'g>(
    kind: Kind,
    choices: &[String],
    graph: &'g SceneGraph,
    matching: &[&'g ObjectNode],
    scope: &Scope<'_>,
) -> Conclusion<'g> {
    let mut conclusion = Conclusion {
        choice: None,
        explanation: String::new(),
        evidence: matching.to_vec(),
        needs_scope_explored: false,
        observable: true,
    };
    match kind {
        Kind::Counting => count(&mut conclusion, choices, matching),
        Kind::Existence => exists(&mut conclusion, choices, matching),
        Kind::Location => locate(&mut conclusion, choices, graph, matching, scope),
        Kind::Colour => colour(&mut conclusion, choices, matching),
        Kind::State => {
            conclusion.observable = false;
            conclusion.explanation =
                "object states are not in the scene graph; the baseline cannot read them".into();
        }
        Kind::Identification => identify(&mut conclusion, choices, graph, matching, scope),
    }
    conclusion
}

/// The first usable option `pred` holds for.
fn find(choices: &[String], pred: &dyn Fn(&str) -> bool) -> Option<usize> {
    choices.iter().position(|c| usable(c) && pred(c))
}

/// "How many …": the option naming the count, else the nearest number.
fn count(conclusion: &mut Conclusion<'_>, choices: &[String], matching: &[&ObjectNode]) {
    let n = matching.len();
    conclusion.needs_scope_explored = true;
    conclusion.choice = find(choices, &|c| number_of(c) == Some(n)).or_else(|| {
        choices
            .iter()
            .enumerate()
            .filter(|(_, c)| usable(c))
            .filter_map(|(i, c)| number_of(c).map(|k| (i, k.abs_diff(n))))
            .min_by_key(|(_, d)| *d)
            .map(|(i, _)| i)
    });
    conclusion.explanation = format!("the graph holds {n} matching object(s)");
}

/// "Is there …": yes when a matching object is in the graph.
fn exists(conclusion: &mut Conclusion<'_>, choices: &[String], matching: &[&ObjectNode]) {
    let found = !matching.is_empty();
    conclusion.needs_scope_explored = !found;
    let yes = |c: &str| c.trim().to_lowercase().starts_with("yes");
    conclusion.choice = if found {
        find(choices, &yes)
    } else {
        find(choices, &|c| !yes(c))
    };
    conclusion.explanation = if found {
        format!("{} is in the graph", matching[0].id)
    } else {
        "no matching object is in the graph".into()
    };
}

/// "Where is …": the option naming the target's room type (else its label), else the option
/// naming the object nearest the target ("Next to the TV").
fn locate<'g>(
    conclusion: &mut Conclusion<'g>,
    choices: &[String],
    graph: &'g SceneGraph,
    matching: &[&'g ObjectNode],
    scope: &Scope<'_>,
) {
    let Some(object) = matching.first() else {
        conclusion.explanation = "the object is not in the graph yet".into();
        return;
    };
    // The room's type from its objects, else its label.
    let label = graph
        .rooms
        .iter()
        .find(|r| r.id == object.room_id)
        .map(|r| normalise(&r.label))
        .unwrap_or_default();
    let room = scope.room_type(&object.room_id).to_owned();
    conclusion.choice = [&room, &label]
        .into_iter()
        .filter(|r| !r.is_empty())
        .find_map(|r| {
            find(choices, &|c| {
                mentions(&normal_words(c), r) || normalise(c) == *r
            })
        });
    conclusion.evidence = vec![object];
    if conclusion.choice.is_none()
        && let Some((i, landmark, d)) = nearest_named(choices, graph, object)
    {
        conclusion.choice = Some(i);
        conclusion.evidence.push(landmark);
        conclusion.explanation = format!(
            "{} is {d:.1} m from {} ({})",
            object.id, landmark.id, landmark.label
        );
        return;
    }
    conclusion.explanation = format!(
        "{} is in {} ({})",
        object.id,
        object.room_id,
        if room.is_empty() { "untyped" } else { &room }
    );
}

/// "What color is …": the option naming the most observed instance's colour (its mean colour
/// is the steadiest), else the option whose colour is nearest to its mean RGB.
fn colour<'g>(conclusion: &mut Conclusion<'g>, choices: &[String], matching: &[&'g ObjectNode]) {
    let Some(object) = matching
        .iter()
        .filter(|o| !o.color_name.is_empty())
        .max_by_key(|o| o.observation_count)
    else {
        conclusion.explanation = "no matching object with a colour is in the graph".into();
        return;
    };
    let colour = normalise(&object.color_name);
    conclusion.choice = find(choices, &|c| normalise(c) == colour).or_else(|| {
        nearest_colour_option(choices, [object.color_r, object.color_g, object.color_b])
    });
    conclusion.evidence = vec![object];
    conclusion.explanation = format!("{} looks {colour}", object.id);
}

/// "What is on …" and "which of these": the option naming what rests on the target, else the
/// option whose label is present (in the question's room when it names one).
fn identify<'g>(
    conclusion: &mut Conclusion<'g>,
    choices: &[String],
    graph: &'g SceneGraph,
    matching: &[&'g ObjectNode],
    scope: &Scope<'_>,
) {
    if let Some(support) = matching.first() {
        let on = resting_on(graph, support);
        let named = choices
            .iter()
            .enumerate()
            .filter(|(_, c)| usable(c))
            .find_map(|(i, c)| {
                let text = normal_words(c);
                let items: Vec<&'g ObjectNode> = on
                    .iter()
                    .copied()
                    .filter(|o| mentions(&text, &normalise(&o.label)))
                    .collect();
                (!items.is_empty()).then_some((i, items))
            });
        if let Some((i, items)) = named {
            conclusion.choice = Some(i);
            conclusion.explanation = format!(
                "{} ({}) rests on {} ({})",
                items[0].id, items[0].label, support.id, support.label
            );
            conclusion.evidence = std::iter::once(*support).chain(items).collect();
            return;
        }
    }
    let present: Vec<(usize, &'g ObjectNode)> = choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .filter_map(|(i, c)| {
            let label = normalise(c);
            graph
                .objects
                .iter()
                .filter(|o| scope.holds(o))
                .find(|o| {
                    let l = normalise(&o.label);
                    !l.is_empty() && (l == label || mentions(&normal_words(c), &l))
                })
                .map(|o| (i, o))
        })
        .collect();
    if let [(i, object)] = present[..] {
        conclusion.choice = Some(i);
        conclusion.evidence = vec![object];
        conclusion.explanation = format!(
            "{} ({}) is the only option present",
            object.id, object.label
        );
    } else if let Some((i, object)) = present.first() {
        conclusion.choice = Some(*i);
        conclusion.evidence = vec![*object];
        conclusion.observable = false;
        conclusion.explanation =
            format!("{} options are present; the first is taken", present.len());
    } else {
        conclusion.explanation = "none of the options is in the graph yet".into();
    }
}

/// The usable option naming the object nearest to `target` (within 3 m), with that object and
/// its distance.
fn nearest_named<'g>(
    choices: &[String],
    graph: &'g SceneGraph,
    target: &ObjectNode,
) -> Option<(usize, &'g ObjectNode, f64)> {
    const LANDMARK_RANGE_M: f64 = 3.0;
    let at = target.centroid.unwrap_or_default();
    choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .flat_map(|(i, c)| {
            let text = normal_words(c);
            graph
                .objects
                .iter()
                .filter(move |o| o.id != target.id && mentions(&text, &normalise(&o.label)))
                .map(move |o| {
                    let p = o.centroid.unwrap_or_default();
                    (
                        i,
                        o,
                        ((p.x - at.x).powi(2) + (p.y - at.y).powi(2) + (p.z - at.z).powi(2)).sqrt(),
                    )
                })
        })
        .filter(|(_, _, d)| *d <= LANDMARK_RANGE_M)
        .min_by(|a, b| a.2.total_cmp(&b.2))
}

/// The objects resting on `support`: their bottom within a hand's breadth of its top and their
/// centre over its footprint.
fn resting_on<'g>(graph: &'g SceneGraph, support: &ObjectNode) -> Vec<&'g ObjectNode> {
    const MARGIN_M: f64 = 0.1;
    let Some(base) = support.bounding_box.as_ref() else {
        return Vec::new();
    };
    let (Some(lo), Some(hi)) = (base.min, base.max) else {
        return Vec::new();
    };
    graph
        .objects
        .iter()
        .filter(|o| o.id != support.id)
        .filter(|o| {
            let (Some(c), Some(bottom)) = (o.centroid, o.bounding_box.and_then(|b| b.min)) else {
                return false;
            };
            c.x >= lo.x - MARGIN_M
                && c.x <= hi.x + MARGIN_M
                && c.y >= lo.y - MARGIN_M
                && c.y <= hi.y + MARGIN_M
                && c.z > hi.z - MARGIN_M
                && (bottom.z - hi.z).abs() <= 2.0 * MARGIN_M
        })
        .collect()
}

/// The usable option naming the colour nearest to `rgb`, when options name colours.
fn nearest_colour_option(choices: &[String], rgb: [u32; 3]) -> Option<usize> {
    let distance = |p: [u8; 3]| -> u32 {
        (0..3)
            .map(|c| rgb[c].abs_diff(u32::from(p[c])).pow(2))
            .sum()
    };
    choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .filter_map(|(i, c)| colour_rgb(&normalise(c)).map(|p| (i, distance(p))))
        .min_by_key(|(_, d)| *d)
        .map(|(i, _)| i)
}

/// The answers an open-vocabulary question of `kind` can get from the graph, as options for
/// the multiple-choice rules; empty where the graph cannot answer (object states).
pub(super) fn open_candidates(kind: Kind, graph: &SceneGraph, scope: &Scope<'_>) -> Vec<String> {
    let distinct = |labels: &mut dyn Iterator<Item = String>| -> Vec<String> {
        let set: BTreeSet<String> = labels.filter(|l| !l.is_empty()).collect();
        set.into_iter().collect()
    };
    match kind {
        Kind::Counting => (0..=MAX_OPEN_COUNT).map(|n| n.to_string()).collect(),
        Kind::Existence => vec!["yes".into(), "no".into()],
        Kind::Location => distinct(
            &mut graph
                .rooms
                .iter()
                .map(|r| scope.room_type(&r.id).to_owned()),
        ),
        Kind::Colour => distinct(&mut graph.objects.iter().map(|o| normalise(&o.color_name))),
        Kind::Identification => distinct(&mut graph.objects.iter().map(|o| normalise(&o.label))),
        Kind::State => Vec::new(),
    }
}

/// The largest count offered as an open-vocabulary answer.
const MAX_OPEN_COUNT: usize = 30;
