//! A thin safe layer over the raw ODE bindings: process and thread initialisation, RAII
//! owners for worlds, joint groups, geoms and triangle meshes, contacts and their forces.
//! Every raw `sys::` call of the crate is in this file.
//!
//! The FFI edge of the geometry: ODE's vectors, its `dMatrix3` (3 rows of 4 doubles, the 4th
//! padding) and its `[w, x, y, z]` quaternion become `geometry`'s [`Point`], [`Vector`],
//! [`Rotation`] and [`Orientation`] here ([`rotation_from_ode`], [`rotation_to_ode`]), and
//! nowhere else.
//!
//! Ownership model (why handles are `Copy`): ODE destroys a world's bodies and joints with the
//! world, so [`Body`] and [`Joint`] are plain handles whose validity is tied to the [`World`]
//! that made them. They are crate-private and always stored next to their world inside the
//! plant, which drops geoms, meshes and joint groups before the world (field order). Geoms and
//! triangle meshes are real owners ([`Geom`], [`TriMesh`]) and destroy themselves; a trimesh
//! keeps its vertex and index buffers alive as long as ODE may read them.

use crate::sys;
use geometry::nalgebra::{Matrix3, Quaternion};
use geometry::{Orientation, Point, Rotation, Vector};
use std::os::raw::{c_char, c_int};
use std::sync::{Mutex, Once};

/// Serialises every trimesh collision of the process, whichever copy of this crate makes it.
///
/// Debian's ODE 0.16 is built without `ODE_EXT_mt_collisions` (see `dGetConfiguration()`):
/// the trimesh colliders keep their working memory in ONE process-wide cache
/// (`g_ccTrimeshCollidersCache`), whatever per-thread data is allocated, so ODE's per-thread
/// collision data cannot help. Two plants colliding with their own meshes in parallel threads
/// race on it (observed: bit-different trajectories on height maps only); plane collisions are
/// stateless and need no lock. A lock in this crate alone is not enough when libode is shared
/// by several copies of the crate (the plant FMU beside the in-process plant, two extractions
/// of the FMU): each copy would lock only its own plants. So the lock is shared through
/// libode's own process-wide state: the first copy to initialise ODE's hooks
/// ([`install_process_hooks`]) replaces libode's trimesh colliders (`dSetColliderOverride`)
/// with ones that take this copy's lock, and every copy's collisions then run through them.
/// Mesh building and destruction touch only their own objects; they take the local lock as
/// before.
static TRIMESH_LOCK: Mutex<()> = Mutex::new(());

fn trimesh_lock() -> std::sync::MutexGuard<'static, ()> {
    // A panic while holding the lock leaves no ODE state half-updated that we rely on.
    TRIMESH_LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

static INIT: Once = Once::new();

/// Per-thread ODE data, released when the thread ends.
struct ThreadData;

impl Drop for ThreadData {
    fn drop(&mut self) {
        // SAFETY: this thread allocated its ODE data in `ensure_thread` and no world of this
        // thread can outlive the thread itself (plants are !Send).
        unsafe { sys::dCleanupODEAllDataForThread() };
    }
}

thread_local! {
    static THREAD: ThreadData = {
        // SAFETY: dInitODE2 has run (INIT) before any thread allocates its data.
        let ok = unsafe { sys::dAllocateODEDataForThread(sys::dAllocateODEDataFlags_dAllocateMaskAll as u32) };
        assert!(ok != 0, "ODE could not allocate its per-thread data");
        ThreadData
    };
}

/// Initialises ODE once per process (`dInitODE2`; skipping it segfaults on the first
/// collision) and allocates this thread's ODE data (`dAllocateODEDataForThread`). Cheap after
/// the first call; every entry point that creates ODE objects calls it.
pub fn ensure_thread() {
    INIT.call_once(|| {
        // SAFETY: called once per copy of this crate, before its other ODE calls; libode counts
        // the calls of several copies.
        unsafe { sys::dInitODE2(0) };
        install_process_hooks();
    });
    THREAD.with(|_| {});
}

// ---------------------------------------------------------------------------------------------
// libode's process-wide hooks: its message handlers and its trimesh colliders.
//
// ODE reports problems through three process-wide handlers (ode/error.h, error.cpp):
// `dMessage` (a warning; returns to its caller), `dDebug` (an internal error or a failed
// assertion: `abort()` right after the handler returns) and `dError` (`exit(1)` after it).
// A handler must not return for the last two if the process is to live, but the only ways out
// of ODE's call are a longjmp or an unwind through ODE's C++ frames, both of which leave libode's
// process-wide state (the collider cache above, a world's step arena, its threading job list)
// half-updated for every other instance in the process. So the plant keeps ODE away from such
// states instead (bounded parameters, start poses on the terrain, targets clamped, bodies that
// leave the terrain or speed up without bound end the episode before the next ODE call), and
// the handlers here:
// - record a `dMessage` for the plant stepping on this thread ([`take_ode_report`]), which
//   ends its episode with the message (the plant FMU answers fmi2Error, naming it);
// - for `dDebug`/`dError`, which no accepted input should reach, write ODE's message to the
//   log and to stderr (naming this crate and the plant's last step) before ODE ends the
//   process, so the master's user learns why: the least damage possible once ODE has given up.
// Each copy of the crate installs its handlers and passes every message on to the handlers it
// found (those of the copy installed before), so the copy whose plant is stepping sees it.
// ---------------------------------------------------------------------------------------------

thread_local! {
    /// ODE's first message during the current plant call on this thread.
    static ODE_REPORT: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// The handlers found before this copy installed its own (another copy's, or none).
static PREVIOUS_HANDLERS: std::sync::OnceLock<[sys::dMessageFunction; 3]> =
    std::sync::OnceLock::new();

/// The va_list of a message handler, of bindgen's type for that parameter.
type VaList = *mut sys::__va_list_tag;

unsafe extern "C" {
    // SAFETY (declaration): C's vsnprintf; `ap` is the va_list ODE passed to the handler.
    fn vsnprintf(buf: *mut c_char, n: usize, fmt: *const c_char, ap: VaList) -> c_int;
}

/// Which of ODE's three handlers.
#[derive(Clone, Copy)]
enum Severity {
    Error = 0,
    Debug = 1,
    Message = 2,
}

/// Formats ODE's message, records it, logs it and passes it on.
///
/// # Safety
/// Called by libode only, with its `errnum`, format string and the va_list of its arguments.
unsafe fn report(severity: Severity, errnum: c_int, msg: *const c_char, ap: VaList) {
    let mut buf = [0 as c_char; 512];
    let text = if msg.is_null() {
        String::from("(no message)")
    } else {
        // SAFETY: `msg` and `ap` are ODE's format and arguments; vsnprintf writes at most
        // buf.len() bytes, NUL-terminated.
        unsafe { vsnprintf(buf.as_mut_ptr(), buf.len(), msg, ap) };
        // SAFETY: NUL-terminated by vsnprintf (or all zeros).
        unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) }
            .to_string_lossy()
            .into_owned()
    };
    let kind = ["ODE error", "ODE internal error", "ODE message"][severity as usize];
    let line = format!("{kind} {errnum}: {text}");
    match severity {
        Severity::Message => {
            log::warn!("{line}");
            ODE_REPORT.with(|r| {
                r.borrow_mut().get_or_insert(line);
            });
        }
        Severity::Error | Severity::Debug => {
            log::error!("{line}");
            eprintln!(
                "physics-ode: {line}. ODE ends the process after this message (its contract for errors and failed internal checks); the plant's parameter and state bounds should have kept it from this state: please report it with the parameters of the episode"
            );
        }
    }
    // Pass it on without arguments (they are consumed): `%` escaped, so nothing is read.
    let previous = PREVIOUS_HANDLERS.get().and_then(|h| h[severity as usize]);
    if let Some(previous) = previous {
        let plain = std::ffi::CString::new(text.replace('%', "%%")).unwrap_or_default();
        // SAFETY: another copy's handler (or the master's), called as libode calls it; its
        // format has no conversions, so it reads nothing from `ap`.
        unsafe { previous(errnum, plain.as_ptr(), ap) };
    }
}

unsafe extern "C" fn on_error(errnum: c_int, msg: *const c_char, ap: VaList) {
    // SAFETY: libode's arguments (see `report`).
    unsafe { report(Severity::Error, errnum, msg, ap) }
}

unsafe extern "C" fn on_debug(errnum: c_int, msg: *const c_char, ap: VaList) {
    // SAFETY: libode's arguments (see `report`).
    unsafe { report(Severity::Debug, errnum, msg, ap) }
}

unsafe extern "C" fn on_message(errnum: c_int, msg: *const c_char, ap: VaList) {
    // SAFETY: `msg` is ODE's NUL-terminated format (or another copy's query).
    if errnum == QUERY_ERRNUM && !msg.is_null() && unsafe { std::ffi::CStr::from_ptr(msg) } == QUERY
    {
        // SAFETY: only `installed_copy_answers` sends this errnum and text, with `ap` pointing
        // to its answer byte.
        unsafe { *(ap as *mut u8) = 1 };
        return;
    }
    // SAFETY: libode's arguments (see `report`).
    unsafe { report(Severity::Message, errnum, msg, ap) }
}

/// A query one copy of this crate sends through libode's message handler slot to learn whether
/// the handler found there is another copy's (which answers by setting the byte `ap` points to);
/// a foreign handler only logs the text (it has no conversions, so nothing reads `ap`).
const QUERY_ERRNUM: c_int = 0x7068_6f64;
const QUERY: &std::ffi::CStr =
    c"physics-ode: query between copies of the Oncilla plant in one process (ignore)";

/// Whether `handler` (libode's message handler before this copy's) belongs to a copy of this
/// crate, which has then installed the process's locked trimesh colliders.
fn installed_copy_answers(handler: sys::dMessageFunction) -> bool {
    let Some(handler) = handler else {
        return false;
    };
    let mut answer = 0u8;
    // SAFETY: called as libode calls a message handler; see QUERY.
    unsafe {
        handler(
            QUERY_ERRNUM,
            QUERY.as_ptr(),
            (&mut answer as *mut u8).cast(),
        )
    };
    answer == 1
}

/// A geom and a contact buffer as ODE's colliders take them.
type GeomId = sys::dGeomID;
type ContactGeoms = *mut sys::dContactGeom;

/// Declares libode's own trimesh collider `$collide` (a C++ function with a C-compatible
/// signature, exported under its mangled name `$symbol`) and `$name`, the same collider under
/// [`TRIMESH_LOCK`], which `install_process_hooks` installs in its place.
macro_rules! locked_collider {
    ($name:ident, $collide:ident, $symbol:literal) => {
        unsafe extern "C" {
            #[link_name = $symbol]
            fn $collide(_: GeomId, _: GeomId, _: c_int, _: ContactGeoms, _: c_int) -> c_int;
        }

        /// A libode trimesh collider under [`TRIMESH_LOCK`] (installed by `install_process_hooks`).
        unsafe extern "C" fn $name(
            mesh: GeomId,
            other: GeomId,
            flags: c_int,
            contact: ContactGeoms,
            skip: c_int,
        ) -> c_int {
            let _guard = trimesh_lock();
            // SAFETY: libode's own collider with the arguments libode passed to its override.
            unsafe { $collide(mesh, other, flags, contact, skip) }
        }
    };
}
locked_collider!(
    locked_sphere_trimesh,
    ode_collide_sphere_trimesh,
    "_Z11dCollideSTLP6dxGeomS0_iP12dContactGeomi"
);
locked_collider!(
    locked_box_trimesh,
    ode_collide_box_trimesh,
    "_Z11dCollideBTLP6dxGeomS0_iP12dContactGeomi"
);
locked_collider!(
    locked_ray_trimesh,
    ode_collide_ray_trimesh,
    "_Z11dCollideRTLP6dxGeomS0_iP12dContactGeomi"
);

/// Installs this copy's message handlers (chained to those found) and, if no copy of this crate
/// has installed hooks yet (the message handler found, if any, does not answer as one), the
/// locked trimesh colliders; then pins this copy in memory, since libode now calls into it.
///
/// Two copies initialising in the same instant could both find no copy installed; the colliders
/// of the later one then win, and only collisions already under way in the other's at that
/// instant would overlap: the window is a few instructions at the start of the process's first
/// two plants, and plant-fmu's `tests/shared_libode.rs` runs its copies after one another's start.
fn install_process_hooks() {
    // SAFETY: plain reads and writes of libode's handler slots and collider table, after
    // dInitODE2 (which fills the table); the functions installed live as long as the process
    // (this copy is pinned below).
    unsafe {
        let previous = [
            sys::dGetErrorHandler(),
            sys::dGetDebugHandler(),
            sys::dGetMessageHandler(),
        ];
        let first = !installed_copy_answers(previous[Severity::Message as usize]);
        let _ = PREVIOUS_HANDLERS.set(previous);
        sys::dSetErrorHandler(Some(on_error));
        sys::dSetDebugHandler(Some(on_debug));
        sys::dSetMessageHandler(Some(on_message));
        if first {
            let mesh = sys::dTriMeshClass as c_int;
            sys::dSetColliderOverride(
                mesh,
                sys::dSphereClass as c_int,
                Some(locked_sphere_trimesh),
            );
            sys::dSetColliderOverride(mesh, sys::dBoxClass as c_int, Some(locked_box_trimesh));
            sys::dSetColliderOverride(mesh, sys::dRayClass as c_int, Some(locked_ray_trimesh));
        }
        pin_this_object();
    }
}

/// Keeps the shared object holding this code loaded for the life of the process
/// (`RTLD_NODELETE`): a master that unloads one plant FMU must not unmap the handlers and
/// colliders libode calls for the others. A no-op in an executable.
fn pin_this_object() {
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    let here = install_process_hooks as *const std::ffi::c_void;
    // SAFETY: dladdr fills `info` for an address of this object; dlopen with RTLD_NOLOAD only
    // takes another reference to an object already loaded (the handle is kept on purpose).
    unsafe {
        if libc::dladdr(here, &mut info) != 0 && !info.dli_fname.is_null() {
            let _ = libc::dlopen(
                info.dli_fname,
                libc::RTLD_NOW | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
            );
        }
    }
}

/// ODE's first `dMessage` on this thread since the last call, if any (the plant takes it after
/// each of its ODE calls).
pub(crate) fn take_ode_report() -> Option<String> {
    ODE_REPORT.with(|r| r.borrow_mut().take())
}

/// A body handle (valid while its [`World`] lives).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Body(pub(crate) sys::dBodyID);

/// A joint handle (valid while its [`World`] lives).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Joint(pub(crate) sys::dJointID);

/// An ODE world; destroying it destroys its bodies and joints.
///
/// Each world gets its own self-threaded "threading implementation": without one, ODE steps
/// every world through a single process-wide default object, and worlds stepping in parallel
/// threads corrupt its job list ("ODE INTERNAL ERROR 1 ... ReleaseAJob", seen here).
pub(crate) struct World {
    pub(crate) id: sys::dWorldID,
    threading: sys::dThreadingImplementationID,
}

/// Reads the first three doubles at `p` (a `dVector3` or a body's position).
///
/// # Safety
/// `p` must point to at least three readable doubles.
unsafe fn read3(p: *const f64) -> [f64; 3] {
    // SAFETY: the caller guarantees three readable doubles.
    unsafe { [*p, *p.add(1), *p.add(2)] }
}

/// ODE's row-major 3x4 `dMatrix3` (the 4th column is padding) as a rotation.
pub(crate) fn rotation_from_ode(m: &[f64; 12]) -> Rotation {
    Rotation::from_matrix_unchecked(Matrix3::new(
        m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10],
    ))
}

/// A rotation as ODE's row-major 3x4 `dMatrix3` (padding 0).
pub(crate) fn rotation_to_ode(r: &Rotation) -> [f64; 12] {
    let m = r.matrix();
    [
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        0.0,
        m[(1, 0)],
        m[(1, 1)],
        m[(1, 2)],
        0.0,
        m[(2, 0)],
        m[(2, 1)],
        m[(2, 2)],
        0.0,
    ]
}

impl World {
    /// A world with gravity `g` along -z, global ERP/CFM, QuickStep iterations and its
    /// successive over-relaxation factor `sor_w`.
    pub(crate) fn new(g: f64, erp: f64, cfm: f64, iterations: u32, sor_w: f64) -> World {
        ensure_thread();
        // SAFETY: plain ODE calls on a world we just created.
        unsafe {
            let id = sys::dWorldCreate();
            sys::dWorldSetGravity(id, 0.0, 0.0, -g);
            sys::dWorldSetERP(id, erp);
            sys::dWorldSetCFM(id, cfm);
            sys::dWorldSetQuickStepNumIterations(id, iterations as c_int);
            sys::dWorldSetQuickStepW(id, sor_w);
            // Contacts may sink 1 mm before ERP pushes back: without this margin ERP pushes a
            // resting foot fully out, the contact vanishes the next step, and the foot chatters
            // (seen as a foot whose contact flag alternates every step).
            sys::dWorldSetContactSurfaceLayer(id, 0.001);
            // No auto-disable: a resting robot must keep reporting its contact forces.
            sys::dWorldSetAutoDisableFlag(id, 0);
            let threading = sys::dThreadingAllocateSelfThreadedImplementation();
            assert!(
                !threading.is_null(),
                "ODE could not allocate a threading implementation"
            );
            sys::dWorldSetStepThreadingImplementation(
                id,
                sys::dThreadingImplementationGetFunctions(threading),
                threading,
            );
            World { id, threading }
        }
    }

    pub(crate) fn quick_step(&self, dt: f64) {
        // SAFETY: valid world.
        unsafe { sys::dWorldQuickStep(self.id, dt) };
    }

    pub(crate) fn body(&self) -> Body {
        // SAFETY: valid world.
        Body(unsafe { sys::dBodyCreate(self.id) })
    }

    pub(crate) fn hinge(&self, b1: Body, b2: Body, anchor: Point, axis: Vector) -> Joint {
        self.joint(
            sys::dJointCreateHinge,
            (b1, b2),
            &[
                (sys::dJointSetHingeAnchor, anchor.coords),
                (sys::dJointSetHingeAxis, axis),
            ],
        )
    }

    pub(crate) fn universal(
        &self,
        b1: Body,
        b2: Body,
        anchor: Point,
        axis1: Vector,
        axis2: Vector,
    ) -> Joint {
        self.joint(
            sys::dJointCreateUniversal,
            (b1, b2),
            &[
                (sys::dJointSetUniversalAnchor, anchor.coords),
                (sys::dJointSetUniversalAxis1, axis1),
                (sys::dJointSetUniversalAxis2, axis2),
            ],
        )
    }

    /// A massless rod between two anchor points (ODE's "DBall": constant distance).
    pub(crate) fn rod(&self, b1: Body, b2: Body, a1: Point, a2: Point) -> Joint {
        self.joint(
            sys::dJointCreateDBall,
            (b1, b2),
            &[
                (sys::dJointSetDBallAnchor1, a1.coords),
                (sys::dJointSetDBallAnchor2, a2.coords),
            ],
        )
    }

    /// A joint made by `create` (one of ODE's `dJointCreate*`), attached to `b1` and `b2`,
    /// then each setter of `settings` (the type's `dJointSet*Anchor` / `*Axis`) called with
    /// its point or direction, in order.
    fn joint(
        &self,
        create: unsafe extern "C" fn(sys::dWorldID, sys::dJointGroupID) -> sys::dJointID,
        (b1, b2): (Body, Body),
        settings: &[(JointSetter, Vector)],
    ) -> Joint {
        // SAFETY: valid world and bodies of this world; `create` makes a joint of the type
        // whose setters `settings` holds.
        unsafe {
            let j = create(self.id, std::ptr::null_mut());
            sys::dJointAttach(j, b1.0, b2.0);
            for (set, v) in settings {
                set(j, v.x, v.y, v.z);
            }
            Joint(j)
        }
    }
}

/// An ODE setter of one of a joint's anchors or axes (`dJointSetHingeAnchor`, ...).
type JointSetter = unsafe extern "C" fn(sys::dJointID, sys::dReal, sys::dReal, sys::dReal);

impl Drop for World {
    fn drop(&mut self) {
        // SAFETY: we own the world (its bodies and joints go with it) and its threading
        // implementation, which is detached before it is freed.
        unsafe {
            sys::dWorldSetStepThreadingImplementation(
                self.id,
                std::ptr::null(),
                std::ptr::null_mut(),
            );
            sys::dWorldDestroy(self.id);
            sys::dThreadingFreeImplementation(self.threading);
        }
    }
}

impl Body {
    pub(crate) fn set_position(self, p: Point) {
        // SAFETY: valid body (see module doc).
        unsafe { sys::dBodySetPosition(self.0, p.x, p.y, p.z) };
    }
    pub(crate) fn set_rotation(self, r: &Rotation) {
        let m = rotation_to_ode(r);
        // SAFETY: valid body; m has the 12 doubles of a dMatrix3.
        unsafe { sys::dBodySetRotation(self.0, m.as_ptr()) };
    }
    /// Sets a mass whose centre is the body origin and whose inertia (body frame) is `i`
    /// (row-major 3x3 as xx, yy, zz, xy, xz, yz).
    pub(crate) fn set_mass(self, m: f64, i: [f64; 6]) {
        let mut mass = sys::dMass::default();
        // SAFETY: valid body; dMassSetParameters fills the struct we own.
        unsafe {
            sys::dMassSetParameters(
                &mut mass, m, 0.0, 0.0, 0.0, i[0], i[1], i[2], i[3], i[4], i[5],
            );
            sys::dBodySetMass(self.0, &mass);
        }
    }
    /// The body's mass (kg), read back from ODE.
    pub(crate) fn mass(self) -> f64 {
        let mut mass = sys::dMass::default();
        // SAFETY: valid body, out-struct we own.
        unsafe { sys::dBodyGetMass(self.0, &mut mass) };
        mass.mass
    }
    pub(crate) fn position(self) -> Point {
        // SAFETY: ODE returns a pointer to 3 (4) doubles owned by the body.
        Point::from(unsafe { read3(sys::dBodyGetPosition(self.0)) })
    }
    pub(crate) fn linear_vel(self) -> Vector {
        // SAFETY: as above.
        Vector::from(unsafe { read3(sys::dBodyGetLinearVel(self.0)) })
    }
    pub(crate) fn angular_vel(self) -> Vector {
        // SAFETY: as above.
        Vector::from(unsafe { read3(sys::dBodyGetAngularVel(self.0)) })
    }
    pub(crate) fn set_linear_vel(self, v: Vector) {
        // SAFETY: valid body.
        unsafe { sys::dBodySetLinearVel(self.0, v.x, v.y, v.z) };
    }
    pub(crate) fn set_angular_vel(self, w: Vector) {
        // SAFETY: valid body.
        unsafe { sys::dBodySetAngularVel(self.0, w.x, w.y, w.z) };
    }
    /// Makes the body kinematic (`true`: infinite mass, moved only by its set velocity and
    /// pose, unaffected by forces and joints) or dynamic again (`false`: its mass restored).
    pub(crate) fn set_kinematic(self, on: bool) {
        // SAFETY: valid body; ODE keeps the body's mass record while it is kinematic and
        // dBodySetDynamic restores it.
        unsafe {
            if on {
                sys::dBodySetKinematic(self.0);
            } else {
                sys::dBodySetDynamic(self.0);
            }
        }
    }
    pub(crate) fn is_kinematic(self) -> bool {
        // SAFETY: valid body.
        unsafe { sys::dBodyIsKinematic(self.0) != 0 }
    }
    /// The body-to-world rotation as ODE stores it next to the matrix: a unit quaternion
    /// (ODE's `[w, x, y, z]`).
    pub(crate) fn quaternion(self) -> Orientation {
        // SAFETY: valid body (see module doc); ODE returns a pointer to the body's 4-double
        // dQuaternion, read at once (no ODE call in between can move or free it).
        let [w, x, y, z] = unsafe {
            let q = sys::dBodyGetQuaternion(self.0);
            [*q, *q.add(1), *q.add(2), *q.add(3)]
        };
        // ODE keeps it normalised (dNormalize4 after every update).
        Orientation::new_unchecked(Quaternion::new(w, x, y, z))
    }
    /// `v` (body frame) in the world frame, as ODE itself computes it
    /// (`dBodyVectorToWorld`): the reference for the conversions' tests.
    #[cfg(test)]
    pub(crate) fn vector_to_world(self, v: Vector) -> Vector {
        let mut out = [0.0; 4];
        // SAFETY: valid body; ODE writes a dVector3 (4 doubles) into `out`.
        unsafe { sys::dBodyVectorToWorld(self.0, v.x, v.y, v.z, out.as_mut_ptr()) };
        Vector::new(out[0], out[1], out[2])
    }

    /// The body-to-world rotation matrix as ODE stores it (`dBodyGetRotation`).
    pub(crate) fn rotation(self) -> Rotation {
        let mut r = [0.0; 12];
        // SAFETY: ODE returns a pointer to the body's 12-double dMatrix3.
        unsafe {
            r.copy_from_slice(std::slice::from_raw_parts(
                sys::dBodyGetRotation(self.0),
                12,
            ))
        };
        rotation_from_ode(&r)
    }
}

impl Joint {
    /// Sets a parameter of a hinge.
    pub(crate) fn set_hinge_param(self, param: Param, value: f64) {
        // SAFETY: valid hinge (see module doc).
        unsafe { sys::dJointSetHingeParam(self.0, param.code(Axis::First), value) };
    }
    /// Sets a parameter of one axis of a universal joint.
    pub(crate) fn set_universal_param(self, axis: Axis, param: Param, value: f64) {
        // SAFETY: valid universal joint (see module doc).
        unsafe { sys::dJointSetUniversalParam(self.0, param.code(axis), value) };
    }
    pub(crate) fn hinge_angle(self) -> f64 {
        // SAFETY: valid hinge.
        unsafe { sys::dJointGetHingeAngle(self.0) }
    }
    pub(crate) fn hinge_rate(self) -> f64 {
        // SAFETY: valid hinge.
        unsafe { sys::dJointGetHingeAngleRate(self.0) }
    }
    pub(crate) fn add_hinge_torque(self, t: f64) {
        // SAFETY: valid hinge.
        unsafe { sys::dJointAddHingeTorque(self.0, t) };
    }
    pub(crate) fn universal_angles(self) -> (f64, f64) {
        let (mut a, mut b) = (0.0, 0.0);
        // SAFETY: valid universal joint; out-pointers to our locals.
        unsafe { sys::dJointGetUniversalAngles(self.0, &mut a, &mut b) };
        (a, b)
    }
}

/// A joint parameter (ODE's `dParam*`).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Param {
    /// Low stop angle (rad).
    LoStop,
    /// High stop angle (rad).
    HiStop,
    /// Motor target velocity (rad/s).
    Vel,
    /// Largest motor torque (N m).
    FMax,
    /// ERP of the stops.
    StopErp,
    /// CFM of the stops.
    StopCfm,
}

/// Which axis of a joint a parameter is for.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Axis {
    /// A hinge's only axis, a universal joint's axis 1.
    First,
    /// A universal joint's axis 2.
    Second,
}

impl Param {
    /// ODE's parameter number (bindgen makes the enum constants `c_uint`).
    fn code(self, axis: Axis) -> c_int {
        let base = match self {
            Param::LoStop => sys::dParamLoStop,
            Param::HiStop => sys::dParamHiStop,
            Param::Vel => sys::dParamVel,
            Param::FMax => sys::dParamFMax,
            Param::StopErp => sys::dParamStopERP,
            Param::StopCfm => sys::dParamStopCFM,
        };
        let group = match axis {
            Axis::First => 0,
            Axis::Second => sys::dParamGroup,
        };
        (base + group) as c_int
    }
}

/// An owned collision geometry (destroyed on drop).
pub(crate) struct Geom {
    pub(crate) id: sys::dGeomID,
}

impl Geom {
    /// The infinite plane z = 0 (normal +z).
    pub(crate) fn plane_z0() -> Geom {
        ensure_thread();
        // SAFETY: a geom outside any space.
        Geom {
            id: unsafe { sys::dCreatePlane(std::ptr::null_mut(), 0.0, 0.0, 1.0, 0.0) },
        }
    }
    pub(crate) fn sphere(radius: f64) -> Geom {
        // SAFETY: a geom outside any space.
        Geom {
            id: unsafe { sys::dCreateSphere(std::ptr::null_mut(), radius) },
        }
    }
    /// A box with edge lengths `l` (m).
    pub(crate) fn bx(l: Vector) -> Geom {
        // SAFETY: a geom outside any space.
        Geom {
            id: unsafe { sys::dCreateBox(std::ptr::null_mut(), l.x, l.y, l.z) },
        }
    }
    /// A ray from `origin` along the unit `dir`, `length` long (for tests and probes).
    #[cfg(test)]
    pub(crate) fn ray(origin: Point, dir: Vector, length: f64) -> Geom {
        ensure_thread();
        // SAFETY: a geom outside any space.
        unsafe {
            let id = sys::dCreateRay(std::ptr::null_mut(), length);
            sys::dGeomRaySet(id, origin.x, origin.y, origin.z, dir.x, dir.y, dir.z);
            Geom { id }
        }
    }

    /// Attaches to a body with an offset (body coordinates).
    pub(crate) fn attach(&self, b: Body, offset: Vector) {
        // SAFETY: valid geom and body; the body outlives the attachment (see module doc).
        unsafe {
            sys::dGeomSetBody(self.id, b.0);
            sys::dGeomSetOffsetPosition(self.id, offset.x, offset.y, offset.z);
        }
    }

    /// The geom's world position (its body's pose applied to its offset).
    pub(crate) fn position(&self) -> Point {
        // SAFETY: valid geom; ODE returns a pointer to its 3 (4) doubles.
        Point::from(unsafe { read3(sys::dGeomGetPosition(self.id)) })
    }
}

impl Drop for Geom {
    fn drop(&mut self) {
        if self.id.is_null() {
            return;
        }
        // SAFETY: we own the geom; it is in no space.
        unsafe { sys::dGeomDestroy(self.id) };
    }
}

/// A triangle mesh geom with its ODE mesh data and the buffers that data points into.
pub(crate) struct TriMesh {
    // Field order is drop order: the geom, then the mesh data, then the buffers it reads.
    pub(crate) geom: Geom,
    _data: TriMeshData,
    _vertices: Vec<f64>,
    _indices: Vec<u32>,
}

struct TriMeshData(sys::dTriMeshDataID);

impl Drop for TriMesh {
    fn drop(&mut self) {
        // The geom and data fields are dropped right after this, under the lock.
        let _guard = trimesh_lock();
        // SAFETY: we own the geom; it is in no space. Replacing it with a null handle makes
        // the field's own drop a no-op.
        unsafe { sys::dGeomDestroy(self.geom.id) };
        self.geom.id = std::ptr::null_mut();
        // SAFETY: we own the data and its geom is gone.
        unsafe { sys::dGeomTriMeshDataDestroy(self._data.0) };
        self._data.0 = std::ptr::null_mut();
    }
}

impl Drop for TriMeshData {
    fn drop(&mut self) {
        if self.0.is_null() {
            return;
        }
        // SAFETY: we own the data; its geom was destroyed first (field order).
        unsafe { sys::dGeomTriMeshDataDestroy(self.0) };
    }
}

impl TriMesh {
    /// Builds a static mesh of `mesh`'s triangles (counter-clockwise seen from above, so
    /// normals point up).
    pub(crate) fn new(mesh: geometry::TriangleMesh) -> TriMesh {
        ensure_thread();
        let (vertices, indices) = mesh.into_buffers();
        let _guard = trimesh_lock();
        // SAFETY: ODE keeps pointers into the two Vecs, which live in the returned struct and
        // are never resized; strides match the element layout.
        unsafe {
            let data = sys::dGeomTriMeshDataCreate();
            sys::dGeomTriMeshDataBuildDouble(
                data,
                vertices.as_ptr().cast(),
                (3 * std::mem::size_of::<f64>()) as c_int,
                (vertices.len() / 3) as c_int,
                indices.as_ptr().cast(),
                indices.len() as c_int,
                (3 * std::mem::size_of::<u32>()) as c_int,
            );
            let id = sys::dCreateTriMesh(std::ptr::null_mut(), data, None, None, None);
            TriMesh {
                geom: Geom { id },
                _data: TriMeshData(data),
                _vertices: vertices,
                _indices: indices,
            }
        }
    }

    /// The triangles of the buffers ODE was given (double precision, as built).
    #[cfg(test)]
    pub(crate) fn given_triangles(&self) -> Vec<[Point; 3]> {
        let v = |k: u32| {
            let i = 3 * k as usize;
            Point::new(
                self._vertices[i],
                self._vertices[i + 1],
                self._vertices[i + 2],
            )
        };
        self._indices
            .chunks(3)
            .map(|t| [v(t[0]), v(t[1]), v(t[2])])
            .collect()
    }

    /// The triangles as ODE's collider reports them (`dGeomTriMeshGetTriangle`, world
    /// coordinates; OPCODE works in single precision, so each coordinate comes back rounded
    /// to an `f32`).
    #[cfg(test)]
    pub(crate) fn triangles(&self) -> Vec<[Point; 3]> {
        let _guard = trimesh_lock();
        // SAFETY: a valid trimesh geom; each call writes three dVector3 we own.
        unsafe {
            let n = sys::dGeomTriMeshGetTriangleCount(self.geom.id);
            (0..n)
                .map(|i| {
                    let mut v = [[0.0; 4]; 3];
                    let [a, b, c] = &mut v;
                    sys::dGeomTriMeshGetTriangle(self.geom.id, i, a, b, c);
                    v.map(|p| Point::new(p[0], p[1], p[2]))
                })
                .collect()
        }
    }
}

/// A joint group for the contacts of one step, emptied after each step.
pub(crate) struct JointGroup(pub(crate) sys::dJointGroupID);

impl JointGroup {
    pub(crate) fn new() -> JointGroup {
        // SAFETY: plain creation.
        JointGroup(unsafe { sys::dJointGroupCreate(0) })
    }
    pub(crate) fn empty(&self) {
        // SAFETY: valid group.
        unsafe { sys::dJointGroupEmpty(self.0) };
    }
}

impl Drop for JointGroup {
    fn drop(&mut self) {
        // SAFETY: we own the group; its world is dropped after it (field order in the plant).
        unsafe { sys::dJointGroupDestroy(self.0) };
    }
}

/// Scratch for the contact points of one pair of geoms (`dCollide`'s output) and how many
/// the last collision wrote.
pub(crate) struct ContactBuffer {
    records: Vec<sys::dContact>,
    count: usize,
}

impl ContactBuffer {
    /// Room for `n` contact points.
    pub(crate) fn new(n: usize) -> ContactBuffer {
        ContactBuffer {
            records: vec![sys::dContact::default(); n],
            count: 0,
        }
    }

    /// Collides `a` with `b`, keeping at most the buffer's size of contact points; returns
    /// how many. A triangle mesh's collision takes the process's trimesh lock inside libode
    /// (see [`TRIMESH_LOCK`]).
    pub(crate) fn collide(&mut self, a: &Geom, b: &Geom) -> usize {
        let out = &mut self.records;
        self.count = 0;
        if out.is_empty() {
            return 0;
        }
        // SAFETY: the contact buffer holds out.len() dContact records; ODE writes the
        // dContactGeom at the start of each record, `skip` bytes apart (see design doc
        // section 8).
        let n = unsafe {
            sys::dCollide(
                a.id,
                b.id,
                out.len() as c_int,
                &mut out[0].geom,
                std::mem::size_of::<sys::dContact>() as c_int,
            )
        };
        self.count = n.max(0) as usize;
        self.count
    }

    /// Penetration depth of contact `k` (for a ray: the distance along it).
    #[cfg(test)]
    pub(crate) fn depth(&self, k: usize) -> f64 {
        self.records[k].geom.depth
    }
}

/// Friction and softness of the ground contacts.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ContactSurface {
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Contact ERP.
    pub soft_erp: f64,
    /// Contact CFM.
    pub soft_cfm: f64,
}

/// The forces of up to a fixed number of contact joints, read back after a step, each with a
/// tag saying whose contact it was.
pub(crate) struct ContactForces {
    /// Never moved or resized: ODE writes into these records during the step.
    slots: Box<[sys::dJointFeedback]>,
    tags: Vec<usize>,
}

impl ContactForces {
    /// Room for `capacity` contact joints' forces.
    pub(crate) fn new(capacity: usize) -> ContactForces {
        ContactForces {
            slots: vec![sys::dJointFeedback::default(); capacity].into_boxed_slice(),
            tags: Vec::with_capacity(capacity),
        }
    }

    /// Forgets the last step's contacts (call once their joint group is emptied).
    pub(crate) fn clear(&mut self) {
        self.tags.clear();
    }

    /// Each recorded contact's tag and the force (N, world) it applied to its body.
    pub(crate) fn forces(&self) -> impl Iterator<Item = (usize, Vector)> + '_ {
        self.tags
            .iter()
            .zip(self.slots.iter())
            .map(|(&tag, fb)| (tag, Vector::new(fb.f1[0], fb.f1[1], fb.f1[2])))
    }
}

impl JointGroup {
    /// Turns the contact points of `contacts`' last collision into contact joints (with
    /// `surface`) between `body` and the static ground, and has ODE record the forces of as
    /// many of them as `forces` has room for, tagged `tag`. The joints live until
    /// [`Self::empty`].
    pub(crate) fn add_contacts(
        &self,
        world: &World,
        contacts: &mut ContactBuffer,
        body: Body,
        surface: &ContactSurface,
        forces: &mut ContactForces,
        tag: usize,
    ) {
        let n = contacts.count;
        for c in contacts.records[..n].iter_mut() {
            c.surface.mode =
                (sys::dContactApprox1 | sys::dContactSoftERP | sys::dContactSoftCFM) as i32;
            c.surface.mu = surface.mu;
            c.surface.soft_erp = surface.soft_erp;
            c.surface.soft_cfm = surface.soft_cfm;
            // SAFETY: world, group and body are alive; the contact record was initialised by
            // dCollide; the feedback slot is boxed (never moved or resized) and outlives the
            // joint, which goes when the group is emptied, before the slots are reused.
            unsafe {
                let j = sys::dJointCreateContact(world.id, self.0, c);
                sys::dJointAttach(j, body.0, std::ptr::null_mut());
                let k = forces.tags.len();
                if k < forces.slots.len() {
                    sys::dJointSetFeedback(j, &mut forces.slots[k]);
                    forces.tags.push(tag);
                }
            }
        }
    }
}

/// ODE's `dMakeRandomVector`: fills `v` with uniform values in [-a, a] drawn inside libode
/// through its `dRand*` calls (see [`crate::rng::interposition_active`]).
pub(crate) fn make_random_vector(v: &mut [f64], a: f64) {
    // SAFETY: v holds v.len() doubles, the count passed.
    unsafe { sys::dMakeRandomVector(v.as_mut_ptr(), v.len() as c_int, a) };
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::rotation_from_roll_pitch_yaw;

    #[test]
    fn odes_messages_are_recorded_for_the_plant_on_this_thread() {
        ensure_thread();
        let _ = take_ode_report();
        // SAFETY: ODE's variadic dMessage with a format and its one argument.
        unsafe { sys::dMessage(3, c"test %d (%s)".as_ptr(), 42 as c_int, c"x".as_ptr()) };
        assert_eq!(
            take_ode_report().as_deref(),
            Some("ODE message 3: test 42 (x)")
        );
        assert_eq!(take_ode_report(), None);
        // Another thread's messages are its own.
        std::thread::spawn(|| {
            ensure_thread();
            // SAFETY: as above.
            unsafe { sys::dMessage(4, c"elsewhere".as_ptr()) };
        })
        .join()
        .unwrap();
        assert_eq!(take_ode_report(), None);
    }

    #[test]
    fn a_copy_of_this_crate_answers_the_query_and_a_foreign_handler_does_not() {
        assert!(installed_copy_answers(Some(on_message)));
        assert!(!installed_copy_answers(None));
        unsafe extern "C" fn foreign(_: c_int, msg: *const c_char, _: VaList) {
            // SAFETY: the query's NUL-terminated text.
            let text = unsafe { std::ffi::CStr::from_ptr(msg) };
            assert_eq!(text, QUERY);
        }
        assert!(!installed_copy_answers(Some(foreign)));
    }

    /// ODE ends the process after `dDebug` (its contract): the handler's message, naming the
    /// problem, reaches stderr first. Run in a child process (this test binary again).
    #[test]
    fn an_internal_error_of_ode_is_reported_before_ode_ends_the_process() {
        const CHILD: &str = "PHYSICS_ODE_TEST_CALL_DDEBUG";
        if std::env::var_os(CHILD).is_some() {
            ensure_thread();
            // SAFETY: ODE's variadic dDebug; it does not return.
            unsafe { sys::dDebug(7, c"boom %d".as_ptr(), 3 as c_int) };
        }
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "ode::tests::an_internal_error_of_ode_is_reported_before_ode_ends_the_process",
                "--nocapture",
            ])
            .env(CHILD, "1")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{stderr}");
        assert!(
            stderr.contains("physics-ode: ODE internal error 7: boom 3. ODE ends the process"),
            "{stderr}"
        );
    }

    /// ODE's own verdict on the conversions: a rotation handed to ODE and read back is the
    /// same rotation (to ODE's renormalisation through its quaternion), it turns vectors as
    /// ODE's `dBodyVectorToWorld` does, and ODE's quaternion is the same rotation.
    #[test]
    fn rotations_cross_the_ffi_edge_unchanged() {
        let world = World::new(9.81, 0.2, 1e-5, 20, 1.3);
        let body = world.body();
        for rpy in [
            Vector::new(0.0, 0.0, 0.0),
            Vector::new(0.3, -0.2, 1.1),
            Vector::new(-1.2, 0.7, -2.9),
        ] {
            let r = rotation_from_roll_pitch_yaw(&rpy);
            assert_eq!(rotation_from_ode(&rotation_to_ode(&r)), r);
            body.set_rotation(&r);
            let back = body.rotation();
            assert!((back.matrix() - r.matrix()).abs().max() < 1e-15, "{rpy:?}");
            for v in [Vector::x(), Vector::y(), Vector::new(0.3, -1.0, 2.0)] {
                assert!((body.vector_to_world(v) - back * v).norm() < 1e-15);
            }
            let q = body.quaternion().to_rotation_matrix();
            assert!((q.matrix() - back.matrix()).abs().max() < 1e-15);
        }
    }
}
