//! The library calls behind `hopf model`: the kinds of its errors, parameter values from
//! assignments, and a map computed in shards, written, and merged back into the whole map.

use hopf_jobs::{shard_files, Shard};
use hopf_model::{
    find_hopf_points, map_table, merge_map, Error, HopfQuery, MapPlan, MapRecord, MapRequest, Model,
};
use hopf_poly::ErrorKind;

const BRUSSELATOR: &str = include_str!("../../../../examples/models/brusselator.toml");

fn brusselator() -> Model {
    Model::from_toml(BRUSSELATOR).expect("valid model")
}

#[test]
fn errors_say_their_kind() {
    let bad = Model::from_toml("[model]\nstates = 1\n").unwrap_err();
    assert_eq!(bad.kind(), ErrorKind::Input, "{bad}");
    let model = brusselator();
    let b = model.parameter_index("b", "the test").unwrap();
    let values = model.parameter_values(&[], "the test", &[b]).unwrap();
    let mut query = HopfQuery::new(b, values);
    query.range = (3.0, 1.0);
    let empty = find_hopf_points(&model, &query).unwrap_err();
    assert!(matches!(empty, Error::BadRange { .. }), "{empty}");
    assert_eq!(empty.kind(), ErrorKind::Input);
    query.range = (0.0, 10.0);
    query.max_terms = 1.0;
    let budget = find_hopf_points(&model, &query).unwrap_err();
    assert!(
        matches!(budget, Error::Derive(hopf_derive::Error::TooLarge { .. })),
        "{budget}"
    );
    assert_eq!(budget.kind(), ErrorKind::Input);
}

#[test]
fn assignments_override_defaults_and_name_what_is_wrong() {
    let model = brusselator();
    let values = model
        .parameter_values(&["b = 3".into(), "a=2".into()], "the test", &[])
        .unwrap();
    assert_eq!(values, [2.0, 3.0]);
    let wrong = |item: &str| {
        model
            .parameter_values(&[item.to_string()], "the test", &[])
            .unwrap_err()
    };
    assert!(matches!(wrong("b"), Error::NotAnAssignment { .. }));
    assert!(matches!(wrong("b=inf"), Error::NotFinite { .. }));
    assert!(matches!(
        wrong("x=1"),
        Error::UnknownParameter { is_state: true, .. }
    ));
}

#[test]
fn a_map_in_three_shards_merges_into_the_whole_map() {
    let model = brusselator();
    let request = MapRequest {
        x: "a=0.2:3:7",
        y: "b=0.1:8:5",
        assignments: &[],
        max_terms: 1e6,
        axis_place: "the test",
        assignment_place: "the test",
    };
    let plan = MapPlan::new(&model, &request).unwrap();
    let whole = plan.run(&plan.rows(Shard::WHOLE), &|| {}).unwrap();
    let dir = tempfile::tempdir().unwrap();
    for index in 1..=3 {
        let shard = Shard { index, count: 3 };
        let part = plan.run(&plan.rows(shard), &|| {}).unwrap();
        let table = map_table(&part, "a", "b", index == 1);
        let record = MapRecord::of("brusselator.toml", BRUSSELATOR, &request, &plan, shard);
        for (name, text) in shard_files("map", shard, table, &record) {
            std::fs::write(dir.path().join(name), text).unwrap();
        }
    }
    let merged = merge_map(dir.path(), "brusselator.toml", BRUSSELATOR, &model).unwrap();
    assert_eq!(merged.shards, 3);
    assert_eq!(
        map_table(&merged.map, &merged.x_name, &merged.y_name, true),
        map_table(&whole, "a", "b", true)
    );
    // The same name with another text is another model.
    let edited = BRUSSELATOR.replace("Brusselator", "Brusselator, edited");
    let other = merge_map(dir.path(), "brusselator.toml", &edited, &model).unwrap_err();
    assert!(matches!(other, Error::OtherModel { .. }), "{other}");
}
