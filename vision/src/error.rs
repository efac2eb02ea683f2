//! The one error type of the crate.

use thiserror::Error;

/// Everything that can go wrong in `vision`. Each message names the offending
/// value and says what a valid one looks like, so a bad config is fixable from
/// the message alone.
#[derive(Debug, Error)]
pub enum VisionError {
    /// The image size is zero, too small for the flow pyramid, or too large.
    #[error(
        "camera resolution {width}x{height} is invalid: width and height must each be in \
         {min}..={max} pixels (the default is 64x48)"
    )]
    InvalidResolution {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// Smallest accepted side.
        min: u32,
        /// Largest accepted side.
        max: u32,
    },

    /// The number of image parts K is not a perfect square, or gives parts too
    /// small to carry a flow estimate.
    #[error(
        "flow parts K = {parts} is invalid: K must be a perfect square n*n (1, 4, 9, ...) \
         with n <= {max_side} for a {width}x{height} image (each part at least {min_part} pixels wide and high)"
    )]
    InvalidParts {
        /// Requested K.
        parts: u32,
        /// Largest accepted n for this image.
        max_side: u32,
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
        /// Smallest accepted part side in pixels.
        min_part: u32,
    },

    /// A scalar field of a spec is out of its range (or not finite).
    #[error("{field} = {value} is invalid: {expected}")]
    InvalidParameter {
        /// Name of the field, as spelled in the serialized spec.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What a valid value looks like.
        expected: &'static str,
    },

    /// The camera centre is at or below the terrain surface, so every ray
    /// would start inside the ground.
    #[error(
        "camera is below the terrain: camera centre at z = {camera_z:.4} m but the ground at \
         (x = {x:.3}, y = {y:.3}) is at z = {ground_z:.4} m; raise the trunk pose or the camera mount offset"
    )]
    CameraBelowTerrain {
        /// World x of the camera centre.
        x: f64,
        /// World y of the camera centre.
        y: f64,
        /// World z of the camera centre.
        camera_z: f64,
        /// Terrain height under the camera centre.
        ground_z: f64,
    },

    /// The trunk pose has a non-finite entry or a rotation that is not
    /// orthonormal.
    #[error("trunk pose is invalid: {reason}")]
    InvalidPose {
        /// What is wrong with it.
        reason: String,
    },

    /// A terrain description is malformed.
    #[error(transparent)]
    InvalidTerrain(#[from] geometry::SurfaceError),

    /// Two images (or an image and a flow buffer) of different sizes were
    /// combined.
    #[error("image size mismatch: expected {expected_w}x{expected_h}, got {got_w}x{got_h}")]
    SizeMismatch {
        /// Expected width.
        expected_w: usize,
        /// Expected height.
        expected_h: usize,
        /// Actual width.
        got_w: usize,
        /// Actual height.
        got_h: usize,
    },

    /// Writing a PNG (or another dump file) failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file that could not be written.
        path: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },

    /// The PNG encoder rejected the data.
    #[error("cannot encode PNG {path}: {source}")]
    Png {
        /// The file being written.
        path: String,
        /// The encoder's error.
        #[source]
        source: png::EncodingError,
    },
}

/// `Ok` if `ok` holds and `value` is finite, else [`VisionError::InvalidParameter`] naming
/// `field` and what a valid value looks like: the check every spec's `validate` is made of.
pub(crate) fn check_param(
    field: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), VisionError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(VisionError::InvalidParameter {
            field,
            value,
            expected,
        })
    }
}
