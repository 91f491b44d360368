// The user's waypoint mission: the points (m) with the cruise speed and the
// turn radius, the one selected and the one the module refused, drawn over
// the track, edited with the pointer (a click on the track adds a
// waypoint, a drag moves one), and kept in the page's URL
// (`#wp=x1,y1;x2,y2;...&v=1&R=5.74`) so that a link shares it. The module
// builds and checks the mission (plannedPath, setWaypoints); nothing of it
// is computed here.

import { cssColor } from './canvas.js';
import { CANVAS_FONT, COLORS, WAYPOINT_HIT, WAYPOINT_RADIUS, WAYPOINT_SNAP } from './constants.js';

/** `v` rounded to the editor's grid, WAYPOINT_SNAP metres. */
const snap = (v) => Number((Math.round(v / WAYPOINT_SNAP) * WAYPOINT_SNAP).toFixed(6));

export class MissionEditor {
  constructor() {
    /** The waypoints `[x, y]`, m. */
    this.points = [];
    /** Cruise speed, m/s; turn radius, m, or null for the module's default. */
    this.cruiseSpeed = 1;
    this.turnRadius = null;
    /** Index (0-based) of the selected waypoint, or -1. */
    this.selected = -1;
    /** Index (0-based) of the waypoint the module refused, or -1. */
    this.invalid = -1;
    /** Whether the editor takes the pointer (the mission scenario is chosen). */
    this.active = false;
    /** Called after every edit. */
    this.onedit = null;
    this.colors = {
      point: cssColor(COLORS.waypoint),
      invalid: cssColor(COLORS.invalid),
      text: cssColor(COLORS.text),
      panel: cssColor(COLORS.panel),
    };
  }

  /** The mission as the module takes it: `{points, cruise_speed, turn_radius}` (m, m/s, m). */
  mission() {
    const m = { points: this.points.map((p) => [...p]), cruise_speed: this.cruiseSpeed };
    if (this.turnRadius !== null) m.turn_radius = this.turnRadius;
    return m;
  }

  /** Replaces the mission (points in m, speed m/s, radius m or null); nothing selected. */
  load(points, cruiseSpeed = 1, turnRadius = null) {
    this.points = points.map(([x, y]) => [x, y]);
    this.cruiseSpeed = cruiseSpeed;
    this.turnRadius = turnRadius;
    this.selected = -1;
    this.invalid = -1;
  }

  edited() {
    this.onedit?.();
  }

  /** Adds a waypoint at the world point (m), snapped to the grid, after the last; selects it. */
  add(x, y) {
    this.points.push([snap(x), snap(y)]);
    this.selected = this.points.length - 1;
    this.edited();
  }

  /** Moves waypoint `i` to the world point (m), snapped; `done` once the drag ends. */
  move(i, x, y, done) {
    this.points[i] = [snap(x), snap(y)];
    if (done) this.edited();
  }

  /** Removes the selected waypoint; false if none is. */
  removeSelected() {
    if (this.selected < 0) return false;
    this.points.splice(this.selected, 1);
    this.selected = Math.min(this.selected, this.points.length - 1);
    this.edited();
    return true;
  }

  clear() {
    this.load([], this.cruiseSpeed, this.turnRadius);
    this.edited();
  }

  /** The waypoint within WAYPOINT_HIT CSS px of the canvas point, the nearest, or -1. */
  hit(view, px, py) {
    let best = -1;
    let bestD = WAYPOINT_HIT;
    this.points.forEach(([x, y], i) => {
      const [sx, sy] = view.toScreen(x, y);
      const d = Math.hypot(sx - px, sy - py);
      if (d <= bestD) [best, bestD] = [i, d];
    });
    return best;
  }

  /** The waypoints as circles numbered from 1, the selected filled, the refused ringed in red. */
  draw(view) {
    const { ctx } = view;
    const points = this.active ? this.points : [];
    ctx.font = CANVAS_FONT;
    points.forEach(([x, y], i) => {
      const [sx, sy] = view.toScreen(x, y);
      const bad = i === this.invalid;
      ctx.lineWidth = 2;
      ctx.strokeStyle = bad ? this.colors.invalid : this.colors.point;
      ctx.fillStyle = i === this.selected ? ctx.strokeStyle : this.colors.panel;
      ctx.beginPath();
      ctx.arc(sx, sy, WAYPOINT_RADIUS, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      if (bad) {
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.arc(sx, sy, WAYPOINT_RADIUS + 5, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.fillStyle = bad ? this.colors.invalid : this.colors.text;
      ctx.fillText(String(i + 1), sx + WAYPOINT_RADIUS + 3, sy - WAYPOINT_RADIUS - 2);
    });
    // For tests and tools: the count, the selected and the refused (0-based, or empty).
    const d = view.canvas.dataset;
    d.waypoints = this.active ? String(this.points.length) : '';
    d.selected = this.selected >= 0 ? String(this.selected) : '';
    d.invalidWaypoint = this.invalid >= 0 ? String(this.invalid) : '';
  }

  /** The URL fragment of the mission: `wp=x1,y1;x2,y2;...&v=1` and `&R=` unless the radius is the default. */
  toHash() {
    const wp = this.points.map(([x, y]) => `${x},${y}`).join(';');
    let hash = `wp=${wp}&v=${this.cruiseSpeed}`;
    if (this.turnRadius !== null) hash += `&R=${this.turnRadius}`;
    return hash;
  }

  /**
   * Loads the mission of a URL fragment (`#wp=...&v=...&R=...`); false if
   * it has none. A number that does not parse is kept as NaN, for the
   * module to refuse by name.
   */
  fromHash(hash) {
    const params = new URLSearchParams(hash.replace(/^#/, ''));
    const wp = params.get('wp');
    if (wp === null) return false;
    const points = wp === '' ? [] : wp.split(';').map((p) => p.split(',').map(Number));
    const v = params.get('v');
    const R = params.get('R');
    this.load(
      points.map(([x, y]) => [x, y ?? Number.NaN]),
      v === null ? 1 : Number(v),
      R === null || R === '' ? null : Number(R),
    );
    return true;
  }
}
