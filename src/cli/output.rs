//! Output destinations: stdout, or a file that appears only when it is complete.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::CliError;

/// Writes through `body` to `path` via a temporary sibling, renamed on success, removed on failure,
/// so that a failed run never leaves a partial or empty file behind.
pub(super) fn write_atomically<F>(path: &Path, body: F) -> Result<(), CliError>
where
    F: FnOnce(&mut dyn Write) -> Result<(), CliError>,
{
    let file_name = path
        .file_name()
        .ok_or_else(|| CliError(format!("--out {}: not a file path", path.display())))?;
    let mut temporary_name = std::ffi::OsString::from(".");
    temporary_name.push(file_name);
    temporary_name.push(format!(".partial-{}", std::process::id()));
    let temporary: PathBuf = path.with_file_name(temporary_name);
    let result = (|| {
        let file = fs::File::create(&temporary)
            .map_err(|err| CliError(format!("--out {}: {err}", path.display())))?;
        let mut writer = BufWriter::new(file);
        body(&mut writer)?;
        // No fsync: the rename already keeps readers from ever seeing a partial file, and
        // syncing a gigabyte of samples would cost more than computing them.
        writer
            .flush()
            .map_err(|err| CliError(format!("--out {}: {err}", path.display())))?;
        drop(writer);
        fs::rename(&temporary, path)
            .map_err(|err| CliError(format!("--out {}: {err}", path.display())))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&temporary);
    }
    result
}

/// Writes through `body` to stdout, or atomically to `--out` when given.
pub(super) fn emit<F>(out: Option<&Path>, body: F) -> Result<(), CliError>
where
    F: FnOnce(&mut dyn Write) -> Result<(), CliError>,
{
    match out {
        Some(path) => write_atomically(path, body),
        None => {
            let stdout = io::stdout();
            let mut writer = BufWriter::new(stdout.lock());
            body(&mut writer)?;
            writer.flush().or_else(ignore_broken_pipe)
        }
    }
}

fn ignore_broken_pipe(err: io::Error) -> Result<(), CliError> {
    if err.kind() == io::ErrorKind::BrokenPipe {
        Ok(())
    } else {
        Err(CliError(format!("stdout: {err}")))
    }
}
