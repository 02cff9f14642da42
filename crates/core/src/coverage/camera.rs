//! A mapping camera's survey geometry, computed as QGroundControl's `CameraCalc` computes it
//! (`_recalcTriggerDistance`, read in QGC's source; docs/coverage.md has the worked comparison):
//!
//! - ground sample distance GSD (cm/px) = AGL × sensor width × 100 ÷ (image width × focal length),
//!   in either orientation (QGC uses the sensor and image widths for both);
//! - the AGL for a GSD is the inverse: image width × GSD × focal length ÷ (sensor width × 100);
//! - footprint: landscape, side = image width × GSD ÷ 100 and front = image height × GSD ÷ 100;
//!   portrait swaps them;
//! - line spacing = side footprint × (1 − side overlap); trigger distance = front footprint ×
//!   (1 − front overlap).
//!
//! A survey flies its lines as a coverage mission whose swath is the side footprint and whose
//! overlap is the side overlap, so the line spacing is the same number.

/// A camera body and lens, and how it is mounted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Sensor width (mm), along the image's width.
    pub sensor_width_mm: f64,
    /// Sensor height (mm).
    pub sensor_height_mm: f64,
    /// Image width (px).
    pub image_width_px: f64,
    /// Image height (px).
    pub image_height_px: f64,
    /// Focal length (mm).
    pub focal_length_mm: f64,
    /// Landscape: the image's width across the flight line; portrait: along it.
    pub landscape: bool,
}

impl Camera {
    /// GSD (cm/px) at `agl_m` above the ground.
    pub fn gsd_cm(&self, agl_m: f64) -> f64 {
        agl_m * self.sensor_width_mm * 100.0 / (self.image_width_px * self.focal_length_mm)
    }

    /// Height above the ground (m) that gives `gsd_cm`.
    pub fn agl_m(&self, gsd_cm: f64) -> f64 {
        self.image_width_px * gsd_cm * self.focal_length_mm / (self.sensor_width_mm * 100.0)
    }

    /// Ground footprint `[side, front]` (m) of one image at `gsd_cm`: side across the line,
    /// front along it.
    pub fn footprint_m(&self, gsd_cm: f64) -> [f64; 2] {
        let w = self.image_width_px * gsd_cm / 100.0;
        let h = self.image_height_px * gsd_cm / 100.0;
        if self.landscape {
            [w, h]
        } else {
            [h, w]
        }
    }
}

/// A survey: a camera flown at a height with overlaps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Survey {
    /// The camera.
    pub camera: Camera,
    /// Height above the ground (m).
    pub agl_m: f64,
    /// Overlap of consecutive images along a line, in [0, 1).
    pub front_overlap: f64,
    /// Overlap of neighbouring lines, in [0, 1).
    pub side_overlap: f64,
}

impl Survey {
    /// GSD (cm/px) at the survey's height.
    pub fn gsd_cm(&self) -> f64 {
        self.camera.gsd_cm(self.agl_m)
    }

    /// Footprint `[side, front]` (m) at the survey's height.
    pub fn footprint_m(&self) -> [f64; 2] {
        self.camera.footprint_m(self.gsd_cm())
    }

    /// Distance between neighbouring lines (m).
    pub fn line_spacing_m(&self) -> f64 {
        self.footprint_m()[0] * (1.0 - self.side_overlap)
    }

    /// Distance between consecutive images along a line (m).
    pub fn trigger_distance_m(&self) -> f64 {
        self.footprint_m()[1] * (1.0 - self.front_overlap)
    }

    /// Images taken along an imaging segment of horizontal length `length_m`: one where it starts
    /// (the camera triggers at once when distance triggering is set) and one per trigger distance.
    pub fn images_along(&self, length_m: f64) -> u64 {
        let d = self.trigger_distance_m();
        // Non-negative and far below u64::MAX for any field a request may hold.
        1 + (length_m.max(0.0) / d + 1e-9).floor() as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sony RX100 II (QGC's camera list): 13.2 × 8.8 mm, 5472 × 3648 px, 10.4 mm.
    const RX100: Camera = Camera {
        sensor_width_mm: 13.2,
        sensor_height_mm: 8.8,
        image_width_px: 5472.0,
        image_height_px: 3648.0,
        focal_length_mm: 10.4,
        landscape: true,
    };

    /// MicaSense RedEdge-MX (its spec sheet: 4.8 × 3.6 mm, 1280 × 960 px, 5.4 mm; "8 cm/px at
    /// 120 m").
    const REDEDGE_MX: Camera = Camera {
        sensor_width_mm: 4.8,
        sensor_height_mm: 3.6,
        image_width_px: 1280.0,
        image_height_px: 960.0,
        focal_length_mm: 5.4,
        landscape: true,
    };

    fn near(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-3 * b.abs()
    }

    #[test]
    fn two_real_cameras_give_the_numbers_qgroundcontrols_formulas_give_by_hand() {
        // RX100 II at 2 cm/px, 70 % / 70 %: AGL = 5472 × 2 × 10.4 / (13.2 × 100) = 86.2255 m,
        // footprint 109.44 × 72.96 m, spacing 32.832 m, trigger 21.888 m.
        let s = Survey {
            camera: RX100,
            agl_m: RX100.agl_m(2.0),
            front_overlap: 0.7,
            side_overlap: 0.7,
        };
        assert!(near(s.agl_m, 86.2255), "{}", s.agl_m);
        let [side, front] = s.footprint_m();
        assert!(near(side, 109.44) && near(front, 72.96), "{side} {front}");
        assert!(near(s.line_spacing_m(), 32.832) && near(s.trigger_distance_m(), 21.888));
        // RedEdge-MX at 120 m, 75 % front / 70 % side: GSD = 120 × 4.8 × 100 / (1280 × 5.4)
        // = 8.3333 cm/px, footprint 106.667 × 80 m, spacing 32.0 m, trigger 20.0 m.
        let m = Survey {
            camera: REDEDGE_MX,
            agl_m: 120.0,
            front_overlap: 0.75,
            side_overlap: 0.7,
        };
        assert!(near(m.gsd_cm(), 8.3333), "{}", m.gsd_cm());
        let [side, front] = m.footprint_m();
        assert!(near(side, 106.667) && near(front, 80.0), "{side} {front}");
        assert!(near(m.line_spacing_m(), 32.0) && near(m.trigger_distance_m(), 20.0));
    }

    #[test]
    fn gsd_and_height_are_each_others_inverse_and_linear_in_the_height() {
        let g = RX100.gsd_cm(100.0);
        assert!((g - 100.0 * 13.2 * 100.0 / (5472.0 * 10.4)).abs() < 1e-12);
        assert!((RX100.agl_m(g) - 100.0).abs() < 1e-9);
        assert!((RX100.gsd_cm(50.0) - g / 2.0).abs() < 1e-12);
    }

    #[test]
    fn portrait_swaps_the_footprint_and_the_overlaps_set_spacing_and_trigger_distance() {
        let s = Survey {
            camera: RX100,
            agl_m: RX100.agl_m(2.0),
            front_overlap: 0.75,
            side_overlap: 0.7,
        };
        let [side, front] = s.footprint_m();
        assert!((side - 5472.0 * 0.02).abs() < 1e-9 && (front - 3648.0 * 0.02).abs() < 1e-9);
        assert!((s.line_spacing_m() - side * 0.3).abs() < 1e-9);
        assert!((s.trigger_distance_m() - front * 0.25).abs() < 1e-9);
        let p = Survey {
            camera: Camera {
                landscape: false,
                ..RX100
            },
            ..s
        };
        assert_eq!(p.footprint_m(), [front, side]);
        assert_eq!(
            p.gsd_cm(),
            s.gsd_cm(),
            "the GSD does not depend on the orientation"
        );
    }

    #[test]
    fn a_segment_takes_one_image_where_it_starts_and_one_per_trigger_distance() {
        let s = Survey {
            camera: RX100,
            agl_m: RX100.agl_m(2.0),
            front_overlap: 0.75,
            side_overlap: 0.7,
        };
        let d = s.trigger_distance_m();
        assert_eq!(s.images_along(0.0), 1);
        assert_eq!(s.images_along(d * 0.99), 1);
        assert_eq!(s.images_along(d), 2);
        assert_eq!(s.images_along(10.0 * d + 0.5), 11);
    }
}
