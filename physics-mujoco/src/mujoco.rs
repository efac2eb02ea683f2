//! The thin safe layer over the bindings: a compiled model and its data as one owned value
//! ([`Sim`]), the model's arrays as slices, and MuJoCo's error and warning handlers. The only
//! module that calls `sys`.

use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::NonNull;
use std::sync::Once;

use crate::sys;
use crate::MujocoError;

/// Kinds of named model objects this crate looks up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Obj {
    Body,
    Joint,
    Geom,
    Actuator,
    Sensor,
}

impl Obj {
    fn raw(self) -> c_int {
        let t = match self {
            Obj::Body => sys::mjtObj_mjOBJ_BODY,
            Obj::Joint => sys::mjtObj_mjOBJ_JOINT,
            Obj::Geom => sys::mjtObj_mjOBJ_GEOM,
            Obj::Actuator => sys::mjtObj_mjOBJ_ACTUATOR,
            Obj::Sensor => sys::mjtObj_mjOBJ_SENSOR,
        };
        t as c_int
    }
}

static HANDLERS: Once = Once::new();

/// The text of a message MuJoCo passes to a handler.
fn message(msg: *const c_char) -> String {
    if msg.is_null() {
        return "(no message)".into();
    }
    // SAFETY: MuJoCo passes a NUL-terminated message, valid for the handler's call (null is
    // checked above).
    unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned()
}

/// MuJoCo's warnings (e.g. a full contact buffer) go to this crate's log.
unsafe extern "C" fn on_warning(msg: *const c_char) {
    log::warn!("MuJoCo: {}", message(msg));
}

/// MuJoCo's fatal errors (its `mju_error`: an internal inconsistency, out of memory) must not
/// return to MuJoCo, and a panic cannot unwind through its C frames: the message is logged and
/// the process aborts (MuJoCo's own handler would wait for Enter on stdin, then exit). Models
/// that do not compile never get here: compilation reports them as an error value.
unsafe extern "C" fn on_error(msg: *const c_char) {
    let text = message(msg);
    log::error!("MuJoCo: fatal error: {text}");
    eprintln!("MuJoCo: fatal error: {text}");
    std::process::abort();
}

fn install_handlers() {
    HANDLERS.call_once(|| {
        // SAFETY: the handlers are process-wide function pointers of libmujoco; they are set once
        // (Once), before this crate makes any model, and the functions set have the signature
        // MuJoCo calls (`void (*)(const char*)`).
        unsafe {
            sys::mju_user_warning = Some(on_warning);
            sys::mju_user_error = Some(on_error);
        }
    });
}

/// The version string of the loaded libmujoco (e.g. "4.2.0").
pub fn version() -> String {
    // SAFETY: mj_versionString returns a static NUL-terminated string.
    unsafe { CStr::from_ptr(sys::mj_versionString()) }
        .to_string_lossy()
        .into_owned()
}

/// A compiled model and one data of it, owned together (the data is deleted first).
pub(crate) struct Sim {
    model: NonNull<sys::mjModel>,
    data: NonNull<sys::mjData>,
}

// SAFETY: a model and its data are plain heap memory of libmujoco with no thread affinity;
// `Sim` owns both exclusively (no aliases escape it), so moving it to another thread is sound.
// (It is not `Sync`: `&Sim` exposes no interior mutation, but nothing needs sharing.)
unsafe impl Send for Sim {}

impl Drop for Sim {
    fn drop(&mut self) {
        // SAFETY: both pointers came from mj_makeData / mj_compile and are deleted once, the
        // data before the model it was made from.
        unsafe {
            sys::mj_deleteData(self.data.as_ptr());
            sys::mj_deleteModel(self.model.as_ptr());
        }
    }
}

/// `n` (a MuJoCo size, never negative in a compiled model) as a slice length.
fn len(n: i64) -> usize {
    usize::try_from(n).unwrap_or(0)
}

impl Sim {
    /// Compiles the MJCF `xml` (no files referenced) and makes its data.
    pub fn from_xml(xml: &str) -> Result<Sim, MujocoError> {
        install_handlers();
        let text = CString::new(xml)
            .map_err(|_| MujocoError::Compile("the MJCF contains a NUL byte".into()))?;
        let mut err = [0 as c_char; 1000];
        // SAFETY: `text` is NUL-terminated and outlives the call; `err` is writable for its
        // length, which is passed; a null VFS is allowed (the MJCF references no files).
        let spec = unsafe {
            sys::mj_parseXMLString(
                text.as_ptr(),
                std::ptr::null(),
                err.as_mut_ptr(),
                err.len() as c_int,
            )
        };
        let Some(spec) = NonNull::new(spec) else {
            // SAFETY: MuJoCo wrote a NUL-terminated message into `err` (zeroed before).
            let msg = unsafe { CStr::from_ptr(err.as_ptr()) }.to_string_lossy();
            return Err(MujocoError::Compile(format!("MJCF parse error: {msg}")));
        };
        // SAFETY: `spec` is a valid spec just parsed; a null VFS is allowed.
        let model = unsafe { sys::mj_compile(spec.as_ptr(), std::ptr::null()) };
        let compiled = NonNull::new(model).ok_or_else(|| {
            // SAFETY: the spec is still alive; mjs_getError returns its NUL-terminated message.
            let msg = unsafe { CStr::from_ptr(sys::mjs_getError(spec.as_ptr())) };
            MujocoError::Compile(format!("MJCF compile error: {}", msg.to_string_lossy()))
        });
        // SAFETY: the spec is deleted once; the compiled model does not refer to it.
        unsafe { sys::mj_deleteSpec(spec.as_ptr()) };
        let model = compiled?;
        // SAFETY: `model` is a valid compiled model.
        let data = unsafe { sys::mj_makeData(model.as_ptr()) };
        let Some(data) = NonNull::new(data) else {
            // SAFETY: deleted once; no data refers to it.
            unsafe { sys::mj_deleteModel(model.as_ptr()) };
            return Err(MujocoError::Compile(
                "mj_makeData failed (out of memory)".into(),
            ));
        };
        Ok(Sim { model, data })
    }

    fn m(&self) -> &sys::mjModel {
        // SAFETY: the model is valid while `self` lives and only mutated through `&mut self`.
        unsafe { self.model.as_ref() }
    }

    fn d(&self) -> &sys::mjData {
        // SAFETY: as `m`.
        unsafe { self.data.as_ref() }
    }

    /// The id of the object `name` of kind `obj`, if the model has it.
    pub fn id(&self, obj: Obj, name: &str) -> Option<usize> {
        let c = CString::new(name).ok()?;
        // SAFETY: the model is valid and `c` NUL-terminated for the call.
        let id = unsafe { sys::mj_name2id(self.model.as_ptr(), obj.raw(), c.as_ptr()) };
        usize::try_from(id).ok()
    }

    /// The id of `name`, or the error naming it.
    pub fn require(&self, obj: Obj, name: &str) -> Result<usize, MujocoError> {
        self.id(obj, name).ok_or_else(|| MujocoError::MissingName {
            kind: format!("{obj:?}").to_lowercase(),
            name: name.to_string(),
        })
    }

    /// Bodies in the model (the world body 0 included).
    pub fn nbody(&self) -> usize {
        len(self.m().nbody)
    }

    /// qpos address of joint `j`.
    pub fn jnt_qposadr(&self, j: usize) -> usize {
        // SAFETY: the array has njnt entries.
        let a = unsafe { std::slice::from_raw_parts(self.m().jnt_qposadr, len(self.m().njnt)) };
        len(i64::from(a[j]))
    }

    /// dof address of joint `j`.
    pub fn jnt_dofadr(&self, j: usize) -> usize {
        // SAFETY: the array has njnt entries.
        let a = unsafe { std::slice::from_raw_parts(self.m().jnt_dofadr, len(self.m().njnt)) };
        len(i64::from(a[j]))
    }

    /// Address of sensor `s` in `sensordata`.
    pub fn sensor_adr(&self, s: usize) -> usize {
        // SAFETY: the array has nsensor entries.
        let a = unsafe { std::slice::from_raw_parts(self.m().sensor_adr, len(self.m().nsensor)) };
        len(i64::from(a[s]))
    }

    /// Sets the lower bound of joint `j`'s range (MuJoCo reads it at every step).
    pub fn set_joint_lower_limit(&mut self, j: usize, lo: f64) {
        let n = len(self.m().njnt);
        // SAFETY: jnt_range has 2 njnt entries; `&mut self` makes this the only access.
        let r = unsafe { std::slice::from_raw_parts_mut(self.model.as_mut().jnt_range, 2 * n) };
        r[2 * j] = lo;
    }

    /// The position of body `b` relative to its parent in the model's build pose.
    pub fn body_pos(&self, b: usize) -> [f64; 3] {
        // SAFETY: body_pos has 3 nbody entries.
        let p = unsafe { std::slice::from_raw_parts(self.m().body_pos, 3 * self.nbody()) };
        [p[3 * b], p[3 * b + 1], p[3 * b + 2]]
    }

    /// The model's reference configuration.
    pub fn qpos0(&self) -> &[f64] {
        // SAFETY: qpos0 has nq entries.
        unsafe { std::slice::from_raw_parts(self.m().qpos0, len(self.m().nq)) }
    }

    /// Positions (nq).
    pub fn qpos(&self) -> &[f64] {
        // SAFETY: qpos has nq entries.
        unsafe { std::slice::from_raw_parts(self.d().qpos, len(self.m().nq)) }
    }

    /// Positions to set (nq).
    pub fn qpos_mut(&mut self) -> &mut [f64] {
        let n = len(self.m().nq);
        // SAFETY: qpos has nq entries; `&mut self` makes this the only access.
        unsafe { std::slice::from_raw_parts_mut(self.data.as_mut().qpos, n) }
    }

    /// Velocities (nv).
    pub fn qvel(&self) -> &[f64] {
        // SAFETY: qvel has nv entries.
        unsafe { std::slice::from_raw_parts(self.d().qvel, len(self.m().nv)) }
    }

    /// Controls to set (nu).
    pub fn ctrl_mut(&mut self) -> &mut [f64] {
        let n = len(self.m().nu);
        // SAFETY: ctrl has nu entries; `&mut self` makes this the only access.
        unsafe { std::slice::from_raw_parts_mut(self.data.as_mut().ctrl, n) }
    }

    /// Sensor readings (nsensordata).
    pub fn sensordata(&self) -> &[f64] {
        // SAFETY: sensordata has nsensordata entries.
        unsafe { std::slice::from_raw_parts(self.d().sensordata, len(self.m().nsensordata)) }
    }

    /// World position of body `b`'s frame.
    pub fn xpos(&self, b: usize) -> [f64; 3] {
        // SAFETY: xpos has 3 nbody entries.
        let p = unsafe { std::slice::from_raw_parts(self.d().xpos, 3 * self.nbody()) };
        [p[3 * b], p[3 * b + 1], p[3 * b + 2]]
    }

    /// World orientation of body `b` (3x3, row-major).
    pub fn xmat(&self, b: usize) -> [f64; 9] {
        // SAFETY: xmat has 9 nbody entries.
        let p = unsafe { std::slice::from_raw_parts(self.d().xmat, 9 * self.nbody()) };
        std::array::from_fn(|k| p[9 * b + k])
    }

    /// The contacts of the last step.
    pub fn contacts(&self) -> &[sys::mjContact] {
        let n = usize::try_from(self.d().ncon).unwrap_or(0);
        if n == 0 {
            return &[];
        }
        // SAFETY: contact holds ncon contacts after a step or forward.
        unsafe { std::slice::from_raw_parts(self.d().contact, n) }
    }

    /// Contact `k`'s force and torque in its contact frame (normal first).
    pub fn contact_force(&self, k: usize) -> [f64; 6] {
        let mut f = [0.0; 6];
        // SAFETY: `k` < ncon (the caller's index into `contacts`), `f` has the 6 entries written.
        unsafe {
            sys::mj_contactForce(
                self.model.as_ptr(),
                self.data.as_ptr(),
                k as c_int,
                f.as_mut_ptr(),
            )
        };
        f
    }

    /// Body `b`'s velocity in the world frame: angular (rad/s) then linear (m/s) of its frame's
    /// origin.
    pub fn body_velocity(&self, b: usize) -> [f64; 6] {
        let mut v = [0.0; 6];
        // SAFETY: `b` < nbody, `v` has the 6 entries written.
        unsafe {
            sys::mj_objectVelocity(
                self.model.as_ptr(),
                self.data.as_ptr(),
                Obj::Body.raw(),
                b as c_int,
                v.as_mut_ptr(),
                0,
            )
        };
        v
    }

    /// The distance from `from` along the unit vector `dir` to the first geom hit, ignoring
    /// body `exclude`'s geoms (`None` when nothing is hit).
    pub fn ray(&self, from: [f64; 3], dir: [f64; 3], exclude: usize) -> Option<f64> {
        let mut geom: c_int = -1;
        // SAFETY: model and data are valid; the point and direction are 3 numbers each, `geom`
        // one int to write; a null geomgroup and normal are allowed (all groups, no normal).
        let d = unsafe {
            sys::mj_ray(
                self.model.as_ptr(),
                self.data.as_ptr(),
                from.as_ptr(),
                dir.as_ptr(),
                std::ptr::null(),
                true,
                exclude as c_int,
                &mut geom,
                std::ptr::null_mut(),
            )
        };
        (geom >= 0).then_some(d)
    }

    /// How many times MuJoCo found a non-finite acceleration (and reset the state) so far.
    pub fn bad_qacc_warnings(&self) -> i32 {
        self.d().warning[sys::mjtWarning_mjWARN_BADQACC as usize].number
    }

    /// One physics step.
    pub fn step(&mut self) {
        // SAFETY: model and data are valid and belong together; `&mut self` is exclusive.
        unsafe { sys::mj_step(self.model.as_ptr(), self.data.as_ptr()) }
    }

    /// Computes the derived quantities (poses, sensors, contacts) of the current state.
    pub fn forward(&mut self) {
        // SAFETY: as `step`.
        unsafe { sys::mj_forward(self.model.as_ptr(), self.data.as_ptr()) }
    }
}
