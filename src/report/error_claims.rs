//! Claims 1 to 3: the final errors of the learners against each other and the teachers.

use crate::eval::UNREACHED_ERROR;
use crate::report::claim_check::{ClaimCheck, ClaimPart};
use crate::report::claim_support::{
    Arms, BARELY, CLAIM_1, CLAIM_2, CLAIM_3, SIMILAR_RATIO, WORDS_ABOUT_THE_SAME,
    WORDS_BELOW_TEACHERS, WORDS_HIGHER, WORDS_NO_OBJECTS, WORDS_OUTPERFORMS_HIGH,
    WORDS_SIMILAR_LOW, mean, missing, p_text, space_names, spread,
};
use crate::report::statistics::{ALPHA, below_reference, welch_below, welch_differ};

pub(crate) fn claim_1(arms: &Arms<'_>) -> ClaimCheck {
    if let Some(why) = missing(
        &["random-policy", "sagg-riac", "sgim-acts", "sgim-pb"],
        arms,
    ) {
        return ClaimCheck::cannot(1, CLAIM_1, why);
    }
    let (Some(acts), Some(pb)) = (arms.get("sgim-acts"), arms.get("sgim-pb")) else {
        return ClaimCheck::cannot(1, CLAIM_1, "no SGIM learner".to_string());
    };
    let mut parts = Vec::new();
    for baseline in ["random-policy", "sagg-riac"]
        .iter()
        .filter_map(|l| arms.get(l))
    {
        let base = baseline.final_errors("global");
        for learner in [acts, pb] {
            let own = learner.final_errors("global");
            let p = welch_below(&own, &base);
            parts.push(ClaimPart::new(
                WORDS_HIGHER,
                format!(
                    "{} ends higher than {}: global {} against {} ({})",
                    baseline.label,
                    learner.label,
                    spread(&base),
                    spread(&own),
                    p_text(p)
                ),
                mean(&base) > mean(&own) && p.is_none_or(|p| p < ALPHA),
            ));
        }
        let spaces = space_names(baseline);
        let mut reach = Vec::new();
        let mut barely = true;
        for space in spaces.iter().skip(1) {
            let index = spaces.iter().position(|s| s == space).unwrap_or(0);
            let shares: Vec<f64> = baseline
                .runs
                .iter()
                .map(|run| match &run.episode_counts {
                    Some(counts) => counts.reached[index] as f64 / counts.episodes.max(1) as f64,
                    // Without episodes.csv only "never reached" is known.
                    None if run.final_error(space) == Some(UNREACHED_ERROR) => 0.0,
                    None => 1.0,
                })
                .collect();
            barely &= mean(&shares) < BARELY;
            reach.push(format!("{space} {:.2}%", mean(&shares) * 100.0));
        }
        parts.push(ClaimPart::new(
            WORDS_NO_OBJECTS,
            format!(
                "{} barely reaches Omega1-Omega4: share of its episodes reaching each {}",
                baseline.label,
                reach.join(", ")
            ),
            barely,
        ));
    }
    ClaimCheck::of(1, CLAIM_1, parts, Vec::new())
}

pub(crate) fn claim_2(arms: &Arms<'_>) -> ClaimCheck {
    if let Some(why) = missing(&["teachers", "sgim-acts", "sgim-pb"], arms) {
        return ClaimCheck::cannot(2, CLAIM_2, why);
    }
    let reference = arms
        .get("teachers")
        .map_or(f64::NAN, |t| mean(&t.final_errors("global")));
    let mut parts: Vec<ClaimPart> = ["sgim-pb", "sgim-acts"]
        .iter()
        .filter_map(|l| arms.get(l))
        .map(|learner| {
            let own = learner.final_errors("global");
            let p = below_reference(&own, reference);
            ClaimPart::new(
                WORDS_BELOW_TEACHERS,
                format!(
                    "{} ends below the teachers: global {} against {reference:.4} ({})",
                    learner.label,
                    spread(&own),
                    p_text(p)
                ),
                mean(&own) < reference && p.is_none_or(|p| p < ALPHA),
            )
        })
        .collect();
    if let (Some(pb), Some(acts)) = (arms.get("sgim-pb"), arms.get("sgim-acts")) {
        parts.push(similar_part(
            WORDS_ABOUT_THE_SAME,
            "global, about the same",
            &pb.final_errors("global"),
            &acts.final_errors("global"),
        ));
    }
    ClaimCheck::of(2, CLAIM_2, parts, Vec::new())
}

/// "Similar": the larger of the two means at most [`SIMILAR_RATIO`] times the smaller.
fn similar_part(words: &'static str, what: &str, pb: &[f64], acts: &[f64]) -> ClaimPart {
    let (a, b) = (mean(pb), mean(acts));
    let ratio = a.max(b) / a.min(b);
    ClaimPart::new(
        words,
        format!(
            "{what}: sgim-pb {} against sgim-acts {}, ratio {ratio:.2} (at most {SIMILAR_RATIO}; test that they differ: {})",
            spread(pb),
            spread(acts),
            p_text(welch_differ(pb, acts))
        ),
        ratio <= SIMILAR_RATIO,
    )
}

pub(crate) fn claim_3(arms: &Arms<'_>) -> ClaimCheck {
    let (Some(acts), Some(pb)) = (arms.get("sgim-acts"), arms.get("sgim-pb")) else {
        return ClaimCheck::cannot(
            3,
            CLAIM_3,
            missing(&["sgim-acts", "sgim-pb"], arms).unwrap_or_default(),
        );
    };
    let spaces = space_names(pb);
    let mut parts = Vec::new();
    for (index, space) in spaces.iter().enumerate() {
        let (a, b) = (pb.final_errors(space), acts.final_errors(space));
        let (ma, mb) = (mean(&a), mean(&b));
        if index >= 3 {
            // At least as good: sgim-acts not significantly below sgim-pb.
            let p = welch_below(&b, &a);
            parts.push(ClaimPart::new(
                WORDS_OUTPERFORMS_HIGH,
                format!(
                    "{space}, at least as good: sgim-pb {} against sgim-acts {} (test that sgim-acts is lower: {})",
                    spread(&a),
                    spread(&b),
                    p_text(p)
                ),
                ma <= mb || p.is_some_and(|p| p >= ALPHA),
            ));
        } else {
            parts.push(similar_part(
                WORDS_SIMILAR_LOW,
                &format!("{space}, similar"),
                &a,
                &b,
            ));
        }
    }
    // How many different outcomes each reached: where procedures adapt known outcomes
    // exactly, a learner can reach a space often at few distinct points.
    let mut notes = Vec::new();
    for learner in [pb, acts] {
        if learner.runs.iter().all(|r| r.episode_counts.is_none()) {
            continue;
        }
        let per_space: Vec<String> = spaces
            .iter()
            .enumerate()
            .map(|(index, space)| {
                let reached: Vec<f64> = learner
                    .runs
                    .iter()
                    .filter_map(|r| r.episode_counts.as_ref())
                    .map(|c| c.reached[index] as f64)
                    .collect();
                let distinct: Vec<f64> = learner
                    .runs
                    .iter()
                    .filter_map(|r| r.episode_counts.as_ref())
                    .map(|c| c.distinct[index] as f64)
                    .collect();
                format!(
                    "{space} {:.0} ({:.0} distinct)",
                    mean(&reached),
                    mean(&distinct)
                )
            })
            .collect();
        notes.push(format!(
            "{}: episodes reaching each space, mean over seeds: {}",
            learner.label,
            per_space.join(", ")
        ));
    }
    ClaimCheck::of(3, CLAIM_3, parts, notes)
}
