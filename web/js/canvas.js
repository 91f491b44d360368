// Canvases drawn at the screen's device pixel ratio: the backing store is
// the CSS size times devicePixelRatio and the context is scaled by it, so
// the drawing code works in CSS pixels and lines stay sharp on high-DPI
// screens. A canvas that is not laid out (detached, hidden) keeps its
// attribute size at a ratio of 1.

/** The value of the custom property `name` of the page's style sheet, e.g. a colour. */
export function cssColor(name) {
  return getComputedStyle(document.documentElement).getPropertyValue(name).trim();
}

export class HiDpiCanvas {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.width = canvas.width; // CSS px
    this.height = canvas.height; // CSS px
    this.ratio = 1; // device px per CSS px
    this.resize();
  }

  /**
   * Matches the backing store to the CSS content size times the device
   * pixel ratio; returns whether it changed.
   */
  resize() {
    const c = this.canvas;
    const [w, h] = [c.clientWidth, c.clientHeight];
    if (w === 0 || h === 0) return false;
    const ratio = window.devicePixelRatio || 1;
    const [bw, bh] = [Math.round(w * ratio), Math.round(h * ratio)];
    const changed = c.width !== bw || c.height !== bh || this.ratio !== ratio;
    this.width = w;
    this.height = h;
    this.ratio = ratio;
    if (c.width !== bw) c.width = bw;
    if (c.height !== bh) c.height = bh;
    return changed;
  }

  /** Clears the whole backing store and sets the CSS-pixel transform. */
  begin() {
    const { ctx, canvas: c } = this;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, c.width, c.height);
    ctx.setTransform(c.width / this.width, 0, 0, c.height / this.height, 0, 0);
  }
}

/**
 * Calls `callback` when any of `canvases` changes size and when the device
 * pixel ratio changes (a window moved to another screen, a zoom), the
 * latter watched with matchMedia on the current resolution.
 */
export function watchResize(canvases, callback) {
  const observer = new ResizeObserver(() => callback());
  for (const c of canvases) observer.observe(c);
  const watchRatio = () => {
    const query = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    query.addEventListener(
      'change',
      () => {
        callback();
        watchRatio();
      },
      { once: true },
    );
  };
  watchRatio();
  return observer;
}
