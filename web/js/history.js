// The recorded frames of the current run, stored flat in one growing
// Float64Array (a frame is `fields.length` numbers, in the order the wasm
// module reports with frameFields()).

export class History {
  /** @param {string[]} fields names of the values of a frame */
  constructor(fields) {
    this.fields = fields;
    this.stride = fields.length;
    this.index = Object.fromEntries(fields.map((name, i) => [name, i]));
    this.data = new Float64Array(this.stride * 1024);
    this.length = 0; // frames
  }

  clear() {
    this.length = 0;
  }

  /** Appends frames given flat, as Sim.takeFrames() returns them. */
  append(flat) {
    const n = flat.length / this.stride;
    if (!Number.isInteger(n)) {
      throw new Error(`frame data of length ${flat.length} is not a multiple of ${this.stride}`);
    }
    const needed = (this.length + n) * this.stride;
    if (needed > this.data.length) {
      let size = this.data.length;
      while (size < needed) size *= 2;
      const grown = new Float64Array(size);
      grown.set(this.data.subarray(0, this.length * this.stride));
      this.data = grown;
    }
    this.data.set(flat, this.length * this.stride);
    this.length += n;
  }

  /** Value `name` of frame `i`. */
  get(i, name) {
    return this.data[i * this.stride + this.index[name]];
  }

  /** Column index of `name`; throws for an unknown name. */
  column(name) {
    const c = this.index[name];
    if (c === undefined) throw new Error(`no frame field named ${name}`);
    return c;
  }

  /** The whole run as CSV: a header of field names, one row per frame. */
  toCsv() {
    const rows = [this.fields.join(',')];
    for (let i = 0; i < this.length; i++) {
      const row = this.data.subarray(i * this.stride, (i + 1) * this.stride);
      rows.push(Array.from(row, String).join(','));
    }
    return `${rows.join('\n')}\n`;
  }
}

/**
 * Several runs as one CSV: a `law` column (the controller's name) before
 * the frame fields, then the rows of each run in turn.
 * @param {{law: string, history: History}[]} runs
 */
export function lawsCsv(runs) {
  const rows = [['law', ...runs[0].history.fields].join(',')];
  for (const { law, history } of runs) {
    for (let i = 0; i < history.length; i++) {
      const row = history.data.subarray(i * history.stride, (i + 1) * history.stride);
      rows.push(`${law},${Array.from(row, String).join(',')}`);
    }
  }
  return `${rows.join('\n')}\n`;
}
