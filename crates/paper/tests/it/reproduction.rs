//! The whole reproduction: every check explained, the summary counting each once.

use hopf_paper::reproduction::{SECTIONS, STATUSES};
use hopf_paper::{reproduce, Error};
use hopf_poly::ErrorKind;

#[test]
fn the_summary_counts_every_check_once_in_status_order() {
    let r = reproduce().expect("every difference is explained");
    let statuses: Vec<_> = r.summary.iter().map(|(s, _)| *s).collect();
    assert_eq!(statuses, STATUSES);
    let counted: usize = r.summary.iter().map(|(_, n)| n).sum();
    assert_eq!(counted, r.checks.len());
    let by_section: usize = SECTIONS.iter().map(|&s| r.in_section(s).count()).sum();
    assert_eq!(
        by_section,
        r.checks.len(),
        "every check is in a reported section"
    );
}

#[test]
fn an_unexplained_difference_is_no_result_and_names_the_checks() {
    let e = Error::UnexplainedDifferences {
        ids: vec!["eq24.a1".into(), "table2".into()],
    };
    assert_eq!(e.kind(), ErrorKind::NoResult);
    assert_eq!(
        e.to_string(),
        "checks differ from the paper without explanation: eq24.a1, table2"
    );
}
