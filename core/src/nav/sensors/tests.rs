//! Sensor statistics against their settings, from long runs.

use super::*;

const STEP: f64 = 0.01;

fn still(x: f64, y: f64) -> Truth {
    Truth {
        position: [x, y],
        psi: 0.3,
        velocity: [1.0, 0.0],
        r: 0.01,
    }
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    (m, var.sqrt())
}

#[test]
fn dvl_and_compass_noise_match_their_settings() {
    let mut s = Sensors::new(SensorSettings::default(), STEP, 3).unwrap();
    let truth = still(50.0, 0.0);
    let (mut du, mut dv, mut psi) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..400_000 {
        let m = s.sample(k, &truth);
        if let Some((z, sigma)) = m.dvl {
            assert_eq!(sigma, 0.012);
            du.push(z[0] - 1.0);
            dv.push(z[1]);
        }
        if let Some(c) = m.compass {
            psi.push(c - 0.3);
        }
    }
    // 5 Hz and 10 Hz over 4000 s.
    assert_eq!((du.len(), psi.len()), (20_000, 40_000));
    for (name, v, sigma) in [
        ("u", &du, 0.012),
        ("v", &dv, 0.012),
        ("psi", &psi, 0.5f64.to_radians()),
    ] {
        let (m, sd) = mean_std(v);
        let se = sigma / (v.len() as f64).sqrt();
        assert!(m.abs() < 4.0 * se, "{name}: mean {m}");
        assert!(
            (sd / sigma - 1.0).abs() < 0.03,
            "{name}: std {sd} against {sigma}"
        );
    }
}

#[test]
fn the_gyro_bias_is_gauss_markov_with_its_time_constant() {
    let mut set = SensorSettings::default();
    set.heading.gyro_bias_tau = 2.0;
    set.heading.gyro_bias_sigma = 0.01;
    let mut s = Sensors::new(set, 0.02, 11).unwrap();
    let truth = still(0.0, 0.0);
    let (mut bias, mut white) = (Vec::new(), Vec::new());
    for k in 0..400_000 {
        let b = s.gyro_bias();
        let g = s.sample(k, &truth).gyro.unwrap();
        white.push(g - truth.r - b);
        bias.push(b);
    }
    let (_, sd) = mean_std(&bias);
    assert!((sd / 0.01 - 1.0).abs() < 0.05, "bias std {sd}");
    // 4000 correlation times: the standard's relative standard error is
    // about sqrt(tau / T) = 1.6 %. Autocorrelation at one correlation time
    // (100 samples): 1/e.
    let n = bias.len() - 100;
    let c0: f64 = bias[..n].iter().map(|b| b * b).sum();
    let c1: f64 = (0..n).map(|i| bias[i] * bias[i + 100]).sum();
    assert!(
        (c1 / c0 - (-1.0f64).exp()).abs() < 0.05,
        "autocorrelation {}",
        c1 / c0
    );
    // White part: density times sqrt(rate).
    let (m, sd) = mean_std(&white);
    let sigma = 3.4e-4 * 50f64.sqrt();
    assert!(m.abs() < 4.0 * sigma / (white.len() as f64).sqrt());
    assert!(
        (sd / sigma - 1.0).abs() < 0.01,
        "white std {sd} against {sigma}"
    );
}

#[test]
fn usbl_fixes_arrive_late_with_range_dependent_noise() {
    let mut s = Sensors::new(SensorSettings::default(), STEP, 5).unwrap();
    // 100 m out, 20 m down: slant 102 m, sigma 0.5 % of it plus 0.3 m.
    let truth = still(60.0, 80.0);
    let sigma = 0.005 * (100f64 * 100.0 + 400.0).sqrt() + 0.3;
    let mut dx = Vec::new();
    for k in 0..2_000_000u64 {
        if let Some(f) = s.sample(k, &truth).fix {
            let t = k as f64 * STEP;
            assert!((t - f.time - 0.5).abs() < 1e-9, "fix of {} at {t}", f.time);
            assert!((f.time - f.time.round()).abs() < 1e-9);
            assert!((f.sigma - sigma).abs() < 1e-12);
            dx.push(f.position[0] - 60.0);
            dx.push(f.position[1] - 80.0);
        }
    }
    assert_eq!(dx.len(), 2 * 20_000);
    let (m, sd) = mean_std(&dx);
    assert!(m.abs() < 4.0 * sigma / (dx.len() as f64).sqrt());
    assert!(
        (sd / sigma - 1.0).abs() < 0.02,
        "fix std {sd} against {sigma}"
    );
}

#[test]
fn dropouts_and_outages_take_samples_away() {
    let mut set = SensorSettings::default();
    set.usbl.dropout = 0.25;
    set.dvl.outages[1] = [100.0, 300.0];
    let mut s = Sensors::new(set, STEP, 9).unwrap();
    let (mut fixes, mut dvl_in_outage, mut dvl) = (0, 0, 0);
    for k in 0..400_000u64 {
        let m = s.sample(k, &still(10.0, 10.0));
        fixes += usize::from(m.fix.is_some());
        let t = k as f64 * STEP;
        if m.dvl.is_some() {
            dvl += 1;
            dvl_in_outage += usize::from((100.0..300.0).contains(&t));
        }
    }
    // 4000 fixes, a quarter lost: 3000 +- 4 standard deviations (27).
    assert!((fixes as f64 - 3000.0).abs() < 110.0, "{fixes} fixes");
    assert_eq!(dvl_in_outage, 0);
    assert_eq!(dvl, 20_000 - 1000);
}

#[test]
fn bad_settings_are_refused_by_name() {
    let step = STEP;
    type Edit = fn(&mut SensorSettings);
    let cases: [(&str, Edit); 8] = [
        ("dvl_sigma_speed", |s| s.dvl.sigma_speed = -0.01),
        ("compass_sigma", |s| s.heading.compass_sigma = f64::NAN),
        ("gyro_rate", |s| s.heading.gyro_rate = 0.0),
        ("gyro_rate", |s| s.heading.gyro_rate = 300.0), // not a whole number of 0.01 s steps
        ("dvl_rate", |s| s.dvl.rate = 7.0),             // not a whole number of gyro periods
        ("usbl_latency", |s| s.usbl.latency = 3.5),     // more than 3 fix periods
        ("usbl_latency", |s| s.usbl.latency = 0.51),    // not a whole number of gyro periods
        ("usbl_dropout", |s| s.usbl.dropout = 1.0),
    ];
    for (name, edit) in cases {
        let mut set = SensorSettings::default();
        edit(&mut set);
        let e = Sensors::new(set, step, 0).unwrap_err();
        assert_eq!(e.name, name, "{e}");
    }
    let mut set = SensorSettings::default();
    set.dvl.outages[2] = [5.0, 4.0];
    let e = set.validate(step).unwrap_err();
    assert_eq!((e.name, e.index), ("dvl_outages", Some(2)));
    assert!(SensorSettings::default().validate(step).is_ok());
}

#[test]
fn a_restored_state_repeats_the_noise() {
    let mut s = Sensors::new(SensorSettings::default(), STEP, 21).unwrap();
    let truth = still(30.0, 40.0);
    for k in 0..1234 {
        s.sample(k, &truth);
    }
    let saved = s.save();
    let a: Vec<Measurements> = (1234..2000).map(|k| s.sample(k, &truth)).collect();
    let mut t = Sensors::new(SensorSettings::default(), STEP, 99).unwrap();
    t.restore(&saved);
    let b: Vec<Measurements> = (1234..2000).map(|k| t.sample(k, &truth)).collect();
    assert_eq!(a, b);
}
