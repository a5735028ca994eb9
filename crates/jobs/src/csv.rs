//! CSV text written and read by the `csv` crate (RFC 4180 both ways: a field is quoted when it
//! holds a comma, a quote or a line break, and quotes are doubled), for every table `hopf`
//! writes; fields are text, so each client formats its own numbers.

use crate::Error;

/// The CSV text of an optional header row and the rows, each line ended by `\n`.
///
/// ```
/// let text = hopf_jobs::csv::write_rows(
///     Some(&["p1", "reason"]),
///     [["1", "plain"], ["2", "a, \"quoted\" one"]],
/// );
/// assert_eq!(text, "p1,reason\n1,plain\n2,\"a, \"\"quoted\"\" one\"\n");
/// ```
pub fn write_rows<H, R, F>(header: Option<&[H]>, rows: impl IntoIterator<Item = R>) -> String
where
    H: AsRef<str>,
    R: IntoIterator<Item = F>,
    F: AsRef<str>,
{
    let mut writer = ::csv::WriterBuilder::new()
        .terminator(::csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    let mut write = |fields: Vec<String>| {
        // A record of one empty field is written as `""`, so that it is not an empty line.
        writer
            .write_record(&fields)
            .expect("writing to a Vec<u8> cannot fail");
    };
    if let Some(header) = header {
        write(header.iter().map(|h| h.as_ref().to_string()).collect());
    }
    for row in rows {
        write(row.into_iter().map(|f| f.as_ref().to_string()).collect());
    }
    let bytes = writer
        .into_inner()
        .expect("flushing to a Vec<u8> cannot fail");
    String::from_utf8(bytes).expect("the fields are UTF-8")
}

/// One row read back: its 1-based line in the text and its fields.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    /// The 1-based line on which the row starts.
    pub line: u64,
    /// The fields, unquoted.
    pub fields: Vec<String>,
}

/// The rows of CSV `text` (`source` names it in errors), every row with `width` fields; the
/// header, if `header` is given, must be exactly that row and is not returned.
///
/// ```
/// let rows = hopf_jobs::csv::read_rows("x,y\n1,\"a,b\"\n", "t.csv", Some(&["x", "y"]), 2)?;
/// assert_eq!(rows[0].fields, ["1", "a,b"]);
/// assert_eq!(rows[0].line, 2);
/// # Ok::<(), hopf_jobs::Error>(())
/// ```
pub fn read_rows<H: AsRef<str>>(
    text: &str,
    source: &str,
    header: Option<&[H]>,
    width: usize,
) -> Result<Vec<Row>, Error> {
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let bad = |line: u64, message: String| Error::BadRow {
        file: source.to_string(),
        line,
        message,
    };
    let mut rows = Vec::new();
    let mut expect_header = header;
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            bad(line, e.to_string())
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let fields: Vec<String> = record.iter().map(str::to_string).collect();
        if let Some(expected) = expect_header.take() {
            let expected: Vec<&str> = expected.iter().map(AsRef::as_ref).collect();
            if fields != expected {
                return Err(bad(
                    line,
                    format!("the header must be {}", expected.join(",")),
                ));
            }
            continue;
        }
        if fields.len() != width {
            return Err(bad(
                line,
                format!("{} fields where a row has {width}", fields.len()),
            ));
        }
        rows.push(Row { line, fields });
    }
    if expect_header.is_some() {
        return Err(bad(1, "the header row is missing".to_string()));
    }
    Ok(rows)
}
