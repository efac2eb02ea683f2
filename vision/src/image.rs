//! Plain image buffers: grayscale frames and dense flow fields.

use crate::VisionError;

/// A grayscale image, row-major (`data[y * width + x]`, row 0 at the top),
/// intensities in [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Pixel intensities, `width * height` of them.
    pub data: Vec<f32>,
}

impl Image {
    /// A black image.
    pub fn new(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            data: vec![0.0; width * height],
        }
    }

    /// An image whose pixel (x, y) is `f(x, y)`.
    pub fn from_fn(width: usize, height: usize, mut f: impl FnMut(usize, usize) -> f32) -> Self {
        let mut data = Vec::with_capacity(width * height);
        for y in 0..height {
            for x in 0..width {
                data.push(f(x, y));
            }
        }
        Self {
            width,
            height,
            data,
        }
    }

    /// Pixel (x, y).
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> f32 {
        self.data[y * self.width + x]
    }

    /// Intensities as 8-bit values (0..=255, rounded), for PNG files and
    /// third-party tools.
    pub fn to_u8(&self) -> Vec<u8> {
        self.data
            .iter()
            .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect()
    }

    /// Errors unless `other` has the same size.
    pub fn check_same_size(&self, width: usize, height: usize) -> Result<(), VisionError> {
        if self.width == width && self.height == height {
            Ok(())
        } else {
            Err(VisionError::SizeMismatch {
                expected_w: width,
                expected_h: height,
                got_w: self.width,
                got_h: self.height,
            })
        }
    }
}

/// A dense flow field: `u` (image x, to the right) and `v` (image y, down)
/// displacement in pixels from the earlier frame to the later one, per pixel
/// of the earlier frame.
#[derive(Debug, Clone, PartialEq)]
pub struct FlowField {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Horizontal displacement, pixels (positive to the right).
    pub u: Vec<f32>,
    /// Vertical displacement, pixels (positive downward).
    pub v: Vec<f32>,
}

impl FlowField {
    /// An all-zero field.
    pub fn zeros(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            u: vec![0.0; width * height],
            v: vec![0.0; width * height],
        }
    }
}
