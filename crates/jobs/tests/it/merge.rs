//! A merge: shards of one job reassemble in order; every damaged or foreign shard is refused
//! with its file named.

use std::path::Path;

use hopf_jobs::{merge, shard_files, Error, Merged, Provenance, Shard, Table};

/// A job of `items` rows of `width` cells each: cell `(j, i)` holds `j * width + i`.
#[derive(serde::Serialize, serde::Deserialize, Clone, Debug)]
struct Job {
    items: usize,
    width: usize,
    seed: u32,
    shard: String,
}

impl Provenance for Job {
    const WRITER: &'static str = "the test";
    fn items(&self) -> usize {
        self.items
    }
    fn rows_per_item(&self) -> usize {
        self.width
    }
}

fn write_job(dir: &Path, items: usize, width: usize, count: usize) {
    for index in 1..=count {
        let shard = Shard { index, count };
        let header = if index == 1 { "cell\n" } else { "" };
        let rows: String = shard
            .items(items)
            .flat_map(|j| (0..width).map(move |i| format!("{}\n", j * width + i)))
            .collect();
        let job = Job {
            items,
            width,
            seed: 7,
            shard: shard.to_string(),
        };
        for (name, text) in shard_files("job", shard, format!("{header}{rows}"), &job) {
            std::fs::write(dir.join(name), text).unwrap();
        }
    }
}

fn merged(dir: &Path) -> Result<Merged<Job, usize>, Error> {
    let table = Table {
        prefix: "job",
        header: &|_: &Job| vec!["cell".to_string()],
        width: 1,
    };
    merge(dir, &table, |row, slot, _| {
        let cell: usize = row.fields[0]
            .parse()
            .map_err(|_| "not a cell".to_string())?;
        (cell == slot)
            .then_some(cell)
            .ok_or_else(|| format!("cell {cell} out of place"))
    })
}

#[test]
fn shards_of_one_job_merge_in_order() {
    for (items, width, count) in [(7, 1, 3), (5, 4, 2), (3, 2, 3), (1, 3, 1), (2, 2, 5)] {
        // With more shards than items (2 items, 5 shards) the extra shards hold no rows.
        let dir = tempfile::tempdir().unwrap();
        write_job(dir.path(), items, width, count);
        let m = merged(dir.path()).unwrap();
        assert_eq!(m.shards, count);
        assert_eq!(m.rows, (0..items * width).collect::<Vec<_>>());
    }
}

fn refused(dir: &Path) -> String {
    merged(dir).unwrap_err().to_string()
}

#[test]
fn shard_names_outside_one_to_n_are_refused_by_name() {
    for name in [
        "job.shard-1-of-0.csv",
        "job.shard-4-of-3.csv",
        "job.shard-0-of-3.csv",
    ] {
        let dir = tempfile::tempdir().unwrap();
        write_job(dir.path(), 6, 1, 3);
        std::fs::write(dir.path().join(name), "").unwrap();
        let message = refused(dir.path());
        assert!(message.contains(name), "{name}: {message}");
        assert!(message.contains("not a shard file"), "{message}");
    }
    let dir = tempfile::tempdir().unwrap();
    write_job(dir.path(), 6, 1, 3);
    std::fs::copy(
        dir.path().join("job.shard-2-of-3.csv"),
        dir.path().join("job.shard-02-of-3.csv"),
    )
    .unwrap();
    assert!(refused(dir.path()).contains("not a shard file"));
}

#[test]
fn missing_mixed_or_absent_shards_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    assert!(refused(dir.path()).contains("no job.shard-I-of-N.csv files"));
    write_job(dir.path(), 6, 1, 3);
    std::fs::remove_file(dir.path().join("job.shard-2-of-3.csv")).unwrap();
    assert!(refused(dir.path()).ends_with("shards 2 of 3 are missing"));
    write_job(dir.path(), 6, 1, 2);
    assert!(refused(dir.path()).contains("their N differ"));
}

#[test]
fn a_record_of_another_command_names_the_field() {
    let dir = tempfile::tempdir().unwrap();
    write_job(dir.path(), 6, 1, 2);
    let path = dir.path().join("job.shard-2-of-2.json");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, text.replace("\"seed\": 7", "\"seed\": 8")).unwrap();
    match merged(dir.path()).unwrap_err() {
        Error::Mismatch { index, field, .. } => assert_eq!((index, field.as_str()), (2, "seed")),
        other => panic!("{other}"),
    }
    // A record that names another shard than its file.
    std::fs::write(&path, text.replace("\"2/2\"", "\"1/2\"")).unwrap();
    assert!(refused(dir.path()).contains("its shard differs"));
    std::fs::write(&path, "{").unwrap();
    assert!(refused(dir.path()).contains("not a shard record written by the test"));
    std::fs::remove_file(&path).unwrap();
    assert!(refused(dir.path()).contains("record of what produced it"));
}

#[test]
fn cut_short_emptied_padded_or_shuffled_tables_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    write_job(dir.path(), 6, 2, 2);
    let path = dir.path().join("job.shard-2-of-2.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, &text[..text.len() - 1]).unwrap();
    assert!(refused(dir.path()).contains("is cut short"));
    std::fs::write(&path, "").unwrap();
    assert!(refused(dir.path()).contains("the rest is missing"));
    std::fs::write(&path, format!("{text}99\n")).unwrap();
    assert!(refused(dir.path()).contains("rows of another job"));
    let mut lines: Vec<&str> = text.lines().collect();
    lines.swap(0, 1);
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    let message = refused(dir.path());
    assert!(message.contains("line 1: cell 3 out of place"), "{message}");
}

#[test]
fn shard_text_is_checked() {
    for bad in ["0/3", "4/3", "1/0", "a/b", "3", ""] {
        let e = bad.parse::<Shard>().unwrap_err();
        assert!(e.to_string().contains("1 <= I <= N"), "{bad}: {e}");
    }
    assert_eq!(
        " 2 / 3 ".trim().parse::<Shard>().unwrap(),
        Shard { index: 2, count: 3 }
    );
}
