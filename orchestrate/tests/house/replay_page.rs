//! The 3-D replay (`evaluate --replay`) in a real browser: Debian's headless Chromium opens the
//! page; it must load without a console error, draw the trunk where the trajectory says at two
//! times set through the time slider, survive fallen and non-finite episodes, and be small and
//! quick to load.
//!
//! These tests need `chromium` on the PATH (`make system-deps` installs it, as for CI): without
//! it they fail, naming the package.

use crate::support;

use std::path::Path;

use cosim::CosimBackend;
use cosim::World;
use experiments::config::{Experiment, RunConfig, Sensor};
use experiments::Backend;
use physics_ode::{FallReason, Status};
use replay::browser::{file_url, BrowserRun, Chromium};
use replay::{self, Replay, Scene, Track, TrackRecorder};
use support::{assert_mentions, orchestrate, TempDir};

fn chromium() -> Chromium {
    Chromium::find().unwrap_or_else(|e| panic!("{e:#}"))
}

/// One browser at a time: the tests run in parallel, and the load-time figure should not
/// measure browsers fighting over two cores.
fn one_browser() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// The open loop of the flat preset for `seconds` in `world`, recorded for a replay.
fn open_loop_track(world: &World, seconds: f64, label: &str, color: &str) -> (Track, Scene) {
    let backend = CosimBackend::native();
    let mut cfg = RunConfig::preset(Experiment::Flat, Sensor::Gyro);
    cfg.episode.duration_s = seconds;
    let params = backend.open_loop_params(&cfg);
    let mut runner = backend.make_runner(0, &cfg).unwrap();
    let spec = experiments::episode_spec(&cfg, 3);
    let mut rec = TrackRecorder::new(label, color);
    let outcome = runner
        .run_inspected(&params, world, &spec, &mut |p, o| rec.record(p, o))
        .unwrap();
    rec.finish(&outcome, world).unwrap()
}

fn flat() -> World {
    World::Flat { course_m: None }
}

/// A `data-NAME="..."` attribute of the dumped DOM's `<html>` element.
fn html_attr<'a>(dom: &'a str, name: &str) -> Option<&'a str> {
    let head = &dom[dom.find("<html")?..];
    let head = &head[..head.find('>')?];
    let key = format!("{name}=\"");
    let start = head.find(&key)? + key.len();
    Some(&head[start..start + head[start..].find('"')?])
}

/// Checks that the page started and reported no error or warning, in its DOM and its console.
fn assert_clean(run: &BrowserRun) {
    let dom = &run.stdout;
    let console = run.console();
    assert_eq!(
        html_attr(dom, "data-replay"),
        Some("ready"),
        "the page did not start; console: {console:#?}"
    );
    assert_eq!(html_attr(dom, "data-errors"), Some("0"), "{console:#?}");
    assert_eq!(html_attr(dom, "data-warnings"), Some("0"), "{console:#?}");
    let bad: Vec<&String> = console
        .iter()
        .filter(|l| l.contains("REPLAY ERROR") || l.contains("Uncaught") || l.contains("Error"))
        .collect();
    assert!(bad.is_empty(), "console errors: {bad:#?}");
    assert!(
        console.iter().any(|l| l.starts_with("REPLAY READY")),
        "{console:#?}"
    );
}

/// A fixed camera of the page (`#cam=...&fov=...`): eye, target, vertical field of view (deg).
struct View {
    eye: [f64; 3],
    target: [f64; 3],
    fov_deg: f64,
    size: (u32, u32),
}

impl View {
    fn hash(&self, t: f64) -> String {
        let [e, g] = [self.eye, self.target];
        format!(
            "t={t}&ui=0&fov={}&cam={},{},{},{},{},{}",
            self.fov_deg, e[0], e[1], e[2], g[0], g[1], g[2]
        )
    }

    /// Pixel (x right, y down) of a world point: a pinhole looking from the eye at the target
    /// with +z up, as three.js's PerspectiveCamera.lookAt does.
    fn project(&self, p: [f64; 3]) -> (f64, f64) {
        let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let unit = |a: [f64; 3]| {
            let n = dot(a, a).sqrt();
            [a[0] / n, a[1] / n, a[2] / n]
        };
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let f = unit(sub(self.target, self.eye));
        let r = unit(cross(f, [0.0, 0.0, 1.0]));
        let u = cross(r, f);
        let d = sub(p, self.eye);
        let (w, h) = (f64::from(self.size.0), f64::from(self.size.1));
        let tan = (0.5 * self.fov_deg.to_radians()).tan();
        let (nx, ny) = (
            dot(d, r) / (dot(d, f) * tan * w / h),
            dot(d, u) / (dot(d, f) * tan),
        );
        ((nx + 1.0) * 0.5 * w, (1.0 - ny) * 0.5 * h)
    }
}

/// An RGB screenshot.
struct Shot {
    w: usize,
    h: usize,
    rgb: Vec<u8>,
}

impl Shot {
    fn load(path: &Path) -> Shot {
        let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        let channels = info.color_type.samples();
        assert!(channels >= 3, "{:?}", info.color_type);
        let rgb = buf[..info.buffer_size()]
            .chunks(channels)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        Shot {
            w: info.width as usize,
            h: info.height as usize,
            rgb,
        }
    }

    /// Pixels within `radius` px of `(x, y)` whose colour `is` accepts.
    fn pixels(&self, (x, y): (f64, f64), radius: f64, is: impl Fn([f64; 3]) -> bool) -> usize {
        let mut n = 0;
        for j in 0..self.h {
            for i in 0..self.w {
                let (dx, dy) = (i as f64 + 0.5 - x, j as f64 + 0.5 - y);
                let k = 3 * (j * self.w + i);
                let rgb = [self.rgb[k], self.rgb[k + 1], self.rgb[k + 2]].map(f64::from);
                if dx * dx + dy * dy <= radius * radius && is(rgb) {
                    n += 1;
                }
            }
        }
        n
    }

    /// Pixels of the closed loop's trunk colour (#e8590c, lit or shaded) near `(x, y)`.
    fn trunk_pixels(&self, at: (f64, f64), radius: f64) -> usize {
        self.pixels(at, radius, |[r, g, b]| {
            r >= 70.0 && g <= 0.6 * r && g >= 0.15 * r && b <= 0.35 * r
        })
    }

    /// Pixels of the end marker's red (#e03131, unlit) near `(x, y)`.
    fn marker_pixels(&self, at: (f64, f64), radius: f64) -> usize {
        self.pixels(at, radius, |[r, g, b]| {
            r >= 180.0 && (g - 49.0).abs() < 30.0 && (b - 49.0).abs() < 30.0
        })
    }
}

/// Opens the page at time `t` seen by `view`: checks the DOM after load (started, no error,
/// the slider's frame and the clock at `t`), then screenshots it into `png`.
fn open_at(html: &Path, view: &View, track: &Track, t: f64, png: &Path) -> Shot {
    let browser = chromium();
    let _browser = one_browser();
    let url = file_url(html, &view.hash(t)).unwrap();
    let run = browser.dump_dom(&url, view.size).unwrap();
    assert_clean(&run);
    let frame = track
        .frames
        .iter()
        .rposition(|f| f.time <= t + 1e-4)
        .unwrap();
    assert_eq!(
        html_attr(&run.stdout, "data-frame"),
        Some(frame.to_string().as_str()),
        "the slider is at the frame of t = {t}"
    );
    // The page holds times as f32.
    let shown = track.frames[frame].time as f32 as f64;
    assert!(
        run.stdout.contains(&format!("t = {shown:.3} s")),
        "the time label shows t = {shown:.3} s"
    );
    let run = browser.screenshot(&url, png, view.size).unwrap();
    assert!(!run.console().iter().any(|l| l.contains("REPLAY ERROR")));
    let shot = Shot::load(png);
    assert_eq!((shot.w as u32, shot.h as u32), view.size);
    shot
}

#[test]
fn the_replay_loads_cleanly_draws_the_trunk_where_the_trajectory_says_and_the_slider_moves_it() {
    let dir = TempDir::new("replay-pixels");
    let world = flat();
    // Any walking controller will do: the open loop, drawn in the closed loop's colour.
    let (track, scene) = open_loop_track(&world, 4.0, "closed loop", replay::CLOSED_LOOP_COLOR);
    let (t1, t2) = (0.5, 3.5);
    let (p1, p2) = (
        track.frame_at(t1).bodies[0].translation.vector,
        track.frame_at(t2).bodies[0].translation.vector,
    );
    assert!(
        p2[0] - p1[0] > 0.5,
        "the robot must walk for this test: {p1:?} -> {p2:?}"
    );
    let page = Replay::new("pixels", "test", &world, scene, vec![track.clone()]);
    let html = dir.join("replay.html");
    std::fs::write(&html, page.to_html()).unwrap();

    let mid = 0.5 * (p1[0] + p2[0]);
    let view = View {
        eye: [mid, p1[1] - 2.3, 0.9],
        target: [mid, p1[1], 0.12],
        fov_deg: 40.0,
        size: (800, 500),
    };
    let shots: Vec<Shot> = [t1, t2]
        .iter()
        .enumerate()
        .map(|(k, &t)| open_at(&html, &view, &track, t, &dir.join(&format!("t{k}.png"))))
        .collect();
    // Play: from t1 at twice real time for 1 s of the page's time.
    let url = file_url(&html, &format!("{}&play=1&speed=2", view.hash(t1))).unwrap();
    let run = {
        let _browser = one_browser();
        chromium().dump_dom_after(&url, view.size, 1000).unwrap()
    };
    assert_clean(&run);
    let played: f64 = html_attr(&run.stdout, "data-time")
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        played > t1 + 1.0,
        "playing moved the time from {t1} s to {played} s only"
    );
    let (q1, q2) = (view.project(p1.into()), view.project(p2.into()));
    assert!(
        (q2.0 - q1.0).abs() > 120.0,
        "{q1:?} {q2:?}: the test needs the trunk to move"
    );
    for (k, shot) in shots.iter().enumerate() {
        let (here, there) = if k == 0 { (q1, q2) } else { (q2, q1) };
        let (n_here, n_there) = (
            shot.trunk_pixels(here, 30.0),
            shot.trunk_pixels(there, 30.0),
        );
        println!("t{k}: {n_here} trunk pixels at {here:?}, {n_there} at {there:?}");
        assert!(
            n_here >= 150,
            "t{k}: only {n_here} trunk pixels at the projected trunk {here:?}"
        );
        assert!(
            n_there <= 10,
            "t{k}: {n_there} trunk pixels where the trunk is at the other time"
        );
    }
}

/// `track` again as if its state had turned NaN halfway through, its end worked out as the
/// recorder does.
fn non_finite_copy(track: &Track, world: &World) -> Track {
    let mut broken = track.clone();
    broken.label = "non-finite".into();
    broken.color = replay::OPEN_LOOP_COLOR.into();
    let half = broken.frames.len() / 2;
    for f in &mut broken.frames[half..] {
        f.bodies[0].translation.vector.fill(f64::NAN);
        f.rpy[1] = f64::INFINITY;
    }
    let outcome = cosim::EpisodeOutcome {
        fallen: true,
        note: Some("non-finite plant state".into()),
        ..Default::default()
    };
    let status = Status::Fallen(FallReason::NonFiniteState);
    broken.end = replay::TrackEnd::of(&broken.frames, &status, &outcome, world.finish_m());
    assert_eq!(broken.end.time, broken.frames[half].time);
    assert_eq!(
        broken.end.position,
        <[f64; 3]>::from(broken.frames[half - 1].bodies[0].translation.vector)
    );
    broken
}

#[test]
fn a_fallen_and_a_non_finite_episode_still_open_and_say_where_and_why_they_ended() {
    let dir = TempDir::new("replay-bad");
    let steep = World::Slope {
        angle_rad: 0.75,
        course_m: 5.0,
    };
    let (fallen, scene) = open_loop_track(&steep, 8.0, "fallen", replay::CLOSED_LOOP_COLOR);
    assert_eq!(fallen.end.kind, replay::EndKind::Fallen, "{:?}", fallen.end);
    assert!(
        fallen.end.message.starts_with("fell: "),
        "{}",
        fallen.end.message
    );
    let broken = non_finite_copy(&fallen, &steep);
    let broken_end_t = broken.end.time;
    assert_eq!(
        broken.end.kind,
        replay::EndKind::NonFinite,
        "{:?}",
        broken.end
    );
    let page = Replay::new(
        "bad",
        "test",
        &steep,
        scene.clone(),
        vec![fallen.clone(), broken.clone()],
    );
    let html = dir.join("bad.html");
    std::fs::write(&html, page.to_html()).unwrap();
    let end = fallen.end.time.max(broken_end_t) + 0.5;
    let url = file_url(&html, &format!("t={end}")).unwrap();
    let run = {
        let _browser = one_browser();
        chromium().dump_dom(&url, (1200, 800)).unwrap()
    };
    assert_clean(&run);
    assert_both_ends_shown(&run.stdout, &fallen);
    assert_drawn_where_it_ended(broken, scene, &steep, &dir);
}

/// The DOM of the page of a fallen and a non-finite track, past both ends.
fn assert_both_ends_shown(dom: &str, fallen: &Track) {
    assert!(
        dom.contains("data-end=\"fallen\""),
        "the fallen track is marked"
    );
    assert!(
        dom.contains("data-end=\"non_finite\""),
        "the non-finite track is marked"
    );
    assert!(
        dom.contains(&fallen.end.message),
        "the fall's reason is shown"
    );
    assert!(
        dom.contains("non-finite state from t = "),
        "the NaN is shown"
    );
    // The banner over the 3-D view names both once the time is past their ends.
    let banner = &dom[dom.find("id=\"banner\"").unwrap()..];
    let banner = &banner[..banner.find("</div>").unwrap()];
    assert!(!banner.contains("hidden"), "{banner}");
    assert_mentions(banner, &["fallen: fell: ", "non-finite: "]);
}

/// A page of `track` alone shows, past its end, the robot at its last finite pose and the
/// red X above it.
fn assert_drawn_where_it_ended(mut track: Track, scene: Scene, world: &World, dir: &TempDir) {
    track.color = replay::CLOSED_LOOP_COLOR.into();
    let html = dir.join("alone.html");
    std::fs::write(
        &html,
        Replay::new("alone", "test", world, scene, vec![track.clone()]).to_html(),
    )
    .unwrap();
    let p = track.end.position;
    let view = View {
        eye: [p[0], p[1] - 2.0, p[2] + 0.6],
        target: [p[0], p[1], p[2] + 0.15],
        fov_deg: 40.0,
        size: (800, 500),
    };
    let t = track.frames.last().unwrap().time;
    let shot = open_at(&html, &view, &track, t, &dir.join("alone.png"));
    let trunk = shot.trunk_pixels(view.project(p), 40.0);
    let marker = shot.marker_pixels(view.project([p[0], p[1], p[2] + 0.32]), 40.0);
    assert!(
        trunk >= 100,
        "the last finite pose is drawn: {trunk} trunk pixels"
    );
    assert!(marker >= 50, "the red X marks the end: {marker} pixels");
}

/// Writes the slope preset's open loop to `open.json` in `dir`.
fn write_open_loop_file(dir: &TempDir) {
    let cfg = RunConfig::preset(Experiment::Slope, Sensor::Gyro);
    let open = CosimBackend::native().open_loop_params(&cfg);
    std::fs::write(dir.join("open.json"), serde_json::to_string(&open).unwrap()).unwrap();
}

#[test]
fn evaluate_refuses_replay_flags_that_draw_nothing() {
    let dir = TempDir::new("replay-flags");
    write_open_loop_file(&dir);
    let (code, _, err) = orchestrate("evaluate open.json --world flat --replay-open", dir.path());
    assert_eq!(code, 1);
    assert!(
        err.contains("--replay-open overlays the open loop"),
        "{err}"
    );
    let (code, _, err) = orchestrate("evaluate open.json --world flat --snapshots 1", dir.path());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--snapshot-dir"), "{err}");
    let (code, _, err) = orchestrate(
        "evaluate open.json --world flat --snapshots=-1 --snapshot-dir s",
        dir.path(),
    );
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("-1 is not a time"), "{err}");
}

#[test]
fn evaluate_writes_the_replay_with_the_open_loop_and_snapshots() {
    let dir = TempDir::new("replay-cli");
    write_open_loop_file(&dir);
    let _browser = one_browser();
    let (code, out, err) = orchestrate("evaluate open.json --world slope:0.3:3.9 --controller native --replay r.html --replay-open --snapshots 0.5,2 --snapshot-dir snaps", dir.path());
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("replay         r.html"), "{out}");
    let html = std::fs::read_to_string(dir.join("r.html")).unwrap();
    assert!(html.contains("\"label\":\"closed loop\"") && html.contains("\"label\":\"open loop\""));
    assert!(
        !html.contains("src=\"http") && !html.contains("href=\"http"),
        "nothing external"
    );
    for t in ["0.500", "2.000"] {
        let png = dir.join(&format!("snaps/snapshot-{t}s.png"));
        assert!(out.contains(&format!("snapshot-{t}s.png")), "{out}");
        let shot = Shot::load(&png);
        assert_eq!(
            (shot.w as u32, shot.h as u32),
            replay::browser::SNAPSHOT_SIZE
        );
        // The side view is centred on the closed loop's trunk.
        let centre = (shot.w as f64 / 2.0, shot.h as f64 / 2.0);
        assert!(
            shot.trunk_pixels(centre, 60.0) > 200,
            "{}: no trunk in the middle",
            png.display()
        );
    }
}

#[test]
fn a_20_s_episode_is_under_5_mb_and_draws_its_first_frame() {
    let dir = TempDir::new("replay-size");
    let world = flat();
    let (closed, scene) = open_loop_track(&world, 20.0, "closed loop", replay::CLOSED_LOOP_COLOR);
    let (open, _) = open_loop_track(&world, 20.0, "open loop", replay::OPEN_LOOP_COLOR);
    assert!(
        closed.frames.len() > 3300,
        "20 s at 6 ms: {}",
        closed.frames.len()
    );
    for (name, tracks) in [("one", vec![closed.clone()]), ("two", vec![closed, open])] {
        let html = dir.join(&format!("{name}.html"));
        std::fs::write(
            &html,
            Replay::new("20 s", "test", &world, scene.clone(), tracks).to_html(),
        )
        .unwrap();
        let size = std::fs::metadata(&html).unwrap().len();
        let run = {
            let _browser = one_browser();
            chromium()
                .dump_dom(&file_url(&html, "").unwrap(), (1280, 720))
                .unwrap()
        };
        assert_clean(&run);
        let first: f64 = html_attr(&run.stdout, "data-first-frame-ms")
            .unwrap()
            .parse()
            .unwrap();
        println!(
            "20 s episode, {name} track(s): {:.2} MB, first frame {first:.0} ms after navigation, \
             browser run {:.2} s",
            size as f64 / 1e6,
            run.wall_s
        );
        assert!(size < 5_000_000, "{name}: {size} bytes");
        // The first frame's time (2 s on an idle machine is the target) is printed, not
        // asserted: it measures the machine as much as the page (a loaded one took 8 s).
        assert!(first > 0.0, "{name}: the page reported no first frame");
    }
}
