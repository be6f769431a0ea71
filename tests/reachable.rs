//! The reachable-set surface against the kinematics on both sides of it, and against the two
//! reaches known in closed form.

use orthoglide::physics::Vec3;
use orthoglide::physics::kinematics;
use orthoglide::physics::params::Geometry;
use orthoglide::physics::reachable::{RadialSurface, Region, boundary_radius_m, direction};

#[test]
fn points_inside_the_surface_are_reachable_and_points_just_outside_are_not() {
    let geometry = Geometry::default();
    for region in [Region::Reachable, Region::Conditioned(0.3)] {
        let surface = RadialSurface::of(&geometry, region, 13, 24);
        for row in 0..surface.rows {
            for column in 0..surface.columns {
                let boundary = surface.point(row, column);
                let radius = boundary.norm();
                assert!(radius > 0.05, "{region:?}: {row}, {column}: {radius}");
                // The whole segment from home is inside...
                for k in 1..=20 {
                    let p = boundary * (0.995 * k as f64 / 20.0);
                    assert!(region.contains(&geometry, &p), "{region:?}: {p:?}");
                }
                // ...and a millimetre further out is not.
                let outside = boundary * ((radius + 1e-3) / radius);
                assert!(
                    !region.contains(&geometry, &outside),
                    "{region:?}: {outside:?}"
                );
                if region == Region::Reachable {
                    assert!(kinematics::evaluate(&geometry, &outside).is_err());
                }
            }
        }
    }
}

#[test]
fn the_reach_along_the_axes_and_the_diagonal_has_its_closed_form() {
    let geometry = Geometry::default();
    let l = geometry.leg_length_m;
    // Along +-z the x and y legs need L^2 - z^2 > 0 and the Jacobian stays triangular with a
    // unit diagonal: the reach is L.
    for d in [Vec3::z(), -Vec3::z(), Vec3::x(), -Vec3::y()] {
        let r = boundary_radius_m(&geometry, Region::Reachable, &d);
        assert!((r - l).abs() < 1e-9, "{d:?}: {r} vs {l}");
    }
    // Along (1, 1, 1): with g t = t / sqrt(L^2 - 2 t^2), det J = (1 + g t)^2 (1 - 2 g t), zero at
    // g t = 1/2, that is t = L / sqrt(6): a radius of sqrt(3) t = L / sqrt(2).
    let diagonal = Vec3::repeat(1.0).normalize();
    let r = boundary_radius_m(&geometry, Region::Reachable, &diagonal);
    assert!((r - l / 2f64.sqrt()).abs() < 1e-9, "{r}");
    // The grid's poles are the z axis.
    assert!((direction(5, 8, 0, 3) - Vec3::z()).norm() < 1e-15);
    assert!((direction(5, 8, 4, 0) + Vec3::z()).norm() < 1e-15);
}
