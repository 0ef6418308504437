// Pointer, wheel and keyboard input on a canvas, turned into intentions: a
// click (or tap) at a point, an orbit by a drag, a zoom by the wheel or a
// pinch, a long press, and the editing keys. Knows nothing of the session.

/** A press that moves less than this many CSS pixels is a click (or tap). */
export const DRAG_THRESHOLD = 4;
/** A press held this long without moving closes the boundary (touch has no Enter). */
export const LONG_PRESS_MS = 600;
/** CSS pixels of a brush stroke's travel between two dabs of the load. */
export const BRUSH_SPACING = 8;
/** Camera steps for the keyboard. */
const KEY_ORBIT_PX = 12;
const KEY_ZOOM = 1.15;

/** What a key does on the view, or undefined. */
export function keyAction(event) {
  const ctrl = event.ctrlKey || event.metaKey;
  if (ctrl && (event.key === 'z' || event.key === 'Z' || event.key === 'y')) {
    return event.key === 'y' || event.shiftKey ? { edit: 'redo' } : { edit: 'undo' };
  }
  const camera = { ArrowLeft: [-KEY_ORBIT_PX, 0], ArrowRight: [KEY_ORBIT_PX, 0], ArrowUp: [0, -KEY_ORBIT_PX], ArrowDown: [0, KEY_ORBIT_PX] };
  if (camera[event.key]) return { orbit: camera[event.key] };
  switch (event.key) {
    case 'Enter': return { edit: 'close' };
    case 'Backspace': return { edit: 'removeLastPoint' };
    case 'Escape': return { edit: 'clear' };
    // The sculptors' view keys (Blender's numpad): front, side, top; F
    // frames the region, Home the whole surface.
    case '1': return { look: 'front' };
    case '3': return { look: 'side' };
    case '7': return { look: 'top' };
    case 'f': case 'F': return { frame: 'region' };
    case 'Home': return { frame: 'all' };
    case '+': case '=': return { zoom: 1 / KEY_ZOOM };
    case '-': return { zoom: KEY_ZOOM };
    default: return undefined;
  }
}

/**
 * Listens on `canvas` and calls `handlers`: `click(x, y)` in CSS pixels from
 * the canvas's corner, `orbit(dx, dy)`, `zoom(factor)`, `longPress()`,
 * `busy()` (true while input must wait), and the handle's: `grab(x, y)`
 * (true when a press takes the handle; its moves then go to `pull(x, y)`
 * and its release to `release()`), `hover(x, y)` for moves without a
 * press, and the strokes of the tool `tool()` names: `preview(points)`
 * while drawing, then `lasso(points)` or `circle(centre, edge)`; the load
 * tool's `paint(x, y, remove)` at the press and every few pixels of its
 * drag (false ends the stroke). `listen(target, type, handler, options)`
 * adds a listener that the caller removes later.
 */
export class Gestures {
  #canvas;
  #handlers;
  #press = null;
  #pointers = new Map();

  constructor(canvas, handlers, listen) {
    this.#canvas = canvas;
    this.#handlers = handlers;
    listen(canvas, 'pointerdown', (e) => this.#down(e));
    listen(canvas, 'pointermove', (e) => this.#move(e));
    listen(canvas, 'pointerup', (e) => this.#up(e));
    listen(canvas, 'pointercancel', (e) => this.#cancel(e));
    listen(canvas, 'wheel', (e) => this.#wheel(e), { passive: false });
    listen(canvas, 'contextmenu', (e) => e.preventDefault());
  }

  /** Forgets a press in progress (the view is going away). */
  stop() {
    this.#cancelPress();
  }

  #down(event) {
    if (this.#handlers.busy()) return;
    try {
      // Keep getting moves when the pointer leaves the canvas mid-drag.
      this.#canvas.setPointerCapture(event.pointerId);
    } catch {
      // A pointer the browser no longer tracks (a synthetic one) cannot be captured; carry on.
    }
    this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (this.#pointers.size === 1) {
      const press = { id: event.pointerId, x: event.clientX, y: event.clientY, moved: false, done: false };
      this.#press = press;
      const box = this.#canvas.getBoundingClientRect();
      const at = [event.clientX - box.left, event.clientY - box.top];
      if (this.#handlers.grab(...at)) {
        press.handle = true;
        // Where the pull is: the pointer, or for a pen its motion scaled by
        // the pressure (below).
        press.pulled = at;
        return;
      }
      // The lasso and the circle draw with a plain press; Alt (or a second
      // button) still orbits.
      const tool = this.#handlers.tool();
      // The load brush paints with a plain press and takes away with Alt;
      // Ctrl or a second button orbits.
      if (tool === 'load' && event.button === 0 && !event.ctrlKey && !event.metaKey) {
        press.brush = { remove: event.altKey, last: at };
        if (!this.#handlers.paint(...at, event.altKey)) press.brush = null;
        press.moved = true; // a brush stroke is never a click
        return;
      }
      if ((tool === 'lasso' || tool === 'circle') && event.button === 0 && !event.altKey && !event.ctrlKey && !event.metaKey) {
        press.stroke = [at];
        press.tool = tool;
        return;
      }
      press.timer = setTimeout(() => {
        if (this.#press === press && !press.moved) {
          press.done = this.#handlers.longPress();
        }
      }, LONG_PRESS_MS);
    } else {
      this.#cancelPress();
    }
  }

  #move(event) {
    const last = this.#pointers.get(event.pointerId);
    const box = this.#canvas.getBoundingClientRect();
    if (!last) {
      if (!this.#handlers.busy()) this.#handlers.hover(event.clientX - box.left, event.clientY - box.top);
      return;
    }
    if (this.#handlers.busy()) return;
    if (this.#press?.handle) {
      // A pen pulls at a rate of twice its pressure: 1 at the 0.5 a device
      // without pressure reports, finer when held lightly, faster pressed
      // hard. Any other pointer pulls to where it is.
      const rate = event.pointerType === 'pen' && event.pressure > 0 ? 2 * event.pressure : 1;
      const [px, py] = this.#press.pulled;
      this.#press.pulled = [px + rate * (event.clientX - last.x), py + rate * (event.clientY - last.y)];
      this.#handlers.pull(...this.#press.pulled);
      this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      return;
    }
    if (this.#press?.brush !== undefined) {
      const brush = this.#press.brush;
      const at = [event.clientX - box.left, event.clientY - box.top];
      // A dab every few pixels of travel: overlapping dabs build the load
      // up evenly along the stroke.
      if (brush && Math.hypot(at[0] - brush.last[0], at[1] - brush.last[1]) >= BRUSH_SPACING) {
        brush.last = at;
        if (!this.#handlers.paint(...at, brush.remove)) this.#press.brush = null;
      }
      this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      return;
    }
    if (this.#press?.stroke) {
      const press = this.#press;
      press.stroke.push([event.clientX - box.left, event.clientY - box.top]);
      press.moved ||= Math.hypot(event.clientX - press.x, event.clientY - press.y) > DRAG_THRESHOLD;
      this.#handlers.preview(press.stroke);
      this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
      return;
    }
    if (this.#pointers.size === 2) {
      // Pinch: the change in distance between the two fingers zooms.
      const other = [...this.#pointers.entries()].find(([id]) => id !== event.pointerId)[1];
      const before = Math.hypot(last.x - other.x, last.y - other.y);
      const after = Math.hypot(event.clientX - other.x, event.clientY - other.y);
      if (before > 0 && after > 0) this.#handlers.zoom(before / after);
    } else if (this.#press) {
      const press = this.#press;
      if (!press.moved && Math.hypot(event.clientX - press.x, event.clientY - press.y) > DRAG_THRESHOLD) {
        press.moved = true;
        clearTimeout(press.timer);
      }
      if (press.moved) this.#handlers.orbit(event.clientX - last.x, event.clientY - last.y);
    }
    this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  }

  #up(event) {
    const press = this.#press;
    this.#pointers.delete(event.pointerId);
    if (!press || press.id !== event.pointerId) return;
    clearTimeout(press.timer);
    this.#press = null;
    if (press.handle) {
      this.#handlers.release();
      return;
    }
    const box = this.#canvas.getBoundingClientRect();
    if (press.stroke && press.moved) {
      press.stroke.push([event.clientX - box.left, event.clientY - box.top]);
      this.#handlers.preview([]);
      if (press.tool === 'lasso') this.#handlers.lasso(press.stroke);
      else this.#handlers.circle(press.stroke[0], press.stroke.at(-1));
      return;
    }
    if (press.stroke) this.#handlers.preview([]);
    if (press.moved || press.done || this.#handlers.busy()) return;
    this.#handlers.click(event.clientX - box.left, event.clientY - box.top);
  }

  #cancel(event) {
    this.#pointers.delete(event.pointerId);
    this.#cancelPress();
  }

  #cancelPress() {
    if (this.#press) clearTimeout(this.#press.timer);
    if (this.#press?.handle) this.#handlers.release();
    if (this.#press?.stroke) this.#handlers.preview([]);
    this.#press = null;
  }

  #wheel(event) {
    event.preventDefault();
    if (this.#handlers.busy()) return;
    this.#handlers.zoom(Math.exp(event.deltaY * 0.0015));
  }
}
