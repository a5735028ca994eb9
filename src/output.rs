//! Writing the result: stdout all at once, a closed pipe ends the run quietly (exit 0, as
//! ripgrep does), any other write error is one line on stderr and exit 2; stderr writes never
//! panic.

use std::io::{ErrorKind, Write};

use crate::failure::Failure;

/// Writes `text` to stdout and flushes it. A closed pipe is not an error.
pub fn write_stdout(text: &str) -> Result<(), Failure> {
    if stdout_is_closed() {
        return Err(Failure::input(
            "cannot write standard output: it is closed (run without `>&-`, or redirect it to a file)",
        ));
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::input(format!(
            "cannot write standard output: {}",
            describe(&e)
        ))),
    }
}

/// Writes `text` to stderr; a failure to write there is ignored (there is nowhere to say it).
pub fn write_stderr(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = err.write_all(text.as_bytes()).and_then(|()| err.flush());
}

/// An I/O error without Rust's `(os error N)` suffix: "No space left on device".
fn describe(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

/// Whether stdout was closed when the program started: the Rust runtime then opens
/// `/dev/null` read-write in its place (a shell's `> /dev/null` opens it write-only), so the
/// output would be lost silently.
#[cfg(target_os = "linux")]
fn stdout_is_closed() -> bool {
    // SAFETY: F_GETFL on a file descriptor only reads its status flags.
    let flags = unsafe { libc::fcntl(1, libc::F_GETFL) };
    let read_write = flags >= 0 && flags & libc::O_ACCMODE == libc::O_RDWR;
    read_write && std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p.as_os_str() == "/dev/null")
}

#[cfg(not(target_os = "linux"))]
fn stdout_is_closed() -> bool {
    false
}
