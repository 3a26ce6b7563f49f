//! Small helpers shared by the readers and writers: atomic file and directory output, the
//! clean-up of what a killed writer left, and input decoding.
use std::io::{self, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// A file written under a temporary name in the target's directory and renamed into place by
/// [`AtomicFile::commit`]; dropped without commit, the temporary file is removed, so an
/// interrupted run never leaves a file that looks finished.
pub struct AtomicFile {
    tmp: PathBuf,
    target: PathBuf,
    file: Option<io::BufWriter<std::fs::File>>,
}

impl AtomicFile {
    /// Creates `TARGET.tmp-PID` beside `target`.
    pub fn create(target: &Path) -> io::Result<Self> {
        let tmp = temp_path(target)?;
        let file = std::fs::File::create(&tmp)?;
        Ok(AtomicFile {
            tmp,
            target: target.to_path_buf(),
            file: Some(io::BufWriter::new(file)),
        })
    }

    /// The writer to the temporary file.
    pub fn writer(&mut self) -> &mut io::BufWriter<std::fs::File> {
        self.file.as_mut().expect("AtomicFile used after commit")
    }

    /// Flushes, syncs and renames the temporary file to the target name.
    pub fn commit(mut self) -> io::Result<()> {
        let mut w = self.file.take().expect("AtomicFile committed twice");
        w.flush()?;
        let f = w.into_inner().map_err(|e| e.into_error())?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&self.tmp, &self.target)
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.writer().write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.writer().flush()
    }
}

impl Seek for AtomicFile {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        self.writer().seek(pos)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// An anonymous temporary file in a given directory, written once and read back once: where a
/// streaming writer parks what it may only put into its output later (an MCAP file's
/// messages until the vehicle ends, a RINEX body until its header is known), so that memory
/// holds a write buffer instead of the data. The file has no name (the operating system
/// removes it when the spool is dropped, also when the process is killed), and it lives
/// beside the output, on the same file system.
pub struct Spool {
    file: io::BufWriter<std::fs::File>,
    len: u64,
}

impl Spool {
    /// An empty spool in `dir`.
    pub fn create_in(dir: &Path) -> io::Result<Self> {
        Ok(Spool {
            file: io::BufWriter::new(tempfile::tempfile_in(dir)?),
            len: 0,
        })
    }

    /// Bytes written so far.
    pub fn len(&self) -> u64 {
        self.len
    }

    /// Whether nothing was written.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The bytes written, from the first, as a buffered reader.
    pub fn into_reader(self) -> io::Result<io::BufReader<std::fs::File>> {
        let mut f = self.file.into_inner().map_err(|e| e.into_error())?;
        f.seek(SeekFrom::Start(0))?;
        Ok(io::BufReader::new(f))
    }
}

impl Write for Spool {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.file.write(buf)?;
        self.len += n as u64;
        Ok(n)
    }
    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.file.write_all(buf)?;
        self.len += buf.len() as u64;
        Ok(())
    }
    fn flush(&mut self) -> io::Result<()> {
        self.file.flush()
    }
}

/// Writes `bytes` to `target` atomically (temporary file + rename).
pub fn write_atomic(target: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = AtomicFile::create(target)?;
    f.write_all(bytes)?;
    f.commit()
}

/// Whether `name` is a temporary name of this module: `.NAME.tmp-PID` (an [`AtomicFile`] or an
/// [`AtomicDir`] under construction, or left behind by a killed process).
pub fn is_temp_name(name: &str) -> bool {
    temp_pid(name).is_some()
}

/// The target name and the process id of a temporary name `.NAME.tmp-PID`.
fn temp_pid(name: &str) -> Option<(&str, u32)> {
    let rest = name.strip_prefix('.')?;
    let (base, pid) = rest.rsplit_once(".tmp-")?;
    if base.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    Some((base, pid.parse().ok()?))
}

/// Whether process `pid` may still be running (and writing its temporary files). Without a
/// `/proc` to ask, every other process is assumed alive, so nothing of it is removed.
fn may_be_alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    let proc_root = Path::new("/proc");
    !proc_root.join("self").exists() || proc_root.join(pid.to_string()).exists()
}

/// Removes the temporary files and directories in `dir` (not recursively) that a process which
/// is no longer running left behind (killed before it could commit or clean up), and returns
/// their number. Temporary entries of running processes are left alone. A missing `dir` has
/// none.
pub fn remove_stale_temps(dir: &Path) -> io::Result<usize> {
    remove_stale(dir, None)
}

/// [`remove_stale_temps`], limited to the temporary entries of the target named `only` when
/// given (a directory shared with other writers, e.g. on other hosts, whose processes this
/// one cannot see).
fn remove_stale(dir: &Path, only: Option<&str>) -> io::Result<usize> {
    let rd = match std::fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(0),
        Err(e) => return Err(e),
    };
    let mut n = 0;
    for entry in rd {
        let entry = entry?;
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let Some((base, pid)) = temp_pid(&name) else {
            continue;
        };
        if only.is_some_and(|o| o != base) || may_be_alive(pid) {
            continue;
        }
        let p = entry.path();
        if entry.file_type()?.is_dir() {
            std::fs::remove_dir_all(&p)?;
        } else {
            std::fs::remove_file(&p)?;
        }
        n += 1;
    }
    Ok(n)
}

/// The temporary name of `target` for this process: `.NAME.tmp-PID` beside it.
fn temp_path(target: &Path) -> io::Result<PathBuf> {
    let name = target.file_name().ok_or_else(|| {
        io::Error::new(io::ErrorKind::InvalidInput, "output path has no file name")
    })?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    Ok(target.with_file_name(tmp_name))
}

/// A directory built under a temporary name beside its target (`.NAME.tmp-PID`) and moved
/// into place by [`AtomicDir::commit`], so that the target is never seen half-written: it is
/// absent, or what it was before, or complete. Dropped without commit, the temporary directory
/// is removed; a killed process leaves it under its temporary name, which the next
/// [`AtomicDir::create`] for the same target removes.
pub struct AtomicDir {
    tmp: PathBuf,
    target: PathBuf,
    committed: bool,
}

impl AtomicDir {
    /// Creates the empty temporary directory beside `target` (and `target`'s parent if
    /// needed), after removing the temporary directories of `target` that dead processes left
    /// there (only `target`'s: other writers, perhaps on other hosts, may share the parent).
    pub fn create(target: &Path) -> io::Result<Self> {
        let target = absolute(target)?;
        let parent = target.parent().ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                "output directory has no parent",
            )
        })?;
        std::fs::create_dir_all(parent)?;
        let tmp = temp_path(&target)?;
        remove_stale(parent, target.file_name().and_then(|n| n.to_str()))?;
        if tmp.exists() {
            std::fs::remove_dir_all(&tmp)?;
        }
        std::fs::create_dir(&tmp)?;
        Ok(AtomicDir {
            tmp,
            target,
            committed: false,
        })
    }

    /// The temporary directory to write into.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Moves the temporary directory to the target. An absent or empty target is replaced by
    /// one rename. A target with contents (the caller decided it may be replaced) is renamed
    /// away first, and the entries of the old target that the new one does not have (files a
    /// user put there) are moved back into the new one before the old is removed; a process
    /// killed in between leaves them in `.NAME.old-PID` beside the target.
    pub fn commit(mut self) -> io::Result<()> {
        let is_dir = self.target.is_dir();
        if is_dir && std::fs::read_dir(&self.target)?.next().is_none() {
            std::fs::remove_dir(&self.target)?;
        }
        if !self.target.exists() {
            std::fs::rename(&self.tmp, &self.target)?;
            self.committed = true;
            return Ok(());
        }
        if !is_dir {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                "the output path exists and is not a directory",
            ));
        }
        let mut old_name = std::ffi::OsString::from(".");
        old_name.push(self.target.file_name().unwrap_or_default());
        old_name.push(format!(".old-{}", std::process::id()));
        let old = self.target.with_file_name(old_name);
        if old.exists() {
            std::fs::remove_dir_all(&old)?;
        }
        std::fs::rename(&self.target, &old)?;
        std::fs::rename(&self.tmp, &self.target)?;
        self.committed = true;
        for entry in std::fs::read_dir(&old)? {
            let entry = entry?;
            let dest = self.target.join(entry.file_name());
            if !dest.exists() && !is_temp_name(&entry.file_name().to_string_lossy()) {
                std::fs::rename(entry.path(), dest)?;
            }
        }
        std::fs::remove_dir_all(&old)
    }
}

impl Drop for AtomicDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.tmp);
        }
    }
}

/// `path` made absolute (against the working directory) with `.` and `..` components
/// resolved lexically where the path does not exist yet, so that it has a file name.
fn absolute(path: &Path) -> io::Result<PathBuf> {
    if let Ok(p) = path.canonicalize() {
        return Ok(p);
    }
    let abs = std::env::current_dir()?.join(path);
    let mut out = PathBuf::new();
    for c in abs.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    Ok(out)
}

/// Opens a file for reading, transparently decompressing it when its name ends in `.gz`.
pub fn open_maybe_gz(path: &Path) -> io::Result<Box<dyn io::BufRead>> {
    let f = std::fs::File::open(path)?;
    let gz = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gz"));
    if gz {
        Ok(Box::new(io::BufReader::with_capacity(
            1 << 16,
            flate2::read::MultiGzDecoder::new(f),
        )))
    } else {
        Ok(Box::new(io::BufReader::with_capacity(1 << 16, f)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_file_not_visible_until_commit() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.txt");
        {
            let mut f = AtomicFile::create(&target).unwrap();
            f.write_all(b"half").unwrap();
            assert!(!target.exists());
        }
        assert!(!target.exists());
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            0,
            "temporary file left behind"
        );
        write_atomic(&target, b"whole").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"whole");
    }

    #[test]
    fn temp_names_and_stale_ones_removed() {
        assert!(is_temp_name(".veh0.obs.tmp-123"));
        assert!(is_temp_name(".run.tmp-7"));
        for n in [
            "veh0.obs",
            ".tmp-12",
            ".x.tmp-",
            ".x.tmp-12a",
            "x.tmp-12",
            ".x.old-12",
        ] {
            assert!(!is_temp_name(n), "{n}");
        }
        let dir = tempfile::tempdir().unwrap();
        // A pid above the kernel's limit (4194304) is never a running process.
        let dead = dir.path().join(".a.csv.tmp-99999999");
        let dead_dir = dir.path().join(".run.tmp-99999999");
        let mine = dir
            .path()
            .join(format!(".b.csv.tmp-{}", std::process::id()));
        let keep = dir.path().join("c.csv");
        for p in [&dead, &mine, &keep] {
            std::fs::write(p, b"x").unwrap();
        }
        std::fs::create_dir_all(dead_dir.join("obs")).unwrap();
        let removed = remove_stale_temps(dir.path()).unwrap();
        if Path::new("/proc/self").exists() {
            assert_eq!(removed, 2);
            assert!(!dead.exists() && !dead_dir.exists());
        }
        assert!(mine.exists() && keep.exists());
        assert_eq!(remove_stale_temps(&dir.path().join("absent")).unwrap(), 0);
    }

    #[test]
    fn atomic_dir_replaces_the_target_and_keeps_foreign_files() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("run");
        let listing = || -> Vec<String> {
            let mut v: Vec<String> = std::fs::read_dir(root.path())
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        };
        // The temporary directory a dead process left for another target stays (its writer
        // may be on another host); the one for this target goes (see the kill test).
        let other = root.path().join(".other.tmp-99999999");
        std::fs::create_dir(&other).unwrap();
        drop(AtomicDir::create(&target).unwrap());
        assert!(other.exists());
        std::fs::remove_dir(&other).unwrap();
        // Dropped uncommitted: nothing is left.
        {
            let d = AtomicDir::create(&target).unwrap();
            std::fs::write(d.path().join("a.txt"), b"1").unwrap();
            assert!(!target.exists());
        }
        assert!(listing().is_empty(), "{:?}", listing());
        // Into an absent target.
        let d = AtomicDir::create(&target).unwrap();
        std::fs::write(d.path().join("a.txt"), b"1").unwrap();
        std::fs::write(d.path().join("old_only.txt"), b"1").unwrap();
        d.commit().unwrap();
        assert_eq!(std::fs::read(target.join("a.txt")).unwrap(), b"1");
        // Over a target with contents: the new entries replace the old ones of the same name;
        // the old entries the new target lacks (a user's file) are kept.
        std::fs::write(target.join("notes.md"), b"mine").unwrap();
        let d = AtomicDir::create(&target).unwrap();
        std::fs::write(d.path().join("a.txt"), b"2").unwrap();
        d.commit().unwrap();
        assert_eq!(std::fs::read(target.join("a.txt")).unwrap(), b"2");
        assert_eq!(std::fs::read(target.join("notes.md")).unwrap(), b"mine");
        assert!(target.join("old_only.txt").exists());
        assert_eq!(listing(), ["run"]);
        // Into an existing empty directory.
        let empty = root.path().join("empty");
        std::fs::create_dir(&empty).unwrap();
        let d = AtomicDir::create(&empty).unwrap();
        std::fs::write(d.path().join("a.txt"), b"3").unwrap();
        d.commit().unwrap();
        assert_eq!(std::fs::read(empty.join("a.txt")).unwrap(), b"3");
    }
}
