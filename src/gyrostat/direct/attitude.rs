//! The direct problem's attitudes relative to a named orbital frame (`equilibria --frame`,
//! `--dcm`, `--euler`): the counterpart of `gyrostat::export`'s `apply_conventions` for the
//! equilibria of a given `J` and `k`.

use super::DirectSolution;
use crate::exact::decimal_of_enclosure as decimal;
use crate::gyrostat::bits_for;
use crate::gyrostat::frames::{
    dcm_from_axes, decimal_of_interval, euler_angles_deg, frame_quaternion,
};
use crate::gyrostat::FrameOptions;

/// The attitude of one equilibrium of the direct problem relative to a named frame, as
/// certified decimals ([`apply_conventions`](crate::gyrostat::apply_conventions)'s counterpart for `equilibria`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attitude {
    /// The quaternion relative to the frame, in the options' order.
    pub quaternion: [String; 4],
    /// The DCM (rows: body axes in frame coordinates), when asked for.
    pub dcm: Option<[[String; 3]; 3]>,
    /// Euler angles in degrees, when asked for (`None` for an undecided angle).
    pub euler_deg: Option<[Option<String>; 3]>,
}

/// The attitude of every equilibrium of `s` relative to `options.frame`, from its enclosures.
pub fn direct_attitudes(
    s: &DirectSolution,
    options: &FrameOptions,
    digits: usize,
) -> Vec<Attitude> {
    let bits = bits_for(digits);
    s.equilibria
        .iter()
        .map(|e| {
            let q = frame_quaternion(options.frame, &e.quaternion, bits);
            let c = dcm_from_axes(options.frame, [&e.alpha, &e.beta, &e.gamma], |x| x.neg());
            Attitude {
                quaternion: options.order.arrange(q.map(|x| decimal(&x, digits))),
                dcm: options
                    .dcm
                    .then(|| c.clone().map(|row| row.map(|x| decimal(&x, digits)))),
                euler_deg: options.euler.map(|sequence| {
                    euler_angles_deg(&c, sequence)
                        .map(|a| a.map(|a| decimal_of_interval(&a, digits.min(15))))
                }),
            }
        })
        .collect()
}

/// Re-expresses the JSON answer `out` of [`super::report::solution_json`] for `s`
/// relative to `options.frame`: each equilibrium's `"quaternion"` in the frame and order, with
/// `"dcm"` and `"euler_deg"` when asked for, and `"conventions"` stated. With the default
/// options `out` is unchanged. (`equilibria` itself serialises
/// [`super::report::EquilibriaReport`], which does the same in one step.)
pub fn apply_conventions_direct(
    out: &mut serde_json::Value,
    s: &DirectSolution,
    options: &FrameOptions,
    digits: usize,
) {
    let report = super::report::EquilibriaReport::new(s, digits, options);
    out["conventions"] = serde_json::to_value(&report.conventions).expect("conventions serialise");
    if *options != FrameOptions::default() {
        out["equilibria"] = serde_json::to_value(&report.equilibria).expect("strings serialise");
    }
}
