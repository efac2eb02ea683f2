//! A thin safe layer over the raw ODE bindings: process and thread initialisation, and RAII
//! owners for worlds, joint groups, geoms and triangle meshes.
//!
//! Ownership model (why handles are `Copy`): ODE destroys a world's bodies and joints with the
//! world, so [`Body`] and [`Joint`] are plain handles whose validity is tied to the [`World`]
//! that made them. They are crate-private and always stored next to their world inside the
//! plant, which drops geoms, meshes and joint groups before the world (field order). Geoms and
//! triangle meshes are real owners ([`Geom`], [`TriMesh`]) and destroy themselves; a trimesh
//! keeps its vertex and index buffers alive as long as ODE may read them.

use crate::math::Vec3;
use crate::sys;
use std::os::raw::c_int;
use std::sync::{Mutex, Once};

/// Serialises every trimesh operation of the process.
///
/// Debian's ODE 0.16 is built without `ODE_EXT_mt_collisions` (see `dGetConfiguration()`):
/// the trimesh colliders keep their working memory in ONE process-wide cache, whatever
/// per-thread data is allocated. Two plants colliding with their own meshes in parallel
/// threads then race on it (observed: bit-different trajectories on height maps only). Plane
/// collisions are stateless and need no lock.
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
        // SAFETY: called exactly once per process, before any other ODE call.
        unsafe { sys::dInitODE2(0) };
        // ODE's error/debug handlers print and abort; we keep ODE's defaults: our own checks
        // (NaN and explosion detection) run before ODE could get into such states.
    });
    THREAD.with(|_| {});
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

unsafe fn read3(p: *const f64) -> Vec3 {
    [*p, *p.add(1), *p.add(2)]
}

impl World {
    /// A world with gravity `g` along -z, global ERP/CFM, and QuickStep iterations.
    pub(crate) fn new(g: f64, erp: f64, cfm: f64, iterations: u32) -> World {
        ensure_thread();
        // SAFETY: plain ODE calls on a world we just created.
        unsafe {
            let id = sys::dWorldCreate();
            sys::dWorldSetGravity(id, 0.0, 0.0, -g);
            sys::dWorldSetERP(id, erp);
            sys::dWorldSetCFM(id, cfm);
            sys::dWorldSetQuickStepNumIterations(id, iterations as c_int);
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

    pub(crate) fn hinge(&self, b1: Body, b2: Body, anchor: Vec3, axis: Vec3) -> Joint {
        // SAFETY: valid world and bodies of this world.
        unsafe {
            let j = sys::dJointCreateHinge(self.id, std::ptr::null_mut());
            sys::dJointAttach(j, b1.0, b2.0);
            sys::dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
            sys::dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
            Joint(j)
        }
    }

    pub(crate) fn universal(
        &self,
        b1: Body,
        b2: Body,
        anchor: Vec3,
        axis1: Vec3,
        axis2: Vec3,
    ) -> Joint {
        // SAFETY: valid world and bodies of this world.
        unsafe {
            let j = sys::dJointCreateUniversal(self.id, std::ptr::null_mut());
            sys::dJointAttach(j, b1.0, b2.0);
            sys::dJointSetUniversalAnchor(j, anchor[0], anchor[1], anchor[2]);
            sys::dJointSetUniversalAxis1(j, axis1[0], axis1[1], axis1[2]);
            sys::dJointSetUniversalAxis2(j, axis2[0], axis2[1], axis2[2]);
            Joint(j)
        }
    }

    /// A massless rod between two anchor points (ODE's "DBall": constant distance).
    pub(crate) fn rod(&self, b1: Body, b2: Body, a1: Vec3, a2: Vec3) -> Joint {
        // SAFETY: valid world and bodies of this world.
        unsafe {
            let j = sys::dJointCreateDBall(self.id, std::ptr::null_mut());
            sys::dJointAttach(j, b1.0, b2.0);
            sys::dJointSetDBallAnchor1(j, a1[0], a1[1], a1[2]);
            sys::dJointSetDBallAnchor2(j, a2[0], a2[1], a2[2]);
            Joint(j)
        }
    }
}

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
    pub(crate) fn set_position(self, p: Vec3) {
        // SAFETY: valid body (see module doc).
        unsafe { sys::dBodySetPosition(self.0, p[0], p[1], p[2]) };
    }
    pub(crate) fn set_rotation(self, r: &[f64; 12]) {
        // SAFETY: valid body; r has the 12 doubles of a dMatrix3.
        unsafe { sys::dBodySetRotation(self.0, r.as_ptr()) };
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
    pub(crate) fn position(self) -> Vec3 {
        // SAFETY: ODE returns a pointer to 3 (4) doubles owned by the body.
        unsafe { read3(sys::dBodyGetPosition(self.0)) }
    }
    pub(crate) fn linear_vel(self) -> Vec3 {
        // SAFETY: as above.
        unsafe { read3(sys::dBodyGetLinearVel(self.0)) }
    }
    pub(crate) fn angular_vel(self) -> Vec3 {
        // SAFETY: as above.
        unsafe { read3(sys::dBodyGetAngularVel(self.0)) }
    }
    pub(crate) fn set_linear_vel(self, v: Vec3) {
        // SAFETY: valid body.
        unsafe { sys::dBodySetLinearVel(self.0, v[0], v[1], v[2]) };
    }
    pub(crate) fn set_angular_vel(self, w: Vec3) {
        // SAFETY: valid body.
        unsafe { sys::dBodySetAngularVel(self.0, w[0], w[1], w[2]) };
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
    /// The body-to-world rotation as ODE stores it: a unit quaternion `[w, x, y, z]`.
    pub(crate) fn quaternion(self) -> [f64; 4] {
        // SAFETY: valid body (see module doc); ODE returns a pointer to the body's 4-double
        // dQuaternion, read at once (no ODE call in between can move or free it).
        unsafe {
            let q = sys::dBodyGetQuaternion(self.0);
            [*q, *q.add(1), *q.add(2), *q.add(3)]
        }
    }
    pub(crate) fn rotation(self) -> [f64; 12] {
        let mut r = [0.0; 12];
        // SAFETY: ODE returns a pointer to the body's 12-double dMatrix3.
        unsafe {
            r.copy_from_slice(std::slice::from_raw_parts(
                sys::dBodyGetRotation(self.0),
                12,
            ))
        };
        r
    }
}

impl Joint {
    pub(crate) fn set_param(self, kind: JointKind, param: u32, value: f64) {
        // SAFETY: valid joint of the stated kind.
        unsafe {
            match kind {
                JointKind::Hinge => sys::dJointSetHingeParam(self.0, param as c_int, value),
                JointKind::Universal => sys::dJointSetUniversalParam(self.0, param as c_int, value),
            }
        }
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

/// Which parameter setter a joint takes.
#[derive(Clone, Copy, Debug)]
pub(crate) enum JointKind {
    Hinge,
    Universal,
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
    pub(crate) fn bx(l: Vec3) -> Geom {
        // SAFETY: a geom outside any space.
        Geom {
            id: unsafe { sys::dCreateBox(std::ptr::null_mut(), l[0], l[1], l[2]) },
        }
    }
    /// A ray from `origin` along the unit `dir`, `length` long (for tests and probes).
    #[allow(dead_code)]
    pub(crate) fn ray(origin: Vec3, dir: Vec3, length: f64) -> Geom {
        ensure_thread();
        // SAFETY: a geom outside any space.
        unsafe {
            let id = sys::dCreateRay(std::ptr::null_mut(), length);
            sys::dGeomRaySet(id, origin[0], origin[1], origin[2], dir[0], dir[1], dir[2]);
            Geom { id }
        }
    }

    /// Attaches to a body with an offset (body coordinates).
    pub(crate) fn attach(&self, b: Body, offset: Vec3) {
        // SAFETY: valid geom and body; the body outlives the attachment (see module doc).
        unsafe {
            sys::dGeomSetBody(self.id, b.0);
            sys::dGeomSetOffsetPosition(self.id, offset[0], offset[1], offset[2]);
        }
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
    /// Builds a static mesh from vertices (x, y, z triples) and triangles (counter-clockwise
    /// seen from above, so normals point up).
    pub(crate) fn new(vertices: Vec<f64>, indices: Vec<u32>) -> TriMesh {
        ensure_thread();
        assert!(vertices.len() % 3 == 0 && indices.len() % 3 == 0);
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

/// Collides two geoms, writing at most `out.len()` contact points; returns how many.
/// `b_is_mesh` must say whether `b` is a triangle mesh (then the trimesh lock is taken).
pub(crate) fn collide(
    a: &Geom,
    b: sys::dGeomID,
    b_is_mesh: bool,
    out: &mut [sys::dContact],
) -> usize {
    if out.is_empty() {
        return 0;
    }
    let _guard = b_is_mesh.then(trimesh_lock);
    // SAFETY: the contact buffer holds out.len() dContact records; ODE writes the dContactGeom
    // at the start of each record, `skip` bytes apart (see design doc section 8).
    let n = unsafe {
        sys::dCollide(
            a.id,
            b,
            out.len() as c_int,
            &mut out[0].geom,
            std::mem::size_of::<sys::dContact>() as c_int,
        )
    };
    n.max(0) as usize
}
