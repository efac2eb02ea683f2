//! The Oncilla as a MuJoCo model: [`mjcf`] writes the MJCF XML of a [`RobotSpec`], so the
//! ODE plant (`model::build`) and a MuJoCo plant are made from one table and a change
//! of the table changes both. Plain text: building it needs no MuJoCo.
//!
//! How each element of the ODE model is mapped (the model's module doc describes the ODE side):
//!
//! | ODE | MJCF |
//! |---|---|
//! | trunk box, its mass and box inertia | body `trunk` with a free joint, an explicit `inertial`, a box geom (its ground contact is a fall) |
//! | universal hip joint (axis 1 = x abduction on the trunk, axis 2 = y protraction on the femur) | two hinges in the femur body, abduction first: MuJoCo composes a body's joints in order, so the second axis turns with the first, as a universal joint's |
//! | femur, tibia, distal segment: thin rods | bodies with the rods' masses and inertias (`fullinertia`, the ODE plant's `rod_inertia`); capsules for drawing only (they collide with nothing, as in ODE) |
//! | pantograph rod (DBall) keeping the distal segment parallel to the femur | a joint `equality`: ankle angle = knee angle (the ankle's axis is the knee's reversed). Both constraints define the same one-degree-of-freedom motion of the leg, and an ideal constraint's forces follow from that motion alone, so the massless rod and the coupling give the same dynamics. MuJoCo's constraints are soft: at the stiffest `solref` the coupling still gives way by up to 0.07 rad under the walking loads (ODE's rod: under 1 mm) |
//! | knee spring with preload and damping | joint `stiffness`, `springref` = -preload / stiffness (so the torque at full extension is the preload), `damping` |
//! | knee stop at full extension and full flexion | the knee's `range` [0, knee_max - knee_min] |
//! | one-way cable as a moving joint stop | not expressible as a static MJCF element: the plant moves the knee's lower range bound to the cable's end point every step (MuJoCo reads `jnt_range` at every step), at `knee_speed`, exactly as the ODE plant moves its joint stop |
//! | hip and abduction servos: velocity motors, commanded speed = gain x error clamped at the speed limit, torque clamped at the limit | `position` actuators with kp = gain x kv and kv = [`MjcfOptions::servo_kv`]: force = kv (gain x error - joint speed), which is the velocity servo's law with a finite velocity stiffness kv instead of a rigid constraint (kv is integrated implicitly); `forcerange` = the torque limit, `ctrlrange` = the joint's range (the ODE plant clamps targets to it). The speed limit is the plant's: it clamps the control to within speed / gain of the joint |
//! | foot spheres, Coulomb friction | sphere geoms at the distal segments' ends with `friction` = foot friction (the floor has the same, MuJoCo takes the larger) |
//! | contact ERP/CFM | `solref` (time constant, damping ratio) of [`MjcfOptions`]: ODE's contact is a spring of ERP / (dt CFM) = 1.3e6 N/m, far stiffer than MuJoCo's soft contacts can be at this step; see the options |
//!
//! Joint coordinates are the controller's conventions ([`crate::joints`]) wherever the joint
//! is one the controller commands: hip positive = foot forward, abduction positive = outward on
//! both sides (the left legs' axis is +x, the right legs' -x), knee = knee angle above full
//! extension (rad; the flexion command u is knee / (knee_max - knee_min)). The numbers a plant
//! needs beyond the MJCF elements (the knee's angles and cable speed, the servos' gains and speed
//! limits) are `custom` `numeric` fields named `oncilla.<field of RobotSpec>`.
//!
//! Names: bodies `trunk`, `LF.femur`, `LF.tibia`, `LF.distal`, ...; joints `LF.abduction`,
//! `LF.hip`, `LF.knee`, `LF.ankle`; actuators `LF.hip`, `LF.abduction`; geoms `trunk`,
//! `LF.foot`, `floor`; site `imu` (trunk centre) with the sensor `gyro`.

use crate::model::{hip_offsets, leg_directions, trunk_height_above_feet, RobotSpec, LEG_NAMES};
use geometry::Vector;
use std::fmt::Write;

/// The MuJoCo choices that are not the robot: the step, the servos' velocity stiffness, the
/// contact softness. `Default` is what the MuJoCo plant uses; each value says why.
#[derive(Clone, Debug, PartialEq)]
pub struct MjcfOptions {
    /// Physics step (s): 1.5 ms, the ODE plant's, so the 6 ms control step is 4 steps.
    pub timestep: f64,
    /// Servo velocity stiffness (N m s/rad): the torque per rad/s of speed error. 1.0 gives
    /// kp = gain x 1 = 100 N m/rad at the default gain: the 3 N m limit is reached at 0.03 rad
    /// of error or 3 rad/s of speed error. A stiffer servo is nearer ODE's rigid motor but its
    /// kp, integrated explicitly, nearer the step's stability limit; the open loop's speed moves
    /// by +7 % and -9 % for kv x0.5 and x2 (`mujoco-plant/sensitivity.py`).
    pub servo_kv: f64,
    /// Contact, joint-stop and pantograph-coupling `solref` time constant (s): 2 steps, the smallest MuJoCo integrates stably
    /// (MuJoCo's rule), so the contact is as stiff as this step permits, as ODE's nearly rigid
    /// contact (1.3e6 N/m) is.
    pub contact_timeconst: f64,
    /// Contact `solref` damping ratio: 1, critical, as MuJoCo's default (ODE's contact at
    /// ERP 0.2 is overdamped; a bouncing foot would be the larger error).
    pub contact_dampratio: f64,
    /// Start height (m) of the feet's lowest point above the floor (the ODE plant: 1 mm).
    pub start_clearance: f64,
}

impl Default for MjcfOptions {
    fn default() -> Self {
        MjcfOptions {
            timestep: 0.0015,
            servo_kv: 1.0,
            contact_timeconst: 0.003,
            contact_dampratio: 1.0,
            start_clearance: 0.001,
        }
    }
}

/// The numbers of `spec` that a MuJoCo plant reads from the model's `custom` fields (see the
/// module doc), as (field name, value).
pub fn plant_numbers(spec: &RobotSpec) -> [(&'static str, f64); 14] {
    [
        ("knee_min", spec.knee_min),
        ("knee_max", spec.knee_max),
        ("knee_speed", spec.knee_speed),
        ("hip_gain", spec.hip_gain),
        ("hip_speed", spec.hip_speed),
        ("abd_gain", spec.abd_gain),
        ("abd_speed", spec.abd_speed),
        ("foot_radius", spec.foot_radius),
        ("total_mass", spec.total_mass()),
        // For checks of the model MuJoCo compiles against the table.
        ("femur_length", spec.femur_length),
        ("tibia_length", spec.tibia_length),
        ("distal_length", spec.distal_length),
        ("hip_range", spec.hip_range),
        ("abd_range", spec.abd_range),
    ]
}

/// Three numbers as an MJCF vector attribute. Rust's `{}` prints the shortest text that reads
/// back as the same f64, so the MJCF carries the table's numbers bit for bit.
fn v3(v: Vector) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// The rod inertia of the ODE model as MJCF's `fullinertia` (ixx iyy izz ixy ixz iyz).
fn full_inertia(m: f64, len: f64, r: f64, e: Vector) -> String {
    let i = crate::model::rod_inertia(m, len, r, e);
    format!("{} {} {} {} {} {}", i[0], i[1], i[2], i[3], i[4], i[5])
}

/// The MJCF XML of the robot `spec` standing on a flat floor at z = 0 in its build pose (legs
/// at the hip zero, knees at full extension, feet `start_clearance` above the floor), heading
/// +x. The robot's numbers are `spec`'s; the MuJoCo choices are `opts`'s.
pub fn mjcf(spec: &RobotSpec, opts: &MjcfOptions) -> String {
    let s = spec;
    let mut x = String::new();
    // `writeln!` into a String cannot fail; the results are ignored with `let _`.
    let _ = writeln!(x, "<!-- The Oncilla quadruped, generated from physics_ode::RobotSpec by physics_ode::mjcf: do not edit; regenerate. -->");
    let _ = writeln!(x, "<mujoco model=\"oncilla\">");
    let _ = writeln!(x, "  <compiler angle=\"radian\" autolimits=\"true\"/>");
    // implicitfast: the servos' kv and the knee damping are integrated implicitly.
    let _ = writeln!(
        x,
        "  <option timestep=\"{}\" gravity=\"0 0 -{}\" integrator=\"implicitfast\"/>",
        opts.timestep,
        crate::plant::GRAVITY
    );
    // Every joint stop (the hip's and abduction's ranges, the knee's, the cable) and the
    // pantograph's coupling as stiff as the step permits, as ODE's nearly rigid stops and rod
    // are; see `contact_timeconst`. (With MuJoCo's default equality solref, 20 ms, the
    // coupling gave way by up to 1.5 rad and the robot fell on 0.15 rad slopes.)
    let _ = writeln!(
        x,
        "  <default>\n    <joint solreflimit=\"{tc} {dr}\"/>\n    <equality solref=\"{tc} {dr}\"/>\n  </default>",
        tc = opts.contact_timeconst,
        dr = opts.contact_dampratio
    );
    let _ = writeln!(x, "  <custom>");
    for (name, value) in plant_numbers(s) {
        let _ = writeln!(x, "    <numeric name=\"oncilla.{name}\" data=\"{value}\"/>");
    }
    let _ = writeln!(x, "  </custom>");
    let friction = format!("{} 0.005 0.0001", s.foot_friction);
    let solref = format!("{} {}", opts.contact_timeconst, opts.contact_dampratio);
    let _ = writeln!(x, "  <worldbody>");
    // The floor only collides (conaffinity 1); the feet and the trunk only are collided
    // (contype 1), so no two robot geoms ever touch, as in the ODE plant.
    let _ = writeln!(
        x,
        "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\" friction=\"{friction}\" solref=\"{solref}\"/>"
    );
    let z = trunk_height_above_feet(s) + s.foot_radius + opts.start_clearance;
    let [lx, ly, lz] = s.trunk_size;
    let m = s.trunk_mass;
    let _ = writeln!(x, "    <body name=\"trunk\" pos=\"0 0 {z}\">");
    let _ = writeln!(x, "      <freejoint name=\"trunk\"/>");
    let _ = writeln!(
        x,
        "      <inertial pos=\"0 0 0\" mass=\"{m}\" diaginertia=\"{} {} {}\"/>",
        m * (ly * ly + lz * lz) / 12.0,
        m * (lx * lx + lz * lz) / 12.0,
        m * (lx * lx + ly * ly) / 12.0
    );
    let _ = writeln!(
        x,
        "      <geom name=\"trunk\" type=\"box\" size=\"{} {} {}\" contype=\"1\" conaffinity=\"0\" solref=\"{solref}\"/>",
        lx / 2.0,
        ly / 2.0,
        lz / 2.0
    );
    let _ = writeln!(x, "      <site name=\"imu\" pos=\"0 0 0\"/>");
    let (e1, e2) = leg_directions(s, s.knee_min);
    let d = s.knee_direction;
    for (i, hip) in hip_offsets(s).iter().enumerate() {
        let leg = LEG_NAMES[i];
        // Outward is +x rotation for the left legs (0, 2), -x for the right ones.
        let abd_axis = if i % 2 == 0 { 1.0 } else { -1.0 };
        let _ = writeln!(x, "      <body name=\"{leg}.femur\" pos=\"{}\">", v3(*hip));
        let _ = writeln!(
            x,
            "        <joint name=\"{leg}.abduction\" axis=\"{abd_axis} 0 0\" range=\"{} {}\"/>",
            -s.abd_range, s.abd_range
        );
        // A rotation of the femur about -y moves the foot forward: protraction.
        let _ = writeln!(
            x,
            "        <joint name=\"{leg}.hip\" axis=\"0 -1 0\" range=\"{} {}\"/>",
            -s.hip_range, s.hip_range
        );
        segment(&mut x, s, e1, s.femur_length, s.femur_mass, "        ");
        let _ = writeln!(
            x,
            "        <body name=\"{leg}.tibia\" pos=\"{}\">",
            v3(e1 * s.femur_length)
        );
        // With segment directions (d sin phi, 0, -cos phi) a larger knee angle turns the
        // tibia about d * y relative to the femur.
        let _ = writeln!(
            x,
            "          <joint name=\"{leg}.knee\" axis=\"0 {d} 0\" range=\"0 {}\" stiffness=\"{}\" springref=\"{}\" damping=\"{}\"/>",
            s.knee_max - s.knee_min,
            s.knee_spring,
            spring_ref(s),
            s.knee_damping
        );
        segment(&mut x, s, e2, s.tibia_length, s.tibia_mass, "          ");
        let _ = writeln!(
            x,
            "          <body name=\"{leg}.distal\" pos=\"{}\">",
            v3(e2 * s.tibia_length)
        );
        let _ = writeln!(
            x,
            "            <joint name=\"{leg}.ankle\" axis=\"0 {} 0\"/>",
            -d
        );
        segment(
            &mut x,
            s,
            e1,
            s.distal_length,
            s.distal_mass,
            "            ",
        );
        let _ = writeln!(
            x,
            "            <geom name=\"{leg}.foot\" type=\"sphere\" size=\"{}\" pos=\"{}\" mass=\"0\" contype=\"1\" conaffinity=\"0\" friction=\"{friction}\" solref=\"{solref}\"/>",
            s.foot_radius,
            v3(e1 * s.distal_length)
        );
        let _ = writeln!(x, "          </body>\n        </body>\n      </body>");
    }
    let _ = writeln!(x, "    </body>\n  </worldbody>");
    let _ = writeln!(x, "  <equality>");
    for leg in LEG_NAMES {
        // The pantograph: the distal segment stays parallel to the femur.
        let _ = writeln!(
            x,
            "    <joint name=\"{leg}.pantograph\" joint1=\"{leg}.ankle\" joint2=\"{leg}.knee\" polycoef=\"0 1 0 0 0\"/>"
        );
    }
    let _ = writeln!(x, "  </equality>\n  <actuator>");
    for leg in LEG_NAMES {
        for (joint, gain, torque, range) in [
            ("hip", s.hip_gain, s.hip_torque, s.hip_range),
            ("abduction", s.abd_gain, s.abd_torque, s.abd_range),
        ] {
            let _ = writeln!(
                x,
                "    <position name=\"{leg}.{joint}\" joint=\"{leg}.{joint}\" kp=\"{}\" kv=\"{}\" forcerange=\"{} {torque}\" ctrlrange=\"{} {range}\"/>",
                gain * opts.servo_kv,
                opts.servo_kv,
                -torque,
                -range
            );
        }
    }
    let _ = writeln!(
        x,
        "  </actuator>\n  <sensor>\n    <gyro name=\"gyro\" site=\"imu\"/>\n  </sensor>\n</mujoco>"
    );
    x
}

/// The knee's `springref` (rad above full extension): where the linear spring would be
/// relaxed, so that at full extension it still pushes with the preload. Without a spring
/// (stiffness 0) a joint spring cannot carry a preload, and the MJCF has none.
fn spring_ref(s: &RobotSpec) -> f64 {
    if s.knee_spring > 0.0 {
        -s.knee_preload / s.knee_spring
    } else {
        0.0
    }
}

/// A rod segment of the body being written: its inertial (centre half way along `e`) and a
/// capsule for drawing that collides with nothing.
fn segment(x: &mut String, s: &RobotSpec, e: Vector, len: f64, mass: f64, indent: &str) {
    let _ = writeln!(
        x,
        "{indent}<inertial pos=\"{}\" mass=\"{mass}\" fullinertia=\"{}\"/>",
        v3(e * (len / 2.0)),
        full_inertia(mass, len, s.segment_radius, e)
    );
    let _ = writeln!(
        x,
        "{indent}<geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"{}\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>",
        v3(e * len),
        s.segment_radius
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// One element of the MJCF: its tag, attributes and the world position (m, summed over
    /// the enclosing bodies' `pos`; every body frame of the model is unrotated) of its body.
    #[derive(Debug)]
    struct Element {
        tag: String,
        attrs: HashMap<String, String>,
        body_pos: Vector,
    }

    impl Element {
        fn num(&self, key: &str) -> Vec<f64> {
            self.attrs[key]
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect()
        }
    }

    fn parse(xml: &str) -> Vec<Element> {
        use xmlparser::{ElementEnd, Token};
        let mut out: Vec<Element> = Vec::new();
        let mut stack: Vec<Vector> = vec![Vector::zeros()];
        let mut open: Option<Element> = None;
        // A body element's position is only known once its attributes are read, so the
        // stack is pushed at the end of its start tag.
        let finish_start = |open: &mut Option<Element>,
                            stack: &mut Vec<Vector>,
                            out: &mut Vec<Element>,
                            empty: bool| {
            let mut e = open.take().unwrap();
            let parent = *stack.last().unwrap();
            if e.tag == "body" {
                let p = e.attrs.get("pos").map_or(Vector::zeros(), |p| {
                    let v: Vec<f64> = p.split_whitespace().map(|t| t.parse().unwrap()).collect();
                    Vector::new(v[0], v[1], v[2])
                });
                e.body_pos = parent + p;
                if !empty {
                    stack.push(e.body_pos);
                }
            } else {
                e.body_pos = parent;
            }
            out.push(e);
        };
        for token in xmlparser::Tokenizer::from(xml) {
            match token.unwrap() {
                Token::ElementStart { local, .. } => {
                    open = Some(Element {
                        tag: local.to_string(),
                        attrs: HashMap::new(),
                        body_pos: Vector::zeros(),
                    })
                }
                Token::Attribute { local, value, .. } => {
                    open.as_mut()
                        .unwrap()
                        .attrs
                        .insert(local.to_string(), value.to_string());
                }
                Token::ElementEnd { end, .. } => match end {
                    ElementEnd::Open => finish_start(&mut open, &mut stack, &mut out, false),
                    ElementEnd::Empty => finish_start(&mut open, &mut stack, &mut out, true),
                    ElementEnd::Close(_, local) => {
                        if local.as_str() == "body" {
                            stack.pop();
                        }
                    }
                },
                _ => {}
            }
        }
        out
    }

    fn named<'a>(els: &'a [Element], tag: &str, name: &str) -> &'a Element {
        els.iter()
            .find(|e| e.tag == tag && e.attrs.get("name").map(String::as_str) == Some(name))
            .unwrap_or_else(|| panic!("no <{tag} name=\"{name}\">"))
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn the_mjcf_agrees_with_the_table() {
        let s = RobotSpec::default();
        let els = parse(&mjcf(&s, &MjcfOptions::default()));
        // Total mass: every inertial's mass, and no geom adds any.
        let mass: f64 = els
            .iter()
            .filter(|e| e.tag == "inertial")
            .map(|e| e.num("mass")[0])
            .sum();
        assert!(close(mass, s.total_mass()), "mass {mass}");
        assert!(els
            .iter()
            .filter(|e| e.tag == "geom" && e.attrs.contains_key("mass"))
            .all(|e| e.num("mass")[0] == 0.0));
        assert_eq!(els.iter().filter(|e| e.tag == "inertial").count(), 13);
        for (i, leg) in LEG_NAMES.iter().enumerate() {
            let femur = named(&els, "body", &format!("{leg}.femur"));
            let tibia = named(&els, "body", &format!("{leg}.tibia"));
            let distal = named(&els, "body", &format!("{leg}.distal"));
            let foot = named(&els, "geom", &format!("{leg}.foot"));
            let fp = foot.num("pos");
            let foot_at = distal.body_pos + Vector::new(fp[0], fp[1], fp[2]);
            // Segment lengths: joint to joint, ankle to foot centre.
            assert!(close(
                (tibia.body_pos - femur.body_pos).norm(),
                s.femur_length
            ));
            assert!(close(
                (distal.body_pos - tibia.body_pos).norm(),
                s.tibia_length
            ));
            assert!(close((foot_at - distal.body_pos).norm(), s.distal_length));
            // The hips where the ODE model has them; the foot straight below the hip at the
            // table's extended leg length.
            let trunk = named(&els, "body", "trunk").body_pos;
            assert!(close(
                (femur.body_pos - trunk - hip_offsets(&s)[i]).norm(),
                0.0
            ));
            let leg_vec = foot_at - femur.body_pos;
            assert!(close(leg_vec.norm(), s.leg_length(s.knee_min)));
            assert!(leg_vec.x.abs() < 1e-12 && leg_vec.y.abs() < 1e-12);
            assert_eq!(foot.num("size"), [s.foot_radius]);
            assert_eq!(foot.num("friction")[0], s.foot_friction);
            // Joint limits.
            let range = |j: &str| named(&els, "joint", &format!("{leg}.{j}")).num("range");
            assert_eq!(range("hip"), [-s.hip_range, s.hip_range]);
            assert_eq!(range("abduction"), [-s.abd_range, s.abd_range]);
            assert_eq!(range("knee"), [0.0, s.knee_max - s.knee_min]);
            // The knee spring's torque at full extension is the preload.
            let knee = named(&els, "joint", &format!("{leg}.knee"));
            let k = knee.num("stiffness")[0];
            assert_eq!(k, s.knee_spring);
            assert!(close(-k * knee.num("springref")[0], s.knee_preload));
            assert_eq!(knee.num("damping"), [s.knee_damping]);
            // Servos: kp / kv is the ODE servo's gain, the force range its torque limit.
            for (j, gain, torque) in [
                ("hip", s.hip_gain, s.hip_torque),
                ("abduction", s.abd_gain, s.abd_torque),
            ] {
                let a = named(&els, "position", &format!("{leg}.{j}"));
                assert!(close(a.num("kp")[0] / a.num("kv")[0], gain));
                assert_eq!(a.num("forcerange"), [-torque, torque]);
                assert_eq!(a.attrs["joint"], format!("{leg}.{j}"));
            }
        }
        // Feet 1 mm above the floor at the start, as the ODE plant starts them.
        let trunk_z = named(&els, "body", "trunk").body_pos.z;
        let foot_bottom = trunk_z - trunk_height_above_feet(&s) - s.foot_radius;
        assert!(close(foot_bottom, MjcfOptions::default().start_clearance));
        for (name, value) in plant_numbers(&s) {
            let e = named(&els, "numeric", &format!("oncilla.{name}"));
            assert_eq!(e.num("data"), [value]);
        }
    }

    #[test]
    fn a_changed_table_changes_the_mjcf() {
        let s = RobotSpec {
            femur_length: 0.08,
            hip_range: 0.7,
            knee_direction: 1.0,
            ..RobotSpec::default()
        };
        let els = parse(&mjcf(&s, &MjcfOptions::default()));
        let femur = named(&els, "body", "RH.femur");
        let tibia = named(&els, "body", "RH.tibia");
        assert!(close((tibia.body_pos - femur.body_pos).norm(), 0.08));
        assert_eq!(named(&els, "joint", "RH.hip").num("range"), [-0.7, 0.7]);
        // Knees forward: the femur goes forward-down, and the knee axis turns with it.
        assert!(tibia.body_pos.x > femur.body_pos.x);
        assert_eq!(named(&els, "joint", "RH.knee").num("axis"), [0.0, 1.0, 0.0]);
    }
}
