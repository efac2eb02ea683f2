//! Debian's headless Chromium on a replay page: PNG screenshots and the DOM after load, with
//! the browser's log (which carries the page's console, see [`console_lines`]).
//!
//! Every run gets a fresh profile directory (removed afterwards) and the flags that keep
//! Chromium off the network (`--disable-background-networking` and friends: on a closed network
//! its connections are refused) and render WebGL in software (SwiftShader). `make system-deps`
//! installs the `chromium` package.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context};

/// Window size of [`snapshots`] (pixels).
pub const SNAPSHOT_SIZE: (u32, u32) = (1280, 720);
/// A Chromium run that takes longer is killed.
const TIMEOUT: Duration = Duration::from_secs(90);

/// The headless browser.
#[derive(Clone, Debug)]
pub struct Chromium {
    exe: PathBuf,
}

/// What one Chromium run left: its output and how long it took.
#[derive(Clone, Debug)]
pub struct BrowserRun {
    /// Standard output (the DOM for [`Chromium::dump_dom`]).
    pub stdout: String,
    /// Standard error: the browser's log, with the page's console lines.
    pub stderr: String,
    /// Wall time of the whole run, s.
    pub wall_s: f64,
}

impl BrowserRun {
    /// The page's console messages ([`console_lines`]).
    pub fn console(&self) -> Vec<String> {
        console_lines(&self.stderr)
    }
}

impl Chromium {
    /// Finds `chromium` (or `chromium-browser`, `google-chrome`) on the PATH; the environment
    /// variable `CHROMIUM` names another binary.
    pub fn find() -> anyhow::Result<Chromium> {
        if let Some(exe) = std::env::var_os("CHROMIUM") {
            return Ok(Chromium { exe: exe.into() });
        }
        let path = std::env::var_os("PATH").unwrap_or_default();
        for name in ["chromium", "chromium-browser", "google-chrome"] {
            if let Some(exe) = std::env::split_paths(&path)
                .map(|d| d.join(name))
                .find(|p| p.is_file())
            {
                return Ok(Chromium { exe });
            }
        }
        bail!(
            "headless Chromium is not installed (no `chromium` on the PATH): install Debian's \
             package with `make system-deps` or `apt-get install chromium`, or name the \
             binary in CHROMIUM"
        )
    }

    /// The binary.
    pub fn exe(&self) -> &Path {
        &self.exe
    }

    /// Screenshots `url` into the PNG `out` with a window of `size` pixels.
    pub fn screenshot(
        &self,
        url: &str,
        out: &Path,
        size: (u32, u32),
    ) -> anyhow::Result<BrowserRun> {
        let run = self.run(&[
            format!("--screenshot={}", out.display()),
            format!("--window-size={},{}", size.0, size.1),
            url.to_string(),
        ])?;
        if !out.is_file() {
            bail!(
                "Chromium wrote no screenshot {}; its log:\n{}",
                out.display(),
                tail(&run.stderr)
            );
        }
        Ok(run)
    }

    /// The DOM of `url` after its load event (scripts run), window of `size` pixels.
    pub fn dump_dom(&self, url: &str, size: (u32, u32)) -> anyhow::Result<BrowserRun> {
        self.run(&[
            "--dump-dom".to_string(),
            format!("--window-size={},{}", size.0, size.1),
            url.to_string(),
        ])
    }

    /// As [`Self::dump_dom`], after `virtual_ms` ms of the page's (virtual) time: timers and
    /// animation frames run, e.g. to see `#play=1` play.
    pub fn dump_dom_after(
        &self,
        url: &str,
        size: (u32, u32),
        virtual_ms: u32,
    ) -> anyhow::Result<BrowserRun> {
        self.run(&[
            "--dump-dom".to_string(),
            format!("--virtual-time-budget={virtual_ms}"),
            format!("--window-size={},{}", size.0, size.1),
            url.to_string(),
        ])
    }

    fn run(&self, args: &[String]) -> anyhow::Result<BrowserRun> {
        let profile = profile()?;
        let started = Instant::now();
        let mut child = Command::new(&self.exe)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--use-gl=swiftshader",
                "--enable-unsafe-swiftshader",
                "--no-first-run",
                "--no-default-browser-check",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-extensions",
                "--hide-scrollbars",
                "--enable-logging=stderr",
                "--v=0",
            ])
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .with_context(|| format!("cannot start {}", self.exe.display()))?;
        let out = reader(child.stdout.take());
        let err = reader(child.stderr.take());
        let status = wait_with_timeout(&mut child)?;
        let run = BrowserRun {
            stdout: out.join().unwrap_or_default(),
            stderr: err.join().unwrap_or_default(),
            wall_s: started.elapsed().as_secs_f64(),
        };
        if !status.success() {
            bail!(
                "{} failed ({status}); its log:\n{}",
                self.exe.display(),
                tail(&run.stderr)
            );
        }
        Ok(run)
    }
}

/// Reads a child's pipe to its end on a thread (so neither pipe can fill up and block it).
fn reader<R: std::io::Read + Send + 'static>(pipe: Option<R>) -> std::thread::JoinHandle<String> {
    std::thread::spawn(move || {
        let mut buf = Vec::new();
        if let Some(mut p) = pipe {
            let _ = p.read_to_end(&mut buf);
        }
        String::from_utf8_lossy(&buf).into_owned()
    })
}

fn wait_with_timeout(child: &mut std::process::Child) -> anyhow::Result<std::process::ExitStatus> {
    let started = Instant::now();
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(status);
        }
        if started.elapsed() > TIMEOUT {
            // Only the child we started, by its handle.
            let _ = child.kill();
            let _ = child.wait();
            bail!("Chromium did not finish within {} s", TIMEOUT.as_secs());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn tail(log: &str) -> String {
    let lines: Vec<&str> = log.lines().collect();
    lines[lines.len().saturating_sub(25)..].join("\n")
}

/// A fresh, empty Chromium profile directory, removed on drop.
fn profile() -> anyhow::Result<tempfile::TempDir> {
    let tmp = std::env::temp_dir();
    tempfile::Builder::new()
        .prefix("orchestrate-chromium-")
        .tempdir_in(&tmp)
        .with_context(|| format!("cannot create a Chromium profile in {}", tmp.display()))
}

/// The page's console messages in a Chromium log (`--enable-logging=stderr`): the quoted text
/// of every `CONSOLE` line. Chromium logs every level as INFO, so the replay page also prefixes
/// its errors and warnings with `REPLAY ERROR:` / `REPLAY WARNING:`.
pub fn console_lines(stderr: &str) -> Vec<String> {
    stderr
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .filter_map(|l| {
            let start = l.find("] \"")? + 3;
            let end = l.rfind("\", source:").unwrap_or(l.len());
            Some(l[start..end.max(start)].to_string())
        })
        .collect()
}

/// The `file://` URL of `path` (made absolute) with the fragment `hash` (without `#`; empty for
/// none).
pub fn file_url(path: &Path, hash: &str) -> anyhow::Result<String> {
    let abs =
        std::fs::canonicalize(path).with_context(|| format!("cannot find {}", path.display()))?;
    let mut url = String::from("file://");
    for b in abs.to_string_lossy().bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                url.push(b as char)
            }
            _ => url.push_str(&format!("%{b:02X}")),
        }
    }
    if !hash.is_empty() {
        url.push('#');
        url.push_str(hash);
    }
    Ok(url)
}

/// Writes a PNG of the replay page `html` at each of `times` (s) into `dir`, named
/// `snapshot-T.TTTs.png`, seen from the robot's left side with the page's panels hidden (the
/// paper's Fig. 9). Returns the files.
pub fn snapshots(
    chromium: &Chromium,
    html: &Path,
    times: &[f64],
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut files = Vec::new();
    for &t in times {
        anyhow::ensure!(
            t.is_finite() && t >= 0.0,
            "snapshot time {t} must be a number >= 0 (s)"
        );
        let out = dir.join(format!("snapshot-{t:.3}s.png"));
        let url = file_url(html, &format!("t={t}&ui=0&view=side"))?;
        let run = chromium.screenshot(&url, &out, SNAPSHOT_SIZE)?;
        for line in run
            .console()
            .iter()
            .filter(|l| l.starts_with("REPLAY ERROR"))
        {
            log::warn!("{}: {line}", out.display());
        }
        files.push(out);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn console_lines_are_the_quoted_messages() {
        let log = "[1:1:1215/164151.331815:INFO:CONSOLE:14] \"REPLAY READY: x\", source: file:///a.html (14)\n\
                   [1:1:1215/1:WARNING:sandbox] other\n\
                   [1:1:1215/1:INFO:CONSOLE:0] \"Uncaught TypeError: y\", source: file:///a.html (3)";
        assert_eq!(
            console_lines(log),
            vec![
                "REPLAY READY: x".to_string(),
                "Uncaught TypeError: y".to_string()
            ]
        );
    }

    #[test]
    fn file_urls_are_absolute_and_escaped() {
        let dir = std::env::temp_dir().join(format!("replay url {}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("a b#.html");
        std::fs::write(&f, "x").unwrap();
        let url = file_url(&f, "t=1").unwrap();
        assert!(url.starts_with("file:///"), "{url}");
        assert!(url.ends_with("/a%20b%23.html#t=1"), "{url}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
