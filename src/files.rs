//! Writing result files all or nothing: unique exclusive temporary files renamed into place
//! under a directory lock, and removed on an error or on SIGINT/SIGTERM.

use std::path::Path;

/// Temporary files being written, removed by the SIGINT/SIGTERM handler.
static PENDING: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Installs the handler that removes every pending temporary file on SIGINT or SIGTERM and
/// exits with 130 (as a shell reports an interrupted command).
pub fn remove_temporaries_on_signal() {
    let _ = ctrlc::set_handler(|| {
        if let Ok(pending) = PENDING.lock() {
            for path in pending.iter() {
                let _ = std::fs::remove_file(path);
            }
        }
        std::process::exit(130);
    });
}

fn pending(path: &Path, add: bool) {
    if let Ok(mut list) = PENDING.lock() {
        if add {
            list.push(path.to_path_buf());
        } else {
            list.retain(|p| p != path);
        }
    }
}

/// The exclusive lock on `dir/.hopf.lock`, opened without following a link (a link planted
/// there is refused, so no file outside `dir` is created or truncated) and never truncated.
fn lock_directory(dir: &Path) -> Result<std::fs::File, String> {
    use std::os::unix::fs::OpenOptionsExt;
    let path = dir.join(".hopf.lock");
    let file = std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(false)
        .custom_flags(libc::O_NOFOLLOW)
        .open(&path)
        .map_err(|e| {
            if e.raw_os_error() == Some(libc::ELOOP) {
                format!(
                    "{}: is a symbolic link; the output directory's lock file must be a plain file, so nothing was written",
                    path.display()
                )
            } else {
                format!("{}: cannot lock the output directory: {e}", dir.display())
            }
        })?;
    file.lock()
        .map_err(|e| format!("{}: cannot lock the output directory: {e}", dir.display()))?;
    Ok(file)
}

/// Writes every `(name, contents)` into `dir`, all or nothing: each goes to a temporary file
/// created exclusively in `dir` (a unique name, never through a symlink), and only when every
/// one is written are they renamed into place. The renames run under an exclusive lock on
/// `dir/.hopf.lock`, so two runs into one directory each leave a complete set of their own.
/// On an error, and on SIGINT or SIGTERM, no temporary file is left behind.
pub fn write_all(dir: &Path, files: &[(&str, String)]) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{}: cannot create the output directory: {e}", dir.display()))?;
    for (name, _) in files {
        let target = dir.join(name);
        if target.is_dir() {
            return Err(format!(
                "{}: is a directory, so the result cannot be written there; remove it or choose another --out",
                target.display()
            ));
        }
    }
    let mut written = Vec::new();
    for (name, contents) in files {
        let cannot = |e: std::io::Error| format!("{}: cannot write: {e}", dir.join(name).display());
        let mut tmp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".tmp")
            .tempfile_in(dir)
            .map_err(cannot)?;
        pending(tmp.path(), true);
        let result = std::io::Write::write_all(&mut tmp, contents.as_bytes())
            .and_then(|()| tmp.as_file().sync_all());
        if let Err(e) = result {
            pending(tmp.path(), false);
            return Err(cannot(e));
        }
        written.push((tmp, dir.join(name)));
    }
    let lock = lock_directory(dir)?;
    for (tmp, target) in written {
        let path = tmp.path().to_path_buf();
        let result = tmp.persist(&target);
        pending(&path, false);
        result.map_err(|e| format!("{}: cannot write: {}", target.display(), e.error))?;
    }
    drop(lock);
    Ok(())
}

/// The report of a curve diagram (JSON or text), with its files written into `out` if given
/// (the text then says where).
pub fn curve_outcome(
    diagram: &hopf_model::CurveDiagram,
    name: &str,
    json: bool,
    out: Option<&Path>,
) -> crate::failure::Outcome {
    use hopf_report::curve::{curve_files, curve_text, points_json};
    let mut report = if json {
        points_json(diagram)
    } else {
        curve_text(diagram, name)
    };
    if let Some(out) = out {
        let files = curve_files(diagram, name)?;
        write_all(out, &files).map_err(crate::failure::Failure::input)?;
        if !json {
            let paths: Vec<String> = files
                .iter()
                .map(|(n, _)| out.join(n).display().to_string())
                .collect();
            report += &format!("Wrote {}\n", paths.join(", "));
        }
    }
    Ok(report)
}
