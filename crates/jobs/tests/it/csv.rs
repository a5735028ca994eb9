//! CSV text: any fields read back as written (RFC 4180 quoting), and malformed tables refused.

use hopf_jobs::csv::{read_rows, write_rows};
use proptest::prelude::*;

proptest! {
    /// Fields with commas, quotes, line breaks and non-ASCII text survive a round trip.
    #[test]
    fn rows_read_back_as_written(rows in prop::collection::vec(
        prop::collection::vec("[a-z,\"\r\n é0-9]{0,8}", 3), 1..6)
    ) {
        // A row of empty fields is still a row: at least one field is non-empty.
        let rows: Vec<Vec<String>> = rows
            .into_iter()
            .map(|mut r| { r[0].insert(0, 'k'); r })
            .collect();
        let text = write_rows(Some(&["a", "b", "c"]), &rows);
        let back = read_rows(&text, "t.csv", Some(&["a", "b", "c"]), 3).unwrap();
        let fields: Vec<Vec<String>> = back.into_iter().map(|r| r.fields).collect();
        prop_assert_eq!(fields, rows);
    }
}

#[test]
fn a_field_is_quoted_only_when_it_must_be() {
    let text = write_rows(None::<&[&str]>, [["1", "x y", "a,b", "say \"hi\""]]);
    assert_eq!(text, "1,x y,\"a,b\",\"say \"\"hi\"\"\"\n");
}

#[test]
fn a_wrong_header_or_width_names_the_line() {
    let e = read_rows("x,z\n1,2\n", "t.csv", Some(&["x", "y"]), 2).unwrap_err();
    assert_eq!(e.to_string(), "t.csv: line 1: the header must be x,y");
    let e = read_rows("1,2\n3\n", "t.csv", None::<&[&str]>, 2).unwrap_err();
    assert_eq!(e.to_string(), "t.csv: line 2: 1 fields where a row has 2");
    let e = read_rows("", "t.csv", Some(&["x"]), 1).unwrap_err();
    assert!(e.to_string().contains("header row is missing"), "{e}");
}
