//! The flat policy writes exactly what the nested one wrote (a newtype of a list of
//! `Primitive(Vec<f64>)` newtypes) in every format saves and files use, and reads it back;
//! a ragged or damaged list is refused with an error, not a panic.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::world::ComplexPolicy;

/// The shape policies had before they were flat, names included (RON can write them).
mod nested {
    use super::*;

    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    pub struct Primitive(pub Vec<f64>);

    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    pub struct ComplexPolicy(pub Vec<Primitive>);
}

/// Policies of every shape a save can hold, as lists of primitives.
fn shapes() -> Vec<Vec<Vec<Real>>> {
    let yumi: Vec<Real> = (0..14).map(|k| (k as Real * 0.37).sin()).collect();
    let edges = vec![
        -1.0,
        1.0,
        -0.0,
        0.0,
        5e-324,
        0.1 + 0.2,
        -0.999_999_999_999_999_9,
    ];
    vec![
        vec![],
        vec![yumi.clone()],
        vec![yumi.clone(), yumi.iter().map(|x| -x / 3.0).collect(), yumi],
        vec![edges.clone(), edges],
        vec![vec![], vec![]],
    ]
}

fn flat(primitives: &[Vec<Real>]) -> ComplexPolicy {
    ComplexPolicy::from_primitives(primitives).unwrap()
}

fn nested(primitives: &[Vec<Real>]) -> nested::ComplexPolicy {
    nested::ComplexPolicy(primitives.iter().cloned().map(nested::Primitive).collect())
}

fn values(policy: nested::ComplexPolicy) -> Vec<Vec<Real>> {
    policy.0.into_iter().map(|p| p.0).collect()
}

fn ron_configs() -> Vec<Option<ron::ser::PrettyConfig>> {
    vec![
        None,
        Some(ron::ser::PrettyConfig::default()),
        Some(ron::ser::PrettyConfig::default().struct_names(true)),
    ]
}

fn ron_text<T: Serialize>(value: &T, config: Option<&ron::ser::PrettyConfig>) -> String {
    match config {
        None => ron::to_string(value).unwrap(),
        Some(config) => ron::ser::to_string_pretty(value, config.clone()).unwrap(),
    }
}

#[test]
fn postcard_writes_the_bytes_of_the_nested_lists() {
    for shape in shapes() {
        let bytes = postcard::to_allocvec(&flat(&shape)).unwrap();
        assert_eq!(bytes, postcard::to_allocvec(&nested(&shape)).unwrap());
        assert_eq!(bytes, postcard::to_allocvec(&shape).unwrap(), "{shape:?}");
        let read: ComplexPolicy = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(read, flat(&shape));
    }
}

#[test]
fn ron_writes_the_text_of_the_nested_newtypes() {
    for config in ron_configs() {
        for shape in shapes() {
            let text = ron_text(&flat(&shape), config.as_ref());
            assert_eq!(text, ron_text(&nested(&shape), config.as_ref()));
            let read: ComplexPolicy = ron::from_str(&text).unwrap();
            assert_eq!(read, flat(&shape), "{text}");
            let back: nested::ComplexPolicy = ron::from_str(&text).unwrap();
            assert_eq!(back, nested(&shape));
        }
    }
    assert_eq!(
        ron::to_string(&flat(&[vec![0.5, -1.0], vec![0.0, 1.0]])).unwrap(),
        "([([0.5,-1.0]),([0.0,1.0])])"
    );
}

#[test]
fn json_writes_the_text_of_the_nested_newtypes() {
    for shape in shapes() {
        let text = serde_json::to_string(&flat(&shape)).unwrap();
        assert_eq!(text, serde_json::to_string(&nested(&shape)).unwrap());
        // serde_json parses some numbers a bit off (no `float_roundtrip`): alike in both.
        let read: ComplexPolicy = serde_json::from_str(&text).unwrap();
        let nested: nested::ComplexPolicy = serde_json::from_str(&text).unwrap();
        assert_eq!(read, flat(&values(nested)));
    }
}

#[test]
fn a_ragged_policy_is_refused_with_the_primitive_that_breaks_it() {
    let ragged = nested(&[vec![0.1, 0.2], vec![0.3, 0.4], vec![0.5]]);
    let text = ron::to_string(&ragged).unwrap();
    let error = ron::from_str::<ComplexPolicy>(&text)
        .unwrap_err()
        .to_string();
    assert!(
        error.contains(
            "primitive 2 of a policy holds 1 values where the primitives before it hold 2"
        ),
        "{error}"
    );
    let bytes = postcard::to_allocvec(&ragged).unwrap();
    assert!(postcard::from_bytes::<ComplexPolicy>(&bytes).is_err());
    let after_empty = nested(&[vec![], vec![0.1]]);
    assert!(
        postcard::from_bytes::<ComplexPolicy>(&postcard::to_allocvec(&after_empty).unwrap())
            .is_err()
    );
}

#[test]
fn damaged_lengths_are_refused_without_allocating_them() {
    // One primitive of one value, then lengths claiming 2^35 primitives and values.
    let one = postcard::to_allocvec(&nested(&[vec![0.5]])).unwrap();
    let huge = [0xff, 0xff, 0xff, 0xff, 0x7f];
    let mut many_primitives = huge.to_vec();
    many_primitives.extend_from_slice(&one[1..]);
    let mut many_values = vec![1];
    many_values.extend_from_slice(&huge);
    many_values.extend_from_slice(&one[2..]);
    for bytes in [many_primitives, many_values, vec![1], vec![]] {
        assert!(
            postcard::from_bytes::<ComplexPolicy>(&bytes).is_err(),
            "{bytes:?}"
        );
    }
}

#[test]
fn ron_takes_the_texts_the_nested_reader_took() {
    let texts = [
        "ComplexPolicy([Primitive([0.1, 2])])",
        "( [ ( [ 1, -1e-3 ] ) ] )",
        "([([0.1]),(0.2)])",
        "([Primitive([0.1])])",
        "Policy([([0.1])])",
        "[[0.1]]",
        "([[0.1]])",
        "([([0.1]),])",
        "([([0.1],)])",
        "([([])])",
        "()",
    ];
    for text in texts {
        let flat = ron::from_str::<ComplexPolicy>(text);
        let nested = ron::from_str::<nested::ComplexPolicy>(text);
        assert_eq!(flat.is_ok(), nested.is_ok(), "{text}: {flat:?} {nested:?}");
        if let (Ok(flat), Ok(nested)) = (flat, nested) {
            let primitives: Vec<Vec<Real>> = flat.primitives().map(<[Real]>::to_vec).collect();
            assert_eq!(primitives, values(nested), "{text}");
        }
    }
}
