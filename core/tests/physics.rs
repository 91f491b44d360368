//! Whole-model checks of the plant and the control law against identities
//! that must hold exactly, or against independently computed values.

mod common;
use auv_core::controller::primary_controls;
use auv_core::integrator::rk4;
use auv_core::{Plant, VehicleParams};
use common::Rng;
use nalgebra::Vector3;

/// A body-frame velocity `[u, v, r]` from `rng`: m/s in [-2, 2] and
/// [-1, 1], rad/s in [-1, 1].
fn nu(rng: &mut Rng) -> Vector3<f64> {
    Vector3::new(
        rng.uniform(-2.0, 2.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    )
}

fn jubilee() -> Plant {
    Plant::new(&VehicleParams::JUBILEE).unwrap()
}

/// With tau = 0 and no disturbance, the energy of the symmetric part of M
/// never increases along free motion, from many initial velocities.
#[test]
fn free_motion_energy_never_increases() {
    let plant = jubilee();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let zero = Vector3::zeros();
    for _ in 0..200 {
        let mut nu = nu(&mut rng);
        let mut e = plant.kinetic_energy(&nu);
        let e0 = e;
        for _ in 0..2000 {
            nu = rk4(
                |_, n: &Vector3<f64>| Ok::<_, ()>(plant.nu_dot(n, &zero, &zero)),
                0.0,
                &nu,
                0.005,
            )
            .unwrap();
            let e_next = plant.kinetic_energy(&nu);
            assert!(
                e_next <= e * (1.0 + 1e-12),
                "energy rose: {e} -> {e_next} at {nu}"
            );
            e = e_next;
        }
        // 10 s of free motion dissipates most of it.
        assert!(e < 0.5 * e0, "{e} of {e0}");
    }
}

/// The transformed sway equation (11),
/// `vbar_dot = -alpha u r - beta vbar + gamma r`, holds for the full plant
/// with its off-diagonal inertia and damping, whatever the yaw moment.
#[test]
fn transformed_sway_equation_holds_for_full_model() {
    let plant = jubilee();
    let c = *plant.coefficients();
    let mut rng = Rng(42);
    for _ in 0..1000 {
        let nu = nu(&mut rng);
        let tau = Vector3::new(rng.uniform(-30.0, 30.0), 0.0, rng.uniform(-8.0, 8.0));
        let dis_v = rng.uniform(-5.0, 5.0);
        let a = plant.nu_dot(&nu, &tau, &Vector3::new(0.0, dis_v, 0.0));
        let (u, v, r) = (nu[0], nu[1], nu[2]);
        let vbar = v + c.eps() * r;
        let vbar_dot = a[1] + c.eps() * a[2];
        let model = -c.alpha() * u * r - c.beta(v) * vbar + c.gamma(v, r) * r + dis_v / c.m22;
        assert!((vbar_dot - model).abs() < 1e-12, "{vbar_dot} vs {model}");
    }
}

/// The primary controls (12) invert the plant exactly:
/// u_dot = taubar_u and r_dot = taubar_r.
#[test]
fn primary_controls_invert_the_plant() {
    let plant = jubilee();
    let c = *plant.coefficients();
    let mut rng = Rng(7);
    for _ in 0..1000 {
        let nu = nu(&mut rng);
        let (tbu, tbr) = (rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        let (tau_u, tau_r) = primary_controls(&c, &nu, tbu, tbr);
        let a = plant.nu_dot(&nu, &Vector3::new(tau_u, 0.0, tau_r), &Vector3::zeros());
        assert!((a[0] - tbu).abs() < 1e-12, "u_dot {} vs {tbu}", a[0]);
        assert!((a[2] - tbr).abs() < 1e-12, "r_dot {} vs {tbr}", a[2]);
    }
}
