#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

pub mod config;
pub mod error;
pub mod frame;
pub mod names;
pub mod plan;
pub mod runner;

use auv_core::current::MAX_CURRENT_SPEED;
use auv_core::sim::PAPER_DISTURBANCE;
use auv_core::{Current, Gains, ObserverGains};
use serde::Serialize;
use wasm_bindgen::prelude::*;

pub use config::{Config, Mission};
pub use error::{ErrorFields, MarginFields, WebError};
pub use frame::{Frame, FRAME_FIELDS, FRAME_LEN};
pub use names::{CONTROLLERS, CONTROLLER_NAMES, PRESET_NAMES};
pub use plan::{plan, Plan};
pub use runner::Runner;

/// What a call throws: a JS `Error` whose message is the text of `e` and
/// whose own properties are its [`ErrorFields`] (`kind`, then the fields of
/// that kind).
fn throw(e: WebError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    if let Ok(fields) = serde_wasm_bindgen::to_value(&e.fields()) {
        js_sys::Object::assign(&error, fields.unchecked_ref());
    }
    error.into()
}

fn serde_error(e: serde_wasm_bindgen::Error) -> JsValue {
    let msg = e.to_string();
    throw(WebError::Config(
        msg.strip_prefix("Error: ").unwrap_or(&msg).into(),
    ))
}

/// Refuses a key of the object `value` that the serialized default of `T`
/// does not have: serde-wasm-bindgen reads only the fields a struct knows,
/// so a misspelt name would otherwise be ignored without a word.
/// An array is refused too (serde-wasm-bindgen would read its missing
/// fields as defaults).
fn check_keys<T: Default + Serialize>(value: &JsValue, path: &str) -> Result<(), JsValue> {
    if js_sys::Array::is_array(value) {
        let what = path.strip_suffix('.').unwrap_or("the configuration");
        return Err(throw(WebError::Config(format!(
            "{what} must be an object, not an array"
        ))));
    }
    if !value.is_object() {
        return Ok(()); // the deserializer reports the wrong type
    }
    let known = serde_wasm_bindgen::to_value(&T::default()).map_err(serde_error)?;
    let given: &js_sys::Object = value.unchecked_ref();
    for key in js_sys::Object::keys(given).iter() {
        if !js_sys::Reflect::has(&known, &key).unwrap_or(false) {
            let known: &js_sys::Object = known.unchecked_ref();
            let expected: Vec<String> = js_sys::Object::keys(known)
                .iter()
                .filter_map(|k| k.as_string())
                .collect();
            return Err(throw(WebError::Config(format!(
                "unknown field `{path}{}`, expected one of {}",
                key.as_string().unwrap_or_default(),
                expected.join(", ")
            ))));
        }
    }
    Ok(())
}

fn read_gains(value: JsValue) -> Result<Gains, JsValue> {
    check_keys::<Gains>(&value, "gains.")?;
    serde_wasm_bindgen::from_value(value).map_err(serde_error)
}

fn read_observer(value: JsValue) -> Result<ObserverGains, JsValue> {
    check_keys::<ObserverGains>(&value, "observer.")?;
    serde_wasm_bindgen::from_value(value).map_err(serde_error)
}

fn read_current(value: JsValue) -> Result<Current, JsValue> {
    check_keys::<Current>(&value, "current.")?;
    serde_wasm_bindgen::from_value(value).map_err(serde_error)
}

fn read_mission(value: JsValue) -> Result<Option<Mission>, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(None);
    }
    check_keys::<Mission>(&value, "waypoints.")?;
    serde_wasm_bindgen::from_value(value)
        .map(Some)
        .map_err(serde_error)
}

fn read_config(value: JsValue) -> Result<Config, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(Config::default());
    }
    check_keys::<Config>(&value, "")?;
    if let Ok(gains) = js_sys::Reflect::get(&value, &JsValue::from_str("gains")) {
        check_keys::<Gains>(&gains, "gains.")?;
    }
    if let Ok(observer) = js_sys::Reflect::get(&value, &JsValue::from_str("observer")) {
        check_keys::<ObserverGains>(&observer, "observer.")?;
    }
    if let Ok(current) = js_sys::Reflect::get(&value, &JsValue::from_str("current")) {
        check_keys::<Current>(&current, "current.")?;
    }
    if let Ok(mission) = js_sys::Reflect::get(&value, &JsValue::from_str("waypoints")) {
        check_keys::<Mission>(&mission, "waypoints.")?;
    }
    serde_wasm_bindgen::from_value(value).map_err(serde_error)
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    serde_wasm_bindgen::to_value(value).map_err(|e| JsError::new(&e.to_string()).into())
}

/// A closed-loop run of the core [`auv_core::Simulation`] for the page.
///
/// Frames are typed arrays of [`FRAME_LEN`] numbers in the order of
/// [`frame_fields`] (`frameFields()` in JS); SI units as listed by
/// [`frame_units`].
///
/// Every refusal and every stop throws a JS `Error`: its `message` is the
/// text shown to the user, and its own properties are the
/// [`ErrorFields`] of the error — `kind` (`"param"`, `"config"`,
/// `"margin"`, `"deltaDenominator"`, `"nonFinite"`, `"diverged"`) and the
/// fields of that kind, for instance `param`, `value`, `reason` for a
/// refused number and `k2Bound`, `k2` for a stop at the margin `D_r`.
#[wasm_bindgen]
pub struct Sim {
    inner: Runner,
}

#[wasm_bindgen]
impl Sim {
    /// A run at `t = 0` from a configuration object (see [`Config`];
    /// `undefined` gives the default circle). Throws an `Error` naming the
    /// first bad value.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Sim, JsValue> {
        Ok(Sim {
            inner: Runner::new(read_config(config)?).map_err(throw)?,
        })
    }

    /// Replaces the whole configuration and resets. On error the run is
    /// left as it was.
    pub fn configure(&mut self, config: JsValue) -> Result<(), JsValue> {
        self.inner.configure(read_config(config)?).map_err(throw)
    }

    /// The configuration in use, as a plain object.
    #[wasm_bindgen(getter)]
    pub fn config(&self) -> Result<JsValue, JsValue> {
        to_js(self.inner.config())
    }

    /// Back to `t = 0`, keeping the configuration and any changed gains,
    /// observer tuning, disturbance, current and saturation.
    pub fn reset(&mut self) {
        self.inner.reset();
    }

    /// Takes up to `n` internal steps (stopping at the end of the run) and
    /// returns how many it took. Throws when the controller stops at its
    /// margin or the state diverges; the frames up to there stay readable
    /// with `takeFrames`, and `errorKind` says why until the run can go on.
    pub fn step(&mut self, n: u32) -> Result<u32, JsValue> {
        self.inner.step(n).map_err(throw)
    }

    /// The frames recorded since the last call, as one `Float64Array` of
    /// [`FRAME_LEN`] numbers per frame.
    #[wasm_bindgen(js_name = takeFrames)]
    pub fn take_frames(&mut self) -> Vec<f64> {
        self.inner.take_frames()
    }

    /// The current frame (after a stop: the last one that could be
    /// computed), as a `Float64Array`.
    pub fn current(&self) -> Vec<f64> {
        self.inner.current().to_vec()
    }

    /// The integrator state `[x, y, psi, u, v, r, delta, z_u, z_v, z_r,
    /// b_u, b_v, b_r, c_x, c_y]` (m, m, rad, m/s, m/s, rad/s, rad, N, N,
    /// N m, N, N, N m, m/s, m/s; the core's `STATE_NAMES`): the plant, the
    /// law's `delta`, then the compensated law's observer, its integral
    /// part and its estimate of the current, 0 for the paper's law), as a
    /// `Float64Array`.
    pub fn state(&self) -> Vec<f64> {
        self.inner.simulation().state().as_slice().to_vec()
    }

    /// Current time, s.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Length of the run, s.
    #[wasm_bindgen(getter)]
    pub fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// Internal RK4 step, s.
    #[wasm_bindgen(getter, js_name = stepSize)]
    pub fn step_size(&self) -> f64 {
        self.inner.simulation().scenario().step
    }

    /// Internal steps between two recorded frames.
    #[wasm_bindgen(getter, js_name = recordEvery)]
    pub fn record_every(&self) -> u32 {
        self.inner.config().record_every
    }

    /// Whether the run has reached its duration.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.inner.finished()
    }

    /// Why the run stopped (`"margin"`, `"deltaDenominator"`,
    /// `"nonFinite"`, `"diverged"`), or `""` while it can go on.
    #[wasm_bindgen(getter, js_name = errorKind)]
    pub fn error_kind(&self) -> String {
        self.inner.error().map_or("", |e| e.kind()).into()
    }

    /// The message of the error that stopped the run, or `""`.
    #[wasm_bindgen(getter, js_name = errorMessage)]
    pub fn error_message(&self) -> String {
        self.inner.error().map_or(String::new(), |e| e.to_string())
    }

    /// Changes the gains from now on, from `{C1, C2, C3, K1, K2}` (missing
    /// ones take the defaults). Clears a stop at the margin.
    #[wasm_bindgen(js_name = setGains)]
    pub fn set_gains(&mut self, gains: JsValue) -> Result<(), JsValue> {
        self.inner.set_gains(read_gains(gains)?).map_err(throw)
    }

    /// Changes the body-frame disturbance from now on: surge force `x` (N),
    /// sway force `y` (N), yaw moment `n` (N m).
    #[wasm_bindgen(js_name = setDisturbance)]
    pub fn set_disturbance(&mut self, x: f64, y: f64, n: f64) -> Result<(), JsValue> {
        self.inner.set_disturbance([x, y, n]).map_err(throw)
    }

    /// Changes the earth-fixed ocean current from now on, from
    /// `{current_speed, current_direction}` (m/s, at most
    /// [`max_current_speed`]; rad, the direction the water flows towards,
    /// from the earth x axis like `psi`; a missing value is 0). The state is
    /// kept: the velocity over the ground stays, the velocity relative to
    /// the water changes at once.
    #[wasm_bindgen(js_name = setCurrent)]
    pub fn set_current(&mut self, current: JsValue) -> Result<(), JsValue> {
        self.inner
            .set_current(read_current(current)?)
            .map_err(throw)
    }

    /// Speed of the ocean current in use, m/s.
    #[wasm_bindgen(getter, js_name = currentSpeed)]
    pub fn current_speed(&self) -> f64 {
        self.inner.config().current.speed
    }

    /// Direction of the ocean current in use, rad: where the water flows
    /// towards, measured like `psi` from the earth x axis.
    #[wasm_bindgen(getter, js_name = currentDirection)]
    pub fn current_direction(&self) -> f64 {
        self.inner.config().current.direction
    }

    /// Turns the clipping of each thrust to its rating on or off.
    #[wasm_bindgen(js_name = setSaturation)]
    pub fn set_saturation(&mut self, on: bool) -> Result<(), JsValue> {
        self.inner.set_saturation(on).map_err(throw)
    }

    /// The control law's name (one of [`controllers`]).
    #[wasm_bindgen(getter)]
    pub fn controller(&self) -> String {
        self.inner.config().controller.name().into()
    }

    /// Switches to the control law `name` (one of [`controllers`]) and
    /// resets, keeping scenario, gains, observer tuning, disturbance,
    /// current and saturation.
    #[wasm_bindgen(js_name = setController)]
    pub fn set_controller(&mut self, name: &str) -> Result<(), JsValue> {
        let mode = config::controller(name).map_err(throw)?;
        self.inner.set_controller(mode).map_err(throw)
    }

    /// Changes the compensated law's observer from now on, from
    /// `{L_obs, dis_max_force, dis_max_moment, K_int, K_cur}` (1/s, N, N m,
    /// 1/s, 1/s; missing ones take the defaults). No effect on the paper's
    /// law.
    #[wasm_bindgen(js_name = setObserver)]
    pub fn set_observer(&mut self, observer: JsValue) -> Result<(), JsValue> {
        self.inner
            .set_observer(read_observer(observer)?)
            .map_err(throw)
    }

    /// Switches to the scenario `name` (one of [`scenarios`]) and resets,
    /// keeping gains, observer tuning, disturbance, current and saturation.
    #[wasm_bindgen(js_name = setScenario)]
    pub fn set_scenario(&mut self, name: &str) -> Result<(), JsValue> {
        let preset = config::preset(name).map_err(throw)?;
        self.inner.set_scenario(preset).map_err(throw)
    }

    /// Tracks the waypoint mission `{points, cruise_speed, turn_radius}`
    /// (m, m/s, m; see [`Mission`]; `null` or `undefined`: the scenario's
    /// trajectory again) and resets. A refused mission throws with `param`
    /// (`waypoints`, `cruise_speed`, `turn_radius`) and, for a waypoint,
    /// its 0-based `index`; the run is left as it was.
    #[wasm_bindgen(js_name = setWaypoints)]
    pub fn set_waypoints(&mut self, mission: JsValue) -> Result<(), JsValue> {
        self.inner
            .set_waypoints(read_mission(mission)?)
            .map_err(throw)
    }

    /// The leg of the waypoint mission being tracked (1-based: leg `i`
    /// joins waypoints `i - 1` and `i`, a turn counting as the leg it leads
    /// into), or 0 without a mission.
    #[wasm_bindgen(getter)]
    pub fn leg(&self) -> usize {
        self.inner.leg()
    }

    /// The reference path `[x_d0, y_d0, x_d1, y_d1, ...]` (m) sampled every
    /// `dt` seconds over the run, as a `Float64Array`.
    #[wasm_bindgen(js_name = referencePath)]
    pub fn reference_path(&self, dt: f64) -> Result<Vec<f64>, JsValue> {
        self.inner.reference_path(dt).map_err(throw)
    }
}

/// The planned path of a waypoint mission `{points, cruise_speed,
/// turn_radius}` (see [`Mission`]) before any run: `{path, arrivalTime,
/// turnRadius}`, `path` the reference position `[x0, y0, x1, y1, ...]` (m)
/// every `dt` seconds (s) to the arrival at the last waypoint (s), and the
/// turn radius in use (m). Throws as `setWaypoints` does for a refused
/// mission.
#[wasm_bindgen(js_name = plannedPath)]
pub fn planned_path(mission: JsValue, dt: f64) -> Result<JsValue, JsValue> {
    let mission = read_mission(mission)?.unwrap_or_default();
    to_js(&plan(&mission, dt).map_err(throw)?)
}

/// The core's default turn radius at the cruise speed `cruise_speed`
/// (m/s), m (5.74 m at 1 m/s; docs/waypoints.md section 4). Throws for a
/// speed out of [0.2, 2] m/s.
#[wasm_bindgen(js_name = defaultTurnRadius)]
pub fn default_turn_radius(cruise_speed: f64) -> Result<f64, JsValue> {
    auv_core::waypoints::default_turn_radius(cruise_speed).map_err(|e| throw(WebError::Param(e)))
}

/// The survey and zigzag missions of the core
/// ([`auv_core::Waypoints::survey`], [`auv_core::Waypoints::zigzag`]), as
/// `[{name, points, cruise_speed}]` (m, m/s), for the page to start a
/// mission from.
#[wasm_bindgen(js_name = missionPresets)]
pub fn mission_presets() -> Result<JsValue, JsValue> {
    to_js(&names::mission_presets())
}

/// Names of the values of a frame, in order (the paper's symbols).
#[wasm_bindgen(js_name = frameFields)]
pub fn frame_fields() -> Vec<String> {
    FRAME_FIELDS.iter().map(|(n, _)| (*n).into()).collect()
}

/// Units of the values of a frame, in the order of [`frame_fields`].
#[wasm_bindgen(js_name = frameUnits)]
pub fn frame_units() -> Vec<String> {
    FRAME_FIELDS.iter().map(|(_, u)| (*u).into()).collect()
}

/// The scenarios accepted as `scenario` and by `setScenario`: the core's
/// [`auv_core::PRESETS`] in order, as an array of `{name, description}`.
#[wasm_bindgen]
pub fn scenarios() -> Result<JsValue, JsValue> {
    to_js(&names::scenario_menu())
}

/// The control laws accepted as `controller` and by `setController`: the
/// core's closed-loop [`auv_core::ControlMode`]s in order (`backstepping`,
/// the paper's; `compensated`), as an array of `{name, description,
/// observer}`, `observer` telling whether the law's frames carry the
/// disturbance observer's estimates. The open loop is not offered: the page
/// has no inputs for its thrust.
#[wasm_bindgen]
pub fn controllers() -> Result<JsValue, JsValue> {
    to_js(&names::controller_menu())
}

/// The default observer tuning of the compensated law,
/// `{L_obs, dis_max_force, dis_max_moment, K_int, K_cur}` (1/s, N, N m,
/// 1/s, 1/s).
#[wasm_bindgen(js_name = defaultObserver)]
pub fn default_observer() -> Result<JsValue, JsValue> {
    to_js(&ObserverGains::DEFAULT)
}

/// The project's default gains `{C1, C2, C3, K1, K2}` (K2 = 0.5).
#[wasm_bindgen(js_name = defaultGains)]
pub fn default_gains() -> Result<JsValue, JsValue> {
    to_js(&Gains::DEFAULT)
}

/// The gains printed in the paper (K2 = 2), with which the controller stops
/// at its margin `D_r`.
#[wasm_bindgen(js_name = printedGains)]
pub fn printed_gains() -> Result<JsValue, JsValue> {
    to_js(&Gains::AS_PRINTED)
}

/// The paper's disturbance `[X, Y, N]` = (5 N, 5 N, 2 N m), as a
/// `Float64Array`.
#[wasm_bindgen(js_name = paperDisturbance)]
pub fn paper_disturbance() -> Vec<f64> {
    PAPER_DISTURBANCE.to_vec()
}

/// The default ocean current, still water: `{current_speed,
/// current_direction}` (m/s, rad) of the core's `Current::NONE`.
#[wasm_bindgen(js_name = defaultCurrent)]
pub fn default_current() -> Result<JsValue, JsValue> {
    to_js(&Current::NONE)
}

/// The largest current speed `setCurrent` and the configuration accept,
/// m/s: the core's `MAX_CURRENT_SPEED`, the vehicle's rated speed.
#[wasm_bindgen(js_name = maxCurrentSpeed)]
pub fn max_current_speed() -> f64 {
    MAX_CURRENT_SPEED
}
