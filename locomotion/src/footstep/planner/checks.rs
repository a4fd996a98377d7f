//! Paper Eqs. 2-3: the distance between feet and the feet on the surface.

use super::super::model::PlannerModel;
use super::super::output::{FootReference, KinematicCheck};
use super::super::settings::PlannerSettings;
use super::*;
use hylo_dynamics::terrain::Terrain;
use nalgebra::Vector2;
impl HybridPlanner {
    /// The foothold `to` of leg `i`, pulled back toward `from` until it keeps paper Eq. 2 with the
    /// other feet (their current places, or the landing places of swinging ones).
    pub(super) fn eq2_foothold(
        &mut self,
        i: usize,
        from: Vector2<f64>,
        to: Vector2<f64>,
    ) -> Vector2<f64> {
        let ok = |p: &Vector2<f64>, planner: &Self| {
            planner.legs.iter().enumerate().all(|(j, o)| {
                if j == i {
                    return true;
                }
                let q = if o.swinging { o.step.xy_to } else { o.pos.xy() };
                let d = (p - q).norm();
                d > planner.model.min_distance(i, j) && d < planner.model.max_distance(i, j)
            })
        };
        if ok(&to, self) || !ok(&from, self) {
            return to;
        }
        let (mut good, mut bad) = (0.0, 1.0);
        for _ in 0..20 {
            let m = 0.5 * (good + bad);
            if ok(&(from + (to - from) * m), self) {
                good = m;
            } else {
                bad = m;
            }
        }
        self.reactions.stance_rejected = true;
        from + (to - from) * good
    }
}

/// Checks paper Eq. 2 on every pair of feet and Eq. 3 on every supporting foot.
pub fn check_kinematics(
    model: &PlannerModel,
    settings: &PlannerSettings,
    feet: &[FootReference],
    terrain: &Terrain,
) -> KinematicCheck {
    let mut out = KinematicCheck::default();
    let n = feet.len();
    'eq2: for i in 0..n {
        for j in (i + 1)..n {
            let d = (feet[i].position - feet[j].position).norm();
            if d <= model.min_distance(i, j) || d >= model.max_distance(i, j) {
                out.eq2_violation = Some((i, j));
                break 'eq2;
            }
        }
    }
    for (i, f) in feet.iter().enumerate() {
        if f.in_contact {
            let z = terrain.height_at(f.position.x, f.position.y);
            if (z - f.position.z).abs() > settings.surface_tolerance {
                out.eq3_violation = Some(i);
                break;
            }
        }
    }
    out
}
