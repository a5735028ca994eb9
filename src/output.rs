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

/// Whether fd 1 was closed when the process started, recorded before the Rust runtime
/// replaces a closed standard stream by `/dev/null` (which it opens read-write, just as
/// Python's `subprocess.DEVNULL` and `1<>/dev/null` do: only `EBADF` tells the two apart).
#[cfg(target_os = "linux")]
static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Runs from `.init_array`, before `main` and before the runtime touches the standard streams.
#[cfg(target_os = "linux")]
extern "C" fn record_closed_stdout() {
    // SAFETY: F_GETFD on a file descriptor only reads its flags.
    if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
        STDOUT_CLOSED_AT_START.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static RECORD_CLOSED_STDOUT: extern "C" fn() = record_closed_stdout;

/// Whether stdout was really closed (`>&-`) when the program started, so that the output
/// would be lost silently.
#[cfg(target_os = "linux")]
fn stdout_is_closed() -> bool {
    STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed)
}

#[cfg(not(target_os = "linux"))]
fn stdout_is_closed() -> bool {
    false
}
