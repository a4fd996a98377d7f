//! The home posture standing on flat ground: where a robot starts, in simulation or on the bench.

use hylo_robot::{Kinematics, Placements, StateError};

use super::ResolvedDescription;

impl ResolvedDescription {
    /// The home configuration ([`ResolvedDescription::home`], length nq) with its base raised or
    /// lowered so that the lowest wheel touches flat ground at height `ground` (m, world z): the
    /// hub's height minus the wheel radius is `ground` for the lowest leg, the others are above
    /// it.
    ///
    /// # Errors
    /// The [`StateError`] of forward kinematics if `kin` is not the model the description was
    /// resolved against (a configuration of the wrong length).
    ///
    /// # Allocation
    /// The returned configuration and a kinematics workspace: a set-up call, not for the tick.
    pub fn home_on_ground<K: Kinematics + ?Sized>(
        &self,
        kin: &K,
        ground: f64,
    ) -> Result<Vec<f64>, StateError> {
        let mut q = self.home.clone();
        let mut ws = kin.new_workspace();
        let fk = kin.forward_kinematics(&mut ws, &q)?;
        let lowest = self
            .legs
            .iter()
            .map(|l| fk.frame_pose(l.hub).translation.vector.z - self.wheel_radius)
            .fold(f64::INFINITY, f64::min);
        // Base z: q = (position, orientation, joints) of the floating base.
        q[2] += ground - lowest;
        Ok(q)
    }
}
