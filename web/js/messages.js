// What the page tells the user: the state of the page (body[data-state],
// which the style and the tests read), the status line, and the message box
// with its kind (`wasm`, `input`, `margin`, `stopped`, `bug`). The texts of
// a refusal and of a stop are built here from the fields of the module's
// Error (`kind`, `k2`, `k2Bound`, ...), never parsed out of its message.

const $ = (id) => document.getElementById(id);

/** The page's state: `loading`, `ready`, `running`, `paused`, `finished`, `stopped` or `failed`. */
export function setState(state) {
  document.body.dataset.state = state;
}

/** The status line. */
export function status(text) {
  $('status').textContent = text;
}

export function showMessage(kind, text) {
  const box = $('message');
  box.dataset.kind = kind;
  $('message-text').textContent = text;
  box.hidden = false;
}

/** Hides the message if it is of one of `kinds` (any, without arguments). */
export function clearMessage(...kinds) {
  const box = $('message');
  if (kinds.length === 0 || kinds.includes(box.dataset.kind)) {
    box.hidden = true;
    box.dataset.kind = '';
    $('message-text').textContent = '';
  }
}

/** A failure of the page itself, not of the model. */
export function reportBug(err) {
  const text = err instanceof Error ? err.message : String(err);
  showMessage('bug', `Internal error: ${text}. Please reload the page.`);
  setState('failed');
}

export function reportLoadFailure(e) {
  showMessage(
    'wasm',
    `WebAssembly failed to load (${e.message}). The simulation runs only as WebAssembly: ` +
      'use a current browser and open the page through a web server (make serve), not as a file.',
  );
  setState('failed');
  status('Not running.');
}

/** Reports a value the module refused; the previous one stays in effect. */
export function reportRefusal(e) {
  showMessage('input', `Invalid input: ${e.message}. The previous value stays in effect.`);
}

/**
 * Reports a mission the module refused: the waypoint concerned (the
 * error's 0-based `index`, numbered from 1 as on the track) or the input.
 */
export function reportMissionRefusal(e) {
  const where = Number.isInteger(e.index) ? ` at waypoint ${e.index + 1} (marked on the track)` : '';
  showMessage(
    'input',
    `Mission refused${where}: ${e.message}. The run keeps the last accepted mission; move or remove the waypoint, or change the value.`,
  );
}

/**
 * What to say about the stop `e` of a run: at the margin `D_r`, the K2 in
 * use and the K2 at which `D_r` vanishes, both fields of the error.
 */
export function stopText(e) {
  if (e.kind !== 'margin') {
    return `The run stopped: ${e.message}. Change a value and press Play, or Reset.`;
  }
  const advice = Number.isFinite(e.k2Bound)
    ? `K2 = ${e.k2} is too large at this speed: D_r vanishes at K2 = ${e.k2Bound.toFixed(3)} ` +
      '(docs/paper-notes.md section 3). Set K2 well below that and press Play, or Reset.'
    : 'Change a value and press Play, or Reset.';
  return `The controller stopped at its margin: ${e.message}. ${advice}`;
}

/**
 * Shows the stops of `runs` (each a run with `law`, `stopText` and its
 * `sim`); with several runs, each stop is named by its law.
 */
export function reportStops(runs) {
  const stopped = runs.filter((r) => r.stopText);
  const text = runs.length > 1 ? stopped.map((r) => `${r.law}: ${r.stopText}`).join('\n') : stopped[0].stopText;
  showMessage(stopped.some((r) => r.sim.errorKind === 'margin') ? 'margin' : 'stopped', text);
}
