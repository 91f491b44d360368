// The page's own settings, in one place. Everything about the model (names
// of scenarios, controllers, parameters and frame fields, defaults, units)
// comes from the wasm module instead; the colours are the custom
// properties of style.css, named here.

// ---- running ----------------------------------------------------------------

// "As fast as possible": step in chunks for this long per animation frame,
// then draw.
export const MAX_SPEED_BUDGET_MS = 20;
export const MAX_SPEED_CHUNK = 2000; // internal steps, 20 s of simulated time
// At a chosen speed, a longer pause between two animation frames (a hidden
// tab) counts as this much wall time, s.
export const MAX_FRAME_WALL = 0.1;

// ---- the track --------------------------------------------------------------

// The reference path is sampled every this many seconds for drawing.
export const PATH_DT = 0.2; // s
// A path sampled every PATH_DT = 0.2 s moves at most 0.7 m (3.35 m/s, the
// printed sinusoid) between samples; a longer gap is a jump of the printed
// trajectories and is left undrawn.
export const PATH_GAP = 2.0; // m

// JUBILEE's hull: a 0.25 m diameter cylinder 1.065 m long (Table I of the
// paper).
export const HULL_LENGTH = 1.065; // m
export const HULL_BEAM = 0.25; // m
// Below this drawn length a ring marks where the hull is, CSS px.
export const HULL_RING_BELOW = 24;

// Zoom limits of the track view, CSS px per metre.
export const MIN_SCALE = 0.05;
export const MAX_SCALE = 2000;

// The current's arrow in the track's top right corner, CSS px: its length,
// the badge around it (the arrow and its label below) and its distance from
// the edges. While the view fits itself, the track is kept out of the badge.
export const CURRENT_ARROW = { length: 40, width: 84, height: 70, margin: 10 };

// The waypoint editor: a waypoint's circle and how near a press must be to
// take it, CSS px; the grid a waypoint snaps to, m; the area an empty
// mission shows, [x0, x1, y0, y1] in m (a first leg needs 34.8 m at 1 m/s
// for the start from rest).
export const WAYPOINT_RADIUS = 6;
export const WAYPOINT_HIT = 10;
export const WAYPOINT_SNAP = 0.1;
export const MISSION_AREA = [-20, 140, -20, 120];
// A mission's run lasts until this long after its last waypoint, s.
export const MISSION_TAIL = 30;

// ---- units shown ------------------------------------------------------------

// Angles are rad in the module and degrees on the page where an input or a
// readout says so (data-display="deg").
export const DEG_PER_RAD = 180 / Math.PI;

// ---- colours and text -------------------------------------------------------

/** Custom properties of style.css, by role. */
export const COLORS = {
  path: '--path', // the reference path and point
  runs: ['--trail', '--trail-2'], // one run, or the two laws compared
  hull: '--hull',
  current: '--current', // the ocean current's arrow
  panel: '--panel', // the background of the arrow's badge
  grid: '--grid',
  text: '--muted',
  frame: '--frame', // a plot's frame
  waypoint: '--waypoint', // the mission's waypoints
  invalid: '--bad', // a waypoint the module refused
};

export const CANVAS_FONT = '11px system-ui, sans-serif';

// ---- the form ---------------------------------------------------------------

// Inputs of the model's parameters carry its public name as data-param.
export const INPUTS = {
  gains: 'fieldset.gains input[data-param]',
  observer: 'fieldset.observer input[data-param]',
  disturbance: 'fieldset.disturbance input[data-param]',
  current: 'fieldset.current input[data-param]',
  mission: 'fieldset.mission input[data-param]',
};

// ---- the plots --------------------------------------------------------------

/**
 * The time plots: canvas id and series (frame field, label, colour as a
 * custom property of style.css).
 */
export const PLOTS = [
  {
    id: 'plot-pos',
    series: [
      { field: 'x_e', label: 'x_e', color: '--series-1' },
      { field: 'y_e', label: 'y_e', color: '--series-2' },
    ],
  },
  { id: 'plot-psi', series: [{ field: 'psi_e', label: 'ψ_e', color: '--series-3' }] },
  {
    id: 'plot-rpm',
    series: [
      { field: 'n_p', label: 'n_p', color: '--series-4' },
      { field: 'n_s', label: 'n_s', color: '--series-5' },
    ],
  },
];
