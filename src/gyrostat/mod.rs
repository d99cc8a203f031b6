//! Paper 000 (Chaikin 2009): uniaxial relative equilibria of a gyrostat on a circular orbit.
//!
//! Given principal moments `J1 < J2 < J3`, a body-fixed unit vector `a` and an orbital-frame
//! unit vector `b = (a_alpha, a_beta, a_gamma)`, find every relative equilibrium in which `a`
//! points along `b`, and the gyrostatic moment `k` that makes it one.
//!
//! Pipeline: [`Problem`] (validated exact inputs) -> [`ReducedSystem`] (`F1`, `F2`) ->
//! `R(y) = Res_x(F1, F2)` -> certified real roots -> [`Orientation`]s with rigorous enclosures.
//! The [`Circle`] method is the independent twin, complete for exactly unit inputs.
//!
//! ```
//! use resultant_toolkit::gyrostat::{Problem, InputOptions, SolveOptions};
//! let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
//!     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
//! let counts = p.counts();
//! assert_eq!(counts.real_roots, Some(4));
//! assert_eq!((counts.orientations_b, counts.orientations_mirror), (2, 2));
//! ```

mod batch_line;
mod circle;
pub mod direct;
mod export;
mod fast;
mod fast_precise;
mod frame;
mod frames;
pub mod inertia;
mod input;
mod regions;
mod report;
mod roots_bridge;
mod solution;
mod solve;
pub mod stability;
mod sweep;
mod symbolic;
mod system;

pub use batch_line::{
    check_number_sizes, parse_batch_line, read_bounded_line, BatchCase, BatchField, BatchLine,
    BatchLineError, NumberSizeError, MAX_BATCH_NUMBER_DIGITS, MAX_LINE_BYTES,
};
pub use circle::Circle;
pub use export::{
    apply_conventions, apply_export, bits_for, export_csv_header, export_csv_rows,
    inertial_quaternion, ExportError, Orbit, EARTH_RADIUS_KM, MAX_ECCENTRICITY, MU_EARTH_KM3_S2,
};
pub use fast::{filtered_counts, filtered_orientations, FilterFailure, FloatOrientation};
pub use fast_precise::{precise_orientations, precise_orientations_from, PreciseOrientation};
pub use frame::{gyrostatic_moment, max_residual, IVec3, Vec3};
pub use frames::{
    dcm_from_axes, euler_angles_deg, frame_axes_in_body, frame_quaternion, quaternion_product,
    ConventionError, Conventions, EulerSequence, FrameOptions, OrbitalFrame, OrientationEnclosure,
    QuaternionOrder,
};
pub use input::Symmetry;
pub use input::{Field, InputError, InputErrorKind, InputOptions, Number, Problem, UnitStatus};
pub use report::{
    add_stability, count_report, solve_json, solve_report, solve_report_moving, CountCaseReport,
    CountInput, CountReport, CountsReport, ExportReport, InputEcho, IntervalCount,
    OrientationReport, ReportOptions, ResultantDetail, ResultantReport, SolveReport,
};
pub use solution::{
    PrintedOrientation, ProvedBy, Solution, SolvePath, SolveRequest, SolvedOrientation,
};
pub use solve::{Branch, Counts, Orientation, Realises, RootKind, RootOfR, SolveOptions};
pub use sweep::{csv_header, StabilityCount, SweepStability, CSV_STABILITY_COLUMNS};
pub use sweep::{
    exact_direction, split_csv_line, Cell, ExactDirection, Grid, GridKind, RowError, Shard,
    SweepConfig, SweepError, SweepRecord, SweepTarget, CSV_HEADER, MAX_DIRECTIONS,
};
pub use symbolic::{Moments, SymbolicSystem};
pub use system::{primitive_resultant, ReducedSystem, XYPoly};
