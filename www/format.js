// What the page and the element show in words and numbers: readouts, the
// status sentence, alerts, and the message where no 3D view can start. One
// copy, imported by both.

/** A plain number with 6 significant digits, as the readouts show it. */
export const plain = (x) => String(Number(Number(x).toPrecision(6)));

/**
 * Fills every `[data-readout]` element under `root` from the readouts `r`
 * (by the element's key), numbers in plain form; keys `r` lacks are left.
 */
export function fillReadouts(root, r) {
  for (const element of root.querySelectorAll('[data-readout]')) {
    const value = r[element.dataset.readout];
    if (typeof value === 'number') element.textContent = plain(value);
    else if (typeof value === 'string') element.textContent = value;
    // Not known yet (an exact readout before its solve): shown as nothing.
    else if (value === null) element.textContent = '';
  }
}

/**
 * The status sentence under a view: `long` for the demo page, short for an
 * embedded element. The core writes it (one copy, shared with its tests).
 */
export function statusSentence(view, { long = true } = {}) {
  return view.status(long);
}

/** The message of anything thrown. */
export const messageOf = (error) => error?.message ?? String(error);

/** An alert box (`role="alert"`): `show(message)` shows it, `show(null)` hides it. */
export function alertBox(element) {
  return (message) => {
    if (!element) return;
    element.textContent = message ?? '';
    element.hidden = message == null;
  };
}

/**
 * Runs one edit: returns its result and hides the alert, or shows the
 * thrown error as `what: message` and returns undefined.
 */
export function attempt(show, what, action) {
  try {
    const result = action();
    show(null);
    return result;
  } catch (error) {
    show(`${what}: ${messageOf(error)}`);
    return undefined;
  }
}

/**
 * Where no 3D view can start (no WebGPU, no WebGL2): says so in words in
 * place of `container`'s content and in the alert. Returns the message.
 */
export function showNoGpu(container, show, error) {
  const message = `The 3D view cannot start: ${messageOf(error)}`;
  const note = document.createElement('p');
  note.className = 'no-gpu';
  note.textContent = message;
  container.replaceChildren(note);
  show(message);
  return message;
}
