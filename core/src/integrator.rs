//! Fixed-step classical Runge-Kutta integration, allocation-free.

use nalgebra::SVector;

/// A right-hand side `x_dot = f(t, x)`. Every closure
/// `FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>` is one. A
/// type of its own can mark [`Rhs::eval`] `#[inline(always)]` so that a
/// whole step of [`rk4_from_first_stage`] compiles into one body: the
/// stages' state derivatives then stay in registers instead of passing
/// through memory from one call to the next.
pub trait Rhs<const N: usize> {
    /// Why an evaluation can fail.
    type Error;

    /// `x_dot` at time `t` (s) and state `x`.
    fn eval(&mut self, t: f64, x: &SVector<f64, N>) -> Result<SVector<f64, N>, Self::Error>;
}

impl<const N: usize, E, F> Rhs<N> for F
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    type Error = E;

    #[inline(always)]
    fn eval(&mut self, t: f64, x: &SVector<f64, N>) -> Result<SVector<f64, N>, E> {
        self(t, x)
    }
}

/// One classical fourth-order Runge-Kutta step of size `h` from `(t, x)` for
/// `x_dot = f(t, x)`. A failing right-hand side stops the step and its error
/// is returned; `x` is untouched either way.
pub fn rk4<const N: usize, E>(
    mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    t: f64,
    x: &SVector<f64, N>,
    h: f64,
) -> Result<SVector<f64, N>, E> {
    let k1 = f(t, x)?;
    rk4_from_first_stage(&mut f, t, x, &k1, h)
}

/// [`rk4`] with the first stage `k1 = f(t, x)` already known (for example
/// kept from the end of the previous step): `f` is evaluated three times,
/// at `t + h/2` twice and at `t + h`. The result is that of [`rk4`] bit for
/// bit.
#[inline(always)]
pub fn rk4_from_first_stage<const N: usize, R: Rhs<N>>(
    f: &mut R,
    t: f64,
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> Result<SVector<f64, N>, R::Error> {
    let half = 0.5 * h;
    let k2 = f.eval(t + half, &(x + k1 * half))?;
    let k3 = f.eval(t + half, &(x + k2 * half))?;
    let k4 = f.eval(t + h, &(x + k3 * h))?;
    Ok(x + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn harmonic_oscillator_fourth_order() {
        // x'' = -x from (1, 0): exact (cos t, -sin t) at t = 1.
        let err = |n: usize| {
            let h = 1.0 / n as f64;
            let mut x = Vector2::new(1.0, 0.0);
            for i in 0..n {
                x = rk4(
                    |_, x: &Vector2<f64>| Ok::<_, ()>(Vector2::new(x[1], -x[0])),
                    i as f64 * h,
                    &x,
                    h,
                )
                .unwrap();
            }
            (x - Vector2::new(libm::cos(1.0), -libm::sin(1.0))).norm()
        };
        let ratio = err(10) / err(20);
        assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
    }

    #[test]
    fn a_given_first_stage_gives_the_same_step() {
        let f = |t: f64, x: &Vector2<f64>| Ok::<_, ()>(Vector2::new(x[1] * t, -libm::sin(x[0])));
        let (t, x, h) = (0.3, Vector2::new(0.7, -0.2), 0.05);
        let k1 = f(t, &x).unwrap();
        let mut calls = 0;
        let mut counted = |t: f64, x: &Vector2<f64>| {
            calls += 1;
            f(t, x)
        };
        let given = rk4_from_first_stage(&mut counted, t, &x, &k1, h);
        assert_eq!(given, rk4(f, t, &x, h));
        assert_eq!(calls, 3);
    }
}
