//! Parameter-space sweeps: grids of directions over the sphere for `b` (or `a`), each grid point
//! mapped to an *exact* rational unit vector, with fixed `J` and the other vector, optionally
//! over a range of the middle moment `J2`.
//!
//! # Directions
//! A direction with latitude `phi` and longitude `lambda` (degrees) is the unit vector
//! `(cos phi cos lambda, cos phi sin lambda, sin phi)`: the third component (`a_gamma` for `b`,
//! `a3` for `a`) is the polar axis, longitude 0 points along the first axis.
//!
//! # Grids
//! * [`GridKind::LatLon`] with resolution `r` degrees: `round(180/r)` latitude rows times
//!   `round(360/r)` longitude columns; the points are the cell centres (the poles themselves are
//!   never grid points).
//! * [`GridKind::EqualArea`]: zonal equal-area cells. The sphere is cut into `n = round(180/r)`
//!   latitude bands; band `k` (from the south) gets `m_k = max(1, round(2 pi cos(phi_k) / dphi))`
//!   cells, with `phi_k` the nominal centre latitude and `dphi = pi/n`, so cells are nearly
//!   square. The band edges are then placed at `z = sin(phi)` values
//!   `z_0 = -1`, `z_{k+1} = z_k + 2 m_k / M` (`M = sum m_k`). Since the area of a zone is
//!   `2 pi (z_{k+1} - z_k)` (Archimedes), every cell has area *exactly* `4 pi / M` (up to the
//!   rounding of the edges in `f64`). A point is the cell centre in `(z, lambda)`:
//!   `phi = asin((z_k + z_{k+1})/2)`, `lambda = -180 + (j + 1/2) 360 / m_k`.
//!
//! # Exact vectors
//! The nominal `f64` direction is mapped to an exact rational unit vector by the stereographic
//! projection from the pole opposite its largest component; the two projected coordinates are
//! replaced by the simplest rationals within `tolerance` (absolute; `0` means within one ulp, as
//! [`crate::exact::normalize_unit_vector`]), and mapped back, which gives `|u|^2 = 1` exactly.
//! The counts of a row are certified for that exact vector; the row reports its deviation
//! `max_i |u_i - nominal_i|` (evaluated in `f64`). A coarser tolerance gives smaller numbers and a
//! faster exact pipeline.
//!
//! # Ids and shards
//! Point ids are `ratio_index * directions + direction_index`, the directions numbered from the
//! south (row-major: latitude band, then longitude from -180 degrees). Shard `I/N` (`0 <= I < N`)
//! is the set of ids with `id mod N = I`: deterministic, disjoint, and the union over `I` is the
//! whole grid; the round robin spreads the expensive and cheap regions evenly over the shards.
//!
//! ```
//! use resultant_toolkit::gyrostat::{GridKind, SweepConfig, SweepTarget};
//! use resultant_toolkit::exact::parse_number;
//! let q = |s: &str| parse_number(s).unwrap();
//! let cfg = SweepConfig::new(
//!     SweepTarget::B,
//!     GridKind::LatLon,
//!     60.0,
//!     [q("1"), q("2"), q("3")],
//!     [q("2/7"), q("3/7"), q("6/7")],
//! ).unwrap();
//! assert_eq!(cfg.len(), 3 * 6);
//! let rec = cfg.evaluate(0, |p| p.counts()).unwrap();
//! assert!(rec.certified);
//! assert_eq!(resultant_toolkit::exact::norm_squared(&rec.vector), 1u32);
//! ```

use super::input::{Problem, UnitStatus};
use super::solve::Counts;
use crate::exact::traits::SimplestRationalInInterval;
use crate::exact::{f64_exact, rational_to_f64_nearest, Rational};
use std::time::Instant;
use thiserror::Error;

/// Which vector the sweep moves over the sphere.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepTarget {
    /// The orbital-frame vector `b = (a_alpha, a_beta, a_gamma)`; `a` is fixed.
    B,
    /// The body-fixed vector `a`; `b` is fixed.
    A,
}

impl SweepTarget {
    /// `"b"` or `"a"`.
    pub fn as_str(self) -> &'static str {
        match self {
            SweepTarget::B => "b",
            SweepTarget::A => "a",
        }
    }
}

/// The kind of direction grid (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridKind {
    /// Latitude/longitude cell centres.
    LatLon,
    /// Zonal equal-area cells.
    EqualArea,
}

impl GridKind {
    /// `"latlon"` or `"equal-area"`.
    pub fn as_str(self) -> &'static str {
        match self {
            GridKind::LatLon => "latlon",
            GridKind::EqualArea => "equal-area",
        }
    }
}

/// Bad sweep parameters (each names the parameter and the reason).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepError {
    /// The grid resolution is not in `(0, 180]` degrees or gives too many points.
    #[error("resolution: {0}")]
    Resolution(String),
    /// The `J2` range is empty or malformed.
    #[error("J2 steps: {0}")]
    Steps(String),
    /// The moments or the fixed vector are invalid.
    #[error("{0}")]
    Input(String),
    /// The vector tolerance is negative or not finite.
    #[error("tolerance: {0}")]
    Tolerance(String),
    /// The shard is malformed.
    #[error("shard: {0}")]
    Shard(String),
    /// A point id outside the grid.
    #[error("point id {id} is outside the grid of {len} points")]
    Id {
        /// The id.
        id: u64,
        /// The number of points.
        len: u64,
    },
}

/// A cell of a direction grid: its centre and its bounds, in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Latitude of the grid point.
    pub lat: f64,
    /// Longitude of the grid point, in `(-180, 180)`.
    pub lon: f64,
    /// Southern edge of the cell.
    pub lat_lo: f64,
    /// Northern edge.
    pub lat_hi: f64,
    /// Western edge.
    pub lon_lo: f64,
    /// Eastern edge.
    pub lon_hi: f64,
}

impl Cell {
    /// The cell area on the unit sphere, `(lon_hi - lon_lo) (sin lat_hi - sin lat_lo)` in
    /// radians (exact formula, evaluated in `f64`).
    pub fn area(&self) -> f64 {
        (self.lon_hi - self.lon_lo).to_radians()
            * (self.lat_hi.to_radians().sin() - self.lat_lo.to_radians().sin())
    }
    /// The nominal unit vector `(cos lat cos lon, cos lat sin lon, sin lat)`.
    pub fn direction(&self) -> [f64; 3] {
        let (p, l) = (self.lat.to_radians(), self.lon.to_radians());
        [p.cos() * l.cos(), p.cos() * l.sin(), p.sin()]
    }
}

/// The largest number of directions a grid may have (`resolution >= ~0.1 degree`).
pub const MAX_DIRECTIONS: u64 = 10_000_000;

/// A grid of directions over the sphere.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    kind: GridKind,
    resolution: f64,
    /// Per band: (first id, cells, lat_lo, lat_hi, lat centre).
    bands: Vec<Band>,
    len: u64,
}

#[derive(Debug, Clone, PartialEq)]
struct Band {
    first: u64,
    cells: u64,
    lat_lo: f64,
    lat_hi: f64,
    lat: f64,
}

impl Grid {
    /// A grid of the given kind with the given resolution in degrees (`0 < resolution <= 180`).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Grid, GridKind};
    /// let g = Grid::new(GridKind::EqualArea, 10.0).unwrap();
    /// let total: f64 = (0..g.len()).map(|i| g.cell(i).unwrap().area()).sum();
    /// assert!((total - 4.0 * std::f64::consts::PI).abs() < 1e-9);
    /// ```
    pub fn new(kind: GridKind, resolution: f64) -> Result<Grid, SweepError> {
        if !(resolution.is_finite() && resolution > 0.0 && resolution <= 180.0) {
            return Err(SweepError::Resolution(format!(
                "{resolution} is not in (0, 180] degrees"
            )));
        }
        let n = ((180.0 / resolution).round() as u64).max(1);
        let estimate = n.saturating_mul(2 * n);
        if estimate > MAX_DIRECTIONS {
            return Err(SweepError::Resolution(format!(
                "{resolution} degrees gives about {estimate} directions, more than {MAX_DIRECTIONS}; shard a coarser grid or raise the resolution"
            )));
        }
        let mut bands = Vec::with_capacity(n as usize);
        match kind {
            GridKind::LatLon => {
                let step = 180.0 / n as f64;
                let m = 2 * n;
                for k in 0..n {
                    let lo = -90.0 + k as f64 * step;
                    let hi = -90.0 + (k + 1) as f64 * step;
                    bands.push(Band {
                        first: k * m,
                        cells: m,
                        lat_lo: lo,
                        lat_hi: hi,
                        lat: 0.5 * (lo + hi),
                    });
                }
            }
            GridKind::EqualArea => {
                let dphi = std::f64::consts::PI / n as f64;
                let ms: Vec<u64> = (0..n)
                    .map(|k| {
                        let phi = -std::f64::consts::FRAC_PI_2 + (k as f64 + 0.5) * dphi;
                        ((std::f64::consts::TAU * phi.cos() / dphi).round() as u64).max(1)
                    })
                    .collect();
                let total: u64 = ms.iter().sum();
                let mut acc = 0u64;
                for &m in &ms {
                    let z_lo = -1.0 + 2.0 * acc as f64 / total as f64;
                    let z_hi = -1.0 + 2.0 * (acc + m) as f64 / total as f64;
                    bands.push(Band {
                        first: acc,
                        cells: m,
                        lat_lo: z_lo.clamp(-1.0, 1.0).asin().to_degrees(),
                        lat_hi: z_hi.clamp(-1.0, 1.0).asin().to_degrees(),
                        lat: (0.5 * (z_lo + z_hi)).clamp(-1.0, 1.0).asin().to_degrees(),
                    });
                    acc += m;
                }
            }
        }
        let len = bands.iter().map(|b| b.cells).sum();
        Ok(Grid {
            kind,
            resolution,
            bands,
            len,
        })
    }

    /// The grid kind.
    pub fn kind(&self) -> GridKind {
        self.kind
    }
    /// The requested resolution in degrees.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    /// The number of directions.
    pub fn len(&self) -> u64 {
        self.len
    }
    /// `true` iff the grid has no point (never, for a valid grid).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// The number of latitude bands.
    pub fn bands(&self) -> usize {
        self.bands.len()
    }

    /// The cell of direction `index` (`0 <= index < len`), `None` outside.
    pub fn cell(&self, index: u64) -> Option<Cell> {
        if index >= self.len {
            return None;
        }
        let k = self.bands.partition_point(|b| b.first + b.cells <= index);
        let b = &self.bands[k];
        let j = index - b.first;
        let w = 360.0 / b.cells as f64;
        let lon_lo = -180.0 + j as f64 * w;
        let lon_hi = -180.0 + (j + 1) as f64 * w;
        Some(Cell {
            lat: b.lat,
            lon: -180.0 + (j as f64 + 0.5) * w,
            lat_lo: b.lat_lo,
            lat_hi: b.lat_hi,
            lon_lo,
            lon_hi,
        })
    }
}

/// An exact rational unit vector near a nominal direction.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactDirection {
    /// The vector, `|vector|^2 = 1` exactly.
    pub vector: [Rational; 3],
    /// `max_i |vector_i - nominal_i|`, evaluated in `f64` (the nominal vector normalised in
    /// `f64`; accurate to ~1e-16).
    pub deviation: f64,
}

/// Maps a nonzero `f64` direction to an exact rational unit vector by the stereographic
/// parametrisation with rational parameters within `tolerance` of the exact projection
/// (`tolerance = 0`: within one ulp). Returns `None` for a zero or non-finite input or a
/// negative or non-finite tolerance.
///
/// ```
/// use resultant_toolkit::gyrostat::exact_direction;
/// use resultant_toolkit::exact::norm_squared;
/// let d = exact_direction([0.3, -0.4, 0.5], 1e-6).unwrap();
/// assert_eq!(norm_squared(&d.vector), 1u32);
/// assert!(d.deviation < 4e-6);
/// ```
pub fn exact_direction(v: [f64; 3], tolerance: f64) -> Option<ExactDirection> {
    if !(tolerance.is_finite() && tolerance >= 0.0) || v.iter().any(|c| !c.is_finite()) {
        return None;
    }
    let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return None;
    }
    let f = v.map(|c| c / norm);
    let k = (0..3)
        .max_by(|&a, &b| f[a].abs().total_cmp(&f[b].abs()))
        .expect("3 axes");
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let denom = 1.0 + f[k].abs();
    let simplest = |x: f64| -> Rational {
        let width = if tolerance > 0.0 {
            tolerance
        } else {
            (x.abs() * f64::EPSILON).max(f64::MIN_POSITIVE)
        };
        let lo = f64_exact(x - width).expect("finite");
        let hi = f64_exact(x + width).expect("finite");
        Rational::simplest_rational_in_closed_interval(&lo, &hi)
    };
    let p = simplest(f[i] / denom);
    let q = simplest(f[j] / denom);
    let one = Rational::from(1u32);
    let s2 = &p * &p + &q * &q;
    let d = &one + &s2;
    let two = Rational::from(2u32);
    let mut u: [Rational; 3] = [
        Rational::from(0u32),
        Rational::from(0u32),
        Rational::from(0u32),
    ];
    u[i] = &two * &p / &d;
    u[j] = &two * &q / &d;
    let uk = (&one - &s2) / &d;
    u[k] = if f[k] < 0.0 { -uk } else { uk };
    let deviation = (0..3)
        .map(|m| (rational_to_f64_nearest(&u[m]) - f[m]).abs())
        .fold(0.0, f64::max);
    Some(ExactDirection {
        vector: u,
        deviation,
    })
}

/// A shard `I/N` of a grid: the ids with `id mod N = I`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// The index `I`, `0 <= I < N`.
    pub index: u64,
    /// The number of shards `N >= 1`.
    pub count: u64,
}

impl Shard {
    /// The whole grid (`0/1`).
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `"I/N"` with `0 <= I < N`.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::Shard;
    /// let s = Shard::parse("2/5").unwrap();
    /// assert!(s.contains(7) && !s.contains(8));
    /// assert!(Shard::parse("5/5").is_err());
    /// ```
    pub fn parse(s: &str) -> Result<Shard, SweepError> {
        let (i, n) = s.split_once('/').ok_or_else(|| {
            SweepError::Shard(format!("\"{s}\" is not of the form I/N (e.g. 0/8)"))
        })?;
        let bad = |what: &str, t: &str| {
            SweepError::Shard(format!(
                "{what} \"{t}\" in \"{s}\" is not a nonnegative integer"
            ))
        };
        let index: u64 = i.trim().parse().map_err(|_| bad("index", i))?;
        let count: u64 = n.trim().parse().map_err(|_| bad("count", n))?;
        if count == 0 {
            return Err(SweepError::Shard(format!(
                "\"{s}\": the number of shards must be at least 1"
            )));
        }
        if index >= count {
            return Err(SweepError::Shard(format!(
                "\"{s}\": the index must be in 0..{count} (shards are numbered from 0)"
            )));
        }
        Ok(Shard { index, count })
    }

    /// `true` iff the shard holds `id`.
    pub fn contains(&self, id: u64) -> bool {
        id % self.count == self.index
    }

    /// The ids of the shard among `0..len`, in increasing order.
    pub fn ids(&self, len: u64) -> impl Iterator<Item = u64> {
        (self.index..len).step_by(self.count as usize)
    }
}

/// A full sweep: the grid, the fixed data, the optional `J2` range and the vector tolerance.
///
/// The fields are private: every `SweepConfig` is built by a constructor that checks it
/// ([`SweepConfig::new`], [`SweepConfig::from_parts`]) and changed only through the checked
/// [`SweepConfig::with_j2_steps`] and [`SweepConfig::with_tolerance`], so a config in hand is
/// valid (moments `0 < J1 <= J2 <= J3`, `other` exactly unit, steps `>= 1` and not too many
/// points, tolerance in `[0, 0.1]`) and [`SweepConfig::point`] never meets a bad one.
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::gyrostat::{GridKind, SweepConfig, SweepTarget};
/// let j = [ratio(1, 1), ratio(2, 1), ratio(3, 1)];
/// let a = [ratio(2, 7), ratio(3, 7), ratio(6, 7)];
/// let cfg = SweepConfig::new(SweepTarget::B, GridKind::LatLon, 90.0, j, a).unwrap();
/// let cfg = cfg.with_tolerance(1e-3).unwrap().with_j2_steps(Some(2)).unwrap();
/// assert_eq!(cfg.len(), 2 * cfg.grid().len());
/// assert!(cfg.clone().with_tolerance(f64::NAN).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SweepConfig {
    target: SweepTarget,
    grid: Grid,
    moments: [Rational; 3],
    other: [Rational; 3],
    j2_steps: Option<u64>,
    tolerance: f64,
}

/// The result of one grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRecord {
    /// The point id.
    pub id: u64,
    /// The cell of the direction.
    pub cell: Cell,
    /// The index of the `J2` step (0 without a range).
    pub ratio_index: u64,
    /// The `J2` used.
    pub j2: Rational,
    /// The exact unit vector used for the swept vector.
    pub vector: [Rational; 3],
    /// Its deviation from the nominal direction.
    pub deviation: f64,
    /// The counts (`None` if the point could not be evaluated, see `error`).
    pub counts: Option<Counts>,
    /// `true` iff the counts are proven for the exact inputs of the row.
    pub certified: bool,
    /// Why the point has no counts.
    pub error: Option<String>,
    /// Wall time of the evaluation, microseconds (with [`SweepRecord::stability`], the
    /// stability analysis included).
    pub micros: u64,
    /// The stability columns (`sweep --stability`); `None`: not asked for (the row is then
    /// exactly as without stability, in CSV and JSON).
    pub stability: Option<SweepStability>,
}

/// A certified number of orientations, or `Undecided` when some orientation's verdict was not
/// proved (a boundary case, or an orientation whose exact analysis is not available, such as a
/// continuum): never a guess.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StabilityCount {
    /// The proved number.
    Count(usize),
    /// Not every orientation was decided.
    Undecided,
}

impl StabilityCount {
    /// The number, or `"undecided"` (the CSV field and the JSON string).
    pub fn as_text(&self) -> String {
        match self {
            StabilityCount::Count(n) => n.to_string(),
            StabilityCount::Undecided => "undecided".to_string(),
        }
    }

    fn parse(name: &str, s: &str) -> Result<StabilityCount, RowError> {
        if s == "undecided" {
            return Ok(StabilityCount::Undecided);
        }
        s.parse().map(StabilityCount::Count).map_err(|_| {
            RowError(format!(
                "field {name}: \"{s}\" is neither a count nor undecided"
            ))
        })
    }
}

/// The stability columns of a sweep row: among the orientations realising `b` (those counted
/// by `orientations_b`), how many are Lyapunov-stable (`C` positive definite, proved exactly,
/// [`crate::gyrostat::stability`]) for some `k_beta` (the orientation's `k_beta` ranges have a
/// `lyapunov` piece) and how many at the given `k_beta`.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepStability {
    /// The `k_beta` of [`SweepStability::at_k_beta`].
    pub k_beta: Rational,
    /// Orientations realising `b` that are Lyapunov-stable for some `k_beta`.
    pub some_k_beta: StabilityCount,
    /// Orientations realising `b` that are Lyapunov-stable at `k_beta`.
    pub at_k_beta: StabilityCount,
}

impl SweepStability {
    /// The stability columns of `problem` (exactly unit `a` and `b`, as every sweep point is).
    /// An orientation on a continuum, one without an exact form, or one whose verdict (at
    /// `k_beta`, or on some piece of its `k_beta` line) is `undecided` makes the affected
    /// column [`StabilityCount::Undecided`].
    ///
    /// ```
    /// use resultant_toolkit::exact::Rational;
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem, StabilityCount, SweepStability};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// let s = SweepStability::evaluate(&p, &Rational::from(0));
    /// // the worked example: of the two orientations realising b, one has a Lyapunov range
    /// // (k.beta > 32.45...), neither is Lyapunov-stable at k.beta = 0 (docs/stability.md)
    /// assert_eq!((s.some_k_beta, s.at_k_beta), (StabilityCount::Count(1), StabilityCount::Count(0)));
    /// ```
    pub fn evaluate(problem: &Problem, k_beta: &Rational) -> SweepStability {
        use super::solve::{Realises, SolveOptions};
        use super::stability::{ExactEquilibrium, VerdictKind};
        let undecided = SweepStability {
            k_beta: k_beta.clone(),
            some_k_beta: StabilityCount::Undecided,
            at_k_beta: StabilityCount::Undecided,
        };
        let (list, continuum) = problem.orientations(&SolveOptions::default());
        if continuum {
            return undecided;
        }
        let (mut some, mut at) = (Some(0usize), Some(0usize));
        let mut exact = Vec::new();
        for o in list.iter().filter(|o| o.realises != Realises::Mirror) {
            let Ok(e) = ExactEquilibrium::from_orientation(problem, o) else {
                return undecided;
            };
            exact.push(e);
        }
        // all at once: orientations in one number field share the norms
        let all = ExactEquilibrium::k_beta_ranges_all(&exact.iter().collect::<Vec<_>>());
        for (e, ranges) in exact.iter().zip(all) {
            if ranges.of(VerdictKind::Lyapunov).next().is_some() {
                some = some.map(|n| n + 1);
            } else if ranges.of(VerdictKind::Undecided).next().is_some() {
                some = None;
            }
            match e.classify(k_beta).kind {
                VerdictKind::Lyapunov => at = at.map(|n| n + 1),
                VerdictKind::Undecided => at = None,
                _ => {}
            }
        }
        let count = |n: Option<usize>| n.map_or(StabilityCount::Undecided, StabilityCount::Count);
        SweepStability {
            k_beta: k_beta.clone(),
            some_k_beta: count(some),
            at_k_beta: count(at),
        }
    }
}

impl SweepConfig {
    /// A sweep without a `J2` range and with the default tolerance `1e-9`. The moments must
    /// satisfy `0 < J1 <= J2 <= J3` and `other` must be exactly unit.
    ///
    /// # Errors
    ///
    /// [`SweepError::Resolution`] for a bad grid, [`SweepError::Input`] for bad moments or a
    /// fixed vector that is not exactly unit.
    pub fn new(
        target: SweepTarget,
        kind: GridKind,
        resolution: f64,
        moments: [Rational; 3],
        other: [Rational; 3],
    ) -> Result<SweepConfig, SweepError> {
        SweepConfig::from_parts(
            target,
            Grid::new(kind, resolution)?,
            moments,
            other,
            None,
            1e-9,
        )
    }

    /// A sweep from all its parts, checked as [`SweepConfig::new`] is, and the steps and the
    /// tolerance as in [`SweepConfig::with_j2_steps`] and [`SweepConfig::with_tolerance`].
    ///
    /// - `j2_steps`: `Some(N)`: `J2 = J1 + (J3 - J1) s/(N + 1)` for `s = 1..=N` (exact, strictly
    ///   between `J1` and `J3`); `None`: the given `J2`;
    /// - `tolerance`: of the stereographic parameters of the exact vectors (see
    ///   [`exact_direction`]), in `[0, 0.1]`.
    pub fn from_parts(
        target: SweepTarget,
        grid: Grid,
        moments: [Rational; 3],
        other: [Rational; 3],
        j2_steps: Option<u64>,
        tolerance: f64,
    ) -> Result<SweepConfig, SweepError> {
        let cfg = SweepConfig {
            target,
            grid,
            moments,
            other,
            j2_steps,
            tolerance,
        };
        cfg.validate()?;
        Ok(cfg)
    }

    /// The same sweep with a `J2` range of `n` steps (`Some(n)`, `n >= 1`) or none.
    ///
    /// # Errors
    ///
    /// [`SweepError::Steps`] for `Some(0)` or more than `2^40` points in all.
    pub fn with_j2_steps(mut self, j2_steps: Option<u64>) -> Result<SweepConfig, SweepError> {
        self.j2_steps = j2_steps;
        self.validate()?;
        Ok(self)
    }

    /// The same sweep with another vector tolerance.
    ///
    /// # Errors
    ///
    /// [`SweepError::Tolerance`] unless `tolerance` is in `[0, 0.1]` (NaN included).
    pub fn with_tolerance(mut self, tolerance: f64) -> Result<SweepConfig, SweepError> {
        self.tolerance = tolerance;
        self.validate()?;
        Ok(self)
    }

    /// The vector that moves.
    pub fn target(&self) -> SweepTarget {
        self.target
    }

    /// The direction grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The moments `J1 <= J2 <= J3` (equal moments: a symmetric body, solved by the circle
    /// method); with a `J2` range, `J2` is replaced at every step ([`SweepConfig::j2`]).
    pub fn moments(&self) -> &[Rational; 3] {
        &self.moments
    }

    /// The fixed vector (`a` when sweeping `b`, `b` when sweeping `a`), exactly unit.
    pub fn other(&self) -> &[Rational; 3] {
        &self.other
    }

    /// The `J2` range: `Some(N)` steps, or `None` (the given `J2`).
    pub fn j2_steps(&self) -> Option<u64> {
        self.j2_steps
    }

    /// The tolerance of the stereographic parameters of the exact vectors.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// Checks the moments, the fixed vector, the steps and the tolerance.
    fn validate(&self) -> Result<(), SweepError> {
        if !(self.tolerance.is_finite() && (0.0..=0.1).contains(&self.tolerance)) {
            return Err(SweepError::Tolerance(format!(
                "{} is not in [0, 0.1]",
                self.tolerance
            )));
        }
        if let Some(n) = self.j2_steps {
            if n == 0 {
                return Err(SweepError::Steps(
                    "the number of J2 steps must be >= 1".into(),
                ));
            }
            if n.saturating_mul(self.grid.len()) > 1 << 40 {
                return Err(SweepError::Steps(format!("{n} steps: too many points")));
            }
        }
        let unit = [0u32, 0, 1].map(Rational::from);
        let (a, b) = match self.target {
            SweepTarget::B => (self.other.clone(), unit),
            SweepTarget::A => (unit, self.other.clone()),
        };
        let p = Problem::new(self.moments.clone(), a, b)
            .map_err(|e| SweepError::Input(e.to_string()))?;
        debug_assert!(matches!(p.a_status(), UnitStatus::Exact));
        Ok(())
    }

    /// The number of `J2` steps (1 without a range).
    pub fn steps(&self) -> u64 {
        self.j2_steps.unwrap_or(1)
    }

    /// The total number of points, `steps * directions`.
    pub fn len(&self) -> u64 {
        self.steps() * self.grid.len()
    }

    /// `true` iff there is no point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The `J2` of step `s` (exact).
    pub fn j2(&self, step: u64) -> Rational {
        match self.j2_steps {
            None => self.moments[1].clone(),
            Some(n) => {
                let [j1, _, j3] = &self.moments;
                j1 + (j3 - j1) * Rational::from(step + 1) / Rational::from(n + 1)
            }
        }
    }

    /// The cell, step and the exact problem of point `id`.
    ///
    /// # Errors
    ///
    /// [`SweepError::Id`] for an id outside the grid; [`SweepError::Input`] if the point's
    /// problem is refused (not expected for a checked config).
    pub fn point(&self, id: u64) -> Result<(Cell, u64, ExactDirection, Problem), SweepError> {
        if id >= self.len() {
            return Err(SweepError::Id {
                id,
                len: self.len(),
            });
        }
        let (step, dir) = (id / self.grid.len(), id % self.grid.len());
        let cell = self.grid.cell(dir).ok_or(SweepError::Id {
            id,
            len: self.len(),
        })?;
        // the constructors keep the tolerance in [0, 0.1], where an exact direction always
        // exists; the error is for completeness, never a panic
        let exact = exact_direction(cell.direction(), self.tolerance).ok_or_else(|| {
            SweepError::Tolerance(format!(
                "{} gives no exact unit vector near the grid direction",
                self.tolerance
            ))
        })?;
        let mut j = self.moments.clone();
        j[1] = self.j2(step);
        let (a, b) = match self.target {
            SweepTarget::B => (self.other.clone(), exact.vector.clone()),
            SweepTarget::A => (exact.vector.clone(), self.other.clone()),
        };
        let p = Problem::new(j, a, b).map_err(|e| SweepError::Input(e.to_string()))?;
        Ok((cell, step, exact, p))
    }

    /// Evaluates point `id` with `counts` (today [`Problem::counts`]; any certified counting
    /// function can be passed), timing the call.
    pub fn evaluate(
        &self,
        id: u64,
        counts: impl Fn(&Problem) -> Counts,
    ) -> Result<SweepRecord, SweepError> {
        let (cell, step, exact, p) = self.point(id)?;
        let t = Instant::now();
        let c = counts(&p);
        let micros = t.elapsed().as_micros() as u64;
        Ok(SweepRecord {
            id,
            cell,
            ratio_index: step,
            j2: p.moments()[1].clone(),
            vector: exact.vector,
            deviation: exact.deviation,
            counts: Some(c),
            certified: true,
            error: None,
            micros,
            stability: None,
        })
    }

    /// [`SweepConfig::evaluate`] with the stability columns at `k_beta`
    /// ([`SweepStability::evaluate`]); the time includes both.
    pub fn evaluate_with_stability(
        &self,
        id: u64,
        counts: impl Fn(&Problem) -> Counts,
        k_beta: &Rational,
    ) -> Result<SweepRecord, SweepError> {
        let t = Instant::now();
        let mut rec = self.evaluate(id, counts)?;
        let (_, _, _, p) = self.point(id)?;
        rec.stability = Some(SweepStability::evaluate(&p, k_beta));
        rec.micros = t.elapsed().as_micros() as u64;
        Ok(rec)
    }
}

/// The CSV header of [`SweepRecord::to_csv`].
pub const CSV_HEADER: &str = "id,lat,lon,lat_lo,lat_hi,lon_lo,lon_hi,ratio_index,j2,v1,v2,v3,deviation,real_roots,orientations_b,orientations_mirror,continuum,certified,time_us,error";

/// The columns `sweep --stability` appends to [`CSV_HEADER`] (see [`SweepStability`]).
pub const CSV_STABILITY_COLUMNS: &str = "k_beta,lyapunov_some_k_beta,lyapunov_at_k_beta";

/// The CSV header of rows with (`true`) or without stability columns.
pub fn csv_header(stability: bool) -> String {
    if stability {
        format!("{CSV_HEADER},{CSV_STABILITY_COLUMNS}")
    } else {
        CSV_HEADER.to_string()
    }
}

fn fmt_f(x: f64) -> String {
    // shortest representation that round-trips
    format!("{x:?}")
}

fn csv_quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\"").replace(['\n', '\r'], " "))
    } else {
        s.to_string()
    }
}

/// Splits one CSV line (RFC 4180 quoting, no embedded newlines); `None` if a quote is open.
pub fn split_csv_line(line: &str) -> Option<Vec<String>> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') => {
                if chars.peek() == Some(&'"') {
                    cur.push('"');
                    chars.next();
                } else {
                    quoted = false;
                }
            }
            (true, c) => cur.push(c),
            (false, '"') => quoted = true,
            (false, ',') => out.push(std::mem::take(&mut cur)),
            (false, c) => cur.push(c),
        }
    }
    if quoted {
        return None;
    }
    out.push(cur);
    Some(out)
}

/// Why a stored row could not be read back.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{0}")]
pub struct RowError(pub String);

impl SweepRecord {
    /// One CSV line (no newline), columns as [`CSV_HEADER`] (then
    /// [`CSV_STABILITY_COLUMNS`] when the row has stability). Floats are written in the shortest
    /// form that reads back to the same `f64`; empty fields stand for absent values.
    pub fn to_csv(&self) -> String {
        let c = &self.cell;
        let counts = self.counts.as_ref();
        let opt = |o: Option<String>| o.unwrap_or_default();
        let row = [
            self.id.to_string(),
            fmt_f(c.lat),
            fmt_f(c.lon),
            fmt_f(c.lat_lo),
            fmt_f(c.lat_hi),
            fmt_f(c.lon_lo),
            fmt_f(c.lon_hi),
            self.ratio_index.to_string(),
            self.j2.to_string(),
            self.vector[0].to_string(),
            self.vector[1].to_string(),
            self.vector[2].to_string(),
            fmt_f(self.deviation),
            opt(counts.and_then(|c| c.real_roots).map(|n| n.to_string())),
            opt(counts.map(|c| c.orientations_b.to_string())),
            opt(counts.map(|c| c.orientations_mirror.to_string())),
            opt(counts.map(|c| c.continuum.to_string())),
            self.certified.to_string(),
            self.micros.to_string(),
            csv_quote(self.error.as_deref().unwrap_or("")),
        ]
        .join(",");
        match &self.stability {
            None => row,
            Some(st) => format!(
                "{row},{},{},{}",
                st.k_beta,
                st.some_k_beta.as_text(),
                st.at_k_beta.as_text()
            ),
        }
    }

    /// One JSON object (a JSON Lines row); absent values are `null`; rationals are strings.
    /// With stability, the keys `k_beta` (a string), `lyapunov_some_k_beta` and
    /// `lyapunov_at_k_beta` (a number or the string `"undecided"`) follow.
    pub fn to_json(&self) -> serde_json::Value {
        let c = &self.cell;
        let counts = self.counts.as_ref();
        let mut v = serde_json::json!({
            "id": self.id,
            "lat": c.lat,
            "lon": c.lon,
            "lat_lo": c.lat_lo,
            "lat_hi": c.lat_hi,
            "lon_lo": c.lon_lo,
            "lon_hi": c.lon_hi,
            "ratio_index": self.ratio_index,
            "j2": self.j2.to_string(),
            "vector": self.vector.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
            "deviation": self.deviation,
            "real_roots": counts.and_then(|c| c.real_roots),
            "orientations_b": counts.map(|c| c.orientations_b),
            "orientations_mirror": counts.map(|c| c.orientations_mirror),
            "continuum": counts.map(|c| c.continuum),
            "certified": self.certified,
            "time_us": self.micros,
            "error": self.error,
        });
        if let (Some(st), Some(obj)) = (&self.stability, v.as_object_mut()) {
            let count = |c: &StabilityCount| match c {
                StabilityCount::Count(n) => serde_json::json!(n),
                StabilityCount::Undecided => serde_json::json!("undecided"),
            };
            obj.insert("k_beta".into(), st.k_beta.to_string().into());
            obj.insert("lyapunov_some_k_beta".into(), count(&st.some_k_beta));
            obj.insert("lyapunov_at_k_beta".into(), count(&st.at_k_beta));
        }
        v
    }

    /// Reads a row written by [`SweepRecord::to_csv`].
    pub fn from_csv(line: &str) -> Result<SweepRecord, RowError> {
        let f = split_csv_line(line).ok_or_else(|| RowError("unterminated quote".into()))?;
        let mut names: Vec<&str> = CSV_HEADER.split(',').collect();
        let plain = names.len();
        names.extend(CSV_STABILITY_COLUMNS.split(','));
        if f.len() != plain && f.len() != names.len() {
            return Err(RowError(format!(
                "{} fields, expected {plain} (or {} with stability)",
                f.len(),
                names.len()
            )));
        }
        names.truncate(f.len());
        let get = |name: &str| -> &str {
            match names.iter().position(|n| *n == name) {
                Some(i) => f[i].as_str(),
                None => "",
            }
        };
        let opt = |name: &str| -> Option<String> {
            let s = get(name);
            (!s.is_empty()).then(|| s.to_string())
        };
        build_record(&|n| opt(n))
    }

    /// Reads a row written by [`SweepRecord::to_json`].
    pub fn from_json(line: &str) -> Result<SweepRecord, RowError> {
        let v: serde_json::Value =
            serde_json::from_str(line).map_err(|e| RowError(format!("not JSON: {e}")))?;
        let obj = v
            .as_object()
            .ok_or_else(|| RowError("not a JSON object".into()))?;
        let get = |name: &str| -> Option<String> {
            match name {
                "v1" | "v2" | "v3" => {
                    let i = (name.as_bytes()[1] - b'1') as usize;
                    obj.get("vector")?.get(i)?.as_str().map(str::to_string)
                }
                _ => match obj.get(name)? {
                    serde_json::Value::Null => None,
                    serde_json::Value::String(s) => Some(s.clone()),
                    other => Some(other.to_string()),
                },
            }
        };
        build_record(&get)
    }
}

fn build_record(get: &dyn Fn(&str) -> Option<String>) -> Result<SweepRecord, RowError> {
    let need = |n: &str| get(n).ok_or_else(|| RowError(format!("missing field {n}")));
    fn num<T: std::str::FromStr>(n: &str, s: String) -> Result<T, RowError> {
        s.parse()
            .map_err(|_| RowError(format!("field {n}: \"{s}\" does not parse")))
    }
    let rat = |n: &str| -> Result<Rational, RowError> {
        let s = need(n)?;
        crate::exact::parse_number(&s).map_err(|e| RowError(format!("field {n}: {e}")))
    };
    let f = |n: &str| -> Result<f64, RowError> { num(n, need(n)?) };
    let cell = Cell {
        lat: f("lat")?,
        lon: f("lon")?,
        lat_lo: f("lat_lo")?,
        lat_hi: f("lat_hi")?,
        lon_lo: f("lon_lo")?,
        lon_hi: f("lon_hi")?,
    };
    let counts = match get("orientations_b") {
        None => None,
        Some(nb) => Some(Counts {
            real_roots: get("real_roots")
                .map(|s| num("real_roots", s))
                .transpose()?,
            orientations_b: num("orientations_b", nb)?,
            orientations_mirror: num("orientations_mirror", need("orientations_mirror")?)?,
            continuum: num("continuum", need("continuum")?)?,
        }),
    };
    Ok(SweepRecord {
        id: num("id", need("id")?)?,
        cell,
        ratio_index: num("ratio_index", need("ratio_index")?)?,
        j2: rat("j2")?,
        vector: [rat("v1")?, rat("v2")?, rat("v3")?],
        deviation: f("deviation")?,
        counts,
        certified: num("certified", need("certified")?)?,
        error: get("error"),
        micros: num("time_us", need("time_us")?)?,
        stability: match get("k_beta") {
            None => None,
            Some(kb) => Some(SweepStability {
                k_beta: crate::exact::parse_number(&kb)
                    .map_err(|e| RowError(format!("field k_beta: {e}")))?,
                some_k_beta: StabilityCount::parse(
                    "lyapunov_some_k_beta",
                    &need("lyapunov_some_k_beta")?,
                )?,
                at_k_beta: StabilityCount::parse(
                    "lyapunov_at_k_beta",
                    &need("lyapunov_at_k_beta")?,
                )?,
            }),
        },
    })
}
