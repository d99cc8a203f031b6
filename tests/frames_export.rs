//! Issue 21: named orbital frames, attitude conventions and the export of initial conditions.
//!
//! - Each `OrbitalFrame`'s signed permutation against the frame built independently from the
//!   position and velocity of a circular orbit by its own definition (Orekit's `LOFType`).
//! - Quaternion, DCM and Euler angles of every frame agree with each other (the quaternion's
//!   rotation matrix is the DCM; the Euler angles rebuild it).
//! - The export against simulation: the rigid-gyrostat equations in inertial form (attitude
//!   quaternion and body rate; rotor momentum constant in the body; gravity-gradient torque
//!   `3 n^2 g x J g` with `g` the radial unit vector of the circular orbit, in the body frame),
//!   integrated with the crate's DOP853 for two orbits from the exported state: the attitude
//!   relative to the orbital frame stays constant to integrator accuracy (times the growth
//!   factor of small perturbations of an unstable equilibrium), and a wrong start moves it.

mod common;

use common::random_problem;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{parse_number, rational_to_f64_nearest};
use resultant_toolkit::gyrostat::bits_for;
use resultant_toolkit::gyrostat::{
    apply_conventions, apply_export, solve_report, EulerSequence, FrameOptions, InputOptions,
    Orbit, OrbitalFrame, Problem, QuaternionOrder, ReportOptions, ResultantDetail, SolveReport,
    SolveRequest,
};
use resultant_toolkit::ode::{dop853, FnSystem, Tolerances};

type V3 = [f64; 3];

fn cross(u: &V3, v: &V3) -> V3 {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn dot(u: &V3, v: &V3) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

fn unit(v: &V3) -> V3 {
    let n = dot(v, v).sqrt();
    v.map(|c| c / n)
}

fn neg(v: &V3) -> V3 {
    v.map(|c| -c)
}

const MU: f64 = 398600.4418;

/// A random circular orbit of radius `radius` km: (r, v), km and km/s.
fn circular_state(rng: &mut ChaCha8Rng, radius: f64) -> (V3, V3) {
    let u = unit(&[
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    ]);
    let t = [
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    ];
    let w = unit(&cross(&u, &t));
    let speed = (MU / radius).sqrt();
    (u.map(|c| c * radius), w.map(|c| c * speed))
}

/// Each frame by its own definition from (r, v), as Orekit's `LOFType` states them.
fn frame_by_definition(frame: OrbitalFrame, r: &V3, v: &V3) -> [V3; 3] {
    let (rh, vh, hh) = (unit(r), unit(v), unit(&cross(r, v)));
    match frame {
        // x along the velocity, y along the orbital momentum
        OrbitalFrame::Vnc => [vh, hh, cross(&vh, &hh)],
        // x along the position, z along the orbital momentum
        OrbitalFrame::Rsw | OrbitalFrame::Qsw | OrbitalFrame::Lvlh => [rh, cross(&hh, &rh), hh],
        // y along the velocity, z along the orbital momentum
        OrbitalFrame::Ntw => [cross(&vh, &hh), vh, hh],
        // x along the velocity, z along the orbital momentum
        OrbitalFrame::Tnw => [vh, cross(&hh, &vh), hh],
        // z towards the Earth, y opposite to the orbital momentum
        OrbitalFrame::LvlhCcsds => {
            let (y, z) = (neg(&hh), neg(&rh));
            [cross(&y, &z), y, z]
        }
    }
}

#[test]
fn frames_match_their_construction_from_position_and_velocity() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for _ in 0..50 {
        let radius = rng.random_range(6500.0..45000.0);
        let (r, v) = circular_state(&mut rng, radius);
        // the paper's frame: alpha along-track, beta the orbit normal, gamma radial outward
        let vnc = [unit(&v), unit(&cross(&r, &v)), unit(&r)];
        for frame in OrbitalFrame::ALL {
            let expected = frame_by_definition(frame, &r, &v);
            for (j, (i, s)) in frame.axes().into_iter().enumerate() {
                let got = vnc[i].map(|c| f64::from(s) * c);
                for m in 0..3 {
                    assert!(
                        (got[m] - expected[j][m]).abs() < 1e-14,
                        "{frame}: axis {j} {got:?} != {:?}",
                        expected[j]
                    );
                }
            }
        }
        // and the library's own frame of (r, v) encloses the same axes
        let text = |x: &V3| x.map(|c| format!("{c:e}")).join(",");
        let orbit = Orbit::from_flags(None, None, Some(&text(&r)), Some(&text(&v)), 64).unwrap();
        let axes = orbit.inertial.unwrap();
        for (m, axis) in axes.iter().enumerate() {
            for c in 0..3 {
                let mid = rational_to_f64_nearest(&axis[c].midpoint());
                assert!((mid - vnc[m][c]).abs() < 1e-12, "axis {m}");
                assert!(rational_to_f64_nearest(&axis[c].width()) < 1e-15);
            }
        }
        let n = rational_to_f64_nearest(&orbit.rate.midpoint());
        assert!((n - (MU / radius.powi(3)).sqrt()).abs() < 1e-12 * n);
    }
}

fn worked() -> Problem {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap()
}

fn report(p: &Problem, digits: usize, options: &FrameOptions) -> SolveReport {
    let request = SolveRequest::digits(digits);
    let solution = p.solve(&request);
    let ro = ReportOptions {
        resultant: ResultantDetail::None,
        id: None,
    };
    let mut r = solve_report(p, &solution, &request.k_beta, &ro);
    apply_conventions(&mut r, &solution, options);
    r
}

fn num(s: &str) -> f64 {
    rational_to_f64_nearest(&parse_number(s).unwrap_or_else(|e| panic!("{s}: {e}")))
}

/// The Hamilton rotation matrix of (w, x, y, z).
fn rotation(q: [f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

#[test]
fn quaternion_dcm_and_euler_angles_agree_in_every_frame() {
    let mut rng = ChaCha8Rng::seed_from_u64(2121);
    let mut problems = vec![worked()];
    problems.extend((0..3).map(|_| random_problem(&mut rng)));
    let sequences = [
        EulerSequence::S321,
        EulerSequence::S313,
        EulerSequence::S123,
    ];
    let mut checked = 0;
    for p in &problems {
        let base = report(p, 15, &FrameOptions::default());
        // the default options change nothing
        let mut plain = base.clone();
        plain.conventions = Default::default();
        assert_eq!(base, plain);
        assert!(base
            .orientations
            .iter()
            .all(|o| o.dcm.is_none() && o.euler_deg.is_none()));
        for frame in OrbitalFrame::ALL {
            for (k, order) in [QuaternionOrder::Wxyz, QuaternionOrder::Xyzw]
                .into_iter()
                .enumerate()
            {
                let options = FrameOptions {
                    frame,
                    order,
                    euler: Some(sequences[(k + checked) % 3]),
                    dcm: true,
                };
                let r = report(p, 15, &options);
                assert_eq!(r.conventions.frame, frame.as_str());
                assert_eq!(r.orientations.len(), base.orientations.len());
                for (o, b) in r.orientations.iter().zip(&base.orientations) {
                    // the body-frame vectors do not change
                    assert_eq!(
                        (&o.alpha, &o.beta, &o.gamma, &o.k),
                        (&b.alpha, &b.beta, &b.gamma, &b.k)
                    );
                    let q: Vec<f64> = o.quaternion.iter().map(|s| num(s)).collect();
                    let q = match order {
                        QuaternionOrder::Wxyz => [q[0], q[1], q[2], q[3]],
                        QuaternionOrder::Xyzw => [q[3], q[0], q[1], q[2]],
                    };
                    assert!(q[0] >= 0.0, "w >= 0");
                    let dcm = o.dcm.clone().unwrap().map(|row| row.map(|s| num(&s)));
                    // the DCM is C P: C = [alpha | beta | gamma], P the frame's permutation
                    let c =
                        [0, 1, 2].map(|i| [num(&b.alpha[i]), num(&b.beta[i]), num(&b.gamma[i])]);
                    let pm = frame.matrix();
                    let rq = rotation(q);
                    let sequence = options.euler.unwrap();
                    let angles = o
                        .euler_deg
                        .as_ref()
                        .unwrap()
                        .clone()
                        .map(|a| num(a.as_deref().expect("decided angle")).to_radians());
                    let re = sequence.dcm_f64(angles);
                    for i in 0..3 {
                        for j in 0..3 {
                            let cp: f64 = (0..3).map(|m| c[i][m] * f64::from(pm[m][j])).sum();
                            assert_eq!(cp, dcm[i][j], "{frame}: dcm = C P exactly");
                            assert!(
                                (rq[i][j] - dcm[i][j]).abs() < 1e-13,
                                "{frame} {order:?}: R(q) = dcm"
                            );
                            assert!(
                                (re[i][j] - dcm[i][j]).abs() < 1e-12,
                                "{frame} {sequence}: Euler angles rebuild the dcm"
                            );
                        }
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 4 * 7 * 2, "{checked}");
}

/// Integrates the gyrostat in inertial form from (p0, w0) for `orbits` orbits, sampling at
/// each orbit's end: returns the largest deviation of the body axes in the orbital frame from
/// `c0` (row m: orbital axis m in body coordinates, i.e. C_vnc<-B) and of the body rate from
/// `n beta`.
#[allow(clippy::too_many_arguments)]
fn drift(
    j: V3,
    h_rotor: V3,
    n: f64,
    p0: [f64; 4],
    w0: V3,
    orbit: [V3; 3],
    c0: [V3; 3],
    orbits: usize,
) -> f64 {
    let [a0, b0, g0] = orbit;
    // the radial unit vector of the circular orbit at time t (inertial)
    let radial = move |t: f64| -> V3 {
        let (s, c) = (n * t).sin_cos();
        [0, 1, 2].map(|i| c * g0[i] + s * a0[i])
    };
    let along = move |t: f64| -> V3 {
        let (s, c) = (n * t).sin_cos();
        [0, 1, 2].map(|i| -s * g0[i] + c * a0[i])
    };
    let sys = FnSystem::new(7, move |t, y: &[f64], dy: &mut [f64]| {
        let p = [y[0], y[1], y[2], y[3]];
        let w = [y[4], y[5], y[6]];
        // p: body -> inertial (v_N = R(p) v_B); the radial unit vector in the body frame
        let rm = rotation(p);
        let gn = radial(t);
        let g: V3 = [0, 1, 2].map(|i| (0..3).map(|m| rm[m][i] * gn[m]).sum());
        let jw: V3 = [0, 1, 2].map(|i| j[i] * w[i] + h_rotor[i]);
        let jg: V3 = [0, 1, 2].map(|i| j[i] * g[i]);
        let gyro = cross(&w, &jw);
        let grav = cross(&g, &jg);
        for i in 0..3 {
            dy[4 + i] = (-gyro[i] + 3.0 * n * n * grav[i]) / j[i];
        }
        // p' = p (x) (0, w) / 2
        let [pw, px, py, pz] = p;
        dy[0] = 0.5 * (-px * w[0] - py * w[1] - pz * w[2]);
        dy[1] = 0.5 * (pw * w[0] + py * w[2] - pz * w[1]);
        dy[2] = 0.5 * (pw * w[1] + pz * w[0] - px * w[2]);
        dy[3] = 0.5 * (pw * w[2] + px * w[1] - py * w[0]);
    });
    let period = 2.0 * std::f64::consts::PI / n;
    let times: Vec<f64> = (1..=orbits).map(|k| k as f64 * period).collect();
    let mut y0 = p0.to_vec();
    y0.extend_from_slice(&w0);
    let tol = Tolerances::new(1e-13, 1e-16).unwrap();
    let sol = dop853::integrate(&sys, 0.0, &y0, &times, &dop853::Dop853Options::new(tol)).unwrap();
    let mut worst: f64 = 0.0;
    for (t, y) in times.iter().zip(&sol.y) {
        let rm = rotation([y[0], y[1], y[2], y[3]]);
        let axes = [along(*t), b0, radial(*t)];
        for m in 0..3 {
            // orbital axis m in body coordinates: R(p)^T axis_N
            let body: V3 = [0, 1, 2].map(|i| (0..3).map(|l| rm[l][i] * axes[m][l]).sum());
            for i in 0..3 {
                worst = worst.max((body[i] - c0[m][i]).abs());
            }
        }
        for i in 0..3 {
            worst = worst.max((y[4 + i] - n * c0[1][i]).abs() / n);
        }
    }
    worst
}

#[test]
fn exported_state_stays_at_rest_in_the_orbital_frame() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (r, v) = circular_state(&mut rng, 6378.137 + 500.0);
    let text = |x: &V3| x.map(|c| format!("{c:e}")).join(",");
    let p = worked();
    let digits = 16;
    let request = SolveRequest::digits(digits);
    let solution = p.solve(&request);
    let options = FrameOptions {
        frame: OrbitalFrame::Lvlh,
        ..FrameOptions::default()
    };
    let orbit = Orbit::from_flags(
        None,
        None,
        Some(&text(&r)),
        Some(&text(&v)),
        bits_for(digits),
    )
    .unwrap();
    let mut report = solve_report(&p, &solution, &request.k_beta, &ReportOptions::default());
    apply_conventions(&mut report, &solution, &options);
    apply_export(&mut report, &solution, &options, &orbit);
    let j = [1.0, 2.0, 3.0];
    let vnc = [unit(&v), unit(&cross(&r, &v)), unit(&r)];
    let lvlh = frame_by_definition(OrbitalFrame::Lvlh, &r, &v);
    let mut mild = 0;
    for o in &report.orientations {
        let e = o.export.as_ref().unwrap();
        assert_eq!(e.frame, "lvlh");
        assert_eq!(e.quaternion, o.quaternion);
        let q4 = |q: &[String; 4]| [num(&q[0]), num(&q[1]), num(&q[2]), num(&q[3])];
        let qi = q4(e.quaternion_inertial.as_ref().unwrap());
        let n = num(&e.orbit_rate_rad_s);
        let w0 = e.omega_body_rad_s.clone().map(|s| num(&s));
        let h = e.rotor_momentum_nms.clone().map(|s| num(&s));
        let c0 = [&o.alpha, &o.beta, &o.gamma].map(|a| a.clone().map(|s| num(&s)));
        // the inertial quaternion is the LVLH one composed with LVLH built from (r, v):
        // C_BN = C_B,lvlh C_lvlh,N
        let rl = rotation(q4(&e.quaternion));
        let ri = rotation(qi);
        for i in 0..3 {
            for m in 0..3 {
                let composed: f64 = (0..3).map(|l| rl[i][l] * lvlh[l][m]).sum();
                assert!((composed - ri[i][m]).abs() < 1e-12, "C_BN from LVLH");
            }
        }
        // p = conj(q_inertial): body -> inertial
        let p0 = [qi[0], -qi[1], -qi[2], -qi[3]];
        let at_rest = drift(j, h, n, p0, w0, vnc, c0, 2);
        // the growth factor of small perturbations over two orbits (kick the rate by 1e-10 n)
        let kicked = [w0[0] + 1e-10 * n, w0[1], w0[2]];
        let growth = drift(j, h, n, p0, kicked, vnc, c0, 2) / 1e-10;
        let allowed = 1e-9f64.max(1e-13 * growth);
        println!("drift over two orbits {at_rest:.2e}, growth factor {growth:.2e}");
        assert!(
            at_rest < allowed,
            "exported equilibrium drifted by {at_rest:e} (growth factor {growth:e})"
        );
        if growth < 1e4 {
            mild += 1;
        }
        // a wrong start moves: the VNC quaternion taken as inertial, or the rotor momentum
        // of the wrong sign
        let q_vnc = [0, 1, 2, 3].map(|i| num(&report_vnc_quaternion(&solution, i, o)));
        let wrong_frame = drift(
            j,
            h,
            n,
            [q_vnc[0], -q_vnc[1], -q_vnc[2], -q_vnc[3]],
            w0,
            vnc,
            c0,
            1,
        );
        assert!(
            wrong_frame > 1e-2,
            "a wrong attitude is not at rest ({wrong_frame:e})"
        );
        let wrong_rotor = drift(j, h.map(|c| -c), n, p0, w0, vnc, c0, 1);
        assert!(
            wrong_rotor > 1e-6 && wrong_rotor > 1e3 * at_rest,
            "the rotor momentum matters ({wrong_rotor:e})"
        );
    }
    assert!(
        mild >= 1,
        "at least one equilibrium with a mild growth factor"
    );
}

/// The VNC quaternion (w, x, y, z) component `i` of the orientation `o` (the solution's own,
/// before --frame re-expressed it).
fn report_vnc_quaternion(
    solution: &resultant_toolkit::gyrostat::Solution,
    i: usize,
    o: &resultant_toolkit::gyrostat::OrientationReport,
) -> String {
    let printed = solution
        .printed
        .iter()
        .find(|p| p.alpha == o.alpha)
        .expect("the same orientation");
    printed.quaternion[i].clone()
}

#[test]
fn bad_orbits_are_rejected_with_the_option_named() {
    type Flags<'a> = (
        Option<&'a str>,
        Option<&'a str>,
        Option<&'a str>,
        Option<&'a str>,
    );
    let cases: [(Flags, &str); 8] = [
        ((None, None, None, None), "--export"),
        ((Some("0.001"), Some("500"), None, None), "--export"),
        ((Some("0"), None, None, None), "--mean-motion"),
        ((Some("x"), None, None, None), "--mean-motion"),
        ((None, Some("-6378.137"), None, None), "--altitude-km"),
        ((None, None, Some("7000,0,0"), None), "--v"),
        ((None, None, Some("7000,0,0"), Some("0,9,0")), "--v"),
        ((None, None, Some("7000,0"), Some("0,7.5,0")), "--r"),
    ];
    for ((n, h, r, v), field) in cases {
        let e = Orbit::from_flags(n, h, r, v, 64).unwrap_err();
        assert!(e.to_string().starts_with(field), "{e}");
    }
    // a circular orbit within the tolerance is accepted, and the altitude gives sqrt(mu/r^3)
    let rr = 7000.0f64;
    let vv = format!("0,{:e},0", (MU / rr).sqrt() * (1.0 + 1e-4));
    assert!(Orbit::from_flags(None, None, Some("7000,0,0"), Some(&vv), 64).is_ok());
    let o = Orbit::from_flags(None, Some("621.863"), None, None, 64).unwrap();
    let n = rational_to_f64_nearest(&o.rate.midpoint());
    assert!((n - (MU / rr.powi(3)).sqrt()).abs() < 1e-15);
}
