//! An episode as a self-contained 3-D replay in one HTML file (`orchestrate evaluate --replay`).
//!
//! A [`TrackRecorder`] takes, at every observation of [`CosimRunner::run_inspected`] (the start
//! and one per control step), every rigid body's pose from the plant ([`Plant::body_poses`]),
//! the foot contacts, pitch, roll and distance; at the first one it also keeps what the scene
//! needs ([`Scene`]: the terrain's exact geometry, the bodies' shapes, the trunk camera and the
//! ground texture the camera sees). [`Replay::to_html`] writes one page holding
//!
//! - three.js (the npm registry's `three`, pinned by `replay/web/package-lock.json` and
//!   embedded into the binary at build time, see `build.rs`) as `data:` URLs of an import map;
//! - the viewer (`replay/web/replay.{html,css,js}`, embedded the same way);
//! - the episodes as JSON with base64 arrays: per frame and body the position (f32) and the
//!   orientation quaternion (i16, scaled by 32767), and per frame time, contacts, pitch, roll,
//!   distance and whether the frame was finite.
//!
//! The page needs no network. Its URL hash sets what it shows: `t=2.5` (the time, set through
//! the time slider), `ui=0` (only the 3-D view, with a caption), `view=follow|side|top|free`,
//! `cam=EX,EY,EZ,TX,TY,TZ` (a fixed camera at E looking at T, world metres), `fov=DEG`
//! (vertical field of view), `play=1`, `speed=2`. It reports on `<html>`: `data-replay="ready"`
//! once the first frame is drawn, `data-first-frame-ms` (since navigation), `data-errors` and
//! `data-warnings` (every console error or warning, script error or failed module), and
//! `data-time`, `data-frame`.
//!
//! Bad episodes: frames whose poses are not finite are drawn with the last finite pose and
//! flagged; a track that ended early says why (the plant's fall reason, or the non-finite
//! state) in its panel and in a banner, and a red X marks where.
//!
//! [`browser`] runs Debian's headless Chromium on a page: PNG snapshots ([`browser::snapshots`])
//! and the DOM after load, with the console log.
//!
//! [`CosimRunner::run_inspected`]: cosim::CosimRunner::run_inspected

#![warn(missing_docs)]

pub mod browser;

use anyhow::Context;
use physics_ode::geometry::{Ground, HeightGrid, Profile};
use physics_ode::{
    BodyPose, BodyShape, CameraSpec, FallReason, Observation, Plant, Status, Terrain, TextureSpec,
};
use serde::Serialize;
use serde_json::json;

use cosim::{EpisodeOutcome, World};

/// Trunk colour of the closed loop (the learned controller).
pub const CLOSED_LOOP_COLOR: &str = "#e8590c";
/// Trunk colour of the open loop.
pub const OPEN_LOOP_COLOR: &str = "#1c7ed6";

/// The three.js release embedded (the version pinned in `web/package-lock.json`, checked by
/// `build.rs`).
pub const THREE_VERSION: &str = env!("REPLAY_THREE_VERSION");
const THREE_CORE: &str = include_str!(env!("REPLAY_THREE_CORE"));
const THREE_MODULE: &str = include_str!(env!("REPLAY_THREE_MODULE"));
const THREE_ORBIT: &str = include_str!(env!("REPLAY_THREE_ORBIT"));
const PAGE: &str = include_str!("../web/replay.html");
const STYLE: &str = include_str!("../web/replay.css");
const SCRIPT: &str = include_str!("../web/replay.js");

/// How three.js's module build imports its core; rewritten to the import map's name for it.
const CORE_IMPORT: &str = "from\"./three.core.min.js\"";

/// What the scene of an episode is, kept at its first observation.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The terrain's exact geometry (the plant's).
    pub terrain: Terrain,
    /// The bodies' shapes, in the order of the poses ([`Plant::body_shapes`]).
    pub shapes: Vec<BodyShape>,
    /// The trunk camera drawn as a frustum: the plant's, or the default one when the
    /// controller reads no camera ([`Scene::camera_used`] is then false).
    pub camera: CameraSpec,
    /// Whether the episode's controller reads the camera.
    pub camera_used: bool,
    /// The ground texture the camera sees (its seed already mixed with the plant's).
    pub texture: TextureSpec,
    /// Trunk x at the start (the course is measured from it), m.
    pub start_x: f64,
}

/// One observation of a track.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Simulated time, s.
    pub time: f64,
    /// Every body's pose ([`Plant::body_poses`]).
    pub bodies: Vec<BodyPose>,
    /// Foot contacts, legs LF, RF, LH, RH.
    pub contacts: [bool; 4],
    /// Roll, pitch, yaw of the trunk, rad.
    pub rpy: [f64; 3],
    /// Forward distance from the start, m.
    pub distance: f64,
}

impl Frame {
    /// Whether every pose and angle is finite.
    pub fn is_finite(&self) -> bool {
        let finite = |b: &BodyPose| {
            b.translation
                .vector
                .iter()
                .chain(b.rotation.coords.iter())
                .all(|x| x.is_finite())
        };
        self.bodies.iter().all(finite)
            && self.rpy.iter().all(|x| x.is_finite())
            && self.distance.is_finite()
    }
}

/// How a track ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EndKind {
    /// The time limit.
    TimeLimit,
    /// The finish line.
    Finished,
    /// A fall (or a controller that diverged).
    Fallen,
    /// The simulation's state turned non-finite (or exploded).
    NonFinite,
}

/// How and where a track ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrackEnd {
    /// How.
    pub kind: EndKind,
    /// When (s): the last frame, or the first non-finite one.
    pub time: f64,
    /// Why, in words.
    pub message: String,
    /// The trunk's last finite position, m.
    pub position: [f64; 3],
}

/// One episode to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Its name in the page, e.g. "closed loop".
    pub label: String,
    /// Its trunk colour (CSS hex).
    pub color: String,
    /// The frames.
    pub frames: Vec<Frame>,
    /// How it ended.
    pub end: TrackEnd,
}

impl Track {
    /// The frame shown at time `t`: the last one at or before it (as the page picks it).
    pub fn frame_at(&self, t: f64) -> &Frame {
        let k = self.frames.partition_point(|f| f.time <= t + 1e-4);
        &self.frames[k.saturating_sub(1)]
    }
}

/// Records one episode for a replay from [`cosim::CosimRunner::run_inspected`]'s
/// callback.
#[derive(Debug)]
pub struct TrackRecorder {
    label: String,
    color: String,
    frames: Vec<Frame>,
    scene: Option<Scene>,
    status: Status,
}

impl TrackRecorder {
    /// An empty recording named `label`, its trunk drawn in `color` (CSS hex).
    pub fn new(label: &str, color: &str) -> Self {
        TrackRecorder {
            label: label.to_string(),
            color: color.to_string(),
            frames: Vec::new(),
            scene: None,
            status: Status::Running,
        }
    }

    /// Takes in one observation (read-only on the plant).
    pub fn record(&mut self, plant: &Plant, obs: &Observation) {
        let scene = self.scene.get_or_insert_with(|| scene_of(plant, obs));
        self.frames.push(Frame {
            time: obs.time,
            bodies: plant.body_poses(),
            contacts: obs.contacts,
            rpy: obs.rpy.into(),
            distance: obs.position.x - scene.start_x,
        });
        self.status = obs.status.clone();
    }

    /// The track and its scene, once the episode in `world` is over. Errors if nothing was
    /// recorded.
    pub fn finish(self, outcome: &EpisodeOutcome, world: &World) -> anyhow::Result<(Track, Scene)> {
        let scene = self
            .scene
            .with_context(|| format!("{}: the episode recorded no frame", self.label))?;
        let end = TrackEnd::of(&self.frames, &self.status, outcome, world.finish_m());
        Ok((
            Track {
                label: self.label,
                color: self.color,
                frames: self.frames,
                end,
            },
            scene,
        ))
    }
}

fn scene_of(plant: &Plant, obs: &Observation) -> Scene {
    let cfg = plant.config();
    Scene {
        terrain: plant.terrain().clone(),
        shapes: plant.body_shapes().to_vec(),
        camera: cfg.camera.clone().unwrap_or_default(),
        camera_used: cfg.camera.is_some(),
        texture: TextureSpec {
            seed: physics_ode::camera::texture_seed(cfg.seed, cfg.camera_texture.seed),
            ..cfg.camera_texture.clone()
        },
        start_x: obs.position[0],
    }
}

impl TrackEnd {
    /// How the episode of `frames` ended: from its frames (any non-finite one), the plant's
    /// last status, the co-simulation's outcome and note, and whether the trunk reached
    /// `finish_m` (the co-simulation stops there).
    pub fn of(
        frames: &[Frame],
        status: &Status,
        outcome: &EpisodeOutcome,
        finish_m: Option<f64>,
    ) -> TrackEnd {
        let last = frames.last().map_or(0.0, |f| f.time);
        let position = frames
            .iter()
            .rev()
            .find(|f| f.is_finite())
            .map_or([0.0; 3], |f| f.bodies[0].translation.vector.into());
        let note = outcome.note.clone();
        let exploded = matches!(
            status,
            Status::Fallen(FallReason::NonFiniteState | FallReason::Exploded(_))
        );
        let first_bad = frames.iter().find(|f| !f.is_finite());
        let (kind, message) = if let Some(f) = first_bad {
            let why = note.map(|n| format!("; {n}")).unwrap_or_default();
            let message = format!(
                "non-finite state from t = {:.3} s (shown: the last finite pose){why}",
                f.time
            );
            (EndKind::NonFinite, message)
        } else if exploded || outcome.recording.diverged {
            (EndKind::NonFinite, fell(note, status, last))
        } else if outcome.fallen || matches!(status, Status::Fallen(_)) {
            (EndKind::Fallen, fell(note, status, last))
        } else if *status == Status::Finished
            || finish_m.is_some_and(|f| outcome.recording.distance_m >= f)
        {
            (EndKind::Finished, format!("finished at t = {last:.3} s"))
        } else {
            (EndKind::TimeLimit, format!("time limit at t = {last:.3} s"))
        };
        TrackEnd {
            kind,
            time: first_bad.map_or(last, |f| f.time),
            message,
            position,
        }
    }
}

fn fell(note: Option<String>, status: &Status, last: f64) -> String {
    match (note, status) {
        (Some(n), _) => format!("fell: {n}"),
        (None, Status::Fallen(r)) => format!("fell: {r} at t = {last:.3} s"),
        _ => format!("ended early at t = {last:.3} s"),
    }
}

/// A page: the scene, its tracks, a title.
#[derive(Clone, Debug)]
pub struct Replay {
    /// The page's title.
    pub title: String,
    /// A line under it (world, seed, controller).
    pub subtitle: String,
    /// The world as given on the command line.
    pub world: String,
    /// x of the finish line, if the world has one, m.
    pub finish_x: Option<f64>,
    /// The scene (of the first track; every track must be of the same world).
    pub scene: Scene,
    /// The episodes, drawn overlaid.
    pub tracks: Vec<Track>,
}

impl Replay {
    /// A replay of `tracks` in `world`, the scene being the first track's.
    pub fn new(
        title: &str,
        subtitle: &str,
        world: &World,
        scene: Scene,
        tracks: Vec<Track>,
    ) -> Self {
        Replay {
            title: title.to_string(),
            subtitle: subtitle.to_string(),
            world: world.to_string(),
            finish_x: world.finish_m().map(|f| scene.start_x + f),
            scene,
            tracks,
        }
    }

    /// The self-contained HTML page.
    pub fn to_html(&self) -> String {
        let data = serde_json::to_string(&self.data()).expect("plain data serializes");
        fill(
            PAGE,
            &[
                ("{{THREE_VERSION}}", THREE_VERSION),
                ("{{TITLE}}", &escape_html(&self.title)),
                ("{{STYLE}}", STYLE),
                ("{{IMPORTMAP}}", &import_map()),
                ("{{DATA}}", &script_safe(&data)),
                ("{{SCRIPT}}", SCRIPT),
            ],
        )
    }

    fn data(&self) -> serde_json::Value {
        let region = region(self);
        let s = &self.scene;
        json!({
            "version": 1,
            "title": self.title,
            "subtitle": self.subtitle,
            "world": self.world,
            "bodies": s.shapes,
            "camera": {
                "hfov_deg": s.camera.hfov_deg,
                "width": s.camera.width,
                "height": s.camera.height,
                "mount_offset": s.camera.mount_offset,
                "mount_pitch_deg": s.camera.mount_pitch_deg,
                "used": s.camera_used,
            },
            "terrain": terrain_data(s, region, self.finish_x),
            "tracks": self.tracks.iter().map(track_data).collect::<Vec<_>>(),
        })
    }
}

/// Replaces each placeholder once, in one pass over the template (no replacement is searched
/// again, so a placeholder inside embedded text stays as it is).
fn fill(template: &str, pairs: &[(&str, &str)]) -> String {
    let extra: usize = pairs.iter().map(|(_, v)| v.len()).sum();
    let mut out = String::with_capacity(template.len() + extra);
    let mut rest = template;
    while let Some((at, (key, value))) = pairs
        .iter()
        .filter_map(|p| rest.find(p.0).map(|i| (i, p)))
        .min_by_key(|(i, _)| *i)
    {
        out.push_str(&rest[..at]);
        out.push_str(value);
        rest = &rest[at + key.len()..];
    }
    out.push_str(rest);
    out
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// JSON inside `<script>`: `<` only occurs in strings, where `\u003c` means the same, so no
/// `</script>` can end the element early.
fn script_safe(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// The import map: three.js's core, its module build (importing the core by the map's name),
/// and OrbitControls, as base64 `data:` URLs.
fn import_map() -> String {
    let module = THREE_MODULE.replace(CORE_IMPORT, "from\"three-core\"");
    let url = |js: &str| format!("data:text/javascript;base64,{}", base64(js.as_bytes()));
    let map = json!({
        "imports": {
            "three": url(&module),
            "three-core": url(THREE_CORE),
            "three/addons/controls/OrbitControls.js": url(THREE_ORBIT),
        }
    });
    serde_json::to_string_pretty(&map).expect("strings serialize")
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for (i, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if i <= chunk.len() {
                out.push(A[((n >> shift) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn b64_f32(v: impl IntoIterator<Item = f64>) -> String {
    let bytes: Vec<u8> = v
        .into_iter()
        .flat_map(|x| (x as f32).to_le_bytes())
        .collect();
    base64(&bytes)
}

/// The frames with every non-finite one replaced by the last finite frame before it (the
/// first finite one for a bad start), and which were replaced.
fn sanitized(frames: &[Frame]) -> (Vec<&Frame>, Vec<bool>) {
    let fallback = frames.iter().find(|f| f.is_finite()).unwrap_or(&frames[0]);
    let mut last = fallback;
    let mut shown = Vec::with_capacity(frames.len());
    let mut valid = Vec::with_capacity(frames.len());
    for f in frames {
        let ok = f.is_finite();
        if ok {
            last = f;
        }
        shown.push(last);
        valid.push(ok);
    }
    (shown, valid)
}

fn track_data(t: &Track) -> serde_json::Value {
    let (shown, valid) = sanitized(&t.frames);
    let bodies = t.frames.first().map_or(0, |f| f.bodies.len());
    let poses = || shown.iter().flat_map(|f| f.bodies.iter());
    let quaternions: Vec<u8> = poses()
        .flat_map(|b| {
            let q = b.rotation;
            [q.i, q.j, q.k, q.w]
        })
        .flat_map(|q| (((q.clamp(-1.0, 1.0)) * 32767.0).round() as i16).to_le_bytes())
        .collect();
    let contacts: Vec<u8> = shown
        .iter()
        .map(|f| (0..4).fold(0u8, |m, l| m | (u8::from(f.contacts[l]) << l)))
        .collect();
    let deg = |i: usize| b64_f32(shown.iter().map(move |f| f.rpy[i].to_degrees()));
    let mean_abs = |i: usize| {
        let n = shown.len().max(1) as f64;
        shown
            .iter()
            .map(|f| f.rpy[i].abs())
            .sum::<f64>()
            .to_degrees()
            / n
    };
    json!({
        "label": t.label,
        "color": t.color,
        "frames": t.frames.len(),
        "bodies": bodies,
        // Times are the frames' own, also for replaced frames (time goes on).
        "times": b64_f32(t.frames.iter().map(|f| f.time)),
        "positions": b64_f32(poses().flat_map(|b| b.translation.vector.iter().copied())),
        "quaternions": base64(&quaternions),
        "contacts": base64(&contacts),
        "pitch_deg": deg(1),
        "roll_deg": deg(0),
        "distance": b64_f32(shown.iter().map(|f| f.distance)),
        "valid": base64(&valid.iter().map(|&v| u8::from(v)).collect::<Vec<_>>()),
        "end": t.end,
        "summary": {
            "distance_m": shown.last().map_or(0.0, |f| f.distance),
            "duration_s": t.end.time,
            "mean_abs_pitch_deg": mean_abs(1),
            "mean_abs_roll_deg": mean_abs(0),
        },
    })
}

/// The ground drawn: `[x0, y0, x1, y1]` around every finite trunk position (1 m behind and to
/// the sides, 1.5 m ahead) and the finish line.
fn region(r: &Replay) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    let finite = r
        .tracks
        .iter()
        .flat_map(|t| &t.frames)
        .filter(|f| f.is_finite());
    for p in finite.map(|f| f.bodies[0].translation.vector) {
        b = [
            b[0].min(p[0]),
            b[1].min(p[1]),
            b[2].max(p[0]),
            b[3].max(p[1]),
        ];
    }
    if !b[0].is_finite() {
        b = [r.scene.start_x, 0.0, r.scene.start_x, 0.0];
    }
    let mut out = [b[0] - 1.0, b[1] - 1.0, b[2] + 1.5, b[3] + 1.0];
    if let Some(f) = r.finish_x {
        out[2] = out[2].max(f + 0.5);
    }
    out
}

/// Texel size (m) of the ground texture over `region`: 1 cm, coarser for big regions (at most
/// 2048 x 1024 texels).
fn texel(region: [f64; 4]) -> f64 {
    let (w, h) = (region[2] - region[0], region[3] - region[1]);
    0.01f64.max(w / 2048.0).max(h / 1024.0)
}

fn terrain_data(s: &Scene, mut region: [f64; 4], finish_x: Option<f64>) -> serde_json::Value {
    let texel = texel(region);
    let (w, h) = (
        ((region[2] - region[0]) / texel).ceil() as usize,
        ((region[3] - region[1]) / texel).ceil() as usize,
    );
    // The texture's grid of texels defines the region exactly.
    region[2] = region[0] + w as f64 * texel;
    region[3] = region[1] + h as f64 * texel;
    let (vertices, indices, plane_z) = ground_mesh(&s.terrain, region);
    let finish = finish_x.map(|x| {
        let n = ((region[3] - region[1]) / 0.1).ceil() as usize;
        (0..=n)
            .map(|i| {
                let y = region[1] + (region[3] - region[1]) * i as f64 / n as f64;
                [x, y, s.terrain.height_at(x, y)]
            })
            .collect::<Vec<_>>()
    });
    json!({
        "kind": terrain_kind(&s.terrain),
        "vertices": b64_f32(vertices),
        "indices": base64(&indices.iter().flat_map(|i| i.to_le_bytes()).collect::<Vec<_>>()),
        "region": region,
        "plane_z": plane_z,
        "finish": finish,
        "texture": {
            "width": w,
            "height": h,
            "data": base64(&bake_texture(&s.texture, region, texel, w, h)),
        },
    })
}

fn terrain_kind(t: &Terrain) -> &'static str {
    if t.is_plane() {
        "flat"
    } else if t.height_grid().is_some() {
        "heightmap"
    } else {
        "slope"
    }
}

/// The camera's ground texture over `region`, `w x h` texels of `texel` m, row 0 at the
/// region's low y (the page's texture coordinates), albedo as 0..255.
fn bake_texture(spec: &TextureSpec, region: [f64; 4], texel: f64, w: usize, h: usize) -> Vec<u8> {
    let Ok(tex) = physics_ode::vision::Texture::new(spec.clone()) else {
        return vec![128; w * h];
    };
    let mut out = Vec::with_capacity(w * h);
    for j in 0..h {
        let y = region[1] + (j as f64 + 0.5) * texel;
        for i in 0..w {
            let x = region[0] + (i as f64 + 0.5) * texel;
            out.push((tex.albedo(x, y, texel) * 255.0).round().clamp(0.0, 255.0) as u8);
        }
    }
    out
}

/// The drawn ground over `region`: vertices (x, y, z), triangles (counter-clockwise from above),
/// and the height of a plain plane drawn around it (flat ground and height maps, whose ground
/// outside the grid is z = 0; none for slopes). The triangles are the terrain's own (the
/// geometry crate's meshes of its ground).
fn ground_mesh(t: &Terrain, r: [f64; 4]) -> (Vec<f64>, Vec<u32>, Option<f64>) {
    let strip = |p: &Profile| p.mesh(r[0], r[2], r[1], r[3]).into_buffers();
    match t.ground() {
        Ground::Grid(g) => {
            let (v, i) = grid_mesh(g, r).into_buffers();
            (v, i, Some(-0.0005))
        }
        Ground::Profile(p) => {
            let (v, i) = strip(p);
            (v, i, None)
        }
        Ground::Plane(plane) => {
            let flat = Profile::new(vec![(r[0], plane.z)]).expect("one finite point is a profile");
            let (v, i) = strip(&flat);
            (v, i, Some(plane.z - 0.0005))
        }
    }
}

/// The height grid's cells within the region, whole cells.
fn grid_mesh(g: &HeightGrid, r: [f64; 4]) -> physics_ode::geometry::TriangleMesh {
    let span = |lo: f64, hi: f64, o: f64, n: usize| {
        let a = (((lo - o) / g.spacing()).floor().max(0.0) as usize).min(n - 2);
        let b = (((hi - o) / g.spacing()).ceil().max(0.0) as usize).clamp(a + 1, n - 1);
        a..=b
    };
    let (x0, y0) = g.origin();
    g.mesh_of_nodes(span(r[0], r[2], x0, g.nx()), span(r[1], r[3], y0, g.ny()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_standard() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
        assert_eq!(base64(&[0xff, 0xfe, 0x00, 0x3e]), "//4APg==");
    }

    #[test]
    fn the_embedded_three_js_is_rewired_and_cannot_end_a_script() {
        assert_eq!(THREE_MODULE.matches(CORE_IMPORT).count(), 2);
        assert!(!THREE_CORE.contains("from\""), "the core imports nothing");
        assert!(THREE_ORBIT.contains("from 'three'"));
        assert!(THREE_CORE.contains(&format!(
            "=\"{}\"",
            THREE_VERSION.split('.').nth(1).unwrap()
        )));
        let map = import_map();
        assert!(!map.contains("</"), "base64 only");
        assert_eq!(
            script_safe("{\"a\":\"</script>\"}"),
            "{\"a\":\"\\u003c/script>\"}"
        );
    }

    #[test]
    fn fill_replaces_each_placeholder_once_and_leaves_values_alone() {
        let out = fill("a {{X}} b {{Y}} c", &[("{{X}}", "{{Y}}"), ("{{Y}}", "y")]);
        assert_eq!(out, "a {{Y}} b y c");
    }
}
