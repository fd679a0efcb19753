//! Views of a scene and the orthographic camera that draws them.
//!
//! Views are named in the object's frame, whose `+y` is up (the frame of the bundled objects
//! and of the paper's bottle): `front` looks along the object's `−z`, `side` along `−x`, `top`
//! down `−y` (with the object's `−z` at the top of the picture) and `iso` from the `(+x, +y,
//! +z)` octant along `−(1, 1, 1)/√3`.

use super::picture::Rect;
use nalgebra::{Isometry3, Point3, Vector3};

/// A named viewing direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// From the `(+x, +y, +z)` octant.
    Iso,
    /// Along `−z`.
    Front,
    /// Along `−x`.
    Side,
    /// Down `−y`.
    Top,
}

impl View {
    /// Every view, in the order of a 2 × 2 sheet (left to right, top to bottom).
    pub const ALL: [View; 4] = [View::Iso, View::Front, View::Side, View::Top];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            View::Iso => "iso",
            View::Front => "front",
            View::Side => "side",
            View::Top => "top",
        }
    }

    /// The view of a name.
    pub fn named(name: &str) -> Option<View> {
        View::ALL.into_iter().find(|v| v.name() == name)
    }

    /// What the view looks along, for captions.
    pub fn direction(self) -> &'static str {
        match self {
            View::Iso => "along -(1,1,1)",
            View::Front => "along -z",
            View::Side => "along -x",
            View::Top => "down -y",
        }
    }

    /// In the object's frame: the unit vector towards the viewer (`back`) and the one that is
    /// up in the picture.
    fn axes(self) -> (Vector3<f64>, Vector3<f64>) {
        match self {
            View::Iso => (Vector3::new(1.0, 1.0, 1.0).normalize(), Vector3::y()),
            View::Front => (Vector3::z(), Vector3::y()),
            View::Side => (Vector3::x(), Vector3::y()),
            View::Top => (Vector3::y(), -Vector3::z()),
        }
    }
}

/// An orthographic camera: scene point `p` goes to pixel
/// `x = cₓ + s (p · r)`, `y = c_y − s (p · u)`, at depth `−p · b` (metres, larger is farther),
/// with `r`, `u`, `b` the picture's right, up and towards-the-viewer directions in the scene
/// (a right-handed frame: `r = u × b`) and `s` pixels per metre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Right in the picture (scene frame, unit).
    pub right: Vector3<f64>,
    /// Up in the picture (scene frame, unit).
    pub up: Vector3<f64>,
    /// Towards the viewer (scene frame, unit).
    pub back: Vector3<f64>,
    /// Pixels per metre.
    pub scale: f64,
    /// The pixel the scene origin goes to.
    pub centre: [f64; 2],
}

impl Camera {
    /// The camera of `view` (in the frame `object_pose` maps into the scene) that fits
    /// `points` (scene frame) into `viewport` with `margin` pixels to spare on every side, the
    /// points' extent centred. Points all at one spot get 1 pixel per 0.1 mm.
    pub fn fit(
        view: View,
        object_pose: &Isometry3<f64>,
        points: impl IntoIterator<Item = Point3<f64>>,
        viewport: Rect,
        margin: f64,
    ) -> Camera {
        let (back, up) = view.axes();
        let back = object_pose.rotation * back;
        let up = object_pose.rotation * up;
        let right = up.cross(&back).normalize();
        let up = back.cross(&right);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            let (x, y) = (p.coords.dot(&right), p.coords.dot(&up));
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
        if lo[0] > hi[0] {
            (lo, hi) = ([0.0; 2], [0.0; 2]);
        }
        let room = [
            (viewport.width - 2.0 * margin).max(1.0),
            (viewport.height - 2.0 * margin).max(1.0),
        ];
        let extent = [hi[0] - lo[0], hi[1] - lo[1]];
        let scale = if extent[0].max(extent[1]) > 0.0 {
            (room[0] / extent[0]).min(room[1] / extent[1])
        } else {
            1e4
        };
        let middle = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
        Camera {
            right,
            up,
            back,
            scale,
            centre: [
                viewport.x + viewport.width / 2.0 - scale * middle[0],
                viewport.y + viewport.height / 2.0 + scale * middle[1],
            ],
        }
    }

    /// `[x, y, depth]` of a scene point.
    pub fn project(&self, p: &Point3<f64>) -> [f64; 3] {
        [
            self.centre[0] + self.scale * p.coords.dot(&self.right),
            self.centre[1] - self.scale * p.coords.dot(&self.up),
            -p.coords.dot(&self.back),
        ]
    }

    /// A scene direction in the camera's frame: `(· r, · u, · b)`.
    pub fn direction(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(v.dot(&self.right), v.dot(&self.up), v.dot(&self.back))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Rect {
        Rect {
            x: 0.0,
            y: 0.0,
            width: 200.0,
            height: 100.0,
        }
    }

    #[test]
    fn views_look_along_their_axes() {
        let points = [Point3::new(-1.0, -1.0, -1.0), Point3::new(1.0, 1.0, 1.0)];
        let front = Camera::fit(View::Front, &Isometry3::identity(), points, square(), 10.0);
        assert_eq!(front.back, Vector3::z());
        assert_eq!(front.right, Vector3::x());
        // 2 m of height fill 80 pixels: 40 px/m, the origin in the middle, +y up.
        assert_eq!(front.scale, 40.0);
        assert_eq!(front.project(&Point3::origin()), [100.0, 50.0, 0.0]);
        assert_eq!(
            front.project(&Point3::new(1.0, 1.0, 1.0)),
            [140.0, 10.0, -1.0]
        );
        let top = Camera::fit(View::Top, &Isometry3::identity(), points, square(), 10.0);
        assert_eq!(top.right, Vector3::x());
        assert_eq!(top.up, -Vector3::z());
        let side = Camera::fit(View::Side, &Isometry3::identity(), points, square(), 10.0);
        assert_eq!(side.right, -Vector3::z());
        let iso = Camera::fit(View::Iso, &Isometry3::identity(), points, square(), 10.0);
        assert!((iso.right.cross(&iso.up) - iso.back).norm() < 1e-12);
        assert!(iso.up.y > 0.0);
    }

    #[test]
    fn views_follow_the_object_frame() {
        // The object turned a quarter about x: its y (up) is the scene's z and its z the
        // scene's −y, so that the front view looks along the scene's +y.
        let pose = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
        let front = Camera::fit(View::Front, &pose, [Point3::origin()], square(), 10.0);
        assert!((front.up - Vector3::z()).norm() < 1e-12);
        assert!((front.back + Vector3::y()).norm() < 1e-12);
    }

    #[test]
    fn names_round_trip() {
        for v in View::ALL {
            assert_eq!(View::named(v.name()), Some(v));
        }
        assert_eq!(View::named("all"), None);
    }
}
